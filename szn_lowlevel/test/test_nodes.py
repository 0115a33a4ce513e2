"""The lowlevel_controller node: a bad envelope, the status topic, the fallen state and the
lockstep wait, fed synthetic robot states."""
import math
import os
import time

import pytest
import rclpy
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from nav_msgs.msg import Odometry
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState

from szn_lowlevel.lowlevel_node import LowLevelController
from szn_msgs.msg import JointCommand, LipState, LowLevelStatus, StepCommand
from szn_description.robot import JOINT_NAMES, STANDING_HIP_HEIGHT, standing_joint_positions


def test_a_bad_envelope_is_one_fatal_line() -> None:
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        with pytest.raises(ValueError, match='cannot read the envelope'):
            LowLevelController(context=context, parameter_overrides=[
                Parameter('robot', value='/nonexistent/envelope.yaml')])
    finally:
        rclpy.try_shutdown(context=context)


# -- the status topic and the fallen state, fed synthetic robot states ---------------------
def _robot_state(t: float, height: float = STANDING_HIP_HEIGHT, roll: float = 0.0):
    """JointState + Odometry of a standing robot at time t (pelvis at ``height``, rolled
    by ``roll`` about x), one stamp."""
    stamp = Time(sec=int(t), nanosec=int(round((t - int(t)) * 1e9)))
    js = JointState(name=list(JOINT_NAMES), position=standing_joint_positions().tolist(),
                    velocity=[0.0] * len(JOINT_NAMES))
    js.header.stamp = stamp
    od = Odometry()
    od.header.stamp = stamp
    od.pose.pose.position.z = height
    od.pose.pose.orientation.w = math.cos(roll / 2)
    od.pose.pose.orientation.x = math.sin(roll / 2)
    return js, od


class _FakeRobot:
    """A lowlevel_controller fed synthetic states, with everything it publishes recorded."""

    def __init__(self, context, ns: str, overrides=()) -> None:
        # this test's node plays both the robot and the planner
        sources = [Parameter('planner_node', value='fake_robot'),
                   Parameter('state_node', value='fake_robot')]
        self.ctl = LowLevelController(context=context, namespace=ns,
                                      parameter_overrides=sources + list(overrides))
        self.io = rclpy.create_node('fake_robot', context=context, namespace=ns)
        reliable = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
        self.status, self.lips, self.commands, self.diags = [], [], [], []
        self.io.create_subscription(LowLevelStatus, 'robot/lowlevel_status',
                                    self.status.append, 10)      # default QoS must match
        self.io.create_subscription(LipState, 'robot/lip_state', self.lips.append, reliable)
        self.io.create_subscription(JointCommand, 'robot/joint_command', self.commands.append,
                                    reliable)
        self.io.create_subscription(DiagnosticArray, '/diagnostics', self.diags.append, 10)
        self.js_pub = self.io.create_publisher(JointState, 'robot/joint_states', reliable)
        self.od_pub = self.io.create_publisher(Odometry, 'robot/odom', reliable)
        self.cmd_pub = self.io.create_publisher(StepCommand, 'planner/step_command',
                                                QoSProfile(depth=1,
                                                           reliability=ReliabilityPolicy.RELIABLE))
        self.executor = rclpy.executors.SingleThreadedExecutor(context=context)
        self.executor.add_node(self.ctl)
        self.executor.add_node(self.io)
        self.t = 0.0

    def run_until(self, cond, timeout: float = 60.0, **state) -> None:
        """Publish one state per 2 ms of robot time (answered before the next) until
        ``cond()``; fails after ``timeout`` wall seconds."""
        deadline = time.monotonic() + timeout
        while not cond():
            assert time.monotonic() < deadline, 'timed out'
            n = len(self.commands)
            js, od = _robot_state(self.t, **state)
            self.js_pub.publish(js)
            self.od_pub.publish(od)
            while len(self.commands) == n and time.monotonic() < deadline:
                self.executor.spin_once(timeout_sec=0.05)
            self.t = round(self.t + 0.002, 6)
        self.executor.spin_once(timeout_sec=0.01)

    def command(self, **fields) -> None:
        self.cmd_pub.publish(StepCommand(step_duration=0.4, **fields))

    def close(self) -> None:
        self.executor.shutdown()
        self.ctl.destroy_node()
        self.io.destroy_node()


