"""The crowd_sim node: mocap-like PoseArrays that advance with the (simulated) clock."""
import math
import os
import time

import numpy as np
import pytest
import rclpy
from geometry_msgs.msg import PoseArray
from nav_msgs.msg import Odometry
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock

from szn_sim.crowd import load_scenario
from szn_sim.crowd_node import CrowdSimNode

# A domain of its own: /clock is a global topic, other test runs on this machine must not
# drive (or be driven by) this one.
DOMAIN = 100 + os.getpid() % 100


@pytest.fixture
def context():
    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=DOMAIN)
    yield ctx
    rclpy.shutdown(context=ctx)


def _node(ctx, **params) -> CrowdSimNode:
    return CrowdSimNode(context=ctx, parameter_overrides=[
        Parameter(k, value=v) for k, v in params.items()])


def _spin_until(executor, done, timeout: float = 10.0) -> None:
    deadline = time.monotonic() + timeout
    while not done() and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.02)


def test_crowd_advances_by_sim_time_and_publishes_mocap(context) -> None:
    node = _node(context, use_sim_time=True, kind='orca',
                 scenario='hw_stationary_and_approaching', position_noise=0.0, shuffle=False)
    io = rclpy.create_node('crowd_test_io', context=context)
    got: list[PoseArray] = []
    io.create_subscription(PoseArray, 'mocap/pedestrians', got.append,
                           rclpy.qos.qos_profile_sensor_data)
    clock = io.create_publisher(Clock, '/clock', 10)
    executor = rclpy.executors.SingleThreadedExecutor(context=context)
    executor.add_node(node)
    executor.add_node(io)
    try:
        def at(t: float) -> None:
            msg = Clock()
            msg.clock.sec, msg.clock.nanosec = int(t), int(round((t % 1) * 1e9))
            clock.publish(msg)

        # the clock stands at 10 s: messages come (the first anchors the crowd's time)...
        _spin_until(executor, lambda: (at(10.0), len(got) >= 1)[1])
        assert got, 'no PoseArray received'
        msg = got[-1]
        assert msg.header.frame_id == 'world' and len(msg.poses) == 5
        assert msg.header.stamp.sec == 10
        stationary = [p.start for p in load_scenario('hw_stationary_and_approaching')
                      .pedestrians[:3]]
        xy = np.array([[p.position.x, p.position.y] for p in msg.poses])
        np.testing.assert_allclose(xy[:3], stationary, atol=1e-6)
        # ...but wall time passing does not move the crowd
        t_wall = time.monotonic()
        while time.monotonic() - t_wall < 0.5:
            executor.spin_once(timeout_sec=0.02)
        assert node.crowd.time == 0.0
        # one simulated second: the crowd walks 1 s (the walkers ~1 m toward the robot)
        at(11.0)
        _spin_until(executor, lambda: got[-1].header.stamp.sec == 11)
        assert got[-1].header.stamp.sec == 11
        assert node.crowd.time == pytest.approx(1.0, abs=0.051)
        moved = np.array([[p.position.x, p.position.y] for p in got[-1].poses])
        assert np.all(moved[3:, 0] < xy[3:, 0] - 0.8)
        np.testing.assert_allclose(moved[:3], xy[:3], atol=1e-6)
    finally:
        executor.shutdown()
        node.destroy_node()
        io.destroy_node()


HEAD_ON = '''
size: [10.0, 4.0]
origin: [0.0, -2.0]
robot_start: [5.0, 0.0]
robot_goal: [9.0, 0.0]
on_arrival: stop
pedestrians:
  - {start: [1.0, 0.05], waypoints: [[9.0, 0.05]], speed: 1.2}
'''


