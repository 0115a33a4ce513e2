"""pedestrian_tracker: pedestrian tracks from mocap detections, one snapshot per walking step.

Subscribes the anonymous pedestrian detections (geometry_msgs/PoseArray, any rate), the
low level's touchdowns (szn_msgs/LipState) and the robot's pose (nav_msgs/Odometry, for
snapshots without a touchdown);
publishes a szn_msgs/PedestrianTrackArray for each touchdown, stamped with it and built
from the detections stamped up to it. Without touchdowns (a mocap-only replay, say) a
fixed-period timer takes the snapshots instead. Counters of bad input go to /diagnostics
and to throttled warnings. The tracking itself is :class:`PedestrianTracker` (ROS-free).
"""
from __future__ import annotations

import math
import time

import numpy as np
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import Point, PoseArray, Vector3
from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message

from szn_msgs.msg import LipState, PedestrianTrack, PedestrianTrackArray
from szn_util import interfaces as ifc
from szn_util.interfaces import publisher, subscription
from szn_util.node_main import spin_node
from szn_util.node_parameters import NodeParameters
from szn_util.stamps import EpochSeconds

from .cdr import read_pose_array_xy
from .tracker import PedestrianTracker, Snapshot
from .tracker_config import PEDESTRIAN_TRACKER_PARAMETERS, tracker_config

# Counters that mean bad or suspicious input: each raises a throttled warning.
WARN = {
    'invalid_detections': 'dropped {n} detection(s) with NaN/inf or absurd coordinates',
    'bad_stamps': 'dropped {n} detection message(s) with a non-finite stamp',
    'out_of_order': 'dropped {n} detection message(s) stamped before the newest',
    'future_stamps': 'dropped {n} detection message(s) stamped more than future_tolerance '
                     'after the node clock',
    'stamp_outliers': 'dropped {n} detection message(s) stamped far before the newest (an '
                      'outlier, not a restart)',
    'invalid_messages': 'dropped {n} detection message(s) with no valid row',
    'duplicate_stamps': 'dropped {n} detection message(s) with a duplicate stamp',
    'time_resets': 'detection stamps jumped back {n} time(s): tracker reset',
    'bursts': '{n} message(s) with more than max_detections rows: only the max_detections '
              'nearest the robot tracked',
    'possible_teleports': '{n} detection(s) outside every gate while a confirmed track '
                          'missed (a jump?): they may start new tracks',
    'births_refused': 'refused {n} birth(s): max_tracks live tracks',
    'silences': '{n} snapshot(s) with no detection for silence_timeout',
    'late_snapshots': '{n} snapshot(s) requested long after newer detections',
    'wrong_frame': 'dropped {n} detection message(s) not in the tracking frame',
    'malformed_messages': 'dropped {n} detection message(s) that could not be deserialized',
    'bad_robot_poses': 'dropped {n} robot pose(s) with a non-finite position',
    'no_robot_pose': 'skipped {n} snapshot(s): no robot pose yet',
}


