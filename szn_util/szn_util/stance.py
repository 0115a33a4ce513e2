"""The one left/right convention of the stack: a stance (or swing) foot is 0 for the left
foot and 1 for the right, as ``szn_msgs`` LipState / StepCommand ``STANCE_LEFT`` /
``STANCE_RIGHT`` encode it, and as the low level indexes its feet (``FOOT_SITES`` of
``szn_description``). Pure Python: the ROS-free cores use it too."""
from __future__ import annotations

LEFT, RIGHT = 0, 1


def other(side: int) -> int:
    """The other foot."""
    if side not in (LEFT, RIGHT):
        raise ValueError(f'a foot side is LEFT (0) or RIGHT (1), not {side!r}')
    return RIGHT if side == LEFT else LEFT


def name(side: int) -> str:
    """'left' or 'right'."""
    return ('left', 'right')[side]