@pytest.mark.parametrize('visible', [True, False])
def test_a_visible_robot_from_odometry_is_avoided_in_lockstep(context, tmp_path,
                                                              visible) -> None:
    (tmp_path / 'head_on.yaml').write_text(HEAD_ON)
    node = _node(context, use_sim_time=True, kind='orca', robot_visible=visible,
                 scenario=str(tmp_path / 'head_on.yaml'), position_noise=0.0)
    io = rclpy.create_node('crowd_lockstep_io', context=context)
    got: list[PoseArray] = []
    io.create_subscription(PoseArray, 'mocap/pedestrians', got.append,
                           rclpy.qos.qos_profile_sensor_data)
    clock = io.create_publisher(Clock, '/clock', 10)
    odom_pub = io.create_publisher(Odometry, 'robot/odom', rclpy.qos.qos_profile_sensor_data)
    executor = rclpy.executors.SingleThreadedExecutor(context=context)
    executor.add_node(node)
    executor.add_node(io)
    odom = Odometry()
    odom.pose.pose.position.x, odom.pose.pose.orientation.w = 5.0, 1.0  # standing at (5, 0)
    try:
        distances = []
        for k in range(36):   # 7 s of simulated time in 0.2 s steps, as a bridge would
            stamp = Clock()
            stamp.clock.sec, stamp.clock.nanosec = 20 + (2 * k) // 10, (2 * k) % 10 * 10 ** 8
            clock.publish(stamp)
            odom_pub.publish(odom)
            _spin_until(executor, lambda: bool(got) and got[-1].header.stamp == stamp.clock)
            assert got[-1].header.stamp == stamp.clock, f'no PoseArray for step {k}'
            ped = got[-1].poses[0].position
            distances.append(math.hypot(ped.x - 5.0, ped.y))
        assert got[-1].poses[0].position.x > 7.0, 'the pedestrian walked past'
        if visible:
            assert min(distances) > 0.5, min(distances)
        else:
            assert min(distances) < 0.15, min(distances)
    finally:
        executor.shutdown()
        node.destroy_node()
        io.destroy_node()


def test_robot_odometry_reaches_the_crowd_in_world_frame(context) -> None:
    node = _node(context, kind='orca', n_pedestrians=5)
    io = rclpy.create_node('crowd_odom_io', context=context)
    pub = io.create_publisher(Odometry, 'robot/odom', rclpy.qos.qos_profile_sensor_data)
    executor = rclpy.executors.SingleThreadedExecutor(context=context)
    executor.add_node(node)
    executor.add_node(io)
    try:
        odom = Odometry()
        odom.header.frame_id, odom.child_frame_id = 'world', 'base_link'
        odom.pose.pose.position.x, odom.pose.pose.position.y = 2.0, 3.0
        yaw = math.pi / 2   # facing +y: forward body velocity is world +y
        odom.pose.pose.orientation.z, odom.pose.pose.orientation.w = math.sin(yaw / 2), \
            math.cos(yaw / 2)
        odom.twist.twist.linear.x = 0.8
        _spin_until(executor, lambda: (pub.publish(odom), node._robot is not None)[1])
        p, v = node._robot
        np.testing.assert_allclose(p, [2.0, 3.0])
        np.testing.assert_allclose(v, [0.0, 0.8], atol=1e-9)
        bad = Odometry()
        bad.pose.pose.position.x = float('nan')
        pub.publish(bad)
        for _ in range(20):
            executor.spin_once(timeout_sec=0.02)
        np.testing.assert_allclose(node._robot[0], [2.0, 3.0])  # the bad pose is ignored
    finally:
        executor.shutdown()
        node.destroy_node()
        io.destroy_node()


def test_noise_and_dropout_match_their_parameters(context) -> None:
    node = _node(context, kind='orca', n_pedestrians=20, position_noise=0.1,
                 detection_dropout=0.3, shuffle=False)
    try:
        node._t = 0.0
        truth = node.crowd.positions
        counts, errors = [], []
        for _ in range(200):
            msg = node.measurement()
            counts.append(len(msg.poses))
            xy = np.array([[p.position.x, p.position.y] for p in msg.poses])
            # nearest truth per detection (noise 0.1 m << the 0.8 m spawn separation)
            d = np.linalg.norm(xy[:, None] - truth[None], axis=2)
            errors.append(xy - truth[np.argmin(d, axis=1)])
        assert np.mean(counts) == pytest.approx(14.0, abs=0.5)   # 70 % of 20
        assert np.std(np.concatenate(errors)) == pytest.approx(0.1, rel=0.1)
    finally:
        node.destroy_node()


def test_the_crowd_of_the_world_launch_file_is_built_around_the_bridges_spawn(context) -> None:
    # world.launch.yaml starts crowd_sim with its parameter file only: its crowd must
    # surround the robot where digit_bridge stands it, not a start of its own (it was the
    # paper scenario's sampled (0, 8.28) while the robot stood at (0, 0))
    from pathlib import Path
    from szn_sim.digit_sim import DigitSim
    config = Path(__file__).resolve().parents[1] / 'config' / 'crowd_sim.yaml'
    node = CrowdSimNode(context=context, cli_args=['--ros-args', '--params-file', str(config)])
    try:
        spawn = DigitSim().state().base_pos[:2]
        assert node.crowd.scene.robot_start == pytest.approx(tuple(spawn), abs=1e-9)
        assert tuple(spawn) == pytest.approx((0.0, 0.0))
    finally:
        node.destroy_node()


