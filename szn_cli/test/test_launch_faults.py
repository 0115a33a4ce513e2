"""`szn launch` on faults, without a node graph: a fall (the low level's LowLevelStatus,
the planner's ROBOT_FALLEN) in the summary and the exit code, arrival judged from the
robot's position and never from the planner's word, --goal, the exit codes, the record
list's thinned topics, and the respawn limit with back-off."""
from __future__ import annotations

import io
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from szn_util.bag.timing import RateLimit
from szn_cli.bag_cmd import parse_max_rates
from szn_cli.launch.spec import Goal, LaunchError, load
from szn_cli.launch.stats import RunStats
from szn_cli.launch.supervisor import Child, Supervisor
from szn_cli.launch_cmd import EXIT_FELL, EXIT_INTERRUPTED, EXIT_NODE_FAILED, \
    EXIT_NOT_REACHED, EXIT_REACHED, exit_code, parse_goal

LAUNCH_DIR = Path(__file__).resolve().parents[2] / 'szn_bringup' / 'scenes'
STATE_FALLEN, STATE_WALKING = 1, 0           # szn_msgs/LowLevelStatus
GOAL_REACHED, ROBOT_FALLEN = 7, 9            # szn_msgs/PlannerStatus


def test_a_fall_reported_by_the_low_level_is_in_the_summary_and_the_exit_code() -> None:
    s = RunStats(goal=(3.0, 0.0), tolerance=0.4)
    s.on_robot(0.0, 0.0, 0.5)
    s.on_lowlevel_status(STATE_WALKING, 1.0)
    assert not s.fell and 'fell: no' in s.line()
    s.on_lowlevel_status(STATE_FALLEN, 2.04, 'pelvis 0.31 m < 0.45 m')
    s.on_lowlevel_status(STATE_FALLEN, 3.0)             # repeats: the first one counts
    assert s.fell and s.fell_at == pytest.approx(2.04)
    assert 'fell: yes (at 2.0 s)' in s.line()
    d = s.as_dict()
    assert d['fell'] and d['fell_at_s'] == pytest.approx(2.04)
    assert 'pelvis 0.31 m' in d['fall_reported_by']
    assert exit_code(s, 'the robot fell (low level)', True, False) == EXIT_FELL


def test_a_fall_reported_by_the_planner_counts_too_even_after_the_goal() -> None:
    s = RunStats(goal=(1.0, 0.0), tolerance=0.4)
    s.on_robot(0.9, 0.0, 1.0)
    assert s.reached
    s.on_status(ROBOT_FALLEN, float('nan'), 1.5, message='robot fallen: tilt 0.9 rad')
    assert s.fell and s.fell_at == 1.5
    assert s.fall_reason == 'planner: robot fallen: tilt 0.9 rad'
    assert s.statuses == {'robot_fallen': 1}
    assert exit_code(s, 'goal reached', True, False) == EXIT_FELL


def test_arrival_is_the_robots_position_not_the_planners_goal_reached() -> None:
    # the planner declares GOAL_REACHED from its predicted next CoM; the robot stops
    # 0.43 m from the goal with a 0.4 m tolerance: not reached
    s = RunStats(goal=(3.0, 0.0), tolerance=0.4)
    s.on_robot(2.57, 0.0, 9.0)
    s.on_status(GOAL_REACHED, 0.0, 9.2)
    assert not s.reached and s.planner_reached_at == 9.2
    assert s.as_dict()['planner_goal_reached_at_s'] == 9.2
    assert exit_code(s, 'duration 25 s reached', True, False) == EXIT_NOT_REACHED
    s.on_robot(2.61, 0.0, 9.6)
    assert s.reached and s.reached_by == 'robot odometry' and s.reached_at == 9.6


def test_without_odometry_the_measured_touchdowns_decide_arrival() -> None:
    s = RunStats(goal=(1.0, 0.0), tolerance=0.3)       # a mocap replay: LipStates only
    s.on_touchdown(0, 0.0, 0.0, 0.0)
    s.on_touchdown(1, 0.5, 0.0, 0.4)
    assert not s.reached and s.goal_distance() == pytest.approx(0.5)
    s.on_touchdown(2, 0.8, 0.0, 0.8)
    assert s.reached and s.reached_by == 'touchdown CoM'
    # with odometry, touchdowns (the CoM, not the base) no longer judge it
    s = RunStats(goal=(1.0, 0.0), tolerance=0.3)
    s.on_robot(0.0, 0.0, 0.0)
    s.on_touchdown(2, 0.8, 0.0, 0.8)
    assert not s.reached


