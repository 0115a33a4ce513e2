"""szn walk-test --replay: a benchmark trial's latched commands walked again, open loop."""
import dataclasses
import json
import math

import pytest

from command_line import main
from szn_bench.walking.command_replay import load_commands, replay
from szn_description.robot_envelope import resolve
from szn_lowlevel.controller import ControllerParams


def bench_file(tmp_path, commands, planners=('decoupled',), fell=False):
    """A `szn bench --json` file of one trial per planner with these commands."""
    trial = {'spec': {'robot': 'envelope'}, 'commands': commands, 'fell': fell,
             'fall_time': 7.0 if fell else math.nan}
    path = tmp_path / 'bench.json'
    path.write_text(json.dumps({'trials': {p: [trial] for p in planners}}))
    return path


def test_commands_inside_the_envelope_are_walked_as_given(tmp_path) -> None:
    # a ramp to 0.4 m/s with a turn and a side step; then a command beyond the envelope,
    # which the low level's clamp holds to it as it held the benchmark's
    ramp = [[0.2, 0.0, 0.0], [0.4, 0.1, 0.0], [0.4, 0.1, 0.1], [0.4, 0.0, 0.1],
            [0.4, 0.0, 0.0], [0.4, 0.0, 0.0], [0.4, 0.0, 0.0], [2.0, 1.0, 0.0]]
    commands, robot, recorded = load_commands(bench_file(tmp_path, ramp), None, 0)
    assert robot == 'envelope' and math.isnan(recorded)
    result = replay(commands, robot, hold_steps=1)
    assert not result.fell and len(result.steps) == len(ramp) + 1
    latched = [s.command for s in result.steps]
    assert latched[:7] == [tuple(c) for c in ramp[:7]]
    # clamped: 0.4 m/s of speed change per step, 0.26 rad of turn
    assert latched[7] == pytest.approx((0.7, 0.26, 0.0))
    assert [s.touchdown for s in result.steps] == list(range(1, len(ramp) + 2))
    assert abs(result.steps[6].velocity - 0.4) < 0.1        # it walks what it is told


def test_bad_files_are_one_line_usage_errors(tmp_path, capsys) -> None:
    two = bench_file(tmp_path, [[0.2, 0.0, 0.0]], planners=('decoupled', 'dcbf'))
    assert main(['walk-test', '--replay', str(two)]) == 2
    assert 'choose one with --replay-planner' in capsys.readouterr().err
    assert main(['walk-test', '--replay', str(two), '--replay-planner', 'orca']) == 2
    assert "no planner 'orca'" in capsys.readouterr().err
    assert main(['walk-test', '--replay', str(two), '--replay-planner', 'dcbf',
                 '--replay-trial', '3']) == 2
    assert 'has 1 trials, no trial 3' in capsys.readouterr().err
    cases = [('{"trials": {"a": [{"commands": []}]}}', 'has no step commands'),
             ('{"trials": {"a": [{"commands": [[0.1, "x", 0]]}]}}', 'not three finite'),
             ('{"trials": {"a": [{"commands": [[NaN, 0, 0]]}]}}', 'not three finite'),
             ('not json', 'not a szn bench JSON file'),
             ('[1, 2]', 'no "trials"')]
    for text, message in cases:
        path = tmp_path / 'bad.json'
        path.write_text(text)
        assert main(['walk-test', '--replay', str(path)]) == 2, text
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and message in err[0], (text, err)
    assert main(['walk-test', '--replay', str(tmp_path / 'missing.json')]) == 2
    assert 'No such file' in capsys.readouterr().err


def test_the_cli_prints_the_touchdowns_and_the_outcome(tmp_path, capsys) -> None:
    path = bench_file(tmp_path, [[0.2, 0.0, 0.0], [0.3, 0.0, 0.0]], fell=True)
    assert main(['walk-test', '--replay', str(path), '--replay-hold', '1']) == 0
    out = capsys.readouterr().out.strip().splitlines()
    assert len(out) == 1 + 3 + 1 and out[0].split()[0] == 'touchdown'
    assert out[-1] == ("replay of 2 commands (+1 held), robot 'envelope': walked 3 steps "
                       'without a fall; the trial fell at 7.000 s')


# seed 4 of `szn bench --robot-model mujoco --invisible --planners decoupled`, the commands
# the controller latched up to the fall when the lateral spacing bound was 0.70 m: a stop
# with the slow side step, a restart to 0.7 m/s, then a turn reversal at top speed with
# the top-speed side step, whose wide step (0.775 m asked) the old bound clipped
SEED4_COMMANDS = [
    (-0.1, -0.26, -0.1), (-0.1, -0.26, -0.1994), (0.3, 0.26, -0.0994),
    (0.6382, 0.1714, 0.0006), (0.7, -0.0057, 0.1006), (0.7, -0.2218, 0.2006),
    (0.7, -0.0192, 0.2835), (0.7, -0.0979, 0.2835), (0.3, 0.26, 0.3153),
    (0.0, 0.26, 0.4068), (0.4, 0.26, 0.3266), (0.7, 0.26, 0.2835), (0.7, -0.26, 0.2835),
    (0.7, -0.26, 0.2835), (0.7, -0.26, 0.2835), (0.7, -0.26, 0.1835),
    (0.7, -0.1884, 0.203), (0.7, -0.1401, 0.103)]


