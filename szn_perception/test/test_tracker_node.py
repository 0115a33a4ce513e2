"""The pedestrian_tracker node in a real rclpy context: detections in, step snapshots out."""
import math
import time
from pathlib import Path

import pytest
import rclpy
import yaml
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Pose, PoseArray
from nav_msgs.msg import Odometry
from rclpy.parameter import Parameter
from rclpy.qos import qos_profile_sensor_data
from rclpy.serialization import serialize_message
from rosgraph_msgs.msg import Clock

from szn_msgs.msg import LipState, PedestrianTrackArray
from szn_perception.tracker import TrackerConfig
from szn_perception.tracker_config import TRACKER_PARAMETERS
from szn_perception.tracker_node import PedestrianTrackerNode


def _time(t: float) -> Time:
    ns = round(t * 1e9)
    return Time(sec=ns // 10**9, nanosec=ns % 10**9)


def _poses(stamp: Time, xy) -> PoseArray:
    msg = PoseArray(poses=[Pose() for _ in xy])
    msg.header.stamp = stamp
    msg.header.frame_id = 'world'
    for pose, (x, y) in zip(msg.poses, xy):
        pose.position.x, pose.position.y = x, y
    return msg


def _walkers(t: float):
    # near the touchdown at the origin: walking +x at y = 1 and standing at (-2, 0);
    # far: 6 m away; plus a NaN row
    return [(-1.0 + 1.0 * (t - 100.0), 1.0), (-2.0, 0.0), (6.0, 0.0), (math.nan, 0.0)]


class _Harness:
    """A context with the tracker node and a test node, spun together."""

    def __init__(self, overrides):
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.node = PedestrianTrackerNode(context=self.context, parameter_overrides=overrides)
        self.io = rclpy.create_node('tracker_test_io', context=self.context)
        self.tracks, self.diagnostics = [], []
        self.io.create_subscription(PedestrianTrackArray, 'perception/pedestrian_tracks',
                                    self.tracks.append, 10)
        self.io.create_subscription(DiagnosticArray, '/diagnostics', self.diagnostics.append,
                                    10)
        self.mocap = self.io.create_publisher(PoseArray, 'mocap/pedestrians',
                                              qos_profile_sensor_data)
        self.odom = self.io.create_publisher(Odometry, 'robot/odom', qos_profile_sensor_data)
        self.lip = self.io.create_publisher(LipState, 'robot/lip_state', 10)
        self.executor = rclpy.executors.SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.executor.add_node(self.io)
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline and not (
                self.mocap.get_subscription_count() and self.lip.get_subscription_count()
                and self.odom.get_subscription_count()):
            self.spin(0.05)

    def spin(self, duration: float) -> None:
        end = time.monotonic() + duration
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=0.005)

    def close(self) -> None:
        self.executor.shutdown()
        self.node.destroy_node()
        self.io.destroy_node()
        rclpy.shutdown(context=self.context)


# the touchdown tests' harness: no timer snapshots, diagnostics five times a second
TOUCHDOWNS_ONLY = [Parameter('fallback_period', value=0.0),
                   Parameter('diagnostics_period', value=0.2)]


def _odometry(stamp: Time, x: float) -> Odometry:
    msg = Odometry()
    msg.header.stamp = stamp
    msg.pose.pose.position.x = x
    return msg


@pytest.fixture
def harness(request):
    h = _Harness(request.param)
    yield h
    h.close()


