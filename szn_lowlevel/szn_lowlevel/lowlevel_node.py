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

Every tick also feeds the fall detector (``szn_lowlevel.fall_detector``: pelvis height and
tilt from the odometry, foot contact from the kinematics; thresholds are the ``fall_*``
parameters). A fall is latched: from then on the joint command only damps the joints
(zero torque and stiffness, ``fallen_damping``), no LipState or Footstep is published (the
planner must not plan on a fallen robot) and every StepCommand is refused; one ERROR line
says why. ``robot/lowlevel_status`` (szn_msgs/LowLevelStatus: walking / fallen / no state,
what happened to the newest StepCommand, counters) is published at every touchdown,
whenever the state or the command action changes and every ``status_period``; the same
facts go to ``/diagnostics`` (diagnostic_msgs/DiagnosticArray; level ERROR when fallen).

With ``wait_for_step_command`` (lockstep simulations only: the launch files that run the
bridge in lockstep set it) the command answering touchdown q is applied at one fixed
instant of step q, ``step_command_delay`` after the touchdown, and the state of that
instant is held unanswered until the command exists, so the simulated world waits for
the planner and two runs of a scene walk alike (``szn_lowlevel.command_gate``). After
``step_command_wait_limit`` seconds of wall time the low level goes on with what it has,
with a warning and a status message, and waits again only once a command arrives. A
state newer than the one held means the world does not wait (a robot, a realtime
simulation): the wait is switched off for good, with an error, at the cost of that one
unanswered state.
"""
from __future__ import annotations

import math
import time

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from sensor_msgs.msg import JointState

from szn_cli.node_main import spin_node
from szn_msgs.msg import (Footstep, JointCommand, LipState, LowLevelStatus,
                          StepCommand as StepCommandMsg)

from .command_gate import StepCommandGate
from .command_ledger import CommandLedger
from .controller import (JOINT_NAMES, LEFT, RIGHT, ControllerParams, JointTargets, StepCommand,
                         WalkingController)
from .fall_detector import FallConfig, FallDetector, Observation, damping_targets, observe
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


def stamp_ns(stamp) -> int:
    """builtin_interfaces/Time -> integer nanoseconds (exact, for matching stamps)."""
    return stamp.sec * 1_000_000_000 + stamp.nanosec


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
        defaults = FallConfig()
        self.fall_config = FallConfig(     # ValueError: one FATAL line from spin_node
            min_base_height=p('fall_min_base_height', defaults.min_base_height,
                              'a pelvis lower than this above the ground is a fall [m]'),
            max_tilt=p('fall_max_tilt', defaults.max_tilt, 'a pelvis z axis further than '
                       'this from the vertical is a fall [rad]'),
            contact_height=p('fall_contact_height', defaults.contact_height, 'a sole '
                             'within this of the ground counts as in contact [m]'),
            no_contact_duration=p('fall_no_contact_duration', defaults.no_contact_duration,
                                  'no foot in contact for this long is a fall [s]'),
            confirm_time=p('fall_confirm_time', defaults.confirm_time, 'height or tilt '
                           'beyond its bound for this long is a fall [s]'),
            ground_height=p('ground_height', defaults.ground_height,
                            'world z of the ground [m]'))
        self.fallen_damping = p('fallen_damping', 5.0, 'joint damping once fallen: no '
                                'torque, no stiffness [N m s/rad]')
        if not (math.isfinite(self.fallen_damping) and self.fallen_damping >= 0.0):
            raise ValueError(f'fallen_damping must be finite and >= 0, not '
                             f'{self.fallen_damping}')
        self.state_timeout = p('state_timeout', 2.0, 'no robot state for this long (wall '
                               'time): status STATE_NO_STATE [s]')
        status_period = p('status_period', 0.5, 'status and /diagnostics at least this '
                          'often (wall time) [s]')
        wait = p('wait_for_step_command', False, 'lockstep simulation only: hold the state '
                 'step_command_delay after each touchdown until the StepCommand answering '
                 'that touchdown has arrived, so the simulation waits for the planner')
        delay = p('step_command_delay', 0.1, 'with wait_for_step_command: the command '
                  'answering a touchdown is applied this long after it (robot time), not '
                  'on arrival; at least the mocap period, below the planner\'s '
                  'prediction_timeout [s]')
        wait_limit = p('step_command_wait_limit', 10.0, 'with wait_for_step_command: after '
                       'this much wall time waiting go on without the command [s]')
        # ValueError: one FATAL line from spin_node
        self.gate = StepCommandGate(delay, wait_limit) if wait else None
        if wait and not delay < params.step_duration:
            raise ValueError(f'step_command_delay ({delay} s) must be shorter than a step '
                             f'({params.step_duration} s)')
        self.core = WalkingController(params, model_path or None)
        self.detector = FallDetector(self.fall_config)
        self.ledger = CommandLedger(self.command_timeout)
        self._state_wall = -math.inf        # wall time of the newest valid robot state [s]
        self._status_key: tuple | None = None
        self._joints: JointState | None = None
        self._odom: Odometry | None = None
        self._last_t = -math.inf
        self._command: StepCommandMsg | None = None
        self._command_received = -math.inf
        self._last_msg: JointCommand | None = None
        self._held: RobotState | None = None     # the state held for the step's command
        self._wait_note = ''                      # status message after a wait gave up
        self.cmd_pub = self.create_publisher(JointCommand, 'robot/joint_command', COMMAND_QOS)
        self.lip_pub = self.create_publisher(LipState, 'robot/lip_state', RELIABLE)
        self.foot_pub = self.create_publisher(Footstep, 'robot/footsteps', RELIABLE)
        # volatile, reliable: default subscribers match
        self.status_pub = self.create_publisher(LowLevelStatus, 'robot/lowlevel_status',
                                                RELIABLE)
        self.diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', RELIABLE)
        self.create_subscription(JointState, 'robot/joint_states', self._on_joints,
                                 qos_profile_sensor_data)
        self.create_subscription(Odometry, 'robot/odom', self._on_odom, qos_profile_sensor_data)
        self.create_subscription(StepCommandMsg, 'planner/step_command', self._on_step_command,
                                 COMMAND_QOS)
        # a steady clock: the status goes out even when simulation time stops
        self.create_timer(status_period, self._publish_status,
                          clock=Clock(clock_type=ClockType.STEADY_TIME))
        # steady too: the wait's limit must run out while simulation time stands still
        self._wait_timer = self.create_timer(
            min(0.1, wait_limit), self._retry_held, autostart=False,
            clock=Clock(clock_type=ClockType.STEADY_TIME)) if self.gate else None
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
        finite = (math.isfinite(msg.sagittal_velocity) and math.isfinite(msg.heading_change)
                  and math.isfinite(msg.lateral_velocity))
        problem = '' if finite else (f'not finite (v {msg.sagittal_velocity}, dtheta '
                                     f'{msg.heading_change}, vl {msg.lateral_velocity})')
        accepted = self.ledger.receive(self._last_t, problem)
        if not accepted:
            if not self.detector.fallen:
                self.get_logger().warn(f'ignoring a StepCommand: {problem}',
                                       throttle_duration_sec=2.0)
            self._status_changed()
        elif msg.step_duration and abs(msg.step_duration - self.core.p.step_duration) > 1e-3:
            self.get_logger().warn(f'StepCommand step_duration {msg.step_duration} s differs '
                                   f'from this controller\'s {self.core.p.step_duration} s',
                                   throttle_duration_sec=10.0)
        if self.gate is None:
            if accepted:
                self._apply(msg, self._last_t)
            return
        self._wait_note = ''
        now, command = self.gate.receive(msg if accepted else None,
                                         stamp_ns(msg.lip_state_stamp))
        if now:
            self._apply(command, self._last_t)
        if self._held is not None:
            self._retry_held()          # a refused answer releases the hold as well

    def _apply(self, msg: StepCommandMsg, t: float) -> None:
        """``msg`` is the newest command from robot time ``t`` on [s]."""
        self._command = msg
        # age is counted on the robot state's clock (simulation time in simulation)
        self._command_received = t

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
        if self.gate is not None and not self.detector.fallen and not self._gate_opens(state):
            return
        self._tick(state)

    def _gate_opens(self, state: RobotState) -> bool:
        """Whether ``state`` is answered now (False: held for the step's command)."""
        held = self._held
        if held is not None and state.t > held.t:
            # the world went on without our answer: no lockstep simulation behind us
            self.get_logger().error(
                f'a robot state at t = {state.t:.3f} s came while the one at {held.t:.3f} s '
                f'was held for a StepCommand: the robot does not wait (not a lockstep '
                f'simulation); wait_for_step_command is switched off')
            self.gate = None
            self._end_hold()
            return True
        decision = self.gate.tick(state.t, time.monotonic())
        if decision.command is not None:
            self._apply(decision.command, state.t)
        if not decision.proceed:
            if held is None:
                self._held = state
                self._state_wall = time.monotonic()    # a held state is no missing state
                self._wait_timer.reset()
            return False
        self._end_hold()
        if decision.gave_up:
            step = self.core.step_index
            self._wait_note = (
                f'no StepCommand answering the touchdown of step {step} within '
                f'{self.gate.wait_limit:g} s (wall): going on with the previous command '
                f'(stepping in place after command_timeout); waiting again once a '
                f'StepCommand arrives')
            self.get_logger().warn(f'lockstep: {self._wait_note}')
            self._publish_status()
        return True

    def _end_hold(self) -> None:
        self._held = None
        if self._wait_timer is not None:
            self._wait_timer.cancel()

    def _retry_held(self) -> None:
        """Answer the held state if its command came or the wait ran out."""
        state = self._held
        if state is None or self.gate is None:
            self._end_hold()
            return
        if self._gate_opens(state):
            self._tick(state)

    def _tick(self, state: RobotState) -> None:
        """One control period: the joint command answering ``state``."""
        self._last_t = state.t
        self._state_wall = time.monotonic()
        if self.detector.fallen:
            self.core.model.update(state)
            self.detector.update(self._observe(state))
            targets, event = damping_targets(state.q, self.fallen_damping), None
        else:
            self.core.set_command(self._pending_command(state.t))
            try:
                targets, event = self.core.tick(state)
            except (FloatingPointError, np.linalg.LinAlgError) as exc:
                self.get_logger().error(f'controller failed, no command sent: {exc}',
                                        throttle_duration_sec=2.0)
                return
            if self.detector.update(self._observe(state)):   # the core's model holds state
                targets, event = self._fall(state), None
        self._send(targets, state)
        if event is not None:
            if self.gate is not None:
                # before the LipState goes out: the planner's answer names this stamp
                self.gate.touchdown(state.t, stamp_ns(self._joints.header.stamp))
            self._publish_touchdown(event)
            self._publish_status()
        else:
            self._status_changed()

    def _observe(self, state: RobotState) -> Observation:
        """The fall detector's view of ``state`` (the core's model must hold it)."""
        feet = [self.core.model.foot_pose(side)[0] for side in (LEFT, RIGHT)]
        return observe(state.t, state.base_pos, state.base_quat, feet,
                       self.fall_config.ground_height)

    def _fall(self, state: RobotState) -> JointTargets:
        """Latch the fall: the command is dropped, joints are only damped from now on."""
        reason = self.detector.reason
        self.ledger.fall(state.t, reason)
        self.get_logger().error(
            f'{reason} at t = {state.t:.3f} s (step {self.core.step_index}): the robot has '
            f'fallen; joints damped ({self.fallen_damping} N m s/rad, no torque), no more '
            f'steps, StepCommands refused until restart')
        return damping_targets(state.q, self.fallen_damping)

    def _send(self, targets: JointTargets, state: RobotState) -> None:
        """Publish ``targets`` as the answer to ``state``."""
        msg = JointCommand(name=list(JOINT_NAMES), effort=targets.effort.tolist(),
                           position=targets.position.tolist(),
                           velocity=targets.velocity.tolist(), kp=targets.kp.tolist(),
                           kd=targets.kd.tolist())
        msg.header.stamp = self._joints.header.stamp
        msg.tick = int(round(state.t / self.physics_dt)) if self.physics_dt > 0 else 0
        self.cmd_pub.publish(msg)
        self._last_msg = msg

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
        self.ledger.held(now, notes)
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

    # -- status -------------------------------------------------------------------------
    def _robot_state(self) -> int:
        if self.detector.fallen:
            return LowLevelStatus.STATE_FALLEN
        if time.monotonic() - self._state_wall > self.state_timeout:
            return LowLevelStatus.STATE_NO_STATE
        return LowLevelStatus.STATE_WALKING

    def _status_changed(self) -> None:
        """Publish the status when the state or the command action changed."""
        if (self._robot_state(), self.ledger.action, self._wait_note) != self._status_key:
            self._publish_status()

    def _publish_status(self) -> None:
        """robot/lowlevel_status and /diagnostics, now."""
        state, ledger, obs = self._robot_state(), self.ledger, self.detector.last
        self._status_key = (state, ledger.action, self._wait_note)
        msg = LowLevelStatus(state=state, command=ledger.action,
                             step_index=int(self.core.step_index),
                             base_height=obs.base_height if obs else math.nan,
                             tilt=obs.tilt if obs else math.nan,
                             clamped_commands=ledger.clamped, refused_commands=ledger.refused)
        if state == LowLevelStatus.STATE_FALLEN:
            msg.message = (f'{self.detector.reason} at t = {self.detector.fall_time:.3f} s; '
                           f'joints damped, StepCommands refused')
        elif state == LowLevelStatus.STATE_NO_STATE:
            msg.message = 'no valid robot state: no joint command sent'
        else:
            msg.message = '; '.join(m for m in ('lockstep: ' + self._wait_note
                                                if self._wait_note else '', ledger.message)
                                    if m)
        if self._joints is not None and obs is not None:
            msg.header.stamp = self._joints.header.stamp
        msg.header.frame_id = 'world'
        self.status_pub.publish(msg)
        self.diag_pub.publish(diagnostics(msg, f'{self.get_name()}: walking controller',
                                          self.envelope.name))


STATE_WORDS = {LowLevelStatus.STATE_WALKING: 'walking', LowLevelStatus.STATE_FALLEN: 'fallen',
               LowLevelStatus.STATE_NO_STATE: 'no robot state'}
COMMAND_WORDS = {LowLevelStatus.COMMAND_NONE: 'none', LowLevelStatus.COMMAND_ACCEPTED: 'accepted',
                 LowLevelStatus.COMMAND_CLAMPED: 'clamped',
                 LowLevelStatus.COMMAND_REFUSED: 'refused'}


def diagnostics(status: LowLevelStatus, name: str, hardware_id: str) -> DiagnosticArray:
    """``status`` as a one-entry DiagnosticArray: ERROR when fallen, WARN without a robot
    state or with a clamped or refused command, OK otherwise."""
    if status.state == LowLevelStatus.STATE_FALLEN:
        level = DiagnosticStatus.ERROR
    elif status.state == LowLevelStatus.STATE_NO_STATE or status.command in (
            LowLevelStatus.COMMAND_CLAMPED, LowLevelStatus.COMMAND_REFUSED):
        level = DiagnosticStatus.WARN
    else:
        level = DiagnosticStatus.OK
    state, command = STATE_WORDS[status.state], COMMAND_WORDS[status.command]
    values = {'state': state, 'command': command, 'step_index': status.step_index,
              'base_height [m]': f'{status.base_height:.3f}', 'tilt [rad]': f'{status.tilt:.3f}',
              'clamped_commands': status.clamped_commands,
              'refused_commands': status.refused_commands}
    entry = DiagnosticStatus(level=level, name=name, hardware_id=hardware_id,
                             message=status.message or f'{state}, command {command}',
                             values=[KeyValue(key=k, value=str(v)) for k, v in values.items()])
    out = DiagnosticArray(status=[entry])
    out.header.stamp = status.header.stamp
    return out


def main(args=None) -> None:
    spin_node(LowLevelController, 'lowlevel_controller', args)
