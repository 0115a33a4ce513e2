"""The low level and the MuJoCo bridge as nodes: the robot walks the commands it is sent
over ROS topics, held to the robot envelope, and steps in place without one."""
import os
import time

import numpy as np
import pytest
import rclpy
from rclpy.qos import QoSProfile, ReliabilityPolicy

from szn_bench.walking.graph_walk import run_condition_graph, touchdown_array
from szn_bench.walking.walk_test import Condition, metrics
from szn_description.robot_envelope import RobotEnvelope
from szn_lowlevel.lowlevel_node import LowLevelController
from szn_msgs.msg import LipState, StepCommand
from szn_sim.bridge_node import DigitBridge
from rclpy.parameter import Parameter


def test_graph_walks_with_step_commands() -> None:
    rec = run_condition_graph(Condition('v0.3', 0.3, steps=5, lateral_step=-0.1))
    assert not rec.fell
    np.testing.assert_allclose(np.diff(touchdown_array(rec)), 0.4, atol=1e-6)
    assert [int(f[3]) for f in rec.foot] == [1, 0, 1, 0, 1]     # feet alternate
    assert rec.com[-1][0] > 0.3                                   # it went forward
    # the side step travels over the topics both ways: commanded vl in, measured vl out
    assert rec.com[-1][1] < -0.15
    assert rec.lateral_velocity_cmd[-1] == pytest.approx(-0.284, abs=1e-3)
    assert rec.lateral_velocity[-1] == pytest.approx(-0.284, abs=0.08)
    m = metrics(rec)
    assert m['falls'] == 0 and abs(rec.velocity[-1] - 0.3) < 0.1
    assert 'real_time_factor' not in m['pass'] and m['real_time_factor'] > 0


def test_commands_are_held_to_the_robot_envelope(tmp_path) -> None:
    """The old guard passed |v| <= 1.5 m/s and |dtheta| <= 0.5 rad unchanged (and such a
    command knocks the robot over); now every command is clamped into the envelope."""
    env = RobotEnvelope(name='narrow', step_duration=0.4, com_height=0.95,
                        sagittal_velocity=(-0.1, 0.5), sagittal_step=(-0.04, 0.18),
                        sagittal_foot=(-0.1, 0.2), velocity_change=0.1, heading_change=0.15,
                        lateral_velocity=0.15, lateral_step=0.05,
                        lateral_velocity_change=0.1)
    path = env.save(tmp_path / 'narrow.yaml')
    rec = run_condition_graph(Condition('too_much', 1.5, heading_change=0.5, steps=10,
                                        lateral_step=1.0),
                              extra_parameters={'robot': str(path)})
    assert not rec.fell
    v = np.asarray(rec.velocity)
    assert np.all(v < 0.5 + 0.08) and v[-1] == pytest.approx(0.5, abs=0.08)
    assert np.all(np.diff(v[:5]) < 0.1 + 0.05)          # 0.1 m/s per step, not 0.2
    turned = np.unwrap(rec.heading)
    assert np.all(np.abs(np.diff(turned)) < 0.15 + 0.05)
    assert turned[-1] - turned[0] == pytest.approx(0.15 * 6, abs=0.15)
    assert np.all(np.abs(rec.lateral_velocity[2:]) < 0.15 + 0.08)


def test_no_command_steps_in_place_and_bad_commands_are_ignored() -> None:
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        ns = f'/lowlevel_test_{os.getpid()}'      # no cross-talk with other graphs here
        bridge = DigitBridge(context=context, namespace=ns,
                             parameter_overrides=[Parameter('mode', value='lockstep')])
        ctl = LowLevelController(context=context, namespace=ns, parameter_overrides=[
            Parameter('planner_node', value='lowlevel_test_io')])
        io = rclpy.create_node('lowlevel_test_io', context=context, namespace=ns)
        lips = []
        io.create_subscription(LipState, 'robot/lip_state', lips.append,
                               QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
        pub = io.create_publisher(StepCommand, 'planner/step_command',
                                  QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE))
        executor = rclpy.executors.SingleThreadedExecutor(context=context)
        for n in (bridge, ctl, io):
            executor.add_node(n)
        deadline = time.monotonic() + 60
        while len(lips) < 6 and time.monotonic() < deadline:
            pub.publish(StepCommand(sagittal_velocity=0.5, heading_change=float('nan'),
                                    step_duration=0.4))
            pub.publish(StepCommand(sagittal_velocity=0.5, lateral_velocity=float('inf'),
                                    step_duration=0.4))
            executor.spin_once(timeout_sec=0.05)
        assert len(lips) >= 6, 'the robot did not step'
        assert [m.step_index for m in lips[:6]] == [0, 1, 2, 3, 4, 5]
        # in place: the start transient (about 0.18 m/s at the first touchdown) dies out
        assert all(abs(m.sagittal_velocity) < 0.25 for m in lips)
        # no drift: the sway is removed (step 0 starts from the weight shift, which reaches
        # 0.26 of the sway's 0.36 m/s: -0.11 m/s)
        assert abs(lips[0].lateral_velocity) < 0.15
        assert all(abs(m.lateral_velocity) < 0.05 for m in lips[1:])
        assert np.mean([abs(m.sagittal_velocity) for m in lips[3:6]]) < 0.06
        assert abs(lips[5].x - lips[3].x) < 0.1
        assert all(m.header.frame_id == 'world' for m in lips)
        assert bridge.sim.com()[0][2] > 0.85
        executor.shutdown()
        for n in (bridge, ctl, io):
            n.destroy_node()
    finally:
        rclpy.try_shutdown(context=context)
