"""The envelope search: the shipped envelope's measured rows, jump rows judged after the
jump, and the search logic on a stand-in robot."""
import dataclasses
import math

import numpy as np
import pytest

from szn_bench.walking import envelope_search as es, envelope_walks
from szn_bench.walking.envelope_rows import _inside
from szn_bench.walking.envelope_search import Case, HOLD, JUMP_AT, evaluate
from szn_bench.walking.walk_test import SETTLE_STEPS, simulate
from szn_description.robot_envelope import resolve, shipped_path
from szn_planner.lip import LipParams


def test_shipped_envelope_was_measured() -> None:
    env = resolve('envelope')
    assert shipped_path().is_file()
    assert env.source.startswith('szn walk-test --envelope')
    rows = env.measured['rows']
    assert len(rows) > 20 and all({'condition', 'metrics', 'pass'} <= set(r) for r in rows)
    # the bounds come from passing rows: the top speed turned the heading bound both ways
    v_hi, turn = env.sagittal_velocity[1], env.heading_change
    by_name = {r['condition']: r for r in rows}
    for sign in (1, -1):
        assert by_name[f'v{v_hi:+.2f}_turn{sign * turn:+.2f}']['pass']
    assert env.lateral and turn > 0.1 and env.velocity_change > 0
    # the side step's change bound was measured while the top speed turns both ways (a
    # 0.4 m/s reversal of vl there made the heading diverge and the robot fall)
    k = 0.5 * env.lateral_step / env.lateral_velocity
    changes = {(r['command']['v'], r['command']['dtheta']): r for r in rows
               if r['kind'] == 'side_change' and r['pass'] and r['command']['side_step_other']
               == pytest.approx(env.lateral_step - 2 * k * env.lateral_velocity_change,
                                abs=1e-3)}
    assert {(v_hi, turn), (v_hi, -turn), (0.0, 0.0)} <= set(changes), sorted(changes)
    # and every row whose commands lie inside the bounds passed
    k = 0.5 * env.lateral_step / env.lateral_velocity
    bounds = {'v': env.sagittal_velocity, 'dv': env.velocity_change, 'turn': turn,
              'side': env.lateral_step, 'dvl': env.lateral_velocity_change,
              'slow_side': env.lateral_slow_step, 'stop': env.lateral_stop_change,
              'turn_change': env.heading_change_change}
    inside = 0
    for r in rows:
        c = r['command']
        case = Case(r['condition'], r['kind'], c['v'], c['dtheta'], c['side_step'],
                    c.get('v_other'), c.get('side_step_other'),
                    stop_change=c.get('stop_change'), heading_other=c.get('dtheta_other'))
        if _inside(case, bounds):
            inside += 1
            assert r['pass'], r['condition']
    assert inside >= 10 and k == pytest.approx(0.176, abs=1e-3)
    k = math.tanh(0.5 * math.sqrt(9.81 / 0.95) * 0.4) / math.sqrt(9.81 / 0.95)
    assert env.lateral_step == pytest.approx(2 * k * env.lateral_velocity, abs=1e-3)


