"""The controller walks the MuJoCo model in-process (short runs: a few steps each)."""
import math

import numpy as np
import pytest

from szn_bench.walking.walk_test import Condition, check, metrics, run_condition, simulate
from szn_lowlevel.controller import StepCommand, WalkingController
from szn_sim.digit_sim import DigitSim


def test_walks_forward_at_the_commanded_touchdown_velocity() -> None:
    rec = run_condition(Condition('v0.6', 0.6, steps=12))
    m = metrics(rec)
    assert m['falls'] == 0 and m['steps'] == 12
    assert rec.velocity[-1] == pytest.approx(0.6, abs=0.05)
    assert m['velocity_rms'] < 0.05
    assert abs(m['spacing_mean'] - 0.4) < 0.05
    assert m['step_duration_error_max'] < 0.02
    assert rec.com[-1][0] > 2.0                     # about 12 x 0.4 s x 0.5 m/s


def test_turns_by_the_commanded_heading_change() -> None:
    rec = run_condition(Condition('turn', 0.4, heading_change=0.2, steps=10))
    m = metrics(rec)
    assert m['falls'] == 0
    turned = np.unwrap(rec.heading)[-1] - rec.heading[0]
    assert turned == pytest.approx(0.2 * (10 - 4), abs=0.1)
    assert m['heading_error_max'] < 0.05


def test_a_command_is_latched_at_the_next_touchdown() -> None:
    sim, ctl = DigitSim(), WalkingController()
    events = []
    while len(events) < 3:
        targets, ev = ctl.tick(sim.state())
        sim.command(targets.effort, targets.position, targets.velocity, targets.kp,
                    targets.kd)
        sim.step(4)
        if ev is not None:
            events.append(ev)
            ctl.set_command(StepCommand(0.1 * len(events), 0.0))   # for the next step
    assert [e.step_index for e in events] == [0, 1, 2]
    assert [e.command.sagittal_velocity for e in events] == [0.0, 0.1, 0.2]
    assert [e.stance for e in events] == [0, 1, 0]                 # left stance first
    assert events[2].t - events[1].t == pytest.approx(0.4, abs=1e-9)
    with pytest.raises(ValueError, match='finite'):
        ctl.set_command(StepCommand(math.nan, 0.0))
    with pytest.raises(ValueError, match='finite'):
        ctl.set_command(StepCommand(0.0, 0.0, math.inf))


def test_side_steps_by_the_commanded_lateral_velocity() -> None:
    # 0.1 m per step to the left, in place: vl = d / (2 k) = 0.284 m/s after a 2-step ramp
    cond = Condition('side', 0.0, steps=12, lateral_step=0.1)
    assert cond.lateral_velocity == pytest.approx(0.284, abs=1e-3)
    rec = run_condition(cond)
    m = metrics(rec)
    assert m['falls'] == 0
    assert m['lateral_error_rms'] <= 0.03                     # the walk test's target
    assert m['lateral_step_mean'] == pytest.approx(0.1, abs=0.02)
    # the touchdown vl beyond the sway tracks the command (it alternates by about 0.01)
    assert np.mean(rec.lateral_velocity[-4:]) == pytest.approx(0.284, abs=0.03)
    # the spacing alternates wide / narrow around 0.4 m as the drift implies
    assert m['spacing_error_max'] <= 0.05 and abs(m['spacing_mean'] - 0.4) < 0.03
    assert rec.com[-1][1] - rec.com[0][1] > 0.8               # about 10 x 0.1 m
    assert m['velocity_rms'] < 0.05 and abs(rec.com[-1][0]) < 0.15


def test_straight_walking_has_no_lateral_drift() -> None:
    rec = run_condition(Condition('v0.4', 0.4, steps=10))
    m = metrics(rec)
    assert m['lateral_error_rms'] < 0.01
    assert np.max(np.abs(rec.lateral_velocity[4:])) < 0.05    # the sway is removed


def test_a_push_is_rejected_without_falling() -> None:
    rec = simulate('push', lambda k: StepCommand(0.4, 0.0), 10, push=(5, (0.0, 6.0)))
    assert not rec.fell and rec.push_step == 5


def test_check_handles_nan_and_operators() -> None:
    assert check(0.01, '<=', 0.05) and not check(float('nan'), '<=', 0.05)
    assert check(0, '==', 0) and not check(1, '==', 0) and check(2.0, '>=', 1.0)
