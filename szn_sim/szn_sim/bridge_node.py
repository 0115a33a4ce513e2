"""digit_bridge: the MuJoCo Digit-like robot as a ROS 2 node.

Physics at the model timestep (0.5 ms, 2 kHz) with a motor-driver-like servo: the last
``szn_msgs/JointCommand`` (torque + PD targets and gains) is held and applied at every
physics tick; when it is older than ``command_timeout`` the joints are only damped.
Publishes, every control period: ``robot/joint_states`` (sensor_msgs/JointState; effort is
the applied torque), ``robot/odom`` (nav_msgs/Odometry of base_link in world; twist in
base_link), ``robot/imu`` (sensor_msgs/Imu), ``robot/{left,right}_foot/wrench``
(geometry_msgs/WrenchStamped, ground force on each foot in world), ``robot/foot_contact``
(std_msgs/UInt8MultiArray, [left, right] 1 = in contact) and ``/clock``.

Modes: ``lockstep`` (deterministic: the state of tick k is published and the simulation
advances only when the command answering it arrives; its stamp or tick must match) and
``realtime`` (a wall-clock timer advances the simulation, ``real_time_factor`` simulated
seconds per wall second: a world that does not wait, like a robot, slowed down where the
computer cannot run the graph at the robot's pace). Headless unless ``viewer``.

Fault injection (tests, launch files): ``sim/push`` (geometry_msgs/Vector3Stamped, an
impulse [N s] in world axes on the pelvis, spread over 0.1 s) pushes the robot now; the
parameters ``push_time`` (simulation time [s]; negative: never), ``push_impulse`` ([x, y, z]
[N s], world) and ``push_duration`` [s] schedule one push, e.g. ``push_time: 3.0,
push_impulse: [0.0, 60.0, 0.0]`` knocks the walking robot over sideways; they are live
(``ros2 param set /digit_bridge push_time 12.0`` schedules a push in a running simulation),
as are ``command_timeout`` and ``stale_damping``.
"""
from __future__ import annotations

import time

import numpy as np
from geometry_msgs.msg import Vector3Stamped, WrenchStamped
from nav_msgs.msg import Odometry
from rclpy.clock import Clock as RosClock, ClockType
from rclpy.node import Node
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu, JointState
from std_msgs.msg import UInt8MultiArray

from szn_description.robot import JOINT_NAMES, base_rotation
from szn_msgs.msg import JointCommand
from szn_util import interfaces as ifc
from szn_util.interfaces import publisher, subscription
from szn_util.node_main import spin_node
from szn_util.node_parameters import NodeParameters
from szn_util.parameters import Param
from szn_util.stamps import from_seconds

from .digit_sim import DigitSim

BRIDGE_PARAMETERS = (
    Param('mode', 'lockstep', "'lockstep' (deterministic) or 'realtime'",
          choices=('lockstep', 'realtime')),
    Param('real_time_factor', 1.0, 'realtime mode: simulated seconds per wall second (below '
          '1 where the computer cannot run the graph at full speed; the world still does '
          'not wait) [-]', (0.01, 1.0)),
    Param('realtime_wait_for_controller', True, 'realtime mode: hold the world at its first '
          'instant (its state still published) until the first joint command arrives, as a '
          'robot on its gantry waits for its controller; false: it runs (damped) from the '
          'start'),
    Param('publish_rate', 500.0, 'state publication / control rate [Hz]', (1.0, 2000.0)),
    Param('command_timeout', 0.05, 'older commands (simulation time) are dropped for joint '
          'damping [s]', (1e-3, 60.0), live=True),
    Param('stale_damping', 5.0, 'joint damping when commands are stale [N m s/rad]',
          (0.0, 1e3), live=True),
    Param('lockstep_resend_period', 0.5, 'lockstep: re-publish the waiting state after this '
          'much wall time [s]', (0.01, 60.0)),
    Param('model_path', '', 'MJCF file; empty: the packaged digit_like.xml'),
    Param('viewer', False, 'open the MuJoCo viewer (needs a display)'),
    Param('record_video', '', 'film the simulation headless to this MP4 file (tracking '
          'camera, 30 frames per simulated second; szn_sim.render); empty: no film'),
    Param('publish_clock', True, 'publish simulation time on /clock'),
    Param('push_time', -1.0, 'fault injection: push the pelvis at this simulation time [s]; '
          'negative: never', (-1.0, 1e6), live=True),
    Param('push_impulse', [0.0, 0.0, 0.0], 'fault injection: the scheduled push, world axes '
          '[N s]', live=True),
    Param('push_duration', 0.1, 'fault injection: the scheduled push is spread over this '
          'long [s]', (1e-3, 10.0), live=True),
)