@pytest.mark.parametrize('harness', [TOUCHDOWNS_ONLY], indirect=True)
def test_touchdown_snapshot_lists_the_nearby_tracks(harness) -> None:
    h = harness
    h.odom.publish(_odometry(_time(100.0), 20.0))        # touchdowns use their LIP position
    for k in range(101):                                 # 1 s of mocap at 100 Hz
        t = 100.0 + k / 100
        h.mocap.publish(_poses(_time(t), _walkers(t)))
        h.spin(0.003)
    h.mocap.publish(_poses(_time(100.5), [(0.0, 0.0)]))     # out of order: dropped
    h.mocap.publish(_poses(_time(101.002), _walkers(101.002) * 50))     # a 200-row burst
    h.spin(0.01)
    touchdown = _time(100.995)
    h.lip.publish(_lip(touchdown))
    deadline = time.monotonic() + 5
    while not (h.tracks and _counters(h.diagnostics).get('snapshots') == '1') \
            and time.monotonic() < deadline:
        h.spin(0.05)
    assert h.tracks, 'no PedestrianTrackArray received'
    msg = h.tracks[0]
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == (100, 995_000_000)
    assert msg.header.frame_id == 'world'
    assert msg.step_duration == 0.4 and msg.sensory_radius == 4.0
    # the detection at 101.0 s came after the touchdown: not used
    assert (msg.latest_detection_stamp.sec, msg.latest_detection_stamp.nanosec) == \
        (100, 990_000_000)
    assert len(msg.tracks) == 2, [(t.position.x, t.position.y) for t in msg.tracks]
    walker, standing = sorted(msg.tracks, key=lambda t: -t.position.x)
    assert walker.position.x == pytest.approx(-1.0 + 0.995, abs=0.05)
    assert walker.velocity.x == pytest.approx(1.0, abs=0.1)
    assert standing.position.x == pytest.approx(-2.0, abs=0.02)
    for track in msg.tracks:
        assert len(track.history) == len(track.history_valid) == 8
        # 1 s of data: the last three samples (0.195, 0.595, 0.995 s) were observed
        assert track.history_valid == [False] * 5 + [True] * 3
        assert track.history[-1].x == track.position.x
        assert all(math.isfinite(p.x) and math.isfinite(p.y) for p in track.history)
    assert walker.history[-2].x == pytest.approx(-1.0 + 0.595, abs=0.05)
    assert len({t.id for t in msg.tracks}) == 2
    # the next touchdown has no detection after it: published when the wait runs out
    h.lip.publish(_lip(_time(101.395)))
    deadline = time.monotonic() + 5
    while len(h.tracks) < 2 and time.monotonic() < deadline:
        h.spin(0.05)
    assert [m.header.stamp.nanosec for m in h.tracks] == [995_000_000, 395_000_000]
    assert [t.id for t in h.tracks[1].tracks] == [t.id for t in msg.tracks]
    values = _counters(h.diagnostics)
    assert int(values['invalid_detections']) > 0 and int(values['snapshots']) >= 1
    assert values['out_of_order'] == '1' and values['bursts'] == '1'
    # the NaN rows made some report a warning
    assert any(d.status[0].level == DiagnosticStatus.WARN for d in h.diagnostics)


