"""The low level's guard: every command held to the robot envelope."""
import pytest

from szn_description.robot_envelope import RobotEnvelope
from szn_lowlevel.controller import StepCommand
from szn_lowlevel.lowlevel_node import hold_to_envelope

ENV = RobotEnvelope(
    name='test', step_duration=0.4, com_height=0.95, sagittal_velocity=(-0.2, 1.2),
    sagittal_step=(-0.07, 0.42), sagittal_foot=(-0.1, 0.3), velocity_change=0.4,
    heading_change=0.3, lateral_velocity=0.5, lateral_step=0.18,
    lateral_velocity_change=0.4, measured={'rows': [{'condition': 'v+1.20', 'pass': True}]},
    source='pytest')

GOOD = ENV.to_dict()


def test_node_guard_holds_commands_to_the_envelope() -> None:
    # the old guard accepted |v| <= 1.5 m/s and |dtheta| <= 0.5 rad unchanged
    held, notes = hold_to_envelope(ENV, StepCommand(1.5, 0.5, 0.0), StepCommand(0.4, 0.0))
    assert held.sagittal_velocity == pytest.approx(0.8)          # 0.4 + 0.4 per step
    assert held.heading_change == pytest.approx(0.3) and len(notes) == 3
    held, notes = hold_to_envelope(ENV, StepCommand(0.6, 0.0, 0.0), StepCommand(0.4, 0.0))
    assert held == StepCommand(0.6, 0.0, 0.0) and notes == []
