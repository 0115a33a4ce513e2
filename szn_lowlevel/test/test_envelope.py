"""The robot envelope: file round trip, one-line errors for bad files, the shipped file,
and the clamp the low level's guard applies."""
import dataclasses
import math

import pytest

from szn_lowlevel.controller import StepCommand
from szn_planner.robot_envelope import MAX_FILE_BYTES, PAPER, RobotEnvelope, resolve, shipped_path
from szn_lowlevel.lowlevel_node import hold_to_envelope

ENV = RobotEnvelope(
    name='test', step_duration=0.4, com_height=0.95, sagittal_velocity=(-0.2, 1.2),
    sagittal_step=(-0.07, 0.42), sagittal_foot=(-0.1, 0.3), velocity_change=0.4,
    heading_change=0.3, lateral_velocity=0.5, lateral_step=0.18,
    lateral_velocity_change=0.4, measured={'rows': [{'condition': 'v+1.20', 'pass': True}]},
    source='pytest')

GOOD = ENV.to_dict()


def _write(tmp_path, text: str):
    path = tmp_path / 'env.yaml'
    path.write_text(text)
    return path


def test_round_trip(tmp_path) -> None:
    path = ENV.save(tmp_path / 'sub' / 'env.yaml')
    back = RobotEnvelope.load(path)
    assert back == ENV and back.measured == ENV.measured and back.source == 'pytest'
    assert isinstance(back.sagittal_velocity, tuple)
    assert resolve(str(path)) == ENV
    # the paper's unbounded speed change survives YAML as .inf
    paper = RobotEnvelope.load(PAPER.save(tmp_path / 'paper.yaml'))
    assert paper == PAPER and math.isinf(paper.velocity_change) and not paper.lateral


def test_paper_profile_is_the_papers_table() -> None:
    assert resolve('paper') is PAPER
    assert PAPER.sagittal_velocity == (-0.1, 1.0) and PAPER.sagittal_step == (-0.2, 0.2)
    assert PAPER.sagittal_foot == (-0.1, 0.4)
    assert PAPER.heading_change == pytest.approx(math.radians(15.0))
    assert PAPER.lateral_velocity == PAPER.lateral_step == PAPER.lateral_velocity_change == 0


@pytest.mark.parametrize('text, words', [
    ('- 1\n- 2\n', ['mapping']),
    ('name: x\n', ['missing', 'step_duration']),
    ('{}'.format({**GOOD, 'color': 'red'}), ['unknown', 'color']),
    ('{}'.format({**GOOD, 'heading_change': '.nan'}).replace("'.nan'", '.nan'),
     ['heading_change', 'number']),
    ('{}'.format({**GOOD, 'step_duration': '.inf'}).replace("'.inf'", '.inf'),
     ['step_duration', 'finite']),
    ('{}'.format({**GOOD, 'lateral_step': -0.1}), ['lateral_step', '>= 0']),
    ('{}'.format({**GOOD, 'lateral_velocity': '.inf'}).replace("'.inf'", '.inf'),
     ['lateral_velocity', 'finite']),
    ('{}'.format({**GOOD, 'sagittal_velocity': [1.0, -1.0]}), ['sagittal_velocity', 'above']),
    ('{}'.format({**GOOD, 'sagittal_foot': [0.1]}), ['sagittal_foot', 'pair']),
    ('{}'.format({**GOOD, 'com_height': 'tall'}), ['com_height', 'number']),
    ('{}'.format({**GOOD, 'measured': [1, 2]}), ['measured', 'mapping']),
    ('name: [unclosed\n', ['not valid YAML']),
    ('!!python/object/apply:os.system ["echo hi"]\n', ['not valid YAML']),
])
def test_bad_files_give_one_line_value_errors(tmp_path, text, words) -> None:
    path = _write(tmp_path, text)
    with pytest.raises(ValueError) as info:
        RobotEnvelope.load(path)
    message = str(info.value)
    assert '\n' not in message and str(path) in message
    for w in words:
        assert w in message


def test_missing_and_oversized_files_are_refused(tmp_path) -> None:
    with pytest.raises(ValueError, match='cannot read'):
        RobotEnvelope.load(tmp_path / 'none.yaml')
    big = _write(tmp_path, '#' * (MAX_FILE_BYTES + 1))
    with pytest.raises(ValueError, match='more than an envelope file may hold'):
        resolve(str(big))
    with pytest.raises(ValueError, match='empty'):
        resolve('  ')