class PedestrianTrackerNode(Node):
    """Thin ROS wrapper around :class:`PedestrianTracker`."""

    def __init__(self, **kwargs) -> None:
        super().__init__('pedestrian_tracker', **kwargs)
        # one table: the core's config is built from it at start and for each live change
        self.params = NodeParameters(self, PEDESTRIAN_TRACKER_PARAMETERS, tracker_config)
        config = self.params.built
        self.tracker = PedestrianTracker(config)
        v = self.params.values
        self.frame_id = v['frame_id']
        self.fallback_period = v['fallback_period']
        self.snapshot_wait = v['snapshot_wait']
        diag_period = v['diagnostics_period']
        self.counters = dict.fromkeys(('wrong_frame', 'malformed_messages', 'bad_robot_poses',
                                       'no_robot_pose', 'snapshots'), 0)
        self._stamps = EpochSeconds()
        self._odom: list[tuple[float, float, float]] = []   # (t, x, y), oldest first
        self._pending: list[tuple[Time, float, LipState, float]] = []
        self._last_lip: float | None = None                 # node-clock time [s]
        self._lip_xy: tuple[float, float] | None = None     # newest finite touchdown [m]
        self._warned: dict[str, float] = {}                 # kind -> steady time [s]
        self._unwarned: dict[str, int] = {}                 # kind -> count since
        self._diag_dirty: set[str] = set()
        self._received = 0                                  # messages since the last report
        self._diag_time = time.monotonic()
        self._accepted_wall = -math.inf                     # steady time of the last accepted
        self._accepted_clock = -math.inf                    # ... and node-clock time [s]
        self._diag_clock = self._now()                      # node clock at the last report
        self.pub = publisher(self, ifc.PEDESTRIAN_TRACKS)
        self.diag_pub = publisher(self, ifc.DIAGNOSTICS)
        # raw: the detections are read straight from the CDR buffer (see cdr.py)
        mocap_qos = QoSProfile(depth=v['mocap_queue_depth'],
                               reliability=ReliabilityPolicy.BEST_EFFORT,
                               durability=DurabilityPolicy.VOLATILE)
        subscription(self, ifc.MOCAP_PEDESTRIANS, self._on_raw_detections, mocap_qos, raw=True)
        subscription(self, ifc.ROBOT_ODOM, self._on_odom)
        subscription(self, ifc.LIP_STATE, self._on_lip)
        if self.fallback_period > 0:
            self.create_timer(self.fallback_period, self._on_fallback)
        # one-shot wait for late detections, armed by a touchdown (steady: it must expire
        # even when simulated time stands still waiting for this snapshot)
        self._wait_timer = self.create_timer(
            max(self.snapshot_wait, 1e-3), self._flush, autostart=False,
            clock=Clock(clock_type=ClockType.STEADY_TIME))
        if diag_period > 0:
            self.create_timer(diag_period, self._publish_diagnostics)
        self.get_logger().info(
            f'tracking in {self.frame_id!r}, radius {config.sensory_radius} m, '
            f'step {config.step_duration} s x {config.history_length}')

    @property
    def fallback_timeout(self) -> float:
        return self.params['fallback_timeout']

    @property
    def warn_period(self) -> float:
        return self.params['warn_period']

    def _apply_parameter_changes(self) -> None:
        """Live changes accepted since the last message, applied before this one."""
        change = self.params.take()
        if change is not None:
            self.tracker.reconfigure(change.built)

    # ------------------------------------------------------------------ input
    def _on_raw_detections(self, data: bytes) -> None:
        """The subscription's callback: the serialized PoseArray, read without rclpy."""
        self._apply_parameter_changes()
        fast = read_pose_array_xy(data)
        if fast is not None:
            self._ingest(Time(sec=fast.sec, nanosec=fast.nanosec), fast.frame_id, fast.xy)
            return
        try:
            msg = deserialize_message(data, PoseArray)
        except Exception:                  # whatever rclpy raises for a broken buffer
            self._raise('malformed_messages')
            return
        self._on_detections(msg)

    def _on_detections(self, msg: PoseArray) -> None:
        """One PoseArray of detections (also the entry for tests and in-process use)."""
        z = np.array([(p.position.x, p.position.y) for p in msg.poses], dtype=np.float64)
        self._ingest(msg.header.stamp, msg.header.frame_id, z.reshape(-1, 2))

    def _ingest(self, stamp: Time, frame_id: str, xy: np.ndarray) -> None:
        self._received += 1
        if frame_id not in ('', self.frame_id):
            self._raise('wrong_frame')
            return
        t = self._stamps.seconds(stamp)
        # the robot's position picks the rows kept of a crowd beyond max_detections (the
        # odometry search is only worth it then)
        robot = self._robot_xy(t, None) or self._lip_xy \
            if len(xy) > self.tracker.config.max_detections else None
        result = self.tracker.add_detections(t, xy, self._clock_seconds(), robot)
        if result.accepted:
            self._accepted_wall, self._accepted_clock = time.monotonic(), self._now()
        self._report(result.events)
        self._flush()

    def _clock_seconds(self) -> float | None:
        """The node clock on the stamps' time base [s]; None before it runs (simulated
        time before the first /clock)."""
        now = self.get_clock().now()
        return self._stamps.seconds(now.to_msg()) if now.nanoseconds else None

    def _on_odom(self, msg: Odometry) -> None:
        pos = msg.pose.pose.position
        if not (math.isfinite(pos.x) and math.isfinite(pos.y)):
            self._raise('bad_robot_poses')
            return
        t = self._stamps.seconds(msg.header.stamp)
        if self._odom and t < self._odom[-1][0]:
            self._odom.clear()                     # time went back (replay restarted)
        self._odom.append((t, pos.x, pos.y))
        # keep two seconds: enough to find the pose at a touchdown that comes late
        while self._odom[0][0] < t - 2.0:
            self._odom.pop(0)

    def _on_lip(self, msg: LipState) -> None:
        self._apply_parameter_changes()
        self._last_lip = self._now()
        if math.isfinite(msg.x) and math.isfinite(msg.y):
            self._lip_xy = (msg.x, msg.y)
        self._pending.append((msg.header.stamp, self._stamps.seconds(msg.header.stamp), msg,
                              time.monotonic()))
        self._flush()

    def _on_fallback(self) -> None:
        now = self._now()
        if self._last_lip is not None and now - self._last_lip < self.fallback_timeout:
            return
        stamp = self.get_clock().now().to_msg()
        self._publish(stamp, self._stamps.seconds(stamp), None)

    # ----------------------------------------------------------------- output
    def _flush(self) -> None:
        """Publish the touchdown snapshots whose detections are all in (or waited for)."""
        now = time.monotonic()
        while self._pending:
            stamp, t, lip, received = self._pending[0]
            # detections arrive in stamp order (others are dropped): one stamped at or
            # after the touchdown means that all before it are in
            if self.tracker.newest_stamp < t and now - received < self.snapshot_wait:
                if self._wait_timer.is_canceled():
                    self._wait_timer.reset()
                return
            self._pending.pop(0)
            self._publish(stamp, t, lip)
        self._wait_timer.cancel()

    def _robot_xy(self, t: float, lip: LipState | None):
        """Robot position for the radius (and, for a detection message, the rows kept of
        a crowd beyond max_detections): the touchdown's LIP position, else odometry.

        The touchdown's own position is exact at its stamp, is what szn_prediction takes
        as the ego, and does not depend on when odometry happened to arrive (replay). The
        fallback snapshots use the newest odometry not after ``t``.
        """
        if lip is not None and math.isfinite(lip.x) and math.isfinite(lip.y):
            return lip.x, lip.y
        if self._odom:
            before = [o for o in self._odom if o[0] <= t]
            o = before[-1] if before else self._odom[0]
            return o[1], o[2]
        return None

    def _publish(self, stamp: Time, t: float, lip: LipState | None) -> None:
        robot = self._robot_xy(t, lip)
        if robot is None:
            self._raise('no_robot_pose')
            return
        snap = self.tracker.snapshot(t, robot)
        self._report(snap.events)
        self.pub.publish(self._to_msg(stamp, snap))
        self.counters['snapshots'] += 1

    def _to_msg(self, stamp: Time, snap: Snapshot) -> PedestrianTrackArray:
        c = self.tracker.config
        out = PedestrianTrackArray(step_duration=float(c.step_duration),
                                   sensory_radius=float(c.sensory_radius))
        out.header.stamp = stamp
        out.header.frame_id = self.frame_id
        if math.isfinite(snap.latest_detection_stamp):
            out.latest_detection_stamp = self._stamps.time(snap.latest_detection_stamp)
        out.dropped_detections = snap.dropped.count
        out.nearest_dropped_distance = snap.dropped.nearest
        for tr in snap.tracks:
            px, py = (float(v) for v in tr.position)
            vx, vy = (float(v) for v in tr.velocity)
            out.tracks.append(PedestrianTrack(
                id=tr.track_id, position=Point(x=px, y=py), velocity=Vector3(x=vx, y=vy),
                history=[Point(x=float(x), y=float(y)) for x, y in tr.history],
                history_valid=[bool(v) for v in tr.history_valid],
                last_seen=self._stamps.time(tr.last_seen)))
        return out

    # ------------------------------------------------------------ diagnostics
    def _raise(self, kind: str) -> None:
        self.counters[kind] += 1
        self._report({kind: 1})

    def _report(self, events: dict[str, int]) -> None:
        """Throttled warning per kind of bad input (counts accumulate in between)."""
        now = time.monotonic()
        for kind, n in events.items():
            if kind not in WARN:
                continue
            self._diag_dirty.add(kind)
            self._unwarned[kind] = self._unwarned.get(kind, 0) + n
            if now - self._warned.get(kind, -math.inf) >= self.warn_period:
                self.get_logger().warn(WARN[kind].format(n=self._unwarned.pop(kind)))
                self._warned[kind] = now

    def _publish_diagnostics(self) -> None:
        """Counters, the input rate and the newest detection's age (node clock minus its
        stamp); ERROR while no message has been accepted for silence_timeout (steady
        time: silent, all NaN, wrong frame, bad stamps), WARN while bad input arrives."""
        status = DiagnosticStatus(name='pedestrian_tracker: tracking', hardware_id='mocap')
        now, wall = self._clock_seconds(), time.monotonic()
        rate = self._received / max(wall - self._diag_time, 1e-9)
        self._received, self._diag_time = 0, wall
        age = now - self.tracker.newest_stamp if now is not None else math.nan
        quiet = self._quiet(wall)
        bad = ', '.join(sorted(self._diag_dirty))
        if quiet > self.tracker.config.silence_timeout:
            status.level = DiagnosticStatus.ERROR
            status.message = 'no detection received' if math.isinf(quiet) else \
                f'no detection for {quiet:.1f} s'
            if bad:
                status.message += f' (dropped: {bad})'
        elif bad:
            status.level = DiagnosticStatus.WARN
            status.message = 'bad input since last report: ' + bad
        else:
            status.level = DiagnosticStatus.OK
            status.message = 'ok'
        self._diag_dirty = set()
        totals = {**self.tracker.counters, **self.counters,
                  'input_rate_hz': f'{rate:.1f}', 'newest_detection_age_s': f'{age:.3f}'}
        status.values = [KeyValue(key=k, value=str(v)) for k, v in totals.items()]
        out = DiagnosticArray(status=[status])
        out.header.stamp = self.get_clock().now().to_msg()
        self.diag_pub.publish(out)

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _quiet(self, wall: float) -> float:
        """Time since a detection message was accepted [s] (:func:`silence`)."""
        clock, last = self._now(), self._diag_clock
        self._diag_clock = clock
        return silence(clock, self._accepted_clock, last, wall, self._accepted_wall)


def silence(clock: float, accepted_clock: float, last_report_clock: float, wall: float,
            accepted_wall: float) -> float:
    """Time since the last accepted detection message [s]: on the node's clock, which is
    the simulation's in a simulation (a lockstep world runs slower than the wall clock: 5 s
    of its silence are not 130 s), or on the steady clock while the node's clock has stood
    still since the last report (a simulation that stopped, no clock yet) or nothing was
    accepted on it."""
    if clock <= last_report_clock or math.isinf(accepted_clock):
        return wall - accepted_wall
    return clock - accepted_clock


def main(args=None) -> None:
    spin_node(PedestrianTrackerNode, 'pedestrian_tracker', args)