def test_the_status_topic_says_what_happened_to_each_command() -> None:
    """Item 1 of issue 13: a command held to the envelope is reported on
    robot/lowlevel_status (COMMAND_CLAMPED with the clamp notes, counted), a non-finite
    one as refused, one inside as accepted, none (or a stale one) as none."""
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        robot = _FakeRobot(context, f'/status_test_{os.getpid()}',
                           [Parameter('command_timeout', value=0.2)])
        last = lambda: robot.status[-1] if robot.status else None   # noqa: E731
        robot.run_until(lambda: last() is not None and robot.t > 0.05)
        assert last().state == LowLevelStatus.STATE_WALKING
        assert last().command == LowLevelStatus.COMMAND_NONE
        robot.command(sagittal_velocity=1.5, heading_change=0.5)
        robot.run_until(lambda: last().command != LowLevelStatus.COMMAND_NONE)
        s = last()
        assert s.command == LowLevelStatus.COMMAND_CLAMPED, s
        assert 'robot envelope' in s.message and '1.500 ->' in s.message, s.message
        assert '0.500 ->' in s.message, s.message            # the heading change too
        assert s.clamped_commands == 1 and s.refused_commands == 0
        assert s.base_height == pytest.approx(STANDING_HIP_HEIGHT) and s.tilt == 0.0
        robot.command(sagittal_velocity=math.nan)
        robot.run_until(lambda: last().command == LowLevelStatus.COMMAND_REFUSED)
        assert last().refused_commands == 1 and 'not finite' in last().message
        robot.command(sagittal_velocity=0.1)
        robot.run_until(lambda: last().command == LowLevelStatus.COMMAND_ACCEPTED)
        assert last().clamped_commands == 1 and last().message == ''
        robot.run_until(lambda: last().command == LowLevelStatus.COMMAND_NONE)  # 0.2 s later
        assert 0.2 <= robot.t and 'stepping in place' in last().message
        assert robot.diags and robot.diags[-1].status[0].level == DiagnosticStatus.OK
        assert any(d.status[0].level == DiagnosticStatus.WARN for d in robot.diags)
        robot.close()
    finally:
        rclpy.try_shutdown(context=context)


def test_a_fallen_robot_is_damped_reported_and_stops_stepping() -> None:
    """Item 2 of issue 13: after the first step a fallen state (pelvis 0.3 m up, rolled
    1.2 rad) is declared a fall: LowLevelStatus FALLEN with the reason, /diagnostics ERROR,
    a pure damping joint command, no LipState however long it lies, commands refused."""
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        robot = _FakeRobot(context, f'/fallen_test_{os.getpid()}')
        robot.command(sagittal_velocity=0.2)
        robot.run_until(lambda: robot.lips)          # step 0 starts after the weight shift
        assert robot.commands[-1].kp[0] > 0 and not any(
            s.state == LowLevelStatus.STATE_FALLEN for s in robot.status)
        n_cmd = len(robot.commands)
        fallen = lambda: robot.status and robot.status[-1].state == LowLevelStatus.STATE_FALLEN  # noqa: E731,E501
        robot.run_until(fallen, height=0.3, roll=1.2)
        t_fall = robot.t
        s = robot.status[-1]
        assert 'fall detected' in s.message and 'tilted 1.20 rad' in s.message, s.message
        assert 'pelvis 0.30 m' in s.message
        assert s.base_height == pytest.approx(0.3) and s.tilt == pytest.approx(1.2)
        # the confirmation time: a few ticks of walking command, then damping only
        assert len(robot.commands) - n_cmd <= 8
        robot.run_until(lambda: robot.t > t_fall + 0.6, height=0.3, roll=1.2)
        assert [m.step_index for m in robot.lips] == [0]      # no touchdown after the fall
        after = robot.commands[-1]
        assert max(after.kp) == 0.0 and max(map(abs, after.effort)) == 0.0
        assert list(after.kd) == [5.0] * len(JOINT_NAMES)
        assert max(map(abs, after.velocity)) == 0.0
        robot.command(sagittal_velocity=0.3)
        robot.run_until(lambda: robot.status[-1].refused_commands == 1, height=0.3, roll=1.2)
        s = robot.status[-1]
        assert s.state == LowLevelStatus.STATE_FALLEN
        assert s.command == LowLevelStatus.COMMAND_REFUSED
        assert robot.diags[-1].status[0].level == DiagnosticStatus.ERROR
        assert 'fall detected' in robot.diags[-1].status[0].message
        robot.close()
    finally:
        rclpy.try_shutdown(context=context)