def test_the_shipped_lateral_stop_was_measured_from_every_corner() -> None:
    # the braking branch's stops at the shipped stop bound passed from the side step's
    # corners: standing both ways, slow and turning both ways, the top speed straight and
    # turning both ways (and each stop is the branch's, on the shipped bounds)
    env = resolve('envelope')
    D = env.lateral_stop_change
    assert D > env.lateral_velocity_change
    rows = [r for r in env.measured['rows'] if r['kind'] == 'lateral_stop'
            and r['command']['stop_change'] == pytest.approx(D)]
    starts = {(r['command']['v'], r['command']['dtheta'], r['command']['side_step'] > 0)
              for r in rows}
    v_hi, turn, slow = env.sagittal_velocity[1], env.heading_change, es.SLOW_SPEED
    assert {(0.0, 0.0, True), (0.0, 0.0, False), (v_hi, 0.0, True), (v_hi, turn, True),
            (v_hi, -turn, True), (slow, turn, True), (slow, -turn, True)} <= starts
    assert all(r['pass'] for r in rows)
    search = es.Search(env.measured['steps_per_row'])
    lip = LipParams.from_envelope(env)
    for r in rows:
        c = r['command']
        again = search.case('lateral_stop', c['v'], c['dtheta'], c['side_step'], stop=(lip, D))
        assert [list(x) for x in again.stop] == c['stop'], r['condition']
        assert again.judged_steps == c['judged_steps']
    # the slow side step stops in fewer steps than the change bound alone allows
    vl = env.lateral_slow_velocity
    stop = search.case('lateral_stop', 0.0, 0.0, env.lateral_slow_step, stop=(lip, D)).stop
    assert len(stop) == math.ceil(vl / D - 1e-9) < math.ceil(vl / env.lateral_velocity_change)


def test_a_turn_jump_is_judged_on_the_touchdowns_after_it_like_every_jump() -> None:
    # the turn moves from 0.26 to 0.0 rad per step at JUMP_AT and back HOLD steps later
    search = es.Search(steps=JUMP_AT + HOLD + 2)
    case = search.case('turn_change', 0.4, 0.0, 0.1, dtheta_other=0.26)
    assert case.name == 'v+0.40_turn+0.00_from+0.26_side+0.10' and case.jumps
    dtheta = [case.command(k).heading_change for k in range(JUMP_AT + HOLD + 1)]
    assert dtheta[0] == 0.0 and dtheta[JUMP_AT - 1] == 0.26
    assert dtheta[JUMP_AT] == 0.0 and dtheta[JUMP_AT + HOLD] == 0.26
    assert case.describe()['dtheta_other'] == 0.26
    rec = simulate(case.name, case.command, case.steps)
    row = evaluate(case, rec)
    # before, the walk test's record saw no change after the start and left these NaN
    assert np.isfinite(row['metrics']['jump_velocity_rms'])
    assert np.isfinite(row['metrics']['jump_lateral_error_rms'])
    assert row['pass'], row['failed']
    from szn_bench.walking.envelope_rows import _with_heading_jumps
    changed = _with_heading_jumps(rec).changed
    cmds = rec.heading_change_cmd
    for i in range(1, len(cmds)):
        if cmds[i] != cmds[i - 1] and cmds[i - 1] != 0.0:
            assert changed[i] == 0                      # a turn jump restarts the count
    start = next(i for i, x in enumerate(cmds) if x != 0.0)
    assert changed[start] == rec.changed[start] > 0     # the turn's start does not
    bounds = {'v': (0.0, 1.0), 'dv': 0.2, 'turn': 0.26, 'side': 0.1, 'dvl': 0.3}
    assert _inside(case, {**bounds, 'turn_change': 0.26})
    assert not _inside(case, {**bounds, 'turn_change': 0.2})
    assert not _inside(case, {**bounds, 'turn': 0.2})


def test_the_shipped_turn_change_was_measured_at_the_side_steps_corners() -> None:
    # the turn jumped from the heading bound by the shipped heading_change_change in one
    # step and back, at the top speed with the side step and at 0.4 m/s with the slow
    # side step, both ways, and passed; the next rung up missed somewhere (or there is
    # none: a full reversal, or the file's cap)
    env = resolve('envelope')
    turn, change = env.heading_change, env.heading_change_change
    assert turn <= change <= 2 * turn
    rows = [r for r in env.measured['rows'] if r['kind'] == 'turn_change']
    jump = {round(r['command']['dtheta_other'] - r['command']['dtheta'], 4): [] for r in rows}
    for r in rows:
        jump[round(r['command']['dtheta_other'] - r['command']['dtheta'], 4)].append(r)
    at = jump[round(change, 4)]
    v_hi, side, slow = env.sagittal_velocity[1], env.lateral_step, env.lateral_slow_step
    corners = {(r['command']['v'], round(r['command']['side_step'], 4)) for r in at}
    assert corners == {(v_hi, round(side, 4)), (v_hi, round(-side, 4)),
                       (es.SLOW_SPEED, round(slow, 4)), (es.SLOW_SPEED, round(-slow, 4))}
    assert all(r['pass'] and r['command']['dtheta_other'] == turn for r in at)
    above = [x for x in jump if x > change + 1e-9]
    if '--envelope-cap turn_change=' in env.source:
        assert not above                      # the cap stopped the ladder
    elif change < 2 * turn - 1e-9:
        assert not all(r['pass'] for r in jump[min(above)])


