"""A StepCommand that does not fit the walking state is named (the low level warns); a
clamped one is reported once."""
from szn_lowlevel.command_ledger import (COMMAND_ACCEPTED, COMMAND_BRAKING, COMMAND_CLAMPED,
                                         COMMAND_NONE, CommandLedger, step_mismatch)
from szn_lowlevel.controller import LEFT, RIGHT, StepCommand as StepCommandCore
from szn_lowlevel.step_schedule import Latch, LATCHED_BRAKING, LATCHED_COMMAND, LATCHED_REST
from szn_msgs.msg import StepCommand


def test_the_low_levels_sides_are_the_messages() -> None:
    assert (LEFT, RIGHT) == (StepCommand.STANCE_LEFT, StepCommand.STANCE_RIGHT)


def test_a_command_for_the_next_step_on_the_other_foot_fits() -> None:
    # during step 5 (stance left) the command is for step 6, standing on the right foot
    assert step_mismatch(6, RIGHT, 0.4, 5, LEFT, 0.4) == ''
    assert step_mismatch(6, RIGHT, 0.0, 5, LEFT, 0.4) == ''       # no width given


def test_a_late_command_a_wrong_foot_and_another_width_are_named() -> None:
    assert 'for step 6, the next step is 7' in step_mismatch(6, LEFT, 0.4, 6, RIGHT, 0.4)
    assert 'stance left' in step_mismatch(6, LEFT, 0.4, 5, LEFT, 0.4)
    note = step_mismatch(6, RIGHT, 0.3, 5, LEFT, 0.4)
    assert note == 'step_width 0.3 m, the gait walks 0.4 m'


def test_a_clamp_is_reported_once_per_command() -> None:
    # the guard re-evaluates the newest command at every tick (500 Hz): a clamped command
    # is one fault, said once, counted once, and kept in the status until the next one
    book = CommandLedger(timeout=1.0)
    command = Latch(StepCommandCore(0.5, 0.0, 0.0), LATCHED_COMMAND, '')
    assert book.receive(0.0)
    assert book.held(command, []) == ''
    assert book.receive(0.1)
    first = book.held(command, ['vl change 0.142 -> 0.178'])
    assert 'held to the robot envelope' in first and 'vl change 0.142 -> 0.178' in first
    assert [book.held(command, ['vl change 0.142 -> 0.178'])
            for i in range(1, 400)] == [''] * 399
    assert book.clamped == 1 and book.action == COMMAND_CLAMPED
    assert book.receive(0.9)                 # the next command, clamped as well: reported
    assert book.held(command, ['v change 0.500 -> 0.400']) != '' and book.clamped == 2
    assert book.receive(1.3)
    assert book.held(command, []) == '' and book.action == COMMAND_ACCEPTED
    assert book.clamped == 2


def test_a_stretch_without_commands_is_reported_at_its_start_and_at_rest() -> None:
    book = CommandLedger(timeout=1.0)
    assert book.receive(0.0)
    braking = [Latch(StepCommandCore(v, 0.0, 0.0), LATCHED_BRAKING,
                     f'no StepCommand for step {6 + i}: braking branch step {i + 1} of 3')
               for i, v in enumerate((0.3, 0.1, 0.0))]
    rest = Latch(StepCommandCore(), LATCHED_REST, 'braking branch walked, stepping in place')
    reports = [book.held(b, []) for b in braking for _ in range(3)]
    assert reports[0].startswith('no StepCommand for step 6') and not any(reports[1:])
    assert book.action == COMMAND_BRAKING and 'step 3 of 3' in book.message
    for b in braking:
        book.latched(b)
    assert book.braking_steps == 3
    assert 'stepping in place' in book.held(rest, []) and book.action == COMMAND_NONE
    assert book.held(rest, []) == ''
    # the planner answers again: accepted, and the next stretch is reported again
    assert book.receive(2.0)
    assert book.held(Latch(StepCommandCore(0.2), LATCHED_COMMAND, ''), []) == ''
    assert book.action == COMMAND_ACCEPTED
    assert book.held(braking[0], []) != ''
