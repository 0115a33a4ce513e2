"""The lockstep gate of the low level (issue 14, item 6): the command answering touchdown
q is applied at one fixed instant of step q, the world waits for it there, and a wait
runs out after its wall-clock limit."""
import pytest

from szn_lowlevel.command_gate import StepCommandGate

TD0, TD1 = 300_000_000, 700_000_000       # touchdown stamps [ns] at 0.3 s and 0.7 s


def test_an_early_answer_waits_for_the_fixed_instant() -> None:
    gate = StepCommandGate(delay=0.05, wait_limit=1.0)
    gate.touchdown(0.3, TD0)
    assert gate.receive('v0.5', TD0) == (False, None)      # kept, not applied on arrival
    for t in (0.302, 0.32, 0.348):
        assert gate.tick(t, wall=0.0) == (True, None, False)
    assert gate.tick(0.35, wall=0.0) == (True, 'v0.5', False)
    assert gate.tick(0.352, wall=0.0) == (True, None, False)   # applied once


def test_the_world_waits_at_the_fixed_instant_until_the_answer_exists() -> None:
    gate = StepCommandGate(delay=0.05, wait_limit=1.0)
    gate.touchdown(0.3, TD0)
    assert gate.tick(0.35, wall=10.0).proceed is False
    assert gate.waiting
    # an answer to another touchdown does not release it
    gate.receive('old', TD0 - 400_000_000)
    assert gate.tick(0.35, wall=10.5).proceed is False
    gate.receive('v0.5', TD0)
    assert gate.tick(0.35, wall=10.6) == (True, 'v0.5', False)
    assert not gate.waiting
    # the next step waits for its own answer, not the one already applied
    gate.touchdown(0.7, TD1)
    assert gate.tick(0.75, wall=11.0).proceed is False


def test_an_older_answer_after_this_ones_does_not_replace_it() -> None:
    gate = StepCommandGate(delay=0.05, wait_limit=1.0)
    gate.touchdown(0.3, TD0)
    gate.receive('answer', TD0)
    gate.receive('older', TD0 - 400_000_000)
    assert gate.tick(0.35, wall=0.0) == (True, 'answer', False)


def test_after_the_wall_clock_limit_it_goes_on_and_waits_again_after_a_command() -> None:
    gate = StepCommandGate(delay=0.05, wait_limit=1.0)
    gate.touchdown(0.3, TD0)
    assert gate.tick(0.35, wall=10.0).proceed is False
    assert gate.tick(0.35, wall=10.99).proceed is False
    assert gate.tick(0.35, wall=11.0) == (True, None, True)
    assert gate.suspended and gate.gave_up_count == 1
    # a dead planner: later steps do not wait
    gate.touchdown(0.7, TD1)
    assert gate.tick(0.75, wall=11.1) == (True, None, False)
    # the planner is back: its command applies at once, the next step waits again
    assert gate.receive('late', TD0) == (True, 'late')
    gate.touchdown(1.1, TD1 + 400_000_000)
    assert gate.tick(1.15, wall=12.0).proceed is False


def test_a_refused_answer_releases_the_wait_and_keeps_the_command() -> None:
    gate = StepCommandGate(delay=0.05, wait_limit=1.0)
    gate.touchdown(0.3, TD0)
    assert gate.tick(0.35, wall=0.0).proceed is False
    gate.receive(None, TD0)
    assert gate.tick(0.35, wall=0.1) == (True, None, False)


@pytest.mark.parametrize('delay, limit', [(-0.1, 1.0), (float('nan'), 1.0), (0.05, 0.0),
                                          (0.05, float('inf'))])
def test_bad_parameters_are_refused(delay: float, limit: float) -> None:
    with pytest.raises(ValueError, match='step_command'):
        StepCommandGate(delay, limit)