def test_envelope_rows_jump_in_one_step_and_are_judged_on_every_step_after() -> None:
    case = Case('jump', 'speed_change', 0.4, velocity_other=0.2, steps=JUMP_AT + 6)
    v = [case.command(k).sagittal_velocity for k in range(JUMP_AT + HOLD + 1)]
    assert v[:3] == [0.2, 0.2, 0.2]                   # ramped (0.2 per step) to 0.2
    assert v[JUMP_AT - 1] == 0.2 and v[JUMP_AT] == 0.4 and v[JUMP_AT + HOLD] == 0.2
    side = Case('side', 'side', 0.0, lateral_step=0.2)
    assert side.command(10).lateral_velocity == pytest.approx(0.567, abs=1e-3)
    assert side.command(0).lateral_velocity == pytest.approx(0.2)
    row = evaluate(case, simulate(case.name, case.command, case.steps))
    assert row['pass'] and row['failed'] == []
    assert row['metrics']['jump_velocity_rms'] <= 0.05
    # the LIP quantities of the commands: the jump 0.2 -> 0.4 puts the foot behind the CoM
    k = 0.176
    assert row['lip']['dx'][1] == pytest.approx(2 * k * 0.4, abs=2e-3)
    assert row['lip']['u_f'][0] < 0 < row['lip']['u_f'][1]
    assert row['lip']['dv'] == pytest.approx(0.2)
    assert row['measured']['dx'][1] > 0.12
    bounds = {'v': (0.0, 1.0), 'dv': 0.2, 'turn': 0.2, 'side': 0.1, 'dvl': 0.3}
    assert _inside(case, bounds) and not _inside(case, {**bounds, 'dv': 0.1})


class _FakeRobot:
    """A stand-in for the MuJoCo walks: passes a row when its commands lie within a known
    capability (turning and side-stepping shrink with speed)."""

    def __init__(self) -> None:
        self.ran: list = []

    def passes(self, case) -> bool:
        self.ran.append(case.name)
        v = max(abs(case.velocity), abs(case.velocity_other or 0.0))
        turn_ok = abs(case.heading_change) <= (0.35 if v <= 0.4 else 0.3 if v <= 0.9 else 0.1)
        side_ok = abs(case.lateral_step) <= (0.25 if v <= 0.4 else 0.15)
        if case.lateral_other is not None:
            side_ok &= abs(case.lateral_step - case.lateral_other) <= 0.2 + 1e-9
        if case.velocity_other is not None:
            side_ok &= abs(case.velocity - case.velocity_other) <= 0.2 + 1e-9
        if case.heading_change and case.lateral_step and v > 0.4:
            # turning and side-stepping above 0.4 m/s: less the faster (0.1 m at 0.9 m/s)
            side_ok &= abs(case.lateral_step) <= 0.1 + 0.5 * (0.9 - v) + 1e-9
        if case.velocity < -0.2 and case.heading_change:
            turn_ok = False                   # it cannot turn walking backward fast
        if case.stop_change is not None:      # it stops a side step by 0.45 m/s per step
            side_ok &= case.stop_change <= 0.45 + 1e-9
        if case.heading_other is not None:    # its turn moves by 0.45 rad per step
            turn_ok &= abs(case.heading_change - case.heading_other) <= 0.45 + 1e-9
        return -0.3 <= case.velocity <= 1.2 and turn_ok and side_ok


