"""`szn launch` without ROS: launch files, command lines, process supervision, run stats.
(The launcher with real nodes is tested end to end in the workspace's test/test_e2e.py.)"""
from __future__ import annotations

import io
import math
import re
import signal
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from szn_cli.launch.spec import LaunchError, command_line, load, node_parameters, \
    parameter_value, resolve_file
from szn_cli.launch.stats import RunStats
from szn_cli.launch.supervisor import Child, Supervisor

LAUNCH_DIR = Path(__file__).resolve().parents[2] / 'szn_bringup' / 'scenes'


def write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


MINIMAL = """
use_sim_time: true
goal: {position: [1.0, 2.0], tolerance: 0.3}
nodes:
  - {package: pkg_a, executable: node_a, parameters: {x: 1.0, mode: fast}}
  - {package: pkg_b, executable: node_b, name: second, remappings: {a: b}, respawn: true}
"""


def test_a_scene_is_found_by_name_in_the_installed_bringup(tmp_path, monkeypatch) -> None:
    from szn_cli.launch_cmd import find_launch_file
    monkeypatch.chdir(tmp_path)                 # anywhere, not the source tree
    for name in ('paper_scene', 'paper_scene.yaml'):
        path, arguments = find_launch_file(name)
        assert path.parts[-3:] == ('szn_bringup', 'scenes', 'paper_scene.yaml')
        assert path.read_bytes() == (LAUNCH_DIR / 'paper_scene.yaml').read_bytes()
        assert arguments == {}
    with pytest.raises(LaunchError, match=r"'no_such_scene' not found \(nor a scene in "):
        find_launch_file('no_such_scene')


def test_the_shipped_paper_scene_parses_with_the_paper_goal() -> None:
    spec = load(LAUNCH_DIR / 'paper_scene.yaml')
    assert (spec.goal.x, spec.goal.y) == (6.0, 12.0) and spec.use_sim_time
    names = [n.name for n in spec.nodes]
    for node in ('digit_bridge', 'lowlevel_controller', 'crowd_sim', 'pedestrian_tracker',
                 'szn_prediction', 'szn_mpc'):
        assert node in names
    assert spec.node('digit_bridge').parameters['mode'] == 'lockstep'
    assert spec.node('szn_mpc').respawn and '/mocap/pedestrians' in spec.record_topics
    hw = load(LAUNCH_DIR / 'hw_stationary_and_approaching.yaml')
    assert (hw.goal.x, hw.goal.y) == (5.72, 1.18)
    assert hw.scenario == 'hw_stationary_and_approaching'
    # extends keeps the base's nodes and adds the set parameters (no robot_start: the
    # crowd is built around the bridge's spawn)
    assert 'robot_start' not in hw.node('crowd_sim').parameters
    assert hw.node('crowd_sim').parameters['kind'] == 'social_force'


@pytest.mark.parametrize('scene', ['hw_oncoming_pair', 'hw_oncoming_pair_offset',
                                   'hw_oncoming_group', 'hw_standing_group_and_oncoming_pair'])
def test_the_oncoming_scenes_run_the_non_reactive_crowd(scene: str) -> None:
    spec = load(LAUNCH_DIR / f'{scene}.yaml')
    assert spec.scenario == scene and (spec.goal.x, spec.goal.y) == (5.72, 1.18)
    crowd = spec.node('crowd_sim').parameters
    assert crowd['kind'] == 'kinematic' and crowd['robot_visible'] is False
    # the crowd is built around the bridge's spawn (crowd_sim's robot_start NaN): one
    # source of truth for the start, not a copy in each scene
    assert 'robot_start' not in crowd
    scenario = LAUNCH_DIR.parents[1] / 'szn_sim' / 'config' / 'scenarios' / f'{scene}.yaml'
    assert 'crowd: kinematic' in scenario.read_text()


def test_extends_set_and_node_options(tmp_path: Path) -> None:
    write(tmp_path, 'base.yaml', MINIMAL)
    child = write(tmp_path, 'child.yaml', """
extends: base.yaml
goal: {position: [3.0, 0.0]}
set: {node_a: {x: 2.5, y: [1, 2]}}
node_options: {second: {respawn_delay: 4.0}}
""")
    spec = load(child)
    assert (spec.goal.x, spec.goal.tolerance) == (3.0, 0.5)     # replaced, default tol
    assert spec.node('node_a').parameters == {'x': 2.5, 'mode': 'fast', 'y': [1, 2]}
    assert spec.node('second').respawn_delay == 4.0 and spec.node('second').respawn
    assert spec.use_sim_time                                      # from the base