def free_turns(tmp_path) -> str:
    """The shipped envelope without its heading_change_change: a turn may reverse in one
    step (as before the bound); the path of its file."""
    free = dataclasses.replace(resolve('envelope'), name='free_turns',
                               heading_change_change=math.inf)
    return str(free.save(tmp_path / 'free_turns.yaml'))


def test_a_turn_reversal_at_top_speed_with_the_side_step_walks_on(tmp_path) -> None:
    # the shipped lateral spacing bound takes the wide step the placement asks for
    result = replay(SEED4_COMMANDS, hold_steps=3)
    assert not result.fell
    assert len(result.steps) == len(SEED4_COMMANDS) + 3
    assert max(abs(s.lateral_velocity) for s in result.steps) < 0.6
    # with the wide step clipped to 0.70 m the same commands fall, as the trial did, when
    # the guard lets the turn reverse in one step (the shipped turn-change bound alone
    # keeps even the clipped robot walking)
    clipped = dataclasses.replace(ControllerParams(), lateral_bounds=(0.15, 0.70))
    assert replay(SEED4_COMMANDS, free_turns(tmp_path), hold_steps=3, params=clipped).fell
    assert not replay(SEED4_COMMANDS, hold_steps=3, params=clipped).fell


# seed 51 of `szn bench --robot-model mujoco --invisible --seed 50 --planners decoupled`
# with the envelope before the lateral stop bound (commit 83a403d's), the commands latched
# up to its fall at 15.2 s: turns reversed in one step at 0.7 m/s (+0.26 -> -0.26 rad)
# with the side step at the box's 0.28-0.31 m/s, then held at -0.26 while the side step
# stops; the measured lateral velocity runs away from the commands and the robot falls
SEED51_COMMANDS = [
    (0.4, 0.2071, -0.1), (0.7, 0.0633, -0.1992), (0.7, 0.0394, -0.2835),
    (0.7, -0.0076, -0.2835), (0.7, 0.1019, -0.2835), (0.7, -0.117, -0.2835),
    (0.7, 0.0358, -0.2835), (0.7, -0.0443, -0.2835), (0.7, -0.0436, -0.2835),
    (0.3, -0.26, -0.3835), (-0.0429, 0.0784, -0.3867), (-0.1, -0.11, -0.2867),
    (0.0, 0.2503, -0.1884), (-0.0184, 0.044, -0.0884), (0.1415, 0.26, -0.0385),
    (0.5415, -0.13, 0.0615), (0.7, -0.1463, -0.0385), (0.6212, -0.068, -0.016),
    (0.6162, 0.0179, -0.0241), (0.6434, -0.029, -0.1241), (0.2479, 0.26, -0.0241),
    (0.6479, 0.008, -0.0718), (0.5796, -0.0251, -0.0218), (0.1796, 0.0733, 0.0782),
    (-0.043, 0.0174, 0.1621), (0.357, 0.26, 0.2453), (0.7, -0.26, 0.2835),
    (0.6357, -0.1202, 0.3139), (0.2357, 0.0, 0.2139), (0.6357, -0.26, 0.3139),
    (0.7, -0.26, 0.2139), (0.7, -0.26, 0.1432), (0.7, -0.26, 0.1835), (0.7, -0.26, 0.0835),
    (0.3, -0.26, -0.0165), (0.5998, -0.26, 0.0643), (0.6666, -0.26, -0.0357)]


def test_a_turn_reversed_in_one_step_at_top_speed_falls_and_the_turn_change_bound_holds_it(
        tmp_path) -> None:
    fell = replay(SEED51_COMMANDS, free_turns(tmp_path), hold_steps=3)
    assert fell.fell and 14.0 < fell.fall_time < 15.5
    # the guard holds each turn within 0.26 rad of the one before (a reversal passes
    # through a straight step): the same list walks on
    held = replay(SEED51_COMMANDS, hold_steps=3)
    assert not held.fell and len(held.steps) == len(SEED51_COMMANDS) + 3
    turns = [s.command[1] for s in held.steps]
    assert max(abs(b - a) for a, b in zip(turns, turns[1:])) <= 0.26 + 1e-9
    assert max(abs(s.lateral_velocity) for s in held.steps) < 0.6