def test_search_logic_trades_speed_for_turning_and_shrinks_corners(monkeypatch) -> None:
    robot = _FakeRobot()
    search = es.Search()

    def run(case):
        if case.name not in search.rows:
            ok = robot.passes(case)
            lip = {'dx': [0.0, 0.1], 'u_f': [0.0, 0.1]}
            search.rows[case.name] = (case, {'pass': ok, 'lip': lip})
        return search.rows[case.name][1]['pass']
    monkeypatch.setattr(search, 'run', run)
    b = search.measure()
    # 1.2 m/s straight, but only 0.9 m/s turns 15 degrees (0.26 rad) per step
    # backward it walks 0.3 m/s straight, but turns only at 0.2 m/s
    assert b['v_straight'] == 1.2 and b['v'] == (-0.2, 0.9)
    assert b['turn'] == 0.3                  # what 0.9 m/s turns (standing: 0.35)
    assert b['side'] == 0.1                  # the corners (turning at 0.9 m/s) shrink it
    assert b['dv'] == 0.2 and b['vl'] == pytest.approx(0.1 / (2 * 0.1763), abs=1e-3)
    assert b['dvl'] <= 2 * b['vl'] and len(robot.ran) == len(set(robot.ran))   # each once
    env = search.envelope(b, 'fake', 'pytest')
    assert env.sagittal_velocity == (-0.2, 0.9) and env.lateral_step == pytest.approx(0.1)
    # slow walking side-steps wider: 0.2 m up to 0.4 m/s; 0.25 m passes at 0.4 m/s, but
    # the linear fall halfway to the top speed (0.175 m at 0.65 m/s, turning) is more
    # than this robot's 0.15 m above 0.4 m/s
    assert b['slow_side'] == 0.2
    assert not search.rows['v+0.65_turn+0.30_side+0.17'][1]['pass']
    assert search.rows['v+0.40_turn-0.30_side+0.25'][1]['pass']
    assert env.lateral_slow_speed == 0.4 and env.lateral_slow_step == pytest.approx(0.2)
    assert env.lateral_slow_velocity == pytest.approx(0.2 / (2 * 0.1763), abs=1e-3)
    assert env.lateral_bounds(0.3)[1] == pytest.approx(0.2)
    assert env.lateral_bounds(0.9)[1] == pytest.approx(0.1)
    # the side step stops faster than it changes: the braking branch's stops from the
    # corners (standing, slow and turning, the top speed) on the bounds found
    assert b['stop'] == 0.45 and env.lateral_stop_change == 0.45 and b['dvl'] == 0.4
    stops = [case for case, _ in search.rows.values() if case.kind == 'lateral_stop']
    assert {(c.velocity, c.heading_change) for c in stops} >= {
        (0.0, 0.0), (0.4, 0.3), (0.4, -0.3), (0.9, 0.0), (0.9, 0.3), (-0.2, -0.3)}
    slow_stop = search.rows['v+0.00_side+0.20_stop0.45'][0]
    assert slow_stop.command(JUMP_AT - 1).lateral_velocity == pytest.approx(
        0.2 / (2 * 0.1763), abs=1e-3)
    assert [slow_stop.command(JUMP_AT + j).lateral_velocity for j in range(4)] == \
        pytest.approx([0.2 / (2 * 0.1763) - 0.45, 0.0, 0.0, 0.0], abs=1e-3)
    assert not search.rows['v+0.00_side+0.20_stop0.60'][1]['pass']
    # the turn jumps from the heading bound at the side step's corners: 0.45 rad per step
    # passes, 0.5 (from 0.3 to -0.2 rad) misses
    assert b['turn_change'] == 0.45 and env.heading_change_change == 0.45
    jumps = {(c.velocity, c.lateral_step, c.heading_other, c.heading_change): r['pass']
             for c, r in search.rows.values() if c.kind == 'turn_change'}
    assert {(0.9, 0.1, 0.3, 0.0), (0.9, -0.1, 0.3, -0.15), (0.4, 0.2, 0.3, -0.15),
            (0.4, -0.2, 0.3, -0.15)} <= set(jumps)
    assert not jumps[(0.9, 0.1, 0.3, -0.2)]
    # a robot whose side step drops at once above 0.4 m/s keeps the box
    robot2 = _FakeRobot()
    strict = robot2.passes

    def steep(case):
        v = max(abs(case.velocity), abs(case.velocity_other or 0.0))
        if case.heading_change and case.lateral_step and v > 0.4:
            return abs(case.lateral_step) <= 0.1 + 1e-9 and strict(case)
        return strict(case)
    search2 = es.Search()

    def run2(case):
        if case.name not in search2.rows:
            lip = {'dx': [0.0, 0.1], 'u_f': [0.0, 0.1]}
            search2.rows[case.name] = (case, {'pass': steep(case), 'lip': lip})
        return search2.rows[case.name][1]['pass']
    monkeypatch.setattr(search2, 'run', run2)
    b2 = search2.measure()
    assert b2['side'] == 0.1 and b2['slow_side'] == 0.1
    assert search2.envelope(b2, 'fake', 'pytest').lateral_slope == 0.0


