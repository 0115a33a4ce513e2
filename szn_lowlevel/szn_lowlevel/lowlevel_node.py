"""lowlevel_controller: ALIP foot placement + passivity full-body control as a ROS 2 node.

Runs the :class:`WalkingController` core on every new robot state (``robot/joint_states``
and ``robot/odom`` with one stamp; at most ``control_rate``) and publishes the joint
command (``robot/joint_command``, szn_msgs/JointCommand, stamped with the state it
answers). Latches the newest ``planner/step_command`` (szn_msgs/StepCommand) at each
touchdown, the one for the step that starts there; when that one has not come by the
swing foot's freeze phase (the planner is late, stopped or dead), it walks the next step
of the newest command's braking branch, then steps in place at rest, never the newest
command again (``szn_lowlevel.step_schedule``; reported as COMMAND_BRAKING). At each
touchdown it publishes the achieved ``robot/lip_state`` (szn_msgs/LipState, with what was
latched for the step that starts) and the footstep taken (``robot/footsteps``,
szn_msgs/Footstep).

Every command is held to the robot envelope (parameter ``robot``: 'envelope', the measured
``szn_description/config/robot_envelope.yaml``; 'paper'; or a file): speed, speed change
and lateral velocity change against the last latched command, heading change and lateral
velocity are clamped into it and still executed; a non-finite one is refused. The
planner holds its commands with the same clamp against the same command, so a clamp
here is a fault: counted, warned once per command, and kept in the status and
``/diagnostics`` until the next command.
The braking branch and the step in place go through the same clamp, so a planner that
stops answering at speed brakes within the envelope's speed change per step.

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

Only the trusted sources are heard: StepCommands from the planner node ``planner_node``
(its publisher GID, paired as :mod:`szn_util.source_guard` says), robot states from the
node ``state_node``; other publishers on those topics are logged once each, their
messages dropped, and named in the status message and ``/diagnostics`` (WARN) while they
are in the graph. The command subscription keeps every sample until it is taken
(reliable, keep all), so another publisher's commands cannot overwrite the planner's
answer to a touchdown before the low level reads it.
"""
from __future__ import annotations

import math
import time

import numpy as np
from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from sensor_msgs.msg import JointState

from szn_msgs.msg import (Footstep, JointCommand, LipState, LowLevelStatus,
                          StepCommand as StepCommandMsg)
from szn_util import interfaces as ifc
from szn_util.interfaces import publisher
from szn_util.node_main import spin_node
from szn_util.node_parameters import NodeParameters
from szn_util.sourced import GUARDED_COMMAND, SourcedSubscription
from szn_util.stamps import to_ns

from .command_gate import StepCommandGate
from .command_ledger import CommandLedger, step_mismatch
from .controller import (JOINT_NAMES, LEFT, RIGHT, JointTargets, StepCommand,
                         WalkingController)
from .fall_detector import FallConfig, FallDetector, Observation, damping_targets, observe
from .lowlevel_parameters import controller_params, LOWLEVEL_PARAMETERS, lowlevel_settings, \
    LowLevelSettings
from .lowlevel_status import diagnostics, status_message
from .state_input import robot_state
from .step_schedule import LATCHED_COMMAND, PlannedStep, StepSchedule
from szn_description.robot_envelope import RobotEnvelope, resolve
from szn_description.robot import RobotState


def hold_to_envelope(envelope: RobotEnvelope, desired: StepCommand,
                     latched: StepCommand) -> tuple[StepCommand, list[str]]:
    """``desired`` clamped into ``envelope``, the per-step changes taken against the
    command ``latched`` for the current step; returns it and what was clamped."""
    (v, dtheta, vl), notes = envelope.clamp(
        desired.sagittal_velocity, desired.heading_change, desired.lateral_velocity,
        last_sagittal=latched.sagittal_velocity, last_lateral=latched.lateral_velocity,
        last_heading=latched.heading_change)
    return StepCommand(v, dtheta, vl), notes


