"""The lowlevel_controller hears only its trusted sources (issue 23, items 3 and 4): a
second node that publishes StepCommands copying the planner's touchdown stamp, or robot
states, is ignored and reported; in lockstep its traffic neither overwrites nor stands in
for the planner's answer to a touchdown."""
import os
import time

import pytest
import rclpy
from diagnostic_msgs.msg import DiagnosticStatus
from nav_msgs.msg import Odometry
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile, ReliabilityPolicy

from szn_msgs.msg import LowLevelStatus, StepCommand
from test_nodes import _answer_time, _FakeRobot, _robot_state, _spin_answered


class _Forger:
    """A node beside the graph that publishes on the low level's inputs."""

    def __init__(self, robot: _FakeRobot, ns: str) -> None:
        self.node = rclpy.create_node('forger', context=robot.io.context, namespace=ns)
        command_qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE)
        self.cmd = self.node.create_publisher(StepCommand, 'planner/step_command',
                                              command_qos)
        reliable = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
        self.odom = self.node.create_publisher(Odometry, 'robot/odom', reliable)
        robot.executor.add_node(self.node)

    def command(self, n: int = 1, **fields) -> None:
        for _ in range(n):
            self.cmd.publish(StepCommand(step_duration=0.4, **fields))


def _sec(stamp) -> float:
    return stamp.sec + 1e-9 * stamp.nanosec


def test_lockstep_executes_only_the_paired_planners_answer() -> None:
    """Before: the forger's commands (copying the touchdown's stamp and step) overwrote
    the planner's answer in the depth-1 queue and were executed, and one released the
    state held for the planner's answer."""
    context = rclpy.Context()
    rclpy.init(context=context)
    ns = f'/sources_test_{os.getpid()}'
    try:
        robot = _FakeRobot(context, ns, [
            Parameter('wait_for_step_command', value=True),
            Parameter('step_command_delay', value=0.05),
            Parameter('step_command_wait_limit', value=2.0)])
        forger = _Forger(robot, ns)
        while not robot.lips:                             # weight shift: nothing to wait for
            assert _answer_time(robot, 5.0) is not None
        td0 = robot.lips[0]
        # the planner answers touchdown 0; the forger, on the same stamp and step, at once
        # after it, several times (a depth-1 queue keeps only its newest)
        robot.command(sagittal_velocity=0.2, step_index=td0.step_index + 1,
                      lip_state_stamp=td0.header.stamp)
        forger.command(5, sagittal_velocity=0.5, heading_change=0.2,
                       step_index=td0.step_index + 1, lip_state_stamp=td0.header.stamp)
        while robot.t < _sec(td0.header.stamp) + 0.05 + 1e-6:
            assert _answer_time(robot, 5.0) is not None
        assert robot.ctl.core.pending.sagittal_velocity == pytest.approx(0.2)
        assert robot.ctl.core.pending.heading_change == 0.0
        # touchdown 1: only the forger answers; the state stays held for the planner
        while len(robot.lips) < 2:
            assert _answer_time(robot, 5.0) is not None
        td1 = robot.lips[1]
        while robot.t < _sec(td1.header.stamp) + 0.05 - 1e-6:
            assert _answer_time(robot, 5.0) is not None
        n = len(robot.commands)
        forger.command(3, sagittal_velocity=0.5, heading_change=0.2,
                       step_index=td1.step_index + 1, lip_state_stamp=td1.header.stamp)
        assert _answer_time(robot, 0.5) is None            # held: not the planner's answer
        robot.command(sagittal_velocity=0.3, step_index=td1.step_index + 1,
                      lip_state_stamp=td1.header.stamp)
        # released by the planner's answer
        assert _spin_answered(robot, n, time.monotonic(), 1.0) is not None
        assert robot.ctl.core.pending.sagittal_velocity == pytest.approx(0.3)
        assert robot.ctl.gate.gave_up_count == 0
        robot.run_until(lambda: 'forger' in robot.status[-1].message)
        s = robot.status[-1]
        assert s.command == LowLevelStatus.COMMAND_ACCEPTED and s.refused_commands == 0
        assert 'planner/step_command: paired with ' + ns + '/fake_robot' in s.message, \
            s.message
        assert 'other publisher(s): ' + ns + '/forger' in s.message, s.message
        diag = robot.diags[-1].status[0]
        assert diag.level == DiagnosticStatus.WARN and 'forger' in diag.message
        robot.close()
    finally:
        rclpy.try_shutdown(context=context)


def test_forged_odometry_does_not_make_a_fall() -> None:
    """Before: a second odometry publisher's messages, stamped like the real states with
    the pelvis 0.3 m up, were the robot state and the low level declared a fall."""
    context = rclpy.Context()
    rclpy.init(context=context)
    ns = f'/sources_odom_test_{os.getpid()}'
    try:
        robot = _FakeRobot(context, ns)
        forger = _Forger(robot, ns)
        robot.command(sagittal_velocity=0.2)
        robot.run_until(lambda: robot.t > 0.1)
        for _ in range(60):                     # 0.12 s of forged states, each between the
            js, od = _robot_state(robot.t)      # joint state and the real odometry
            _, fake = _robot_state(robot.t, height=0.3, roll=1.2)
            n = len(robot.commands)
            robot.js_pub.publish(js)
            forger.odom.publish(fake)
            for _ in range(5):
                robot.executor.spin_once(timeout_sec=0.002)
            robot.od_pub.publish(od)
            assert _spin_answered(robot, n, time.monotonic(), 5.0) is not None
        robot.run_until(lambda: robot.t > 0.3)
        assert not any(s.state == LowLevelStatus.STATE_FALLEN for s in robot.status)
        robot.run_until(lambda: 'forger' in robot.status[-1].message)
        assert 'robot/odom: paired with ' + ns + '/fake_robot' in robot.status[-1].message
        robot.close()
    finally:
        rclpy.try_shutdown(context=context)
