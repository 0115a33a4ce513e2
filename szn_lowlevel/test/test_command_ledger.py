"""A StepCommand that does not fit the walking state is named (the low level warns)."""
from szn_lowlevel.command_ledger import step_mismatch
from szn_lowlevel.controller import LEFT, RIGHT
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