def test_an_earlier_searchs_rows_are_reused_not_walked_again(monkeypatch) -> None:
    robot, walked = _FakeRobot(), []

    def searcher():
        search = es.Search()

        def run(case):
            if case.name not in search.rows:
                walked.append(case.name)
                search.rows[case.name] = (case, {
                    'condition': case.name, 'kind': case.kind, 'command': case.describe(),
                    'pass': robot.passes(case),
                    'lip': {'dx': [-0.105816741, 0.1], 'u_f': [0.0, 0.198000623]}})
            return search.rows[case.name][1]['pass']
        monkeypatch.setattr(search, 'run', run)
        return search
    first = searcher()
    bounds = first.measure()
    env = first.envelope(bounds, 'fake', 'pytest')
    n = len(walked)
    again = searcher()
    assert again.preload(env.measured) == n
    assert again.measure() == bounds and len(walked) == n       # nothing walked again
    # and the same envelope: the LIP ranges come back with every digit, not rounded inward
    resumed = again.envelope(bounds, 'fake', 'pytest')
    assert resumed.sagittal_step == env.sagittal_step == (-0.105816741, 0.1)
    assert resumed.sagittal_foot == env.sagittal_foot == (0.0, 0.198000623)
    with pytest.raises(ValueError, match='steps each'):
        es.Search(steps=20).preload(env.measured)


def test_a_top_speed_that_cannot_side_step_at_its_corners_gives_way(monkeypatch) -> None:
    # turning 15 degrees with any side step fails above 0.85 m/s: 0.9 m/s turns, but its
    # corners leave no side step, so the top speed is 0.8 m/s (side step 0.15 m there)
    robot = _FakeRobot()
    search = es.Search()

    def run(case):
        if case.name not in search.rows:
            v = max(abs(case.velocity), abs(case.velocity_other or 0.0))
            ok = robot.passes(case) and not (case.heading_change and case.lateral_step
                                             and v > 0.85)
            search.rows[case.name] = (case, {'pass': ok,
                                             'lip': {'dx': [0.0, 0.1], 'u_f': [0.0, 0.1]}})
        return search.rows[case.name][1]['pass']
    monkeypatch.setattr(search, 'run', run)
    b = search.measure()
    assert search.rows['v+0.90_turn+0.26'][1]['pass'] and b['v'][1] == 0.8
    assert b['side'] == 0.15 and b['turn'] == 0.3


