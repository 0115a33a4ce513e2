"""Which command is latched at a touchdown: the planner's for that step, else the braking
branch of the newest one, never the newest one again (ROS-free)."""
import math

from szn_lowlevel.controller import StepCommand
from szn_lowlevel.step_schedule import (latch_for, LATCHED_BRAKING, LATCHED_COMMAND,
                                        LATCHED_REST, PlannedStep, REST, StepSchedule)

BRANCH = ([0.5, 0.3, 0.1, 0.0], [0.05, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0])


def planned(step: int = 7, at: float = 2.8) -> PlannedStep:
    p, problem = PlannedStep.from_fields(step, 0.7, 0.1, 0.08, *BRANCH, received_at=at)
    assert problem == ''
    return p


def test_the_command_for_the_step_is_latched() -> None:
    latch = latch_for(planned(), 7, 2.9, timeout=1.0)
    assert latch.source == LATCHED_COMMAND and latch.message == ''
    assert latch.command == StepCommand(0.7, 0.1, 0.08)


def test_a_missing_answer_walks_the_branch_in_order_then_rests() -> None:
    p = planned()
    walked = [latch_for(p, step, 2.9 + 0.4 * (step - 7), timeout=1.0) for step in range(8, 14)]
    assert [w.source for w in walked] == [LATCHED_BRAKING] * 4 + [LATCHED_REST] * 2
    assert [w.command.sagittal_velocity for w in walked] == [0.5, 0.3, 0.1, 0.0, 0.0, 0.0]
    assert walked[0].command.lateral_velocity == 0.05
    # never the newest command again, however old it is
    assert all(w.command != p.command for w in walked)
    assert 'no StepCommand for step 8 (the newest is for step 7)' in walked[0].message
    assert 'braking branch step 1 of 4' in walked[0].message
    assert 'braking branch walked' in walked[-1].message


def test_no_command_a_later_step_and_a_stale_one() -> None:
    assert latch_for(None, 0, 0.0, 1.0).source == LATCHED_REST
    ahead = latch_for(planned(step=40), 3, 2.9, 1.0)    # a low level restarted under it
    assert ahead.command == REST and 'for step 40, the next step is 3' in ahead.message
    stale = latch_for(planned(), 7, 4.0, 1.0)           # for this step, but 1.2 s old
    assert stale.source == LATCHED_BRAKING and '1.20 s old' in stale.message


def test_a_malformed_branch_is_dropped_and_a_late_step_rests() -> None:
    for arrays in (([0.5, 0.3], [0.0], [0.0, 0.0]), ([0.5, math.nan], [0.0] * 2, [0.0] * 2)):
        p, problem = PlannedStep.from_fields(7, 0.7, 0.0, 0.0, *arrays, received_at=0.0)
        assert problem and p.braking == ()
        assert latch_for(p, 7, 0.1, 1.0).source == LATCHED_COMMAND
        assert latch_for(p, 8, 0.5, 1.0).command == REST


def test_the_schedule_follows_the_newest_command_until_the_freeze_then_decides() -> None:
    schedule = StepSchedule(timeout=1.0)
    schedule.receive(planned(step=7, at=2.8))
    # step 7 is walking; the answer for step 8 is not in yet: the foot follows step 7's
    # command meanwhile, and at the freeze the branch is decided for step 8
    assert schedule.pending(8, False, 2.9).command == StepCommand(0.7, 0.1, 0.08)
    decided = schedule.pending(8, True, 3.12)
    assert decided.source == LATCHED_BRAKING and decided.command.sagittal_velocity == 0.5
    # an answer for step 8 after the freeze is too late: dropped, nothing changes for
    # step 8, and step 9 walks on along step 7's branch (not the late answer's, which
    # starts from a speed the robot never walked)
    assert not schedule.receive(planned(step=8, at=3.15))
    assert schedule.pending(8, True, 3.16) is decided and schedule.latch is decided
    second = schedule.pending(9, True, 3.52)
    assert second.source == LATCHED_BRAKING and second.command.sagittal_velocity == 0.3
    # an answer in time (before the freeze) is latched
    assert schedule.receive(planned(step=10, at=3.65))
    assert schedule.pending(10, False, 3.66).source == LATCHED_COMMAND
    assert schedule.pending(10, True, 3.92).source == LATCHED_COMMAND
