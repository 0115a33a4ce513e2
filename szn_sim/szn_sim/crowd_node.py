"""crowd_sim: a benchmark crowd published like a motion-capture system.

Steps a :mod:`szn_sim.crowd` crowd (social force, ORCA or the UNIV replay) in fixed
``crowd_dt`` increments of the node's clock, so that with ``use_sim_time`` (the bridge's
/clock in lockstep, or a bag's) the crowd advances by simulated time, not wall time.
Publishes the pedestrians as an anonymous ``geometry_msgs/PoseArray`` on
``mocap/pedestrians`` at ``rate`` with Gaussian noise, per-pedestrian and whole-frame
dropout, stamped with the time of the crowd state; the noise, the dropouts and the
shuffling are live parameters (fault injection in a running graph). In visible mode the
pedestrians react to the robot pose from ``robot/odom`` (nav_msgs/Odometry); in invisible
mode (and always for a replay) they ignore it.

With ``step_on_odometry`` (lockstep simulations: the launch files that run the bridge in
lockstep set it) the crowd is advanced by the stamps of ``robot/odom`` instead of a
timer: a lockstep bridge publishes one Odometry per simulated state, so the crowd steps
on the fixed grid of multiples of ``crowd_dt``, each step sees the robot where the newest
odometry at or before the step's start put it, and every ``rate`` instant is published,
however late the messages are processed. A timer callback instead runs some wall-clock
time after its simulated instant, by when the simulation has moved on, so which crowd
states are published and which robot pose each step sees would change from run to run.
The odometry is then subscribed reliably and transient local with a deep queue, as the
lockstep bridge offers it: no state is lost (the simulation runs at most a step or so
ahead of the crowd, since the low level waits for the planner, which waits for the
mocap), and a crowd that matches the bridge late still starts from its first state.
"""
from __future__ import annotations

import math
import time
from dataclasses import replace

import numpy as np
from geometry_msgs.msg import Pose, PoseArray
from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.time import Time

from szn_util import interfaces as ifc
from szn_util.interfaces import publisher, subscription
from szn_util.node_main import spin_node
from szn_util.node_parameters import NodeParameters
from szn_util.parameters import Param
from szn_util.stamps import to_ns

from .crowd import CROWD_KINDS, load_scenario, make_crowd
from .crowd.scene import placement_warnings
from .spawn import SPAWN_XY