def test_a_turn_whose_corners_cannot_side_step_is_lowered_before_the_speed(
        monkeypatch) -> None:
    # this robot turns 0.4 rad per step up to 0.9 m/s, but above 0.4 m/s it side-steps
    # while turning only up to 0.3 rad: the top speed keeps 0.9 m/s, the heading bound
    # comes down to 0.3 rad (not the speed down to 0.4 m/s, where 0.4 rad side-steps)
    def passes(case) -> bool:
        v = max(abs(case.velocity), abs(case.velocity_other or 0.0))
        if abs(case.heading_change) > (0.4 if v <= 0.9 else 0.0) + 1e-9:
            return False
        if abs(case.lateral_step) > (0.25 if v <= 0.4 else 0.15) + 1e-9:
            return False
        if case.heading_change and case.lateral_step and v > 0.4:
            return abs(case.heading_change) <= 0.3 + 1e-9
        if case.velocity_other is not None or case.lateral_other is not None:
            return abs(case.velocity - (case.velocity_other or case.velocity)) <= 0.2 + 1e-9
        return -0.3 <= case.velocity <= 1.2
    search = es.Search()

    def run(case):
        if case.name not in search.rows:
            search.rows[case.name] = (case, {'pass': passes(case),
                                             'lip': {'dx': [0.0, 0.1], 'u_f': [0.0, 0.1]}})
        return search.rows[case.name][1]['pass']
    monkeypatch.setattr(search, 'run', run)
    b = search.measure()
    assert search.rows['v+0.90_turn+0.40'][1]['pass']
    assert not search.rows['v+0.90_turn+0.40_side+0.05'][1]['pass']
    assert b['v'][1] == 0.9 and b['turn'] == 0.3 and b['side'] == 0.15


def test_caps_bound_the_search_and_are_written_into_its_source(monkeypatch) -> None:
    robot = _FakeRobot()
    caps = es.Caps.parse(['speed=0.5', 'turn=0.2', 'speed_change=0.15', 'turn_change=0.25'])
    search = es.Search(caps=caps)

    def run(case):
        if case.name not in search.rows:
            search.rows[case.name] = (case, {'pass': robot.passes(case),
                                             'lip': {'dx': [0.0, 0.1], 'u_f': [0.0, 0.1]}})
        return search.rows[case.name][1]['pass']
    monkeypatch.setattr(search, 'run', run)
    b = search.measure()
    # uncapped this robot gives 0.9 m/s, 0.3 rad and 0.2 m/s per step (the test above)
    assert b['v'][1] == 0.5 and b['turn'] == 0.2 and b['dv'] == 0.15
    assert b['v_straight'] == 1.2                       # what it walks straight, measured
    assert max(abs(c.heading_change) for c, _ in search.rows.values()) <= 0.2
    assert caps.describe() == ('--envelope-cap speed=0.5 --envelope-cap turn=0.2 '
                               '--envelope-cap speed_change=0.15 '
                               '--envelope-cap turn_change=0.25')
    # the turn's change climbs from the turn bound to the cap (never below the turn bound)
    env = search.envelope(b, 'capped', 'szn walk-test ' + caps.describe())
    assert env.heading_change == 0.2 and env.heading_change_change == 0.25
    assert b['turn_change_walked']
    turn_rows = [c for c, _ in search.rows.values() if c.kind == 'turn_change']
    assert max(abs(c.heading_change - c.heading_other) for c in turn_rows) == \
        pytest.approx(0.25)

    def measured(caps, passes=robot.passes):
        s = es.Search(caps=caps)

        def run(case):
            if case.name not in s.rows:
                s.rows[case.name] = (case, {'pass': passes(case),
                                            'lip': {'dx': [0.0, 0.1], 'u_f': [0.0, 0.1]}})
            return s.rows[case.name][1]['pass']
        monkeypatch.setattr(s, 'run', run)
        return s.envelope(s.measure(), 'x', '')
    low = es.Caps.parse(['speed=0.5', 'turn=0.2', 'turn_change=0.1'])
    assert measured(low).heading_change_change == 0.2
    # uncapped, up to a full reversal in one step (2 turn), which this robot walks
    assert measured(es.Caps.parse(['speed=0.5', 'turn=0.2'])).heading_change_change == 0.4
    # a robot whose turn cannot change at all still gets the turn bound (the braking
    # branch's straight stop follows any turn), and the search says its rows missed
    stiff = measured(es.Caps.parse(['speed=0.5', 'turn=0.2']),
                     lambda c: c.heading_other is None and robot.passes(c))
    assert stiff.heading_change_change == 0.2
    assert es.Caps().describe() == ''
    for bad, why in (('speed', 'NAME=VALUE'), ('top=1', 'NAME=VALUE'),
                     ('turn=fast', 'not a number'), ('speed=-1', 'positive')):
        with pytest.raises(ValueError, match=why):
            es.Caps.parse([bad])


