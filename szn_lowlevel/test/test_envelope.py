"""The low level's guard: every command held to the robot envelope."""
from dataclasses import replace

import pytest

from szn_description.robot_envelope import PAPER
from szn_lowlevel.controller import StepCommand
from szn_lowlevel.lowlevel_node import hold_to_envelope

# the paper's table with a speed-change bound, a wider turn and side steps
ENV = replace(PAPER, name='test', sagittal_velocity=(-0.2, 1.2), velocity_change=0.4,
              heading_change=0.3, lateral_velocity=0.5, lateral_step=0.18,
              lateral_velocity_change=0.4)


def test_node_guard_holds_commands_to_the_envelope() -> None:
    # the old guard accepted |v| <= 1.5 m/s and |dtheta| <= 0.5 rad unchanged
    held, notes = hold_to_envelope(ENV, StepCommand(1.5, 0.5, 0.0), StepCommand(0.4, 0.0))
    assert held.sagittal_velocity == pytest.approx(0.8)          # 0.4 + 0.4 per step
    assert held.heading_change == pytest.approx(0.3) and len(notes) == 3
    held, notes = hold_to_envelope(ENV, StepCommand(0.6, 0.0, 0.0), StepCommand(0.4, 0.0))
    assert held == StepCommand(0.6, 0.0, 0.0) and notes == []
