"""lowlevel_controller: ALIP foot placement + passivity full-body control as a ROS 2 node.

Runs the :class:`WalkingController` core on every new robot state (``robot/joint_states``
and ``robot/odom`` with one stamp; at most ``control_rate``) and publishes the joint
command (``robot/joint_command``, szn_msgs/JointCommand, stamped with the state it
answers). Latches the newest ``planner/step_command`` (szn_msgs/StepCommand) at each
touchdown; with no command, or one older than ``command_timeout``, it steps in place. At
each touchdown it publishes the achieved ``robot/lip_state`` (szn_msgs/LipState) and the
footstep taken (``robot/footsteps``, szn_msgs/Footstep).

Every command is held to the robot envelope (parameter ``robot``: 'envelope', the measured
``config/robot_envelope.yaml``; 'paper'; or a file): speed, speed change and lateral
velocity change against the last latched command, heading change and lateral velocity are
clamped into it with a throttled warning and still executed; a non-finite one is refused.
The stepping-in-place fallback goes through the same clamp, so a planner that stops
answering at speed brakes within the envelope's speed change per step.
"""
from __future__ import annotations

import math

import numpy as np
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from sensor_msgs.msg import JointState

from szn_cli.node_main import spin_node
from szn_msgs.msg import Footstep, JointCommand, LipState, StepCommand as StepCommandMsg

from .controller import JOINT_NAMES, ControllerParams, StepCommand, WalkingController
from szn_planner.robot_envelope import RobotEnvelope, resolve
from szn_sim.robot import RobotState, base_rotation

RELIABLE = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
COMMAND_QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE)


def hold_to_envelope(envelope: RobotEnvelope, desired: StepCommand,
                     latched: StepCommand) -> tuple[StepCommand, list[str]]:
    """``desired`` clamped into ``envelope``, the per-step changes taken against the
    command ``latched`` for the current step; returns it and what was clamped."""
    (v, dtheta, vl), notes = envelope.clamp(
        desired.sagittal_velocity, desired.heading_change, desired.lateral_velocity,
        last_sagittal=latched.sagittal_velocity, last_lateral=latched.lateral_velocity)
    return StepCommand(v, dtheta, vl), notes


def stamp_seconds(stamp) -> float:
    """builtin_interfaces/Time -> seconds."""
    return stamp.sec + 1e-9 * stamp.nanosec