def test_constructor_validates_too() -> None:
    with pytest.raises(ValueError, match='heading_change'):
        dataclasses.replace(ENV, heading_change=-0.1)
    with pytest.raises(ValueError, match='velocity_change'):
        dataclasses.replace(ENV, velocity_change=math.nan)
    with pytest.raises(dataclasses.FrozenInstanceError):
        ENV.heading_change = 1.0


def test_shipped_envelope_was_measured() -> None:
    env = resolve('envelope')
    assert shipped_path().is_file()
    assert env.source.startswith('szn walk-test --envelope')
    from szn_lowlevel.envelope_search import Case, _inside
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
              'side': env.lateral_step, 'dvl': env.lateral_velocity_change}
    inside = 0
    for r in rows:
        c = r['command']
        case = Case(r['condition'], r['kind'], c['v'], c['dtheta'], c['side_step'],
                    c.get('v_other'), c.get('side_step_other'))
        if _inside(case, bounds):
            inside += 1
            assert r['pass'], r['condition']
    assert inside >= 10 and k == pytest.approx(0.176, abs=1e-3)
    k = math.tanh(0.5 * math.sqrt(9.81 / 0.95) * 0.4) / math.sqrt(9.81 / 0.95)
    assert env.lateral_step == pytest.approx(2 * k * env.lateral_velocity, abs=1e-3)


def test_clamp_holds_each_bound_and_keeps_good_commands() -> None:
    (v, dtheta, vl), notes = ENV.clamp(0.5, 0.1, 0.2, last_sagittal=0.4, last_lateral=0.1)
    assert (v, dtheta, vl) == (0.5, 0.1, 0.2) and notes == []
    (v, dtheta, vl), notes = ENV.clamp(5.0, -0.9, 2.0)
    assert (v, dtheta, vl) == (1.2, -0.3, 0.5) and len(notes) == 3
    # speed change and lateral-velocity change against the last latched command
    (v, _, vl), notes = ENV.clamp(1.2, 0.0, -0.5, last_sagittal=0.2, last_lateral=0.3)
    assert v == pytest.approx(0.6) and vl == pytest.approx(-0.1)
    assert any('v change' in n for n in notes) and any('vl change' in n for n in notes)
    # the paper has no speed-change bound and no side steps
    (v, _, vl), _ = PAPER.clamp(1.0, 0.0, 0.3, last_sagittal=0.0, last_lateral=0.0)
    assert v == 1.0 and vl == 0.0
    with pytest.raises(ValueError, match='finite'):
        ENV.clamp(math.nan, 0.0, 0.0)
    # a last-digit excess over a bound is held to it silently
    (v, _, vl), notes = ENV.clamp(1.2 + 1e-12, 0.0, 0.5 + 1e-12)
    assert (v, vl) == (1.2, 0.5) and notes == []


def test_node_guard_holds_commands_to_the_envelope() -> None:
    # the old guard accepted |v| <= 1.5 m/s and |dtheta| <= 0.5 rad unchanged
    held, notes = hold_to_envelope(ENV, StepCommand(1.5, 0.5, 0.0), StepCommand(0.4, 0.0))
    assert held.sagittal_velocity == pytest.approx(0.8)          # 0.4 + 0.4 per step
    assert held.heading_change == pytest.approx(0.3) and len(notes) == 3
    held, notes = hold_to_envelope(ENV, StepCommand(0.6, 0.0, 0.0), StepCommand(0.4, 0.0))
    assert held == StepCommand(0.6, 0.0, 0.0) and notes == []


def test_envelope_rows_jump_in_one_step_and_are_judged_on_every_step_after() -> None:
    from szn_lowlevel.benchmark import simulate
    from szn_lowlevel.envelope_search import HOLD, JUMP_AT, Case, _inside, evaluate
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
            side_ok &= abs(case.lateral_step) <= 0.1
        if case.velocity < -0.2 and case.heading_change:
            turn_ok = False                   # it cannot turn walking backward fast
        return -0.3 <= case.velocity <= 1.2 and turn_ok and side_ok


def test_search_logic_trades_speed_for_turning_and_shrinks_corners(monkeypatch) -> None:
    from szn_lowlevel import envelope_search as es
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