@pytest.mark.parametrize('params,match', [
    ({'kind': 'walkers'}, 'kind.*not one of'),
    ({'scenario': 'no_such_scene'}, 'unknown scenario'),
    ({'n_pedestrians': 0}, 'n_pedestrians'),
    ({'detection_dropout': 1.5}, 'detection_dropout'),
    ({'robot_start': [1.0]}, 'robot_start'),
])
def test_bad_parameters_stop_the_node_with_a_clear_error(context, params, match) -> None:
    # a range is rclpy's own check (InvalidParameterValueException); spin_node makes either
    # one FATAL line
    from rclpy.exceptions import InvalidParameterValueException
    with pytest.raises((ValueError, InvalidParameterValueException), match=match):
        _node(context, **params)


def _odometry_run(context, mode: str, visible: bool = True) -> list[tuple]:
    """A visible crowd stepped on 0.6 s of a lockstep bridge's odometry (2 ms apart, the
    robot walking at the pedestrians) delivered 'one_by_one' (each processed before the
    next), in one 'burst' (a node busy elsewhere), or 'late' (the crowd matches the
    bridge after 0.3 s of it: the bridge's transient-local history); what it published."""
    from szn_util.interfaces import LOCKSTEP_ODOM as LOCKSTEP_ODOM_QOS
    io = rclpy.create_node('crowd_odometry_io', context=context)
    got: list[PoseArray] = []
    io.create_subscription(PoseArray, 'mocap/pedestrians', got.append, rclpy.qos.QoSProfile(
        depth=100, reliability=rclpy.qos.ReliabilityPolicy.BEST_EFFORT))
    pub = io.create_publisher(Odometry, 'robot/odom', LOCKSTEP_ODOM_QOS)   # as the bridge
    executor = rclpy.executors.SingleThreadedExecutor(context=context)
    executor.add_node(io)

    def publish(k: int) -> Odometry:
        odom = Odometry()
        odom.header.stamp.sec, odom.header.stamp.nanosec = 0, 2_000_000 * k
        odom.pose.pose.position.x = 4.0 + 0.002 * k     # 1 m/s toward the pair
        odom.pose.pose.orientation.w, odom.twist.twist.linear.x = 1.0, 1.0
        pub.publish(odom)
        if k in (0, 100):
            pub.publish(odom)                           # a re-sent lockstep state
        return odom

    first = 150 if mode == 'late' else 0
    for k in range(first):
        publish(k)
    node = _node(context, kind='orca', scenario='hw_oncoming_pair', step_on_odometry=True,
                 position_noise=0.01, robot_start=[0.0, 0.0], robot_visible=visible,
                 mocap_wait_for_node='')
    try:
        deadline = time.monotonic() + 10.0        # matched before the node runs a callback
        while not (pub.get_subscription_count() and node.pub.get_subscription_count()) \
                and time.monotonic() < deadline:
            time.sleep(0.02)
        assert pub.get_subscription_count() and node.pub.get_subscription_count()
        executor.add_node(node)
        for k in range(first, 301):
            odom = publish(k)
            if mode == 'one_by_one':
                _spin_until(executor, lambda: node._last_odom_ns == odom.header.stamp.nanosec,
                            timeout=2.0)
        _spin_until(executor, lambda: len(got) >= 13)
        return [(m.header.stamp.sec, m.header.stamp.nanosec,
                 tuple((p.position.x, p.position.y) for p in m.poses)) for m in got]
    finally:
        executor.shutdown()
        node.destroy_node()
        io.destroy_node()


def test_stepped_on_odometry_the_crowd_does_not_depend_on_message_timing(context) -> None:
    """Issue 14, item 6: a timer-driven crowd steps whenever its callback runs after the
    simulated instant and sees whatever robot pose arrived last, so two lockstep runs
    differed; stepped on the odometry's stamps it publishes the same states, on the
    0.05 s grid from 0, whenever the messages are processed, and from the first state
    on even when it matches the bridge after the simulation has started."""
    one_by_one = _odometry_run(context, 'one_by_one')
    assert [(s, ns) for s, ns, _ in one_by_one] == [(0, 50_000_000 * k) for k in range(13)]
    assert _odometry_run(context, 'burst') == one_by_one
    assert _odometry_run(context, 'late') == one_by_one
    # the robot's pose counts: walking at the pair it moved them (the noise is the same)
    invisible = _odometry_run(context, 'one_by_one', visible=False)
    assert invisible[0] == one_by_one[0] and invisible[-1] != one_by_one[-1]