# -- lockstep: the world waits for the command answering each touchdown -------------------
def _answer_time(robot: _FakeRobot, wait: float) -> float | None:
    """Publish the next state; the wall seconds until it was answered (None: it was held
    for ``wait`` seconds). Robot time advances only once a state is answered."""
    n, start = len(robot.commands), time.monotonic()
    js, od = _robot_state(robot.t)
    robot.js_pub.publish(js)
    robot.od_pub.publish(od)
    return _spin_answered(robot, n, start, wait)


def _spin_answered(robot: _FakeRobot, n: int, start: float, wait: float) -> float | None:
    while len(robot.commands) == n and time.monotonic() - start < wait:
        robot.executor.spin_once(timeout_sec=0.01)
    if len(robot.commands) == n:
        return None
    robot.t = round(robot.t + 0.002, 6)
    return time.monotonic() - start


def test_lockstep_waits_at_the_fixed_instant_for_the_touchdowns_command() -> None:
    """Issue 14, item 6: with wait_for_step_command the command answering touchdown q is
    not used before touchdown q + step_command_delay, however early it arrives; the state
    of that instant is held (the lockstep world waits) until it exists, an answer to an
    older touchdown does not release it, and after step_command_wait_limit of wall time
    the low level goes on (warning, status message) and does not wait at the next step."""
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        robot = _FakeRobot(context, f'/lockstep_test_{os.getpid()}', [
            Parameter('wait_for_step_command', value=True),
            Parameter('step_command_delay', value=0.05),
            Parameter('step_command_wait_limit', value=1.0),
            Parameter('state_timeout', value=0.3), Parameter('status_period', value=0.1)])
        while not robot.lips:                             # weight shift: nothing to wait for
            assert _answer_time(robot, 5.0) is not None
        td0 = robot.lips[0]
        t0 = td0.header.stamp.sec + 1e-9 * td0.header.stamp.nanosec
        # the answer comes early: kept until t0 + 0.05, used from then on
        robot.command(sagittal_velocity=0.2, lip_state_stamp=td0.header.stamp, step_index=1)
        while robot.t < t0 + 0.05 - 1e-6:
            assert _answer_time(robot, 5.0) is not None
            assert robot.ctl.core.pending.sagittal_velocity == 0.0, robot.t
        assert _answer_time(robot, 5.0) is not None      # the fixed instant: no wait
        assert robot.ctl.core.pending.sagittal_velocity == pytest.approx(0.2)
        # step 1: no answer yet, so the state of touchdown 1 + 0.05 s is held ...
        while len(robot.lips) < 2:
            assert _answer_time(robot, 5.0) is not None
        td1 = robot.lips[1]
        t1 = td1.header.stamp.sec + 1e-9 * td1.header.stamp.nanosec
        while robot.t < t1 + 0.05 - 1e-6:
            assert _answer_time(robot, 5.0) is not None
        n, start = len(robot.commands), time.monotonic()
        assert _answer_time(robot, 0.2) is None
        robot.command(sagittal_velocity=0.5, lip_state_stamp=td0.header.stamp,
                      step_index=1)   # older
        assert _spin_answered(robot, n, time.monotonic(), 0.3) is None
        assert robot.ctl.core.pending.sagittal_velocity == pytest.approx(0.2)
        # ... until its own answer arrives
        robot.command(sagittal_velocity=0.35, lip_state_stamp=td1.header.stamp, step_index=2)
        assert _spin_answered(robot, n, time.monotonic(), 0.3) is not None
        assert time.monotonic() - start < 1.0          # released by the answer, not the limit
        assert robot.ctl.core.pending.sagittal_velocity == pytest.approx(0.35)
        # step 2: the planner is dead; after 1 s of wall time the low level goes on
        while len(robot.lips) < 3:
            assert _answer_time(robot, 5.0) is not None
        while robot.t < t1 + 0.45 - 1e-6:
            assert _answer_time(robot, 5.0) is not None
        before = len(robot.status)
        waited = _answer_time(robot, 5.0)
        assert waited is not None and 1.0 <= waited < 2.0, waited
        assert 'no StepCommand answering the touchdown of step 2' in robot.status[-1].message
        # the held state is a valid one: never "no robot state" while holding it (the
        # statuses of that second of waiting)
        held = robot.status[before:]
        assert len(held) >= 5 and all(s.state != s.STATE_NO_STATE for s in held), \
            [s.state for s in held]
        # and does not wait again at step 3 (stepping in place after command_timeout)
        while len(robot.lips) < 4:
            assert _answer_time(robot, 5.0) is not None
        while robot.t < t1 + 0.9:
            waited = _answer_time(robot, 5.0)
            assert waited is not None and waited < 0.5, (robot.t, waited)
        assert all(math.isfinite(v) for v in robot.commands[-1].effort)
        robot.close()
    finally:
        rclpy.try_shutdown(context=context)


