"""The fall detector core (no ROS): thresholds, latching, damping targets and the command
ledger."""
import math

import numpy as np
import pytest

from szn_lowlevel.command_ledger import (COMMAND_ACCEPTED, COMMAND_BRAKING, COMMAND_CLAMPED,
                                         COMMAND_NONE, COMMAND_REFUSED, CommandLedger)
from szn_lowlevel.controller import StepCommand
from szn_lowlevel.fall_detector import (FallConfig, FallDetector, Observation,
                                        damping_targets, observe, tilt_of)
from szn_lowlevel.step_schedule import (Latch, LATCHED_BRAKING, LATCHED_COMMAND, LATCHED_REST,
                                        LATCHED_UNKNOWN)


def _obs(t, height=0.88, tilt=0.0, feet=(0.0, 0.1)) -> Observation:
    return Observation(t=t, base_height=height, tilt=tilt, foot_heights=feet)


def test_tilt_is_the_angle_from_the_vertical() -> None:
    assert tilt_of([1.0, 0.0, 0.0, 0.0]) == 0.0
    a = 0.3
    assert tilt_of([math.cos(a / 2), math.sin(a / 2), 0.0, 0.0]) == pytest.approx(a)
    # yaw is not tilt; an unnormalised quaternion gives the same angle
    assert tilt_of([math.cos(1.0), 0.0, 0.0, math.sin(1.0)]) == pytest.approx(0.0, abs=1e-12)
    assert tilt_of([2 * math.cos(a / 2), 0.0, 2 * math.sin(a / 2), 0.0]) == pytest.approx(a)
    o = observe(1.0, [0.0, 0.0, 0.9], [1.0, 0.0, 0.0, 0.0], [[0, 0, 0.01], [0, 0, 0.2]],
                ground_height=0.1)
    assert o.base_height == pytest.approx(0.8) and o.foot_heights == pytest.approx((-0.09, 0.1))


def test_height_and_tilt_must_persist_and_the_fall_is_latched() -> None:
    d = FallDetector(FallConfig(confirm_time=0.01))
    assert not d.update(_obs(0.000, tilt=0.6))          # one bad sample is not a fall
    assert not d.update(_obs(0.002))
    assert not d.update(_obs(0.004, height=0.5))
    assert not d.update(_obs(0.010, height=0.5))
    assert d.update(_obs(0.014, height=0.5))
    assert 'pelvis 0.50 m' in d.reason and d.fall_time == 0.014
    assert d.update(_obs(0.016))                        # latched: upright again is still fallen
    d = FallDetector()
    for k in range(6):
        d.update(_obs(0.002 * k, tilt=0.45))
    assert d.fallen and 'tilted 0.45 rad' in d.reason


def test_no_foot_contact_for_long_is_a_fall() -> None:
    d = FallDetector(FallConfig(no_contact_duration=0.2))
    assert not d.update(_obs(0.0, feet=(0.3, 0.3)))     # the first state counts as contact
    assert not d.update(_obs(0.1, feet=(0.3, 0.04)))    # one sole within 0.05 m: contact
    assert not d.update(_obs(0.28, feet=(0.3, 0.3)))
    assert d.update(_obs(0.31, feet=(0.3, 0.3)))
    assert 'no foot within 0.05 m' in d.reason


@pytest.mark.parametrize('kwargs', [{'max_tilt': 0.0}, {'max_tilt': 4.0},
                                    {'min_base_height': -0.1}, {'no_contact_duration': 0.0},
                                    {'confirm_time': -1.0}, {'ground_height': math.nan}])
def test_bad_thresholds_are_one_line_errors(kwargs) -> None:
    with pytest.raises(ValueError, match='fall detector: '):
        FallConfig(**kwargs)


def test_damping_targets_have_no_torque_and_no_stiffness() -> None:
    t = damping_targets(np.full(12, 0.3), 5.0)
    assert np.all(t.effort == 0) and np.all(t.kp == 0) and np.all(t.velocity == 0)
    assert np.all(t.kd == 5.0) and np.all(t.position == 0.3)
    with pytest.raises(ValueError, match='damping'):
        damping_targets(np.zeros(12), math.nan)


def test_command_ledger_says_what_happened_to_the_newest_command() -> None:
    book = CommandLedger(timeout=1.0)
    walk = Latch(StepCommand(0.4), LATCHED_COMMAND, '')
    assert book.action == COMMAND_NONE
    assert book.receive(0.0)
    book.held(walk, [])
    assert book.action == COMMAND_ACCEPTED and book.message == ''
    assert book.receive(0.1)
    book.held(walk, ['v 1.500 -> 0.200'])
    book.held(walk, ['v 1.500 -> 0.400'])
    book.held(walk, [])       # re-evaluated after a touchdown: still the clamped one
    assert book.action == COMMAND_CLAMPED and book.clamped == 1
    assert 'v 1.500 -> 0.400' in book.message
    assert not book.receive(0.4, 'not finite (v nan)')
    book.held(walk, [])       # the previous command still walks; the newest was refused
    assert book.action == COMMAND_REFUSED and book.refused == 1
    # no command for the next step: a braking step, said in the status
    book.held(Latch(StepCommand(0.2), LATCHED_BRAKING, 'no StepCommand for step 4: braking '
                    'branch step 1 of 2'), [])
    assert book.action == COMMAND_BRAKING and 'braking' in book.message
    book.receive(2.0)
    book.fall(2.0, 'fall detected: x')
    assert book.action == COMMAND_REFUSED and 'fall detected: x' in book.message
    assert not book.receive(2.1)
    book.held(walk, [])
    assert book.action == COMMAND_REFUSED and book.refused == 2


def test_the_ledger_constants_are_the_message_constants() -> None:
    msg = pytest.importorskip('szn_msgs.msg')
    s = msg.LowLevelStatus
    assert (COMMAND_NONE, COMMAND_ACCEPTED, COMMAND_CLAMPED, COMMAND_REFUSED,
            COMMAND_BRAKING) == (s.COMMAND_NONE, s.COMMAND_ACCEPTED, s.COMMAND_CLAMPED,
                                 s.COMMAND_REFUSED, s.COMMAND_BRAKING)
    lip = msg.LipState
    assert (LATCHED_UNKNOWN, LATCHED_COMMAND, LATCHED_BRAKING, LATCHED_REST) == (
        lip.LATCHED_UNKNOWN, lip.LATCHED_COMMAND, lip.LATCHED_BRAKING, lip.LATCHED_REST)
