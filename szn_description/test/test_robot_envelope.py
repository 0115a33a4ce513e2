"""The robot envelope: file round trip, one-line errors for bad files, the paper's table
and the clamp."""
import dataclasses
import math

import numpy as np
import pytest

from szn_description.robot_envelope import (MAX_FILE_BYTES, PAPER, RobotEnvelope, change_window,
                                            resolve)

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


SLOW = dataclasses.replace(ENV, name='slow', sagittal_velocity=(-0.3, 0.7),
                           lateral_velocity=0.28, lateral_step=0.1, lateral_slow_speed=0.4,
                           lateral_slow_velocity=0.71, lateral_slow_step=0.25,
                           lateral_velocity_change=math.inf)


def test_slow_walking_side_steps_wider_falling_linearly_to_the_top_speed() -> None:
    assert SLOW.lateral_bounds(0.0) == SLOW.lateral_bounds(-0.3) == (0.71, 0.25)
    assert SLOW.lateral_bounds(0.4) == pytest.approx((0.71, 0.25))
    assert SLOW.lateral_bounds(0.7) == pytest.approx((0.28, 0.1))
    assert SLOW.lateral_bounds(0.55) == pytest.approx((0.495, 0.175))
    # the clamp takes the bound at the speed the command ends the step with
    (v, _, vl), notes = SLOW.clamp(0.3, 0.0, 0.9)
    assert vl == pytest.approx(0.71) and notes == ['vl 0.900 -> 0.710']
    (v, _, vl), notes = SLOW.clamp(0.9, 0.0, 0.6)
    assert v == 0.7 and vl == pytest.approx(0.28) and len(notes) == 2
    assert SLOW.clamp(0.55, 0.0, -0.49)[1] == []
    # a box has no slope; a box reader's bounds (lateral_velocity) hold at every speed
    assert ENV.lateral_slope == 0.0 and ENV.lateral_bounds(0.0) == (ENV.lateral_velocity,
                                                                    ENV.lateral_step)
    assert all(SLOW.lateral_bounds(v)[0] >= SLOW.lateral_velocity for v in (-0.3, 0.2, 0.7))


def test_the_slow_side_step_is_optional_in_files_and_checked(tmp_path) -> None:
    doc = SLOW.to_dict()
    path = tmp_path / 'slow.yaml'
    SLOW.save(path)
    assert RobotEnvelope.load(path) == SLOW
    box = {k: v for k, v in doc.items() if not k.startswith('lateral_slow')}
    assert RobotEnvelope.from_dict(box).lateral_slope == 0.0      # older files: a box
    with pytest.raises(ValueError, match='lateral_slow_speed'):
        RobotEnvelope.from_dict({**doc, 'lateral_slow_speed': 0.7})
    with pytest.raises(ValueError, match='lateral_slow_step'):
        RobotEnvelope.from_dict({**doc, 'lateral_slow_step': 0.05})


def test_the_side_step_stops_faster_than_it_starts_or_reverses(tmp_path) -> None:
    fast = dataclasses.replace(ENV, name='fast', lateral_velocity_change=0.1,
                               lateral_stop_change=0.3)
    assert fast.lateral_stop_bound == 0.3
    # toward rest by up to 0.3 per step, but never past 0 faster than the change bound
    assert change_window(0.45, 0.1, 0.3) == pytest.approx((0.15, 0.55))
    assert change_window(0.2, 0.1, 0.3) == pytest.approx((0.0, 0.3))
    assert change_window(0.05, 0.1, 0.3) == pytest.approx((-0.05, 0.15))
    assert change_window(-0.45, 0.1, 0.3) == pytest.approx((-0.55, -0.15))
    assert change_window(0.3, 0.1, None) == change_window(0.3, 0.1, 0.05) == (0.3 - 0.1, 0.4)
    last = np.array([0.45, 0.2, 0.05, 0.0, -0.05, -0.2, -0.45])
    lo, hi = change_window(last, 0.1, 0.3, np)
    for i, x in enumerate(last):
        assert (lo[i], hi[i]) == pytest.approx(change_window(float(x), 0.1, 0.3))
    # the guard's clamp lets the stop through and holds a reversal at the change bound
    assert fast.clamp(0.0, 0.0, 0.15, last_sagittal=0.0, last_lateral=0.45)[1] == []
    (_, _, vl), notes = fast.clamp(0.0, 0.0, -0.3, last_sagittal=0.0, last_lateral=0.2)
    assert vl == pytest.approx(0.0) and notes == ['vl change -0.300 -> 0.000']
    (_, _, vl), _ = ENV.clamp(0.0, 0.0, 0.0, last_sagittal=0.0, last_lateral=0.5)
    assert vl == pytest.approx(0.1)          # no stop bound: the change bound both ways
    # optional in files (older files: the change bound both ways), and checked
    assert RobotEnvelope.load(fast.save(tmp_path / 'fast.yaml')) == fast
    doc = {k: v for k, v in fast.to_dict().items() if k != 'lateral_stop_change'}
    assert RobotEnvelope.from_dict(doc).lateral_stop_bound == 0.1
    with pytest.raises(ValueError, match='lateral_stop_change'):
        RobotEnvelope.from_dict({**doc, 'lateral_stop_change': -0.2})


def test_the_heading_change_changes_by_at_most_its_bound_and_is_optional(tmp_path) -> None:
    turn = ENV.heading_change
    slow = dataclasses.replace(ENV, name='slow_turns', heading_change_change=turn)
    assert slow.turn_change_bound == turn and ENV.turn_change_bound == 2 * turn
    # the guard's clamp: a reversal passes through a straight step, a smaller change is
    # let through, and without a latched command only the turn bound applies
    (_, dtheta, _), notes = slow.clamp(0.0, -turn, 0.0, last_heading=turn)
    assert dtheta == pytest.approx(0.0) and notes == [f'dtheta change {-turn:.3f} -> 0.000']
    assert slow.clamp(0.0, 0.1 - turn, 0.0, last_heading=0.1)[1] == []
    assert slow.clamp(0.0, -turn, 0.0)[1] == []
    assert ENV.clamp(0.0, -turn, 0.0, last_heading=turn)[1] == []
    # optional in files (absent: no bound, and not written), and checked
    assert RobotEnvelope.load(slow.save(tmp_path / 'slow.yaml')) == slow
    assert 'heading_change_change' not in ENV.to_dict()
    doc = slow.to_dict()
    with pytest.raises(ValueError, match='heading_change_change.*at least heading_change'):
        RobotEnvelope.from_dict({**doc, 'heading_change_change': turn / 2})
    with pytest.raises(ValueError, match='heading_change_change'):
        RobotEnvelope.from_dict({**doc, 'heading_change_change': 'fast'})