def test_a_robot_that_does_not_wait_switches_the_lockstep_wait_off() -> None:
    """wait_for_step_command on a robot (or a realtime simulation) that keeps sending
    states: the next state ends the wait at once, and no later state is held."""
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        robot = _FakeRobot(context, f'/lockstep_off_test_{os.getpid()}', [
            Parameter('wait_for_step_command', value=True),
            Parameter('step_command_delay', value=0.05),
            Parameter('step_command_wait_limit', value=30.0)])
        while not robot.lips:
            assert _answer_time(robot, 5.0) is not None
        t0 = robot.lips[0].header.stamp.sec + 1e-9 * robot.lips[0].header.stamp.nanosec
        while robot.t < t0 + 0.05 - 1e-6:
            assert _answer_time(robot, 5.0) is not None
        assert _answer_time(robot, 0.3) is None             # held: no answer
        robot.t = round(robot.t + 0.002, 6)                 # the robot moved on regardless
        assert _answer_time(robot, 2.0) is not None
        assert robot.ctl.gate is None
        while robot.t < t0 + 0.6:                           # step 1's instant passes too
            assert _answer_time(robot, 2.0) is not None
        robot.close()
    finally:
        rclpy.try_shutdown(context=context)


def test_a_late_planner_gets_its_braking_branch_walked_never_its_old_command() -> None:
    """Issue 23 item 5: with no StepCommand for the next step the low level walks the
    newest command's braking branch in order, then steps in place at rest; each LipState
    says what was latched, the status says COMMAND_BRAKING (counted, /diagnostics WARN)."""
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        robot = _FakeRobot(context, f'/braking_test_{os.getpid()}',
                           [Parameter('status_period', value=0.1)])
        robot.run_until(lambda: robot.lips)               # step 0 starts
        robot.command(sagittal_velocity=0.2, heading_change=0.1, step_index=1,
                      braking_sagittal_velocity=[0.1, 0.0],
                      braking_lateral_velocity=[0.0, 0.0],
                      braking_heading_change=[0.0, 0.0])
        robot.run_until(lambda: len(robot.lips) >= 5)
        latched = [(m.step_index, m.latched_source, round(m.latched_sagittal_velocity, 6),
                    round(m.latched_heading_change, 6)) for m in robot.lips[:5]]
        assert latched == [(0, LipState.LATCHED_REST, 0.0, 0.0),
                           (1, LipState.LATCHED_COMMAND, 0.2, 0.1),
                           (2, LipState.LATCHED_BRAKING, 0.1, 0.0),
                           (3, LipState.LATCHED_BRAKING, 0.0, 0.0),
                           (4, LipState.LATCHED_REST, 0.0, 0.0)], latched
        braking = [s for s in robot.status if s.command == LowLevelStatus.COMMAND_BRAKING]
        assert braking and 'no StepCommand for step 2' in braking[0].message
        assert 'braking branch step 1 of 2' in braking[0].message
        assert robot.status[-1].braking_steps == 2
        assert 'braking branch walked' in robot.status[-1].message
        assert any(d.status[0].level == DiagnosticStatus.WARN and 'braking branch' in
                   d.status[0].message for d in robot.diags)
        robot.close()
    finally:
        rclpy.try_shutdown(context=context)