@pytest.mark.parametrize('text, message', [
    ('nodes: []', 'no nodes'),
    ('nodes: [{package: a}]', "missing 'executable'"),
    ('nodes: [{package: a, executable: b, respwan: true}]', 'unknown keys respwan'),
    ('nodes: [{package: a, executable: b}, {package: c, executable: b}]', 'unique'),
    ('goal: {position: [1.0]}\nnodes: [{package: a, executable: b}]', 'two finite'),
    ('colour: red\nnodes: [{package: a, executable: b}]', 'unknown keys colour'),
    ('set: {b: {x: 1}}\nnodes: [{package: a, executable: b}]', 'need extends'),
    ('nodes: [{package: a, executable: b, parameters: [1, 2]}]', 'expected dict'),
])
def test_bad_launch_files_name_the_problem(tmp_path: Path, text: str, message: str) -> None:
    with pytest.raises(LaunchError, match=message):
        load(write(tmp_path, 'bad.yaml', text))


def test_extends_loop_is_an_error(tmp_path: Path) -> None:
    write(tmp_path, 'a.yaml', 'extends: b.yaml\n')
    write(tmp_path, 'b.yaml', 'extends: a.yaml\n')
    with pytest.raises(LaunchError, match='extends itself'):
        load(tmp_path / 'a.yaml')


def test_parameter_values_keep_their_ros_types() -> None:
    assert parameter_value(6.0) == '6.0'          # a float stays a float for ROS
    assert parameter_value(3) == '3'
    assert parameter_value(True) == 'true'
    assert parameter_value('1') == '"1"'          # a string stays a string
    assert parameter_value([0.0, math.nan]) == '[0.0, .nan]'
    assert parameter_value(-math.inf) == '-.inf'
    with pytest.raises(LaunchError):
        parameter_value({'a': 1})


def test_command_line_files_then_overrides_then_remaps(tmp_path: Path) -> None:
    spec = load(write(tmp_path, 'l.yaml', MINIMAL + "scenario: s1\ncrowd_node: node_a\n"
                      "viewer: {node: node_a, parameter: show}\n"))
    a, b = spec.nodes
    params = node_parameters(spec, a, viewer=True)
    assert params == {'use_sim_time': True, 'scenario': 's1', 'x': 1.0, 'mode': 'fast',
                      'show': True}
    assert node_parameters(spec, b, viewer=None) == {'use_sim_time': True}
    argv = command_line(Path('/x/node_a'), a, [Path('/p/a.yaml')], params)
    assert argv[:4] == ['/x/node_a', '--ros-args', '--params-file', '/p/a.yaml']
    assert argv[argv.index('-p') + 1] == 'use_sim_time:=true'
    argv_b = command_line(Path('/x/node_b'), b, [], {})
    assert argv_b[-2:] == ['-r', 'a:=b']
    assert spec.select(['second'], None) == [b]
    assert spec.select(None, ['second']) == [a]
    with pytest.raises(LaunchError, match='no node named nope'):
        spec.select(['nope'], None)


def test_parameter_files_resolve_in_the_share_dir_or_next_to_the_launch_file(
        tmp_path: Path) -> None:
    (tmp_path / 'share' / 'pkg' / 'config').mkdir(parents=True)
    (tmp_path / 'share' / 'pkg' / 'config' / 'p.yaml').write_text('{}')
    write(tmp_path, 'local.yaml', '{}')
    share = lambda pkg: tmp_path / 'share' / pkg       # noqa: E731
    assert resolve_file('package://pkg/config/p.yaml', tmp_path, share).is_file()
    assert resolve_file('local.yaml', tmp_path, share) == tmp_path / 'local.yaml'
    with pytest.raises(LaunchError, match='not found'):
        resolve_file('package://pkg/missing.yaml', tmp_path, share)


def python(code: str) -> list[str]:
    return [sys.executable, '-u', '-c', code]