@pytest.mark.parametrize('harness', [TOUCHDOWNS_ONLY], indirect=True)
def test_a_crowd_beyond_max_detections_keeps_the_people_near_the_robot(harness) -> None:
    # issue 23 item 1: 200 detections a message (max_detections 100): 198 people standing
    # 16 m and more from the robot, listed first, and a pair walking at it
    h = harness
    h.odom.publish(_odometry(_time(100.0), 10.0))        # the robot, from odometry
    h.spin(0.05)
    far = [(26.0 + 0.5 * (k % 18), 0.5 * (k // 18) - 2.5) for k in range(198)]
    for k in range(101):                                 # 1 s at 100 Hz
        t = 100.0 + k / 100
        x = 13.0 - 1.2 * (t - 100.0)
        h.mocap.publish(_poses(_time(t), far + [(x, 0.35), (x, -0.35)]))
        h.spin(0.003)
    lip = LipState(x=10.0, y=0.0)
    lip.header.stamp, lip.header.frame_id = _time(100.995), 'world'
    h.lip.publish(lip)
    deadline = time.monotonic() + 5
    while not (h.tracks and h.diagnostics) and time.monotonic() < deadline:
        h.spin(0.05)
    assert h.tracks, 'no PedestrianTrackArray received'
    msg = h.tracks[0]
    assert sorted(t.position.y for t in msg.tracks) == \
        [pytest.approx(-0.35, abs=0.05), pytest.approx(0.35, abs=0.05)], msg.tracks
    # the messages of the step before the touchdown each left their 100 farthest rows out
    # (best effort: a few may have been lost on the way)
    assert 30 * 100 <= msg.dropped_detections <= 40 * 100 and \
        msg.dropped_detections % 100 == 0, msg.dropped_detections
    assert 16.0 <= msg.nearest_dropped_distance < 30.0
    values = _counters(h.diagnostics)
    assert int(values['bursts']) > 0 and int(values['burst_detections_dropped']) > 0
    status = h.diagnostics[-1].status[0]
    assert status.level == DiagnosticStatus.WARN and 'bursts' in status.message


def _counters(diagnostics) -> dict:
    return {kv.key: kv.value for kv in diagnostics[-1].status[0].values} if diagnostics \
        else {}


def _lip(stamp: Time) -> LipState:
    msg = LipState(x=0.0, y=0.0)
    msg.header.stamp = stamp
    msg.header.frame_id = 'world'
    return msg


@pytest.mark.parametrize('harness', [[Parameter('fallback_period', value=0.2),
                                      Parameter('fallback_timeout', value=0.2)]],
                         indirect=True)
def test_fallback_timer_snapshots_without_touchdowns(harness) -> None:
    h = harness
    clock = h.node.get_clock()
    start = time.monotonic()
    while time.monotonic() < start + 3 and not any(m.tracks for m in h.tracks):
        now = clock.now().to_msg()
        odom = Odometry()
        odom.header.stamp = now
        odom.pose.pose.position.x = 4.0                  # both within 4 m of (4, 0)
        h.odom.publish(odom)
        h.mocap.publish(_poses(now, [(1.0, 1.0), (math.inf, 2.0), (6.0, 1.0)]))
        h.spin(0.01)
    with_tracks = [m for m in h.tracks if m.tracks]
    assert with_tracks, f'{len(h.tracks)} snapshots, none with a track'
    xy = sorted((t.position.x, t.position.y) for t in with_tracks[0].tracks)
    assert xy == [pytest.approx((1.0, 1.0), abs=1e-3), pytest.approx((6.0, 1.0), abs=1e-3)]


def test_output_does_not_depend_on_when_the_touchdown_arrives() -> None:
    """Touchdown before or after the next detections (a replay's race): identical arrays."""
    def replay(lag: int):
        context = rclpy.Context()
        rclpy.init(context=context)
        try:
            node = PedestrianTrackerNode(context=context, parameter_overrides=[
                Parameter('fallback_period', value=0.0),
                Parameter('snapshot_wait', value=60.0)])     # only a detection ends a wait
            out = []
            node.pub.publish = out.append
            due = []                                          # (message index, LipState)
            for k in range(300):                              # 3 s at 100 Hz, stamps x.xx5
                t = 100.005 + k / 100
                node._on_detections(_poses(_time(t), _walkers(t)))
                if k % 40 == 39:
                    due.append((k + lag, _lip(_time(t + 0.002))))
                while due and (due[0][0] <= k or k == 299):
                    node._on_lip(due.pop(0)[1])
            node.destroy_node()
            return out
        finally:
            rclpy.shutdown(context=context)
    # the touchdown before the next detection, or after 5 (50 ms) more of them
    on_time, late = replay(lag=0), replay(lag=5)
    assert len(on_time) == len(late) == 7
    assert [len(m.tracks) for m in on_time][-1] == 2
    assert on_time == late


def test_yaml_defaults_and_malformed_buffers() -> None:
    yaml_path = Path(__file__).resolve().parents[1] / 'config' / 'pedestrian_tracker.yaml'
    params = yaml.safe_load(yaml_path.read_text())['/**/pedestrian_tracker']['ros__parameters']
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        node = PedestrianTrackerNode(context=context)
        declared = {name: node.get_parameter(name).value
                    for name in node._parameters
                    if name not in ('use_sim_time', 'start_type_description_service')}
        assert declared == params
        # every config field declared
        assert tuple(p.name for p in TRACKER_PARAMETERS) == TrackerConfig.names()
        for name in declared:
            assert node.describe_parameter(name).description, name
        # the raw subscription callback: a broken buffer is counted, never raised
        node._on_raw_detections(b'\x00\x00\x00\x00' + b'\xff' * 40)
        node._on_raw_detections(serialize_message(_poses(_time(5.0), [(1.0, 2.0)])))
        assert node.counters['malformed_messages'] == 1
        assert node.tracker.counters['detections'] == 1
        node.destroy_node()
    finally:
        rclpy.shutdown(context=context)


@pytest.mark.parametrize('harness', [[Parameter('use_sim_time', value=True),
                                      Parameter('fallback_period', value=0.2),
                                      Parameter('fallback_timeout', value=0.2)]],
                         indirect=True)
def test_timer_snapshots_follow_simulated_time(harness) -> None:
    h = harness
    clock_pub = h.io.create_publisher(Clock, '/clock', 10)
    sim = 500.0
    start = time.monotonic()
    while time.monotonic() < start + 5 and not any(m.tracks for m in h.tracks):
        sim += 0.01
        clock_pub.publish(Clock(clock=_time(sim)))
        odom = Odometry()
        odom.header.stamp = _time(sim)
        h.odom.publish(odom)
        h.mocap.publish(_poses(_time(sim), [(1.0, -1.0)]))
        h.spin(0.01)
    stamped = [m for m in h.tracks if m.tracks]
    assert stamped, f'{len(h.tracks)} snapshots, none with a track'
    assert 500.0 < stamped[0].header.stamp.sec + stamped[0].header.stamp.nanosec * 1e-9 \
        <= sim + 1e-6


@pytest.mark.parametrize('harness', [TOUCHDOWNS_ONLY], indirect=True)
def test_outlier_stamps_do_not_blind_the_tracker(harness) -> None:
    # issue 13 item 4: one PoseArray stamped +1.5 s (or +1000 s, or 0) among live mocap
    h = harness
    clock = h.node.get_clock()

    def now() -> float:
        return clock.now().nanoseconds * 1e-9

    start, outliers, touchdowns = now(), [1.5, 1000.0, None], []
    while now() < start + 2.4:
        t = now()
        h.mocap.publish(_poses(_time(t), [(0.5 * (t - start), 1.0)]))
        if outliers and t > start + 0.5 + 0.4 * (3 - len(outliers)):
            dt = outliers.pop(0)
            h.mocap.publish(_poses(_time(0.0 if dt is None else t + dt), [(5.0, 5.0)]))
        if t > start + 0.8 + 0.4 * len(touchdowns):
            touchdowns.append(t)
            h.lip.publish(_lip(_time(t)))
        h.spin(0.01)
    deadline = time.monotonic() + 5
    while len(h.tracks) < len(touchdowns) and time.monotonic() < deadline:
        h.spin(0.05)
    assert len(h.tracks) == len(touchdowns) >= 4
    for msg, t in zip(h.tracks, touchdowns):
        # every snapshot sees the walker, from detections up to its touchdown
        assert [tr.id for tr in msg.tracks] == [1], t - start
        latest = msg.latest_detection_stamp.sec + msg.latest_detection_stamp.nanosec * 1e-9
        assert t - 0.1 < latest <= t + 1e-6
    h.spin(0.8)                                      # mocap silent for 0.8 s
    values = _counters(h.diagnostics)
    assert values['future_stamps'] == '2' and values['stamp_outliers'] == '1'
    assert values['out_of_order'] == values['time_resets'] == '0'
    assert float(values['newest_detection_age_s']) > 0.5
    assert float(values['input_rate_hz']) == 0.0
    last = h.diagnostics[-1].status[0]
    assert last.level == DiagnosticStatus.ERROR and 'no detection for' in last.message
    assert any(float(kv.value) > 20 for d in h.diagnostics for kv in d.status[0].values
               if kv.key == 'input_rate_hz')


def test_live_gates_apply_at_the_next_message_and_the_history_shape_is_read_only() -> None:
    from rclpy.parameter_client import AsyncParameterClient
    h = _Harness([Parameter('use_sim_time', value=False)])
    client = AsyncParameterClient(h.io, 'pedestrian_tracker')
    try:
        assert client.wait_for_services(5.0)

        def set_(**values):
            fut = client.set_parameters([Parameter(k, value=v) for k, v in values.items()])
            deadline = time.monotonic() + 10
            while not fut.done() and time.monotonic() < deadline:
                h.spin(0.02)
            return fut.result().results

        for values, reason in [({'history_length': 4}, 'read-only'),
                               ({'max_missing_time': -1.0}, 'out of range'),
                               ({'fallback_period': 0.1}, 'read-only')]:
            (r,) = set_(**values)
            assert not r.successful and reason in r.reason, (values, r.reason)
        assert all(r.successful for r in set_(sensory_radius=1.5, gate_chi2=20.0))
        assert h.node.tracker.config.sensory_radius == 4.0     # not before the next message
        h.mocap.publish(_poses(_time(100.0), [(1.0, 1.0)]))
        deadline = time.monotonic() + 5
        while h.node.tracker.counters['messages'] == 0 and time.monotonic() < deadline:
            h.spin(0.02)
        assert h.node.tracker.config.sensory_radius == 1.5
        assert h.node.tracker.config.gate_chi2 == 20.0
        assert h.node.tracker.config.history_length == 8
    finally:
        h.close()


def test_silence_is_graph_time_while_the_graph_clock_runs() -> None:
    from szn_perception.tracker_node import silence
    # lockstep: 5 s of simulated silence took 131.9 s of wall time
    assert silence(15.0, 10.0, 14.9, 1131.9, 1000.0) == pytest.approx(5.0)
    # the simulation stopped (its clock stands): the wall clock counts
    assert silence(15.0, 10.0, 15.0, 1131.9, 1000.0) == pytest.approx(131.9)
    # never accepted on the node clock: the wall clock (inf: never at all)
    assert silence(15.0, -math.inf, 14.0, 1131.9, -math.inf) == math.inf