class LowLevelController(Node):
    """Thin ROS wrapper around :class:`szn_lowlevel.controller.WalkingController`."""

    def __init__(self, **kwargs) -> None:
        super().__init__('lowlevel_controller', **kwargs)
        # one table; the live fall thresholds, damping and timeouts are rebuilt into a
        # LowLevelSettings at start and for each accepted change (ValueError: one FATAL
        # line from spin_node at start, a refusal with the reason at run time)
        self.params = NodeParameters(self, LOWLEVEL_PARAMETERS, lowlevel_settings)
        v = self.params.values
        self.min_period = 1.0 / v['control_rate'] - 1e-6
        self.physics_dt = v['physics_timestep']
        params = controller_params(v)
        model_path = v['model_path']
        self.envelope = resolve(v['robot'])  # ValueError: one FATAL line from spin_node
        if abs(self.envelope.step_duration - params.step_duration) > 1e-9:
            raise ValueError(f'robot envelope {self.envelope.name!r} was measured with '
                             f'{self.envelope.step_duration} s steps, this controller '
                             f'walks {params.step_duration} s')
        self.settings: LowLevelSettings = self.params.built
        status_period = v['status_period']
        # ValueError: one FATAL line from spin_node
        self.gate = StepCommandGate(v['step_command_delay'], v['step_command_wait_limit']) \
            if v['wait_for_step_command'] else None
        if self.gate is not None and not v['step_command_delay'] < params.step_duration:
            raise ValueError(f"step_command_delay ({v['step_command_delay']} s) must be "
                             f'shorter than a step ({params.step_duration} s)')
        self.core = WalkingController(params, model_path or None)
        self.detector = FallDetector(self.settings.fall)
        self.ledger = CommandLedger(self.settings.command_timeout)
        self._state_wall = -math.inf        # wall time of the newest valid robot state [s]
        self._status_key: tuple | None = None
        self._joints: JointState | None = None
        self._odom: Odometry | None = None
        self._last_t = -math.inf
        self.schedule = StepSchedule(self.settings.command_timeout)
        self._last_msg: JointCommand | None = None
        self._held: RobotState | None = None     # the state held for the step's command
        self._wait_note = ''                      # status message after a wait gave up
        self.cmd_pub = publisher(self, ifc.JOINT_COMMAND)
        self.lip_pub = publisher(self, ifc.LIP_STATE)
        self.foot_pub = publisher(self, ifc.FOOTSTEPS)
        # volatile, reliable: default subscribers match
        self.status_pub = publisher(self, ifc.LOWLEVEL_STATUS)
        self.diag_pub = publisher(self, ifc.DIAGNOSTICS)
        # the trusted sources only (see the module docstring)
        self.sources = (
            SourcedSubscription(self, ifc.ROBOT_JOINT_STATES, self._on_joints,
                                v['state_node']),
            SourcedSubscription(self, ifc.ROBOT_ODOM, self._on_odom, v['state_node']),
            SourcedSubscription(self, ifc.STEP_COMMAND, self._on_step_command,
                                v['planner_node'], GUARDED_COMMAND))
        # a steady clock: the status goes out even when simulation time stops
        self.create_timer(status_period, self._publish_status,
                          clock=Clock(clock_type=ClockType.STEADY_TIME))
        # steady too: the wait's limit must run out while simulation time stands still
        self._wait_timer = self.create_timer(
            min(0.1, v['step_command_wait_limit']), self._retry_held, autostart=False,
            clock=Clock(clock_type=ClockType.STEADY_TIME)) if self.gate else None
        e = self.envelope
        self.get_logger().info(
            f'lowlevel_controller ready: ALIP + passivity walking; commands held to the '
            f'{e.name!r} envelope (v {e.sagittal_velocity[0]}..{e.sagittal_velocity[1]} m/s, '
            f'dv {e.velocity_change} m/s, dtheta {e.heading_change} rad, vl '
            f'{e.lateral_velocity} m/s per step)')

    @property
    def fall_config(self) -> FallConfig:
        return self.settings.fall

    @property
    def fallen_damping(self) -> float:
        return self.settings.fallen_damping

    @property
    def state_timeout(self) -> float:
        return self.settings.state_timeout

    def _apply_parameter_changes(self) -> None:
        """Live changes accepted since the last tick, applied before this one."""
        change = self.params.take()
        if change is not None:
            self.settings = change.built
            self.detector.config = self.settings.fall
            self.ledger.timeout = self.settings.command_timeout
            self.schedule.timeout = self.settings.command_timeout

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
        else:
            if msg.step_duration and abs(msg.step_duration - self.core.p.step_duration) > 1e-3:
                self.get_logger().warn(f'StepCommand step_duration {msg.step_duration} s '
                                       f'differs from this controller\'s '
                                       f'{self.core.p.step_duration} s',
                                       throttle_duration_sec=10.0)
            if self.core.walking and int(msg.step_index) > self.core.step_index and (
                    note := step_mismatch(int(msg.step_index), int(msg.stance_foot),
                                          msg.step_width, self.core.step_index,
                                          self.core.stance, self.core.p.step_width)):
                self.get_logger().warn(f'StepCommand {note}: executed within the envelope '
                                       f'at the step it is for',
                                       throttle_duration_sec=5.0)
        if self.gate is None:
            if accepted:
                self._apply(msg, self._last_t)
            return
        self._wait_note = ''
        now, command = self.gate.receive(msg if accepted else None,
                                         to_ns(msg.lip_state_stamp))
        if now:
            self._apply(command, self._last_t)
        if self._held is not None:
            self._retry_held()          # a refused answer releases the hold as well

    def _apply(self, msg: StepCommandMsg, t: float) -> None:
        """``msg`` is the newest command from robot time ``t`` on [s] (its age is counted
        on the robot state's clock: simulation time in simulation)."""
        planned, problem = PlannedStep.from_fields(
            int(msg.step_index), msg.sagittal_velocity, msg.heading_change,
            msg.lateral_velocity, msg.braking_sagittal_velocity, msg.braking_lateral_velocity,
            msg.braking_heading_change, t)
        if not self.schedule.receive(planned):
            self.get_logger().warn(
                f'StepCommand for step {msg.step_index} came after that step\'s latch was '
                f'decided (the freeze phase of the step before): too late, not executed; '
                f'the braking branch being walked goes on', throttle_duration_sec=5.0)
        elif problem:
            self.get_logger().warn(f'StepCommand for step {msg.step_index}: {problem}; a '
                                   f'late step brings the robot to rest instead',
                                   throttle_duration_sec=5.0)

    def _on_joints(self, msg: JointState) -> None:
        self._joints = msg
        self._maybe_tick()

    def _on_odom(self, msg: Odometry) -> None:
        self._odom = msg
        self._maybe_tick()

    # -- control ----------------------------------------------------------------------
    def _state(self) -> RobotState | None:
        if self._joints is None or self._odom is None:
            return None
        state, problem = robot_state(self._joints, self._odom)
        if problem:
            self.get_logger().warn(problem, throttle_duration_sec=2.0)
        return state

    def _maybe_tick(self) -> None:
        self._apply_parameter_changes()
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
                f'{self.gate.wait_limit:g} s (wall): going on without it (the newest '
                f"command's braking branch, then at rest); waiting again once a "
                f'StepCommand arrives')
            self.get_logger().warn(f'lockstep: {self._wait_note}')
            self._publish_status()
        return True

    def _end_hold(self) -> None:
        if self._held is not None:
            self._state_wall = time.monotonic()   # answered now: as fresh as a new state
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
                self.gate.touchdown(state.t, to_ns(self._joints.header.stamp))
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
        """The command to latch at the next touchdown (:func:`latch_for`), held to the
        envelope against the one latched for the current step (checked every tick: the
        latched one changes at each touchdown). Until the swing foot's freeze phase the
        answer for the next step may still come, and the foot follows the newest command
        meanwhile; from the freeze on, the latch is decided for the step."""
        latch = self.schedule.pending(self.core.next_step_index,
                                      self.core.placement_frozen(now), now)
        held, notes = hold_to_envelope(self.envelope, latch.command, self.core.command)
        # once per command, once per stretch without one (the ledger counts them; the
        # status and /diagnostics keep them)
        if report := self.ledger.held(latch, notes):
            if latch.source == LATCHED_COMMAND:
                self.get_logger().warn(f'{report} (the {self.envelope.name!r} envelope; '
                                       f'{self.ledger.clamped} clamped so far)')
            else:
                self.get_logger().warn(report)
        return held

    def _publish_touchdown(self, ev) -> None:
        latch, latched = self.schedule.latch, self.core.command
        if latch is not None:
            self.ledger.latched(latch)
        lip = LipState(x=float(ev.com[0]), y=float(ev.com[1]),
                       sagittal_velocity=float(ev.velocity),
                       lateral_velocity=float(ev.lateral_velocity), heading=float(ev.heading),
                       step_index=int(ev.step_index), stance_foot=int(ev.stance),
                       latched_source=latch.source if latch is not None else 0,
                       latched_sagittal_velocity=float(latched.sagittal_velocity),
                       latched_lateral_velocity=float(latched.lateral_velocity),
                       latched_heading_change=float(latched.heading_change))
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
        # a lockstep hold is a state kept on purpose: the world waits with it
        holding = self.gate is not None and self.gate.waiting
        if time.monotonic() - self._state_wall > self.state_timeout and not holding:
            return LowLevelStatus.STATE_NO_STATE
        return LowLevelStatus.STATE_WALKING

    def _status_changed(self) -> None:
        """Publish the status when the state or the command action changed."""
        if (self._robot_state(), self.ledger.action, self._wait_note,
                self._sources_note()) != self._status_key:
            self._publish_status()

    def _publish_status(self) -> None:
        """robot/lowlevel_status and /diagnostics, now."""
        state, ledger, obs = self._robot_state(), self.ledger, self.detector.last
        sources = self._sources_note()
        self._status_key = (state, ledger.action, self._wait_note, sources)
        msg = status_message(state, ledger, self.detector, int(self.core.step_index),
                             self._wait_note, sources)
        if self._joints is not None and obs is not None:
            msg.header.stamp = self._joints.header.stamp
        msg.header.frame_id = 'world'
        self.status_pub.publish(msg)
        self.diag_pub.publish(diagnostics(msg, f'{self.get_name()}: walking controller',
                                          self.envelope.name, sources))

    def _sources_note(self) -> str:
        """The publishers other than the trusted ones on the inputs ('' when none)."""
        return '; '.join(n for n in (s.note() for s in self.sources) if n)


def main(args=None) -> None:
    spin_node(LowLevelController, 'lowlevel_controller', args)