def wait_until(predicate, timeout: float = 10.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return
        time.sleep(0.02)
    raise AssertionError('timed out')


def test_output_is_prefixed_and_a_crashed_child_respawns() -> None:
    out = io.StringIO()
    sup = Supervisor(out)
    crash = sup.add(Child('crasher', python("print('up'); raise SystemExit(3)"),
                          respawn=True, respawn_delay=0.2))
    sup.start_all()
    wait_until(lambda: (sup.poll(), crash.starts >= 2 and crash.exits == [3, 3])[1])
    sup.stop()
    text = out.getvalue()
    assert re.search(r'\[crasher\] +up', text)
    assert 'crasher exited with 3; respawning in 0.2 s' in text
    assert sup.failed is None


def test_a_required_child_that_dies_fails_the_launch() -> None:
    sup = Supervisor(io.StringIO())
    sup.add(Child('once', python('raise SystemExit(1)'), required=True))
    sup.add(Child('optional', python('raise SystemExit(0)'), required=False))
    sup.start_all()
    wait_until(lambda: (sup.poll(), sup.failed == 'once')[1])
    sup.stop()


def test_stop_sends_sigint_then_escalates() -> None:
    out = io.StringIO()
    sup = Supervisor(out)
    # each child says when its signal handling is in place
    clean = sup.add(Child('clean', python(
        "import time\ntry:\n    print('set', flush=True)\n    time.sleep(60)\n"
        "except KeyboardInterrupt:\n    print('bye'); raise SystemExit(0)")))
    stubborn = sup.add(Child('stubborn', python(
        "import signal, time\nsignal.signal(signal.SIGINT, signal.SIG_IGN)\nprint('ready')\n"
        'time.sleep(60)')))
    waiting = sup.add(Child('waiting', python('pass'), wait_for=['/topic']))
    # a launcher started in the background by a script inherits SIGINT ignored; its
    # children must still get the default (they did not: 'clean' ignored the Ctrl-C)
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        sup.start_all()
    finally:
        signal.signal(signal.SIGINT, previous)
    wait_until(lambda: 'ready' in out.getvalue() and re.search(r'\[clean\] +set', out.getvalue()))
    assert sup.waiting() == [waiting] and waiting.starts == 0
    t0 = time.monotonic()
    sup.stop(sigint_wait=0.5, sigterm_wait=2.0)
    assert time.monotonic() - t0 < 5.0
    assert clean.exits == [0] and stubborn.exits == [-15]          # SIGTERM after SIGINT
    assert re.search(r'\[clean\] +bye', out.getvalue())
    assert 'SIGTERM to stubborn' in out.getvalue()


def test_run_stats_goal_distance_and_summary_line() -> None:
    s = RunStats(goal=(3.0, 0.0), tolerance=0.4)
    s.on_touchdown(0, 0.0, 0.0, 0.3)
    s.on_robot(0.0, 0.0, 0.3)
    s.on_pedestrians(np.array([[1.0, 1.0], [np.nan, 0.0], [0.0, 0.8]]))
    assert s.min_distance == pytest.approx(0.8) and not s.reached
    s.on_status(0, 0.02, 0.4)
    s.on_status(5, 0.0, 0.5)                 # an invalid-input stop is not a solve
    s.on_touchdown(7, 2.7, 0.1, 3.0)
    s.on_robot(2.7, 0.1, 3.0)
    assert s.reached and s.reached_by == 'robot odometry' and s.steps == 7
    assert s.solve_times == [0.02]
    line = s.line()
    assert line.startswith('reached goal: yes') and 'min distance: 0.80 m' in line
    assert 'median solve: 20.0 ms' in line
    d = s.as_dict()
    assert d['planner_statuses'] == {'ok': 1, 'invalid_input': 1}
    assert d['path_length_m'] == pytest.approx(math.hypot(2.7, 0.1))
    assert d['fallback_rate'] == 0.0 and d['freezing_steps'] == 0


def test_with_the_goal_action_its_result_decides_arrival_not_the_odometry() -> None:
    s = RunStats(goal=(3.0, 0.0), tolerance=0.4, arrival_from='action')
    s.on_robot(2.9, 0.0, 5.0)                # odometry inside the tolerance: not judged
    assert not s.reached and s.goal_distance() == pytest.approx(0.1)
    s.on_goal_result('reached', 'the CoM at a touchdown is 0.31 m from the goal', 5.4)
    assert s.reached and s.reached_at == 5.4
    assert s.reached_by == 'navigate_to_goal: the CoM at a touchdown is 0.31 m from the goal'
    d = s.as_dict()
    assert d['reached_goal'] and d['goal_outcome'] == 'reached'
    assert s.line().startswith('reached goal: yes (at 5.4 s)')
    fell = RunStats(goal=(3.0, 0.0), arrival_from='action')
    fell.on_goal_result('fell', 'the low level reports a fall: tilt', 2.0)
    assert fell.fell and not fell.reached and 'navigate_to_goal' in fell.fall_reason
    # without the planner: the CoM at a touchdown, not the odometry, as the planner judges
    world = RunStats(goal=(3.0, 0.0), tolerance=0.4, arrival_from='touchdown')
    world.on_robot(2.7, 0.0, 5.0)
    assert not world.reached
    world.on_touchdown(9, 2.65, 0.0, 5.2)
    assert world.reached and world.reached_by == 'touchdown CoM' and world.reached_at == 5.2
    refused = RunStats(goal=(3.0, 0.0), arrival_from='action')
    refused.on_goal_result('refused', "frame 'map', expected 'world'", 0.1)
    assert not refused.reached and refused.as_dict()['goal_outcome_reason'].startswith('frame')


def test_longest_stop_is_the_longest_run_of_freezing_steps_not_their_sum() -> None:
    s = RunStats(goal=(10.0, 0.0))
    x = 0.0
    # walk, stand 2 steps, walk, stand 3 steps, walk: 5 freezing steps, longest 1.2 s
    for k, moving in enumerate([1, 1, 0, 0, 1, 1, 0, 0, 0, 1, 1]):
        x += 0.2 * moving
        s.on_touchdown(k, x, 0.0, 0.4 * k)
    d = s.as_dict()
    assert d['freezing_steps'] == 5
    assert d['longest_stop_s'] == pytest.approx(1.2)


def test_run_stats_safety_metrics_from_stamped_streams() -> None:
    # the robot walks at 0.5 m/s from (0, 0) toward a person standing at (2, 0) and stops
    # at 1.4 m (t = 2.8 s), 0.6 m short; from t = 4 s the person walks into it at 1 m/s
    # and stops 0.1 m from it
    s = RunStats(goal=(5.0, 0.0), tolerance=0.3)
    for k in range(0, 1201):               # odometry at 200 Hz for 6 s
        t = k / 200
        x = min(0.5 * t, 1.4)
        s.on_robot(x, 0.0, t, stamp=100.0 + t)
        if k % 10 == 0:                     # mocap at 20 Hz
            px = 2.0 if t < 4.0 else max(2.0 - (t - 4.0), 1.5)
            s.on_pedestrians(np.array([[px, 0.0], [5.0, 3.0]]), stamp=100.0 + t)
        if k % 80 == 0:                     # touchdowns every 0.4 s
            s.on_touchdown(k // 80, x, 0.0, t, stamp=100.0 + t)
            s.on_status(0, 0.01, t, fallback=4 if k // 80 in (3, 4, 5) else 0)
    d = s.as_dict()
    assert d['min_pedestrian_distance_m'] == pytest.approx(0.1, abs=1e-6)
    assert d['safe'] is False
    assert d['at_fault_intrusions'] == 0 and d['passive_intrusions'] >= 1
    # the steps from the touchdowns at 2.8, 3.2, ..., 5.6 s made no progress
    assert d['freezing_steps'] == 8
    assert d['longest_stop_s'] == pytest.approx(8 * 0.4)      # one stop of 8 steps
    assert d['fallback_rate'] == pytest.approx(3 / 16) and d['fallbacks'] == 3
    line = s.line()
    assert 'intrusions at fault / passive: 0 / ' in line
    assert 'freezing: 8 steps (longest stop 3.2 s)' in line
    assert 'fallbacks: 19%' in line
    # the robot that keeps walking into the standing person instead is at fault
    s = RunStats()
    for k in range(0, 801):
        t = k / 200
        s.on_robot(0.5 * t, 0.0, t, stamp=t)
        if k % 10 == 0:
            s.on_pedestrians(np.array([[2.0, 0.0]]), stamp=t)
        if k % 80 == 0:
            s.on_touchdown(k // 80, 0.5 * t, 0.0, t, stamp=t)
    d = s.as_dict()
    assert d['at_fault_intrusions'] >= 1 and d['freezing_steps'] == 0
    assert d['fallback_rate'] is None