def test_exit_codes() -> None:
    s = RunStats(goal=(1.0, 0.0))
    assert exit_code(s, 'duration 5 s reached', True, False) == EXIT_NOT_REACHED == 1
    assert exit_code(s, 'interrupted', True, False) == EXIT_INTERRUPTED == 130
    assert exit_code(s, 'required node szn_mpc exited', True, True) == EXIT_NODE_FAILED == 4
    assert exit_code(s, 'every node exited', False, False) == EXIT_REACHED == 0
    assert EXIT_FELL == 3
    s.on_robot(1.0, 0.0, 1.0)
    assert exit_code(s, 'goal reached', True, False) == 0


def test_goal_option_overrides_the_launch_files_goal() -> None:
    base = Goal(6.0, 12.0, 'map', 0.3)
    assert parse_goal('1.5,-2', base) == Goal(1.5, -2.0, 'map', 0.3)
    assert parse_goal('1,2', None) == Goal(1.0, 2.0)
    for bad in ('1', '1,2,3', 'a,b', 'nan,1', '1,inf', ''):
        with pytest.raises(LaunchError, match='--goal'):
            parse_goal(bad, base)


def test_goal_option_from_the_command_line() -> None:
    bad = subprocess.run(['szn', 'launch', str(LAUNCH_DIR / 'paper_scene.yaml'), '--goal',
                          'six,12', '--print'], capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and 'Traceback' not in bad.stderr
    assert bad.stderr.strip().splitlines() == [
        "szn launch: error: --goal 'six,12': expected X,Y in metres, e.g. 6.0,12.0"]
    ok = subprocess.run(['szn', 'launch', str(LAUNCH_DIR / 'paper_scene.yaml'), '--goal',
                         '2,1', '--print', '--record', '/tmp/never_written.mcap'],
                        capture_output=True, text=True, timeout=60)
    assert ok.returncode == 0, ok.stderr
    record = next(line for line in ok.stdout.splitlines() if line.startswith('record:'))
    assert '/robot/lowlevel_status' in record and '--max-rate=/robot/odom=20' in record
    help_text = subprocess.run(['szn', 'launch', '--help'], capture_output=True, text=True,
                               timeout=60).stdout
    assert '3 the robot fell' in help_text and '--goal X,Y' in help_text


def test_print_gives_command_lines_a_shell_reads_back(tmp_path: Path) -> None:
    import shlex
    scene = tmp_path / 'spaces.yaml'
    scene.write_text('description: a value with a space\nnodes:\n  - {package: szn_sim, '
                     "executable: crowd_sim, parameters: {robot_start: [1.0, 2.0], "
                     "frame_id: 'my world'}}\n")
    proc = subprocess.run([sys.executable, '-m', 'szn_cli.main', 'launch', str(scene),
                           '--print'], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    crowd = next(line for line in proc.stdout.splitlines() if line.startswith('crowd_sim: '))
    argv = shlex.split(crowd.split(': ', 1)[1])
    # a value with a space is one word (it used to print unquoted: two words in a shell)
    for value in ('robot_start:=[1.0, 2.0]', 'frame_id:="my world"'):
        assert value in argv and argv[argv.index(value) - 1] == '-p', argv


def test_the_shipped_launch_files_record_where_the_robot_was_and_its_status() -> None:
    for name in ('paper_scene', 'hw_crossing', 'hw_oncoming_pair'):
        spec = load(LAUNCH_DIR / f'{name}.yaml')
        assert '/robot/lowlevel_status' in spec.record_topics
        assert '/robot/odom' in spec.record_topics and spec.record_rates['/robot/odom'] == 20


@pytest.mark.parametrize('entry, message', [
    ('{topic: /a, max_rate: 0}', 'max_rate must be > 0'),
    ('{topic: /a, rate: 5}', 'expected {topic'),
    ('{max_rate: 5}', 'expected {topic'),
    ('5', 'expected str'),
])
def test_bad_record_entries(tmp_path: Path, entry: str, message: str) -> None:
    path = tmp_path / 'l.yaml'
    path.write_text(f'record: [{entry}]\nnodes: [{{package: a, executable: b}}]\n')
    with pytest.raises(LaunchError, match=message):
        load(path)


def test_rate_limit_thins_one_topic_by_log_time() -> None:
    limit = RateLimit({'/robot/odom': 20.0})
    kept = [t for t in range(0, 1_000_000_000, 2_000_000)       # 500 Hz for 1 s
            if limit.keep('/robot/odom', t)]
    assert len(kept) == 20 and kept[1] - kept[0] == 50_000_000
    assert all(limit.keep('/other', t) for t in range(10))
    assert limit.keep('/robot/odom', 0)                 # the clock went back: start over
    assert parse_max_rates(['/robot/odom=20', 'a=b=2.5']) == {'/robot/odom': 20.0, 'a=b': 2.5}
    for bad in ('/robot/odom', '=3', '/x=0', '/x=-1', '/x=fast', '/x=nan'):
        with pytest.raises(ValueError, match='--max-rate'):
            parse_max_rates([bad])


def test_the_monitor_hears_a_fall_and_odometry_and_ignores_goal_reached() -> None:
    """The launcher's node with real messages over DDS (a private domain)."""
    import rclpy
    from nav_msgs.msg import Odometry
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import QoSProfile, qos_profile_sensor_data
    from szn_msgs.msg import LowLevelStatus, PlannerStatus

    from szn_cli.launch.monitor import LaunchMonitor
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=100 + (os.getpid() + 53) % 100)
    from szn_cli.launch.monitor import TRUSTED
    # the probe plays the bridge, the low level and the planner
    monitor = LaunchMonitor(Goal(2.0, 0.0, tolerance=0.3), False,
                            {topic: 'fault_probe' for topic in TRUSTED}, context=context)
    probe = rclpy.create_node('fault_probe', context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(monitor)
    executor.add_node(probe)
    try:
        status_pub = probe.create_publisher(PlannerStatus, 'planner/status', QoSProfile(depth=10))
        low_pub = probe.create_publisher(LowLevelStatus, 'robot/lowlevel_status',
                                         QoSProfile(depth=10))   # reliable: still heard
        odom_pub = probe.create_publisher(Odometry, 'robot/odom', qos_profile_sensor_data)

        def spin_until(done, what: str, publish) -> None:
            deadline = time.monotonic() + 20.0
            while not done():
                assert time.monotonic() < deadline, f'the monitor never heard {what}'
                publish()
                executor.spin_once(timeout_sec=0.05)

        far = Odometry()
        far.pose.pose.position.x = 1.5
        spin_until(lambda: monitor.stats.robot is not None, 'odometry',
                   lambda: odom_pub.publish(far))
        spin_until(lambda: monitor.stats.planner_reached_at is not None, 'GOAL_REACHED',
                   lambda: status_pub.publish(PlannerStatus(status=GOAL_REACHED)))
        assert not monitor.stats.reached and not monitor.stats.fell
        spin_until(lambda: monitor.stats.fell, 'the fall', lambda: low_pub.publish(
            LowLevelStatus(state=STATE_FALLEN, message='tilt 1.2 rad')))
        assert monitor.stats.fall_reason == 'low level: tilt 1.2 rad'
        near = Odometry()
        near.pose.pose.position.x = 1.8
        spin_until(lambda: monitor.stats.reached, 'odometry at the goal',
                   lambda: odom_pub.publish(near))
        assert monitor.stats.reached_by == 'robot odometry'
    finally:
        executor.shutdown()
        probe.destroy_node()
        monitor.destroy_node()
        context.try_shutdown()


def test_graph_clock_jumps_are_not_elapsed_time() -> None:
    from szn_cli.launch.graph_clock import GraphClock
    clock = GraphClock()
    readings = [(10.0, 0.0), (10.5, 0.5), (11.0, 1.0),        # real time
                (111.0, 1.05), (111.0, 1.06), (111.0, 1.07),   # one /clock 100 s ahead
                (11.1, 1.1), (11.6, 1.6),                     # the true clock again
                (13.6, 1.7)]                                  # lockstep at 20x: counted
    notes = [clock.update(g, w) for g, w in readings]
    assert clock.elapsed == pytest.approx(1.0 + 0.1 + 0.5 + 2.0)
    assert [bool(n) for n in notes] == [False, False, False, True] + [False] * 5
    assert 'jumped ahead 100 s' in notes[3] and clock.jumps == [notes[3]]
    # a clock that restarted at 0 and runs on: trusted after three advancing readings,
    # the jump back not counted
    for g, w in ((0.0, 2.0), (0.1, 2.1), (0.2, 2.2), (0.3, 2.3), (0.5, 2.5)):
        clock.update(g, w)
    assert clock.elapsed == pytest.approx(3.6 + 0.1 + 0.2)
    assert len(clock.jumps) == 2 and 'went back 13.6 s' in clock.jumps[1]


def test_one_clock_message_far_ahead_does_not_end_the_run() -> None:
    """The launcher's node on sim time, a real /clock over DDS (a private domain)."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rosgraph_msgs.msg import Clock

    from szn_cli.launch.monitor import LaunchMonitor
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=100 + (os.getpid() + 59) % 100)
    monitor = LaunchMonitor(None, True, context=context)
    probe = rclpy.create_node('clock_probe', context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(monitor)
    executor.add_node(probe)
    pub = probe.create_publisher(Clock, '/clock', 10)

    def tick(t: float, until) -> None:
        deadline = time.monotonic() + 20.0
        msg = Clock()
        msg.clock.sec, msg.clock.nanosec = int(t), int(round((t % 1.0) * 1e9))
        while not until():
            assert time.monotonic() < deadline, f'the monitor never read /clock {t}'
            pub.publish(msg)
            executor.spin_once(timeout_sec=0.05)
            monitor.elapsed()            # as the launcher's loop reads it
    try:
        now = lambda: monitor.get_clock().now().nanoseconds * 1e-9   # noqa: E731
        for t in (2.0, 2.1, 2.2):
            tick(t, lambda: abs(now() - t) < 1e-6)
        tick(102.35, lambda: now() > 100.0)        # one clock message 100 s ahead
        assert monitor.elapsed() == pytest.approx(0.2, abs=1e-6)   # was 100.35: the end
        tick(2.3, lambda: abs(now() - 2.3) < 1e-6)
        assert monitor.elapsed() == pytest.approx(0.3, abs=1e-6)
        assert len(monitor.clock.jumps) == 1, monitor.clock.jumps
    finally:
        executor.shutdown()
        probe.destroy_node()
        monitor.destroy_node()
        context.try_shutdown()


def python(code: str) -> list[str]:
    return [sys.executable, '-u', '-c', code]


def poll_until(sup, predicate, timeout: float = 30.0) -> None:
    deadline = time.monotonic() + timeout
    while not predicate():
        assert time.monotonic() < deadline, 'timed out'
        sup.poll()
        time.sleep(0.02)


def test_a_node_failing_at_start_is_respawned_with_back_off_then_given_up() -> None:
    out = io.StringIO()
    sup = Supervisor(out)
    bad = sup.add(Child('bad', python('raise SystemExit(2)'), respawn=True,
                        respawn_delay=0.1, respawn_limit=2))
    sup.start_all()
    poll_until(sup, lambda: sup.failed is not None)
    sup.stop()
    text = out.getvalue()
    assert bad.exits == [2, 2, 2] and bad.starts == 3 and sup.failed == 'bad'
    assert 'bad exited with 2; respawning in 0.1 s' in text
    assert 'bad exited with 2; respawning in 0.2 s' in text        # doubled
    assert sup.failure == ('bad failed 3 times in a row, each within 10 s of its start '
                           '(last exit code 2): not respawned again')
    assert sup.failure in text


def test_a_node_that_ran_a_while_before_it_died_is_respawned_again_and_again() -> None:
    sup = Supervisor(io.StringIO())
    flaky = sup.add(Child('flaky', python('import time; time.sleep(0.4)\nraise SystemExit(1)'),
                          respawn=True, respawn_delay=0.05, respawn_limit=1,
                          stable_after=0.2))
    sup.start_all()
    poll_until(sup, lambda: flaky.starts >= 4)
    sup.stop()
    assert sup.failed is None and flaky.exits[:3] == [1, 1, 1]


def test_respawn_limit_in_launch_files(tmp_path: Path) -> None:
    path = tmp_path / 'l.yaml'
    path.write_text('nodes: [{package: a, executable: b, respawn: true, respawn_limit: 5}]\n')
    assert load(path).nodes[0].respawn_limit == 5
    path.write_text('nodes: [{package: a, executable: b}]\n')
    assert load(path).nodes[0].respawn_limit == 3
    for bad in ('-1', 'true', '2.5'):
        path.write_text(f'nodes: [{{package: a, executable: b, respawn_limit: {bad}}}]\n')
        with pytest.raises(LaunchError, match='respawn_limit'):
            load(path)


def test_a_goal_subscription_that_matches_later_gets_the_goal() -> None:
    """The planner subscribes the goal volatile (issue 24 item 4), which receives no
    history: the launcher sends its goal again to each subscription that matches later,
    so a planner started or respawned after it still gets the goal."""
    import rclpy
    from geometry_msgs.msg import PoseStamped
    from rclpy.executors import SingleThreadedExecutor

    from szn_cli.launch.monitor import LaunchMonitor
    from szn_util import interfaces as ifc
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=100 + (os.getpid() + 61) % 100)
    monitor = LaunchMonitor(Goal(2.5, -1.0, tolerance=0.3), False, context=context)
    probe = rclpy.create_node('late_planner', context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(monitor)
    executor.add_node(probe)
    try:
        deadline = time.monotonic() + 1.0             # the goal is out before it matches
        while time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        got: list[PoseStamped] = []
        probe.create_subscription(PoseStamped, ifc.GOAL_POSE.name, got.append,
                                  ifc.GOAL_POSE.qos)
        deadline = time.monotonic() + 20.0
        while not got and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        assert got, 'a volatile subscription matched after the goal never got it'
        assert (got[0].pose.position.x, got[0].pose.position.y) == (2.5, -1.0)
        assert ifc.GOAL_POSE.qos.durability == rclpy.qos.DurabilityPolicy.VOLATILE
    finally:
        executor.shutdown()
        probe.destroy_node()
        monitor.destroy_node()
        context.try_shutdown()