def _publish_standing_odometry(pub, n: int) -> None:
    """Once ``pub`` has matched the crowd: n lockstep states 2 ms apart from t = 0, the
    robot standing at the origin."""
    deadline = time.monotonic() + 10.0
    while not pub.get_subscription_count() and time.monotonic() < deadline:
        time.sleep(0.02)
    for k in range(n):
        odom = Odometry()
        odom.header.stamp.nanosec = 2_000_000 * k
        odom.pose.pose.orientation.w = 1.0
        pub.publish(odom)


def test_a_lockstep_crowd_holds_its_first_frame_until_the_tracker_subscribes(context) -> None:
    """A best-effort frame published before the tracker has matched is lost in one run
    and not in the other: the lockstep crowd waits for the tracker's subscription (another
    subscriber, such as a recorder, is not enough), then publishes every frame from the
    first state on."""
    from szn_util.interfaces import LOCKSTEP_ODOM as LOCKSTEP_ODOM_QOS
    io = rclpy.create_node('crowd_hold_io', context=context)
    pub = io.create_publisher(Odometry, 'robot/odom', LOCKSTEP_ODOM_QOS)
    node = _node(context, kind='orca', scenario='hw_oncoming_pair', step_on_odometry=True,
                 robot_start=[0.0, 0.0], mocap_match_wait=20.0)
    executor = rclpy.executors.SingleThreadedExecutor(context=context)
    executor.add_node(io)
    executor.add_node(node)
    try:
        _publish_standing_odometry(pub, 200)       # 0.4 s of 2 ms states, nobody listening
        _spin_until(executor, lambda: node._held is not None and len(node._held) == 200, 5.0)
        assert node._held is not None and len(node._held) == 200 and node._t_ns is None
        best_effort = rclpy.qos.QoSProfile(depth=100, reliability=(
            rclpy.qos.ReliabilityPolicy.BEST_EFFORT))
        recorder: list[PoseArray] = []
        io.create_subscription(PoseArray, 'mocap/pedestrians', recorder.append, best_effort)
        _spin_until(executor, lambda: node.pub.get_subscription_count() > 0, 5.0)
        _spin_until(executor, lambda: False, 0.5)    # 2.5 x the grace: still held
        assert node._held is not None and not recorder
        tracker = rclpy.create_node('pedestrian_tracker', context=context)
        executor.add_node(tracker)
        got: list[PoseArray] = []
        tracker.create_subscription(PoseArray, 'mocap/pedestrians', got.append, best_effort)
        _spin_until(executor, lambda: len(got) >= 8, 10.0)
        tracker.destroy_node()
        stamps = [m.header.stamp.nanosec for m in got]
        assert stamps[:8] == [50_000_000 * k for k in range(8)], stamps
    finally:
        executor.shutdown()
        node.destroy_node()
        io.destroy_node()


def test_the_lockstep_wait_counts_from_the_first_odometry(context) -> None:
    """The launcher may start the bridge seconds after the crowd: the wait for the
    tracker starts with the first held state, and once it is over the crowd publishes
    anyway (nobody to wait for here)."""
    from szn_util.interfaces import LOCKSTEP_ODOM as LOCKSTEP_ODOM_QOS
    io = rclpy.create_node('crowd_wait_io', context=context)
    pub = io.create_publisher(Odometry, 'robot/odom', LOCKSTEP_ODOM_QOS)
    got: list[PoseArray] = []
    io.create_subscription(PoseArray, 'mocap/pedestrians', got.append,
                           rclpy.qos.QoSProfile(depth=100, reliability=(
                               rclpy.qos.ReliabilityPolicy.BEST_EFFORT)))
    node = _node(context, kind='orca', scenario='hw_oncoming_pair', step_on_odometry=True,
                 robot_start=[0.0, 0.0], mocap_match_wait=0.5)
    executor = rclpy.executors.SingleThreadedExecutor(context=context)
    executor.add_node(io)
    executor.add_node(node)
    try:
        _spin_until(executor, lambda: False, 1.0)      # twice the wait, no odometry yet
        assert node._held == [] and not got
        _publish_standing_odometry(pub, 30)
        _spin_until(executor, lambda: bool(node._held), 2.0)
        assert node._held, 'the first states are held, not published at once'
        _spin_until(executor, lambda: len(got) >= 1, 5.0)
        assert node._held is None and got[0].header.stamp.nanosec == 0
    finally:
        executor.shutdown()
        node.destroy_node()
        io.destroy_node()
