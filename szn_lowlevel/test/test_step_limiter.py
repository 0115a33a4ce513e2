"""step_limiter: commands change by at most the configured rate, in a real rclpy graph."""
import math
import os
import time

import pytest
import rclpy
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile, ReliabilityPolicy

from szn_lowlevel.step_limiter import StepLimiter, limit
from szn_msgs.msg import StepCommand


def test_limit_moves_the_command_into_the_band() -> None:
    assert limit(0.86, 0.26, 0.0, 0.2, 0.2) == (0.2, 0.2)
    assert limit(-0.1, -0.3, 0.5, 0.2, 0.2) == (pytest.approx(0.3), -0.2)
    assert limit(0.55, 0.05, 0.5, 0.2, 0.2) == (0.55, 0.05)       # inside: unchanged


def test_node_ramps_the_speed_and_drops_nan() -> None:
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        ns = f'/limiter_test_{os.getpid()}'        # no cross-talk with other graphs here
        node = StepLimiter(context=context, namespace=ns, parameter_overrides=[
            Parameter('max_velocity_change', value=0.25)])
        io = rclpy.create_node('limiter_test_io', context=context, namespace=ns)
        qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
        out = []
        io.create_subscription(StepCommand, 'planner/step_command', out.append, qos)
        pub = io.create_publisher(StepCommand, 'planner/step_command_raw', qos)
        executor = rclpy.executors.SingleThreadedExecutor(context=context)
        executor.add_node(node)
        executor.add_node(io)
        deadline = time.monotonic() + 10
        while pub.get_subscription_count() == 0 or io.count_publishers(
                f'{ns}/planner/step_command') == 0:
            executor.spin_once(timeout_sec=0.05)
            assert time.monotonic() < deadline
        sent = [(1.0, 0.0), (math.nan, 0.0), (1.0, 0.4), (1.0, -0.1), (0.0, 0.0)]
        for k, (v, dtheta) in enumerate(sent):
            pub.publish(StepCommand(step_index=k, sagittal_velocity=v, heading_change=dtheta,
                                    step_duration=0.4))
            end = time.monotonic() + 0.3
            while time.monotonic() < end:
                executor.spin_once(timeout_sec=0.02)
        assert [m.step_index for m in out] == [0, 2, 3, 4]          # the NaN one dropped
        assert [round(m.sagittal_velocity, 6) for m in out] == [0.25, 0.5, 0.75, 0.5]
        assert [m.heading_change for m in out] == [0.0, 0.2, -0.1, 0.0]
        assert all(m.step_duration == 0.4 for m in out)              # the rest passes
        executor.shutdown()
        node.destroy_node()
        io.destroy_node()
    finally:
        context.try_shutdown()
