"""The planner plans inside the very bounds the low level's guard enforces: the shipped
envelope, its clamp (``RobotEnvelope.clamp``) and its reference, the command latched for
the step before (not the velocity the robot reached)."""
import numpy as np
import pytest

from szn_description.robot_envelope import resolve
from szn_planner import pipeline
from szn_planner.lip import LipParams, foot_for_velocity, step as lip_step
from szn_planner.mpc.scene import EgoState
from szn_planner.step_loop import Touchdown

ENVELOPE = resolve('envelope')


def _guard(command, latched) -> list[str]:
    """What the lowlevel_controller's guard would clamp of ``command`` while ``latched``
    (v, vl) is the current step's command."""
    _, notes = ENVELOPE.clamp(command.sagittal_velocity, command.heading_change,
                              command.lateral_velocity, last_sagittal=latched[0],
                              last_lateral=latched[1])
    return notes


@pytest.mark.parametrize('mode', ['decoupled', 'dcbf'])
def test_a_lagging_robots_commands_never_trigger_the_guard(mode) -> None:
    values = {'mode': mode, 'robot': 'envelope'}
    loop = pipeline.step_loop(pipeline.load_planner(values), values)
    loop.set_goal((3.0, 4.0))             # off the heading: turns, speed changes
    lip: LipParams = loop.planner.cfg.lip
    x = np.zeros(5)
    sent = {}
    for q in range(14):
        executing = sent.get(q)           # the low level's command for step q
        latched = ((0.0, 0.0, 0.0) if executing is None else
                   (executing.sagittal_velocity, executing.lateral_velocity,
                    executing.heading_change))
        result = loop.on_touchdown(Touchdown(EgoState(*x), q, q % 2), None)
        command = result.command
        assert command.step_index == q + 1
        assert _guard(command, latched) == [], (q, command, latched)
        assert loop.held_count == 0
        sent[q + 1] = command
        # step q: the robot reaches only 70 % of each commanded speed change, and a
        # lateral velocity 0.12 m/s off the command (more than the envelope's change per
        # step) that alternates with the stance
        v_next = x[2] + 0.7 * (latched[0] - x[2])
        vl_next = latched[1] + 0.12 * (1.0 if q % 2 else -1.0)
        u = (foot_for_velocity(lip, x[2], v_next), latched[2],
             foot_for_velocity(lip, x[4], vl_next))
        x = np.array(lip_step(lip, x, u, math=np))
    assert sent[14].sagittal_velocity > 0.3          # it walked, and sped up within bounds


def test_a_command_outside_the_envelope_is_held_by_the_guards_clamp() -> None:
    values = {'mode': 'decoupled', 'robot': 'envelope'}
    lip = pipeline.step_loop(pipeline.load_planner(values), values).planner.cfg.lip
    assert lip.robot_envelope is not None and lip.robot_envelope.name == ENVELOPE.name
    held, notes = lip.hold_command(0.7, 0.0, 0.0, 0.0, 0.0)
    assert held[0] == pytest.approx(ENVELOPE.velocity_change) and len(notes) == 1
    assert (held, notes) == ENVELOPE.clamp(0.7, 0.0, 0.0, last_sagittal=0.0, last_lateral=0.0)
