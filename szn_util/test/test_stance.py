"""The left/right convention matches every message that carries a foot side."""
import pytest
from szn_msgs.msg import Footstep, LipState, StepCommand

from szn_util.stance import LEFT, RIGHT, name, other


def test_the_convention_is_the_messages() -> None:
    for msg in (LipState, StepCommand):
        assert (msg.STANCE_LEFT, msg.STANCE_RIGHT) == (LEFT, RIGHT)
    assert (Footstep.SIDE_LEFT, Footstep.SIDE_RIGHT) == (LEFT, RIGHT)


def test_other_alternates_and_refuses_what_is_no_foot() -> None:
    assert other(LEFT) == RIGHT and other(RIGHT) == LEFT
    assert name(LEFT) == 'left' and name(RIGHT) == 'right'
    for bad in (2, -1, None, 'left'):
        with pytest.raises(ValueError):
            other(bad)