def yaw_of(q) -> float:
    """Heading [rad] of a geometry_msgs/Quaternion (rotation about world z)."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


CROWD_PARAMETERS = (
    Param('kind', 'social_force', 'crowd model', choices=tuple(CROWD_KINDS)),
    Param('scenario', 'paper_open_space', 'scenario YAML: a path, or the name of one in '
          'szn_sim/config/scenarios'),
    Param('n_pedestrians', 30, 'pedestrians of a random scene (a scripted scenario brings '
          'its own)', (0, 10000)),
    Param('robot_visible', True, 'pedestrians react to the robot (replay: never)'),
    Param('seed', 0, 'seed of the crowd and the noise',
          (0, 2 ** 31 - 1)),
    Param('robot_start', [math.nan, math.nan], 'robot start [x, y] for the spawn clearance '
          "[m]; NaN: where digit_bridge spawns the robot (szn_sim.spawn)"),
    Param('rate', 20.0, 'PoseArray publish rate [Hz] (of the node clock)', (0.1, 1000.0)),
    Param('crowd_dt', 0.05, 'crowd step [s] of the node clock', (1e-3, 1.0)),
    Param('position_noise', 0.01, 'std of the Gaussian noise on each published position [m]',
          (0.0, 10.0), live=True),
    Param('detection_dropout', 0.0, 'probability that a pedestrian is missing from a '
          'message', (0.0, 1.0), live=True),
    Param('frame_dropout', 0.0, 'probability that a whole message is not sent', (0.0, 1.0),
          live=True),
    Param('shuffle', True, 'publish the pedestrians in random order (anonymous detections)',
          live=True),
    Param('frame_id', 'world', 'frame of the published poses'),
    Param('max_catch_up', 1.0, 'a clock jump longer than this [s] is skipped, not simulated',
          (1e-3, 1e6)),
    Param('data_dir', '', 'ETH/UCY folder for replay; empty: $SZN_DATA_DIR, else the '
          "workspace's data/eth_ucy"),
    Param('step_on_odometry', False, 'advance on the stamps of robot/odom (a lockstep '
          'bridge: one per simulated state) instead of a timer, so runs are reproducible'),
    Param('mocap_match_wait', 2.0, 'step_on_odometry: hold the first frame until '
          'mocap_wait_for_node has subscribed to mocap/pedestrians, at most this long (wall '
          'time, from the first odometry) [s]; 0: no wait', (0.0, 60.0)),
    Param('mocap_wait_for_node', 'pedestrian_tracker', 'step_on_odometry: the node (name, or '
          '/namespace/name) whose mocap/pedestrians subscription the first frame waits for; '
          'empty: any subscriber'),
)

# after the first subscriber has matched, the subscriber's own side of discovery may still
# be completing: a best-effort frame sent then is lost [s, wall]
MATCH_GRACE_S = 0.2


class CrowdSimNode(Node):
    """Thin ROS wrapper around :func:`szn_sim.crowd.make_crowd`."""

    def __init__(self, **kwargs) -> None:
        super().__init__('crowd_sim', **kwargs)
        self.params = NodeParameters(self, CROWD_PARAMETERS)
        v = self.params.values
        kind, scenario, n = v['kind'], v['scenario'], v['n_pedestrians']
        visible, seed, start, rate = v['robot_visible'], v['seed'], v['robot_start'], v['rate']
        self.crowd_dt = v['crowd_dt']
        self.frame_id = v['frame_id']
        self.max_catch_up = v['max_catch_up']
        data_dir = v['data_dir']
        self.step_on_odometry = v['step_on_odometry']

        scene = load_scenario(scenario)
        if len(start) != 2:
            raise ValueError(f'parameter robot_start must be [x, y], got {list(start)}')
        # the robot this crowd surrounds is digit_bridge's: its spawn is the start unless
        # the parameter names another (a scenario's own or sampled start would put the
        # crowd around a place where no robot stands)
        finite = all(math.isfinite(v) for v in start)
        scene = replace(scene, robot_start=(float(start[0]), float(start[1])) if finite
                        else SPAWN_XY)
        for warning in placement_warnings(scene):
            self.get_logger().warning(f'scenario {scene.name!r}: {warning}')
        if kind == 'replay' and visible:
            self.get_logger().warn('replay is non-reactive: the robot is invisible to it')
            visible = False
        if scene.scripted and n not in (0, len(scene.pedestrians)):
            self.get_logger().info(f'scenario {scene.name!r} scripts its '
                                   f'{len(scene.pedestrians)} pedestrians: n_pedestrians '
                                   f'{n} does not apply')
        params = {'data_dir': data_dir or None} if kind == 'replay' else {}
        self.crowd = make_crowd(kind, None if scene.scripted else n,
                                np.random.default_rng(seed), scene, visible, **params)
        self.noise_rng = np.random.default_rng([seed, 1])  # independent of the crowd's
        self._robot: tuple[np.ndarray, np.ndarray] | None = None
        self._t: float | None = None  # node-clock time of the crowd state [s]
        self.pub = publisher(self, ifc.MOCAP_PEDESTRIANS)
        if self.step_on_odometry:
            self._dt_ns = int(round(self.crowd_dt * 1e9))
            self._period_ns = int(round(1e9 / rate))
            self._t_ns: int | None = None            # the crowd state's time [ns]
            self._last_odom_ns: int | None = None    # stamp of the newest odometry [ns]
            self._latest: tuple | None = None        # the newest odometry's (p, v)
            # 2 s of a 500 Hz lockstep stream: no state is lost while the node is busy,
            # and the bridge's transient-local history brings the states from t = 0 when
            # this subscription matches after the simulation has started
            subscription(self, ifc.ROBOT_ODOM, self._on_odom_step, ifc.LOCKSTEP_ODOM)
            # the first frame waits for the tracker's subscription: a best-effort frame
            # sent while the tracker is still matching is lost in one run and not in
            # another (a tracker that missed the frames at 0.05-0.15 s starts its tracks
            # otherwise, and two runs' plans differ). Any subscriber is not enough: the
            # recorder or the launcher's summary may match first. The odometry that
            # arrives meanwhile is held and stepped on in order once the wait is over
            self._held: list[Odometry] | None = [] if v['mocap_match_wait'] > 0 else None
            # the wait counts from the first odometry: the launcher may start the bridge
            # seconds after this node, and nothing is held before it
            self._match_wait = v['mocap_match_wait']
            self._hold_until: float | None = None
            self._matched_at: float | None = None
            self._wait_for = v['mocap_wait_for_node'].strip()
            if self._held is not None:
                self._hold_timer = self.create_timer(
                    0.02, self._release_held, clock=Clock(clock_type=ClockType.STEADY_TIME))
        else:
            subscription(self, ifc.ROBOT_ODOM, self._on_odom)
            self.create_timer(1.0 / rate, self._tick)
        self.get_logger().info(
            f'{kind} crowd of {len(self.crowd.ids)} in {scene.name!r}, robot '
            f'{"visible" if visible else "invisible"}, start {self.crowd.scene.robot_start}, '
            f'goal {scene.robot_goal}')

    # the live detection faults, as of the last published frame
    @property
    def noise(self) -> float:
        return self.params['position_noise']

    @property
    def dropout(self) -> float:
        return self.params['detection_dropout']

    @property
    def frame_dropout(self) -> float:
        return self.params['frame_dropout']

    @property
    def shuffle(self) -> bool:
        return self.params['shuffle']

    def _on_odom(self, msg: Odometry) -> None:
        robot = self._robot_of(msg)
        if robot is not None:
            self._robot = robot

    def _robot_of(self, msg: Odometry) -> tuple[np.ndarray, np.ndarray] | None:
        """The robot's world position and velocity from ``msg`` (None: not finite)."""
        pose, twist = msg.pose.pose, msg.twist.twist
        p = np.array([pose.position.x, pose.position.y])
        v = np.array([twist.linear.x, twist.linear.y])
        if not (np.all(np.isfinite(p)) and np.all(np.isfinite(v))):
            self.get_logger().warn('ignoring an Odometry with a non-finite pose or twist',
                                   throttle_duration_sec=5.0)
            return None
        if msg.child_frame_id not in ('', self.frame_id):
            # nav_msgs/Odometry gives the twist in the child (body) frame: rotate to world.
            c, s = math.cos(yaw_of(pose.orientation)), math.sin(yaw_of(pose.orientation))
            v = np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])
        return p, v

    def _on_odom_step(self, msg: Odometry) -> None:
        """The lockstep odometry: held until the first frame may go out, then stepped on."""
        if self._held is not None:
            self._held.append(msg)
            self._release_held()
            return
        self._step_on(msg)

    def _awaited_subscriber(self) -> bool:
        """Whether mocap_wait_for_node (any node when empty) subscribes mocap/pedestrians."""
        if self.pub.get_subscription_count() == 0:
            return False
        if not self._wait_for:
            return True
        for info in self.get_subscriptions_info_by_topic(self.pub.topic_name):
            full = info.node_namespace.rstrip('/') + '/' + info.node_name
            if self._wait_for in (info.node_name, full):
                return True
        return False

    def _release_held(self) -> None:
        """Step on the held odometry once the awaited subscriber has been there for
        MATCH_GRACE_S, or once mocap_match_wait is over (with a warning)."""
        if self._held is None:
            return
        now = time.monotonic()
        if self._matched_at is None and self._awaited_subscriber():
            self._matched_at = now
        matched = self._matched_at is not None and now - self._matched_at >= MATCH_GRACE_S
        if self._hold_until is None:
            if not self._held:
                return
            self._hold_until = now + self._match_wait
        if not matched and now < self._hold_until:
            return
        who = repr(self._wait_for) if self._wait_for else 'any node'
        if not matched:
            seen = sorted(i.node_namespace.rstrip('/') + '/' + i.node_name for i in
                          self.get_subscriptions_info_by_topic(self.pub.topic_name))
            self.get_logger().warn(f'no subscription of {who} on mocap/pedestrians within '
                                   f'mocap_match_wait (subscribed: {seen or "nobody"}): '
                                   'publishing anyway')
        else:
            self.get_logger().info(f'mocap/pedestrians: {who} subscribed, the first frame '
                                   f'goes out ({len(self._held)} odometry states held)')
        held, self._held = self._held, None
        self._hold_timer.cancel()
        for msg in held:
            self._step_on(msg)

    def _step_on(self, msg: Odometry) -> None:
        """``step_on_odometry``: advance the crowd to the newest grid instant at or before
        this odometry's stamp; the step starting at instant g sees the robot of the newest
        odometry stamped at or before g."""
        robot = self._robot_of(msg)
        if robot is None:
            return
        stamp, dt = to_ns(msg.header.stamp), self._dt_ns
        last = self._last_odom_ns
        if last is not None and stamp <= last:
            if stamp >= self._t_ns - dt:
                return                      # a re-sent lockstep state, or one out of order
            self.get_logger().warn(f'the odometry went back {(last - stamp) * 1e-9:.2f} s: '
                                   'restarting the crowd\'s clock', throttle_duration_sec=5.0)
            self._t_ns = None
        if self._t_ns is not None and stamp - self._t_ns > self.max_catch_up * 1e9:
            self.get_logger().warn(f'the odometry jumped {(stamp - self._t_ns) * 1e-9:.2f} s: '
                                   'skipping ahead', throttle_duration_sec=5.0)
            self._t_ns = None
        self._last_odom_ns = stamp
        if self._t_ns is None:
            self._t_ns = stamp - stamp % dt
            self._robot, self._latest = robot, robot
            self._publish_at(self._t_ns, first=True)
            return
        while self._t_ns + dt <= stamp:
            self.crowd.step(self.crowd_dt, *self._robot)
            self._t_ns += dt
            self._publish_at(self._t_ns)
            # the next step starts at the new instant: the newest odometry before this one
            # is at or before it (this one, stamped after the instant, is not)
            self._robot = self._latest
        if stamp == self._t_ns:
            self._robot = robot
        self._latest = robot

    def _publish_at(self, t_ns: int, first: bool = False) -> None:
        """Publish the crowd state of ``t_ns`` if it is the first at or after a ``rate``
        instant (or the first state)."""
        self._t = t_ns * 1e-9
        if first or t_ns // self._period_ns != (t_ns - self._dt_ns) // self._period_ns:
            self._publish()

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _tick(self) -> None:
        now = self._now()
        if self._t is None:
            self._t = now
        elif now < self._t - self.crowd_dt:
            self.get_logger().warn(f'the clock went back {self._t - now:.2f} s: holding the '
                                   'crowd and restarting its clock', throttle_duration_sec=5.0)
            self._t = now
        elif now - self._t > self.max_catch_up:
            self.get_logger().warn(f'the clock jumped {now - self._t:.2f} s: skipping ahead',
                                   throttle_duration_sec=5.0)
            self._t = now - self.max_catch_up
        robot = self._robot
        while now - self._t >= self.crowd_dt - 1e-9:
            if robot is None:
                self.crowd.step(self.crowd_dt)
            else:
                self.crowd.step(self.crowd_dt, robot[0], robot[1])
                robot = (robot[0] + self.crowd_dt * robot[1], robot[1])
            self._t += self.crowd_dt
        self._publish()

    def _publish(self) -> None:
        """The current crowd on mocap/pedestrians, unless the whole frame drops out."""
        if self.noise_rng.random() < self.frame_dropout:
            return
        self.pub.publish(self.measurement())

    def measurement(self) -> PoseArray:
        """The current crowd as a noisy, anonymous PoseArray stamped with its time."""
        self.params.take()                 # live noise and dropout, from this frame on
        pos, vel = self.crowd.positions, self.crowd.velocities
        keep = self.noise_rng.random(len(pos)) >= self.dropout
        pos = pos[keep] + self.noise_rng.normal(0.0, self.noise, size=(int(keep.sum()), 2))
        vel = vel[keep]
        order = self.noise_rng.permutation(len(pos)) if self.shuffle else np.arange(len(pos))
        msg = PoseArray()
        msg.header.frame_id = self.frame_id
        msg.header.stamp = Time(nanoseconds=int(round(self._t * 1e9))).to_msg()
        for i in order:
            pose = Pose()
            pose.position.x, pose.position.y = float(pos[i, 0]), float(pos[i, 1])
            yaw = math.atan2(vel[i, 1], vel[i, 0]) if np.hypot(*vel[i]) > 0.05 else 0.0
            pose.orientation.z, pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
            msg.poses.append(pose)
        return msg


def main(args=None) -> None:
    spin_node(CrowdSimNode, 'crowd_sim', args)