def _check_push(values: dict) -> dict:
    impulse = np.asarray(values['push_impulse'], float)
    if impulse.shape != (3,) or not np.all(np.isfinite(impulse)):
        raise ValueError(f'push_impulse must be 3 finite numbers [N s], not '
                         f'{list(values["push_impulse"])}')
    return values


def tick_of(t: float, dt: float) -> int:
    """Physics tick number of simulation time t."""
    return int(round(t / dt))


class DigitBridge(Node):
    """Thin ROS wrapper around :class:`szn_sim.digit_sim.DigitSim`."""

    def __init__(self, **kwargs) -> None:
        super().__init__('digit_bridge', **kwargs)
        self.params = NodeParameters(self, BRIDGE_PARAMETERS, _check_push)
        v = self.params.values
        self.mode = v['mode']
        rate = v['publish_rate']
        self.resend_period = v['lockstep_resend_period']
        model_path = v['model_path']
        self.viewer_on = v['viewer']
        self.publish_clock = v['publish_clock']
        self.wait_for_controller = v['realtime_wait_for_controller']
        self._pushed = False             # the scheduled push happened
        self.sim = DigitSim(model_path or None)
        self.substeps = max(1, int(round(1.0 / (rate * self.sim.dt))))
        self.last_command_t = -np.inf
        lockstep = self.mode == 'lockstep'
        self.joint_pub = publisher(self, ifc.ROBOT_JOINT_STATES,
                                   ifc.LOCKSTEP_STATE if lockstep else None)
        self.odom_pub = publisher(self, ifc.ROBOT_ODOM, ifc.LOCKSTEP_ODOM if lockstep else None)
        self.imu_pub = publisher(self, ifc.ROBOT_IMU)
        self.wrench_pubs = [publisher(self, t)
                            for t in (ifc.ROBOT_LEFT_FOOT_WRENCH, ifc.ROBOT_RIGHT_FOOT_WRENCH)]
        self.contact_pub = publisher(self, ifc.ROBOT_FOOT_CONTACT)
        self.clock_pub = publisher(self, ifc.CLOCK)
        subscription(self, ifc.JOINT_COMMAND, self._on_command)
        subscription(self, ifc.SIM_PUSH, self._on_push)
        self.viewer = None
        if self.viewer_on:
            import mujoco.viewer
            self.viewer = mujoco.viewer.launch_passive(self.sim.model, self.sim.data)
        self.video = None
        if v['record_video']:
            from .render.video import LiveRecorder
            self.video = LiveRecorder(v['record_video'], model_path or None)
            self.video.attach(self)          # the pedestrians of /mocap/pedestrians
        self.steps_taken = 0
        self._last_publish_wall = time.monotonic()
        if self.mode == 'lockstep':
            self.create_timer(0.05, self._lockstep_watchdog)
            self.publish_state()
        else:
            steady = RosClock(clock_type=ClockType.STEADY_TIME)
            self.create_timer(self.substeps * self.sim.dt / v['real_time_factor'],
                              self._realtime_tick, clock=steady)
        pace = f', real-time factor {v["real_time_factor"]:g}' \
            if self.mode == 'realtime' and v['real_time_factor'] != 1.0 else ''
        self.get_logger().info(f'{self.mode} mode, physics {1.0 / self.sim.dt:.0f} Hz, state '
                               f'every {self.substeps} ticks{pace}')

    # the live parameters, as of the last physics step
    @property
    def command_timeout(self) -> float:
        return self.params['command_timeout']

    @property
    def damping(self) -> float:
        return self.params['stale_damping']

    @property
    def push_time(self) -> float:
        return self.params['push_time']

    @property
    def push_impulse(self) -> np.ndarray:
        return np.asarray(self.params['push_impulse'], float)

    @property
    def push_duration(self) -> float:
        return self.params['push_duration']

    # -- commands ---------------------------------------------------------------------
    def _on_command(self, msg: JointCommand) -> None:
        try:
            index = {n: i for i, n in enumerate(msg.name)}
            order = [index[n] for n in JOINT_NAMES]
            arrays = [np.asarray(a, float)[order] for a in
                      (msg.effort, msg.position, msg.velocity, msg.kp, msg.kd)]
            self.sim.command(*arrays)
        except (KeyError, IndexError, ValueError) as exc:
            self.get_logger().warn(f'ignoring a bad joint command: {exc}',
                                   throttle_duration_sec=2.0)
            return
        self.last_command_t = self.sim.data.time
        if self.mode == 'lockstep' and self._answers_current(msg):
            self.advance()
            self.publish_state()

    def _answers_current(self, msg: JointCommand) -> bool:
        now = self.sim.data.time
        if msg.tick:
            return msg.tick == tick_of(now, self.sim.dt)
        stamp = msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec
        return abs(stamp - now) < 0.5 * self.sim.dt

    def _on_push(self, msg: Vector3Stamped) -> None:
        impulse = np.array([msg.vector.x, msg.vector.y, msg.vector.z])
        if np.all(np.isfinite(impulse)):
            self.sim.push(impulse, 0.1)
        else:
            self.get_logger().warn('ignoring a non-finite push', throttle_duration_sec=2.0)

    # -- simulation ---------------------------------------------------------------------
    def advance(self) -> None:
        """One control period of physics (stale commands -> damping)."""
        change = self.params.take()
        if change is not None and change.names & {'push_time', 'push_impulse', 'push_duration'}:
            self._pushed = False         # a push set at run time is a new one
        if self.sim.data.time - self.last_command_t > self.command_timeout:
            self.sim.damp(self.damping)
        if not self._pushed and 0.0 <= self.push_time <= self.sim.data.time:
            self.get_logger().info(f'fault injection: pushing the pelvis with '
                                   f'{self.push_impulse.tolist()} N s at t = '
                                   f'{self.sim.data.time:.3f} s')
            self.sim.push(self.push_impulse, self.push_duration)
            self._pushed = True          # once
        self.sim.step(self.substeps)
        self.steps_taken += 1
        if self.viewer is not None and self.viewer.is_running():
            self.viewer.sync()
        if self.video is not None:
            self.video.record(self.sim.data)

    def _realtime_tick(self) -> None:
        if self.last_command_t > -np.inf or not self.wait_for_controller:
            self.advance()
        self.publish_state()

    def _lockstep_watchdog(self) -> None:
        if time.monotonic() - self._last_publish_wall > self.resend_period:
            self.publish_state()      # the controller may have missed it or started late

    def publish_state(self) -> None:
        """Publish every sensor message for the current instant (one stamp)."""
        self._last_publish_wall = time.monotonic()
        s = self.sim.state()
        stamp = from_seconds(s.t)
        if self.publish_clock:
            self.clock_pub.publish(Clock(clock=stamp))
        js = JointState(name=list(JOINT_NAMES), position=s.q.tolist(), velocity=s.dq.tolist(),
                        effort=self.sim.data.ctrl[self.sim._act].tolist())
        js.header.stamp = stamp
        js.header.frame_id = 'base_link'
        odom = Odometry()
        odom.header.stamp = stamp
        odom.header.frame_id = 'world'
        odom.child_frame_id = 'base_link'
        pose = odom.pose.pose
        pose.position.x, pose.position.y, pose.position.z = s.base_pos.tolist()
        (pose.orientation.w, pose.orientation.x, pose.orientation.y,
         pose.orientation.z) = s.base_quat.tolist()
        v_body = base_rotation(s.base_quat).T @ s.base_linvel     # twist is in base_link
        tw = odom.twist.twist
        tw.linear.x, tw.linear.y, tw.linear.z = v_body.tolist()
        tw.angular.x, tw.angular.y, tw.angular.z = s.base_angvel.tolist()
        imu = Imu()
        imu.header.stamp = stamp
        imu.header.frame_id = 'base_link'
        d = self.sim.data
        quat, gyro, acc = d.sensor('imu_quat').data, d.sensor('imu_gyro').data, \
            d.sensor('imu_accel').data
        imu.orientation.w, imu.orientation.x, imu.orientation.y, imu.orientation.z = \
            quat.tolist()
        imu.angular_velocity.x, imu.angular_velocity.y, imu.angular_velocity.z = gyro.tolist()
        (imu.linear_acceleration.x, imu.linear_acceleration.y,
         imu.linear_acceleration.z) = acc.tolist()
        for side, pub in enumerate(self.wrench_pubs):
            w = WrenchStamped()
            w.header.stamp = stamp
            w.header.frame_id = 'world'
            w.wrench.force.x, w.wrench.force.y, w.wrench.force.z = s.foot_force[side].tolist()
            pub.publish(w)
        self.contact_pub.publish(UInt8MultiArray(data=[int(c) for c in s.foot_contact]))
        self.imu_pub.publish(imu)
        self.joint_pub.publish(js)
        self.odom_pub.publish(odom)


def main(args=None) -> None:
    spin_node(DigitBridge, 'digit_bridge', args)