def test_search_on_a_pool_records_the_rows_of_the_serial_search(monkeypatch) -> None:
    from concurrent.futures import ThreadPoolExecutor

    def searched(pool):
        robot = _FakeRobot()

        def walk_row(case, on_step=None):
            return {'pass': robot.passes(case), 'lip': {'dx': [0.0, 0.1], 'u_f': [0.0, 0.1]}}
        monkeypatch.setattr(envelope_walks, 'walk_row', walk_row)
        order: list = []
        walked: list = []
        search = es.Search(on_row=lambda case, row: order.append(case.name),
                           on_steps=walked.append, pool=pool)
        bounds = search.measure()
        env = search.envelope(bounds, 'fake', 'pytest')
        return robot.ran, order, list(search.rows), bounds, env.to_dict(), walked

    ran, order, rows, bounds, env, walked = searched(None)
    assert ran == order == rows
    with ThreadPoolExecutor(4) as pool:
        pool.capacity = 4
        ran4, order4, rows4, bounds4, env4, walked4 = searched(pool)
    assert (order4, rows4, bounds4, env4) == (order, rows, bounds, env)
    # the rungs ahead ran beside the ones asked for, each once; only the asked-for count
    assert len(ran4) > len(ran) and len(set(ran4)) == len(ran4) and set(ran) <= set(ran4)
    assert walked4 == [es.STEPS] * len(rows)


def test_every_rung_of_the_stop_ladder_is_judged_on_the_same_touchdowns() -> None:
    # a faster stop is judged on the touchdowns of the stop at the change bound from the
    # same start (its own shorter window would weigh its first steps more)
    env = dataclasses.replace(resolve('envelope'), lateral_velocity_change=0.1)
    search = es.Search()
    cases = [search.case('lateral_stop', 0.0, 0.0, 0.15, stop=(LipParams.from_envelope(
        dataclasses.replace(env, lateral_stop_change=D)), D)) for D in (0.1, 0.2, 0.45)]
    assert [len(c.stop) for c in cases] == [5, 3, 1]
    assert {c.judged_steps for c in cases} == {5 + SETTLE_STEPS - 1}
    case = cases[-1]
    assert case.command(JUMP_AT - 1).lateral_velocity == pytest.approx(0.15 / (2 * 0.1763),
                                                                       abs=1e-3)
    assert case.command(JUMP_AT).lateral_velocity == 0.0
    assert case.command(JUMP_AT).heading_change == 0.0
    rec = simulate(case.name, case.command, case.steps)
    row = evaluate(case, rec)
    a = rec.arrays()
    judged = slice(JUMP_AT, JUMP_AT + case.judged_steps)      # touchdowns k = JUMP_AT + 1..
    err = (a['lateral_step'] - a['lateral_step_model_lip'])[judged]
    assert row['metrics']['jump_lateral_error_rms'] == pytest.approx(
        float(np.sqrt(np.mean(err ** 2))))
    assert row['command']['judged_steps'] == case.judged_steps