class LowLevelController(Node):
    """Thin ROS wrapper around :class:`szn_lowlevel.controller.WalkingController`."""

    def __init__(self, **kwargs) -> None:
        super().__init__('lowlevel_controller', **kwargs)
        p = self._declare
        self.min_period = 1.0 / p('control_rate', 500.0, 'highest control rate [Hz]') - 1e-6
        self.command_timeout = p('command_timeout', 1.0, 'a StepCommand older than this '
                                 'at a touchdown is ignored: step in place [s]')
        self.physics_dt = p('physics_timestep', 0.0005, 'simulator tick, to fill '
                            'JointCommand.tick in lockstep [s]; 0: leave tick 0')
        params = ControllerParams(
            com_height=p('com_height', 0.95, 'ALIP H: CoM height [m]'),
            step_duration=p('step_duration', 0.4, 'T [s]'),
            step_width=p('step_width', 0.4, 'lateral foot spacing W [m]'),
            clearance=p('swing_clearance', 0.10, 'swing apex above the ground [m]'))
        model_path = p('model_path', '', 'MJCF file; empty: the packaged digit_like.xml')
        robot = p('robot', 'envelope', "the robot envelope every command is held to: "
                  "'envelope' (measured, shipped), 'paper' or a YAML file")
        self.envelope = resolve(robot)      # ValueError: one FATAL line from spin_node
        if abs(self.envelope.step_duration - params.step_duration) > 1e-9:
            raise ValueError(f'robot envelope {self.envelope.name!r} was measured with '
                             f'{self.envelope.step_duration} s steps, this controller '
                             f'walks {params.step_duration} s')
        self.core = WalkingController(params, model_path or None)
        self._joints: JointState | None = None
        self._odom: Odometry | None = None
        self._last_t = -math.inf
        self._command: StepCommandMsg | None = None
        self._command_received = -math.inf
        self._last_msg: JointCommand | None = None
        self.cmd_pub = self.create_publisher(JointCommand, 'robot/joint_command', COMMAND_QOS)
        self.lip_pub = self.create_publisher(LipState, 'robot/lip_state', RELIABLE)
        self.foot_pub = self.create_publisher(Footstep, 'robot/footsteps', RELIABLE)
        self.create_subscription(JointState, 'robot/joint_states', self._on_joints,
                                 qos_profile_sensor_data)
        self.create_subscription(Odometry, 'robot/odom', self._on_odom, qos_profile_sensor_data)
        self.create_subscription(StepCommandMsg, 'planner/step_command', self._on_step_command,
                                 COMMAND_QOS)
        e = self.envelope
        self.get_logger().info(
            f'lowlevel_controller ready: ALIP + passivity walking; commands held to the '
            f'{e.name!r} envelope (v {e.sagittal_velocity[0]}..{e.sagittal_velocity[1]} m/s, '
            f'dv {e.velocity_change} m/s, dtheta {e.heading_change} rad, vl '
            f'{e.lateral_velocity} m/s per step)')

    def _declare(self, name: str, default, description: str):
        return self.declare_parameter(
            name, default, ParameterDescriptor(description=description)).value

    # -- inputs -----------------------------------------------------------------------
    def _on_step_command(self, msg: StepCommandMsg) -> None:
        if not (math.isfinite(msg.sagittal_velocity) and math.isfinite(msg.heading_change)
                and math.isfinite(msg.lateral_velocity)):
            self.get_logger().warn(
                f'ignoring a non-finite StepCommand (v {msg.sagittal_velocity}, dtheta '
                f'{msg.heading_change}, vl {msg.lateral_velocity})',
                throttle_duration_sec=2.0)
            return
        if msg.step_duration and abs(msg.step_duration - self.core.p.step_duration) > 1e-3:
            self.get_logger().warn(f'StepCommand step_duration {msg.step_duration} s differs '
                                   f'from this controller\'s {self.core.p.step_duration} s',
                                   throttle_duration_sec=10.0)
        self._command = msg
        # age is counted on the robot state's clock (simulation time in simulation)
        self._command_received = self._last_t

    def _on_joints(self, msg: JointState) -> None:
        self._joints = msg
        self._maybe_tick()

    def _on_odom(self, msg: Odometry) -> None:
        self._odom = msg
        self._maybe_tick()

    # -- control ----------------------------------------------------------------------
    def _state(self) -> RobotState | None:
        js, od = self._joints, self._odom
        if js is None or od is None or js.header.stamp != od.header.stamp:
            return None
        try:
            index = {n: i for i, n in enumerate(js.name)}
            order = [index[n] for n in JOINT_NAMES]
            q = np.asarray(js.position, float)[order]
            dq = np.asarray(js.velocity, float)[order]
        except (KeyError, IndexError):
            self.get_logger().warn('joint_states lacks some joints of the model',
                                   throttle_duration_sec=5.0)
            return None
        pose, tw = od.pose.pose, od.twist.twist
        quat = np.array([pose.orientation.w, pose.orientation.x, pose.orientation.y,
                         pose.orientation.z])
        pos = np.array([pose.position.x, pose.position.y, pose.position.z])
        v_body = np.array([tw.linear.x, tw.linear.y, tw.linear.z])
        w_body = np.array([tw.angular.x, tw.angular.y, tw.angular.z])
        values = np.concatenate([q, dq, quat, pos, v_body, w_body])
        if not np.all(np.isfinite(values)) or abs(np.linalg.norm(quat) - 1.0) > 1e-3:
            self.get_logger().warn('non-finite or invalid robot state: no command sent',
                                   throttle_duration_sec=2.0)
            return None
        return RobotState(t=stamp_seconds(js.header.stamp), base_pos=pos, base_quat=quat,
                          base_linvel=base_rotation(quat) @ v_body, base_angvel=w_body,
                          q=q, dq=dq)

    def _maybe_tick(self) -> None:
        state = self._state()
        if state is None:
            return
        if state.t == self._last_t and self._last_msg is not None:
            self.cmd_pub.publish(self._last_msg)   # a re-sent state: our answer was lost
            return
        if state.t - self._last_t < self.min_period:
            return
        self._last_t = state.t
        self.core.set_command(self._pending_command(state.t))
        try:
            targets, event = self.core.tick(state)
        except (FloatingPointError, np.linalg.LinAlgError) as exc:
            self.get_logger().error(f'controller failed, no command sent: {exc}',
                                    throttle_duration_sec=2.0)
            return
        msg = JointCommand(name=list(JOINT_NAMES), effort=targets.effort.tolist(),
                           position=targets.position.tolist(),
                           velocity=targets.velocity.tolist(), kp=targets.kp.tolist(),
                           kd=targets.kd.tolist())
        msg.header.stamp = self._joints.header.stamp
        msg.tick = int(round(state.t / self.physics_dt)) if self.physics_dt > 0 else 0
        self.cmd_pub.publish(msg)
        self._last_msg = msg
        if event is not None:
            self._publish_touchdown(event)

    def _pending_command(self, now: float) -> StepCommand:
        """The command to latch at the next touchdown, held to the envelope against the
        one latched for the current step (checked every tick: the latched one changes at
        each touchdown)."""
        msg = self._command
        if msg is None or now - self._command_received > self.command_timeout:
            desired = StepCommand(0.0, 0.0, 0.0)    # no or stale command: step in place
        else:
            desired = StepCommand(msg.sagittal_velocity, msg.heading_change,
                                  msg.lateral_velocity)
        held, notes = hold_to_envelope(self.envelope, desired, self.core.command)
        if notes:
            self.get_logger().warn(f'StepCommand held to the {self.envelope.name!r} robot '
                                   f'envelope: {"; ".join(notes)}', throttle_duration_sec=2.0)
        return held

    def _publish_touchdown(self, ev) -> None:
        lip = LipState(x=float(ev.com[0]), y=float(ev.com[1]),
                       sagittal_velocity=float(ev.velocity),
                       lateral_velocity=float(ev.lateral_velocity), heading=float(ev.heading),
                       step_index=int(ev.step_index), stance_foot=int(ev.stance))
        lip.header.stamp = self._joints.header.stamp
        lip.header.frame_id = 'world'
        self.lip_pub.publish(lip)
        foot = Footstep(step_index=int(ev.step_index), yaw=float(ev.foot_yaw),
                        side=int(ev.stance))
        foot.position.x, foot.position.y, foot.position.z = (float(v) for v in ev.foot)
        self.foot_pub.publish(foot)


def main(args=None) -> None:
    spin_node(LowLevelController, 'lowlevel_controller', args)
