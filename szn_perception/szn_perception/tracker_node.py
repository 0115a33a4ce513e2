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
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, \
    qos_profile_sensor_data
from rclpy.serialization import deserialize_message

from szn_cli.node_main import spin_node
from szn_msgs.msg import LipState, PedestrianTrack, PedestrianTrackArray

from .cdr import read_pose_array_xy
from .tracker import PedestrianTracker, Snapshot, TrackerConfig

RELIABLE = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)

# Descriptions of the tracker parameters (TrackerConfig fields), with units.
TRACKER_PARAMETERS = {
    'step_duration': 'history sample period, the walking step [s]',
    'history_length': 'samples per track history, oldest first, the last at the snapshot',
    'sensory_radius': 'only pedestrians this close to the robot are published [m]',
    'measurement_noise': 'std of a detection x and y [m]',
    'acceleration_noise': 'std of the white acceleration driving the constant-velocity '
                          'model [m/s^2/sqrt(Hz)]',
    'initial_velocity_std': 'prior std of a new track velocity [m/s]',
    'gate_chi2': 'Mahalanobis gate (chi^2, 2 dof) of a detection to a track',
    'max_gate_distance': 'hard cap of the gate whatever the covariance [m]',
    'confirm_hits': 'associated detections before a track is confirmed and published',
    'tentative_missing_time': 'an unconfirmed track dies after this long unseen [s]',
    'max_missing_time': 'a confirmed track dies after this long unseen [s]',
    'max_interp_gap': 'history samples in a gap between detections longer than this are '
                      'flagged not observed [s]',
    'max_detections': 'a message with more rows is a burst: it updates tracks, no births',
    'max_tracks': 'live tracks (tentative included) at most',
    'birth_min_distance': 'no new track this close to a live one [m]',
    'max_abs_coordinate': 'detections farther than this from the origin are dropped [m]',
    'silence_timeout': 'no detection for this long at a snapshot is reported as silence [s]',
    'time_reset_threshold': 'detection stamps going back more than this reset the tracker [s]',
    'reset_confirmations': '... once this many consecutive messages agree on the new time; '
                           'fewer are dropped as outliers (a stamp of 0, say)',
    'future_tolerance': 'detections stamped later than the node clock plus this are dropped '
                        '(not adopted as the newest stamp) [s]',
    'record_margin': 'how late a snapshot may come after newer detections [s]',
}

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
    'bursts': '{n} burst message(s) with more than max_detections rows: no births from them',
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


class _Stamps:
    """ROS stamps <-> float seconds from an epoch near the first stamp (exact to the ns).

    Float seconds since 1970 would only resolve ~0.2 us; the epoch is the first stamp
    rounded down to a multiple of 2^16 s, so it does not depend on which topic spoke first.
    """

    _ROUND = 1 << 16

    def __init__(self) -> None:
        self._epoch: int | None = None      # whole seconds

    def seconds(self, t: Time) -> float:
        if self._epoch is None:
            self._epoch = t.sec - t.sec % self._ROUND
        return (t.sec - self._epoch) + t.nanosec * 1e-9

    def time(self, s: float) -> Time:
        ns = (self._epoch or 0) * 1_000_000_000 + round(s * 1e9)
        return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


class PedestrianTrackerNode(Node):
    """Thin ROS wrapper around :class:`PedestrianTracker`."""

    def __init__(self, **kwargs) -> None:
        super().__init__('pedestrian_tracker', **kwargs)
        defaults = TrackerConfig()
        config = TrackerConfig(**{name: self._declare(name, getattr(defaults, name), desc)
                                  for name, desc in TRACKER_PARAMETERS.items()})
        self.tracker = PedestrianTracker(config)
        p = self._declare
        self.frame_id = p('frame_id', 'world', 'frame of the detections and the tracks')
        self.fallback_period = p('fallback_period', 0.4, 'take snapshots on this timer while '
                                 'no LipState arrives; 0 disables [s]')
        self.fallback_timeout = p('fallback_timeout', 1.0, 'the timer takes over after this '
                                  'long without a LipState [s]')
        self.snapshot_wait = p('snapshot_wait', 0.02, 'after a touchdown, wait at most this '
                               'long (steady clock) for a detection stamped at or after it, '
                               'so that all detections up to it are in [s]')
        self.warn_period = p('warn_period', 5.0, 'throttle of each kind of warning [s]')
        diag_period = p('diagnostics_period', 1.0, 'period of /diagnostics; 0 disables [s]')
        self.counters = dict.fromkeys(('wrong_frame', 'malformed_messages', 'bad_robot_poses',
                                       'no_robot_pose', 'snapshots'), 0)
        self._stamps = _Stamps()
        self._odom: list[tuple[float, float, float]] = []   # (t, x, y), oldest first
        self._pending: list[tuple[Time, float, LipState, float]] = []
        self._last_lip: float | None = None                 # node-clock time [s]
        self._warned: dict[str, float] = {}                 # kind -> steady time [s]
        self._unwarned: dict[str, int] = {}                 # kind -> count since
        self._diag_dirty: set[str] = set()
        self._received = 0                                  # messages since the last report
        self._diag_time = time.monotonic()
        self._accepted_wall = -math.inf                     # steady time of the last accepted
        self.pub = self.create_publisher(PedestrianTrackArray, 'perception/pedestrian_tracks',
                                         RELIABLE)
        self.diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', RELIABLE)
        # raw: the detections are read straight from the CDR buffer (see cdr.py); best
        # effort like any sensor. A deeper queue did not lose fewer frames of a 4x replay
        # on a loaded machine (the node's CPU is the limit there) and lets an overloaded
        # node lag ever more behind, so the default is the sensor-data profile's 5
        mocap_qos = QoSProfile(depth=self._declare(
            'mocap_queue_depth', 5, 'detection messages queued while the node is busy '
            '(best effort: older ones are lost beyond this)'),
            reliability=ReliabilityPolicy.BEST_EFFORT, durability=DurabilityPolicy.VOLATILE)
        self.create_subscription(PoseArray, 'mocap/pedestrians', self._on_raw_detections,
                                 mocap_qos, raw=True)
        self.create_subscription(Odometry, 'robot/odom', self._on_odom,
                                 qos_profile_sensor_data)
        self.create_subscription(LipState, 'robot/lip_state', self._on_lip, RELIABLE)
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

    def _declare(self, name: str, default, description: str):
        return self.declare_parameter(
            name, default, ParameterDescriptor(description=description)).value

    # ------------------------------------------------------------------ input
    def _on_raw_detections(self, data: bytes) -> None:
        """The subscription's callback: the serialized PoseArray, read without rclpy."""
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
        result = self.tracker.add_detections(t, xy, self._clock_seconds())
        if result.accepted:
            self._accepted_wall = time.monotonic()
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
        self._last_lip = self._now()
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
        """Robot position for the radius: the touchdown's LIP position, else odometry.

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
        quiet = wall - self._accepted_wall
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


def main(args=None) -> None:
    spin_node(PedestrianTrackerNode, 'pedestrian_tracker', args)
