"""digit_bridge as a node: lockstep advances only on a command for the current tick."""
import math
import os
import time

import pytest
import rclpy
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState

from szn_msgs.msg import JointCommand
from szn_sim.bridge_node import DigitBridge, tick_of
from szn_description.robot import JOINT_NAMES


def _command(js: JointState, tick: int, effort: float = 0.0) -> JointCommand:
    n = len(JOINT_NAMES)
    msg = JointCommand(name=list(js.name), effort=[effort] * n, position=list(js.position),
                       velocity=[0.0] * n, kp=[200.0] * n, kd=[5.0] * n, tick=tick)
    msg.header.stamp = js.header.stamp
    return msg


def test_lockstep_waits_for_the_command_of_the_current_tick() -> None:
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        ns = f'/bridge_test_{os.getpid()}'        # no cross-talk with other graphs here
        bridge = DigitBridge(context=context, namespace=ns,
                             parameter_overrides=[Parameter('mode', value='lockstep')])
        io = rclpy.create_node('bridge_test_io', context=context, namespace=ns)
        states, clocks = [], []
        io.create_subscription(JointState, 'robot/joint_states', states.append,
                               QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE))
        io.create_subscription(Clock, '/clock', clocks.append, 50)
        pub = io.create_publisher(JointCommand, 'robot/joint_command',
                                  QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE))
        executor = rclpy.executors.SingleThreadedExecutor(context=context)
        executor.add_node(bridge)
        executor.add_node(io)

        def spin_until(cond, timeout=10.0):
            deadline = time.monotonic() + timeout
            while not cond() and time.monotonic() < deadline:
                executor.spin_once(timeout_sec=0.05)
            return cond()

        assert spin_until(lambda: states), 'no joint state published'
        t0 = bridge.sim.data.time
        # a command for another tick and a NaN command: no advance, no crash
        pub.publish(_command(states[-1], tick=tick_of(t0, bridge.sim.dt) + 7))
        pub.publish(_command(states[-1], tick=tick_of(t0, bridge.sim.dt), effort=math.nan))
        for _ in range(10):
            executor.spin_once(timeout_sec=0.02)
        assert bridge.sim.data.time == t0
        # answering each state advances one control period (4 physics ticks = 2 ms)
        for k in range(5):
            n = len(states)
            js = states[-1]
            stamp = js.header.stamp.sec + 1e-9 * js.header.stamp.nanosec
            pub.publish(_command(js, tick=tick_of(stamp, bridge.sim.dt)))
            assert spin_until(lambda: len(states) > n)
        assert bridge.sim.data.time == pytest.approx(t0 + 5 * 0.002)
        assert spin_until(lambda: any(c.clock == states[-1].header.stamp for c in clocks))
        assert list(states[-1].name) == list(JOINT_NAMES)
        executor.shutdown()
        bridge.destroy_node()
        io.destroy_node()
    finally:
        rclpy.try_shutdown(context=context)


def _run_realtime(overrides: list, seconds: float, command=None) -> DigitBridge:
    """A realtime bridge spun for ``seconds`` of wall time (``command``: a JointCommand
    sent to it first); returned destroyed, its simulation state kept."""
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        bridge = DigitBridge(context=context, namespace=f'/bridge_rt_{os.getpid()}',
                             parameter_overrides=[Parameter('mode', value='realtime'),
                                                  *overrides])
        if command is not None:
            bridge._on_command(command)
        executor = rclpy.executors.SingleThreadedExecutor(context=context)
        executor.add_node(bridge)
        t_end = time.monotonic() + seconds
        while time.monotonic() < t_end:
            executor.spin_once(timeout_sec=0.01)
        executor.shutdown()
        bridge.destroy_node()
        return bridge
    finally:
        rclpy.try_shutdown(context=context)


def test_realtime_mode_advances_on_its_own_and_damps_without_commands() -> None:
    bridge = _run_realtime([Parameter('realtime_wait_for_controller', value=False)], 1.0)
    # rclpy timers cannot hold 500 Hz here, but the simulation must move
    assert 0.05 < bridge.sim.data.time <= 1.1
    assert all(bridge.sim.kp == 0.0) and all(bridge.sim.kd == bridge.damping)


def test_realtime_mode_waits_for_the_controller_and_runs_at_its_factor() -> None:
    # by default the world holds its first instant until a joint command arrives (a
    # robot on its gantry): without one it does not move
    assert _run_realtime([], 0.5).sim.data.time == 0.0
    # with one it runs, at most real_time_factor simulated seconds per wall second
    names = list(JOINT_NAMES)
    zeros = [0.0] * len(names)
    hold = JointCommand(name=names, effort=zeros, position=zeros, velocity=zeros, kp=zeros,
                        kd=[5.0] * len(names))
    bridge = _run_realtime([Parameter('real_time_factor', value=0.2)], 1.0, hold)
    assert 0.02 < bridge.sim.data.time <= 0.2 + 0.01


def test_a_scheduled_push_is_applied_once_at_its_time() -> None:
    """Fault injection: push_time / push_impulse / push_duration push the pelvis once."""
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        bridge = DigitBridge(context=context, namespace=f'/bridge_push_{os.getpid()}',
                             parameter_overrides=[
                                 Parameter('mode', value='lockstep'),
                                 Parameter('push_time', value=0.003),
                                 Parameter('push_impulse', value=[0.0, 10.0, 0.0]),
                                 Parameter('push_duration', value=0.05)])
        bridge.advance()                                  # t 0 -> 0.002: not yet
        assert bridge.sim.data.xfrc_applied[bridge.sim._base, 1] == 0.0
        assert bridge.sim.data.qvel[1] == pytest.approx(0.0, abs=1e-3)
        for _ in range(25):                               # through 0.05 s of push
            bridge.advance()
        # about 10 N s into a 48 kg robot standing on its feet: it moves to the left
        assert bridge.sim.data.qvel[1] > 0.05
        assert bridge._pushed                             # once
        for _ in range(5):                                # the push ends at 0.054 s
            bridge.advance()
        assert bridge.sim.data.xfrc_applied[bridge.sim._base, 1] == 0.0
        # a push scheduled at run time (ros2 param set): applied at its time, once more
        assert bridge.set_parameters([Parameter('push_time', value=0.08)])[0].successful
        assert bridge.set_parameters([Parameter('stale_damping', value=4.0)])[0].successful
        while bridge.sim.data.time < 0.08 - 1e-9:        # not yet
            bridge.advance()
            assert bridge.sim.data.xfrc_applied[bridge.sim._base, 1] == 0.0
        bridge.advance()
        assert bridge.sim.data.xfrc_applied[bridge.sim._base, 1] > 0.0
        (mode,) = bridge.set_parameters([Parameter('mode', value='realtime')])
        assert not mode.successful and 'read-only' in mode.reason
        bridge.destroy_node()
        with pytest.raises(ValueError, match='push_impulse'):
            DigitBridge(context=context, parameter_overrides=[
                Parameter('push_impulse', value=[1.0, 2.0])])
    finally:
        rclpy.try_shutdown(context=context)


def test_bridge_rejects_an_unknown_mode() -> None:
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        with pytest.raises(ValueError, match='lockstep'):
            DigitBridge(context=context, parameter_overrides=[Parameter('mode', value='x')])
    finally:
        rclpy.try_shutdown(context=context)
