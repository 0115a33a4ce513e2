"""The planner plans inside the very bounds the low level's guard enforces: the shipped
envelope, its clamp (``RobotEnvelope.clamp``) and its reference, the command latched for
the step before (not the velocity the robot reached)."""
import dataclasses

import numpy as np
import pytest

from szn_description.robot_envelope import resolve
from szn_planner import pipeline
from szn_planner.lip import (FirstStepWindow, LipParams, clip_step, feasible_rollouts,
                             foot_for_velocity, kinematic_violation, next_velocity,
                             next_velocity_range, rollout, step as lip_step)
from szn_planner.mpc.braking import brake
from szn_planner.mpc.config import MpcConfig
from szn_planner.mpc.planner import StepPlanner
from szn_planner.mpc.scene import EgoState, Pedestrians
from szn_planner.step_loop import Touchdown

ENVELOPE = resolve('envelope')


def _guard(command, latched) -> list[str]:
    """What the lowlevel_controller's guard would clamp of ``command`` while ``latched``
    (v, vl, dtheta) is the current step's command."""
    _, notes = ENVELOPE.clamp(command.sagittal_velocity, command.heading_change,
                              command.lateral_velocity, last_sagittal=latched[0],
                              last_lateral=latched[1],
                              last_heading=latched[2] if len(latched) > 2 else None)
    return notes


@pytest.mark.parametrize('mode', ['decoupled', 'dcbf'])
def test_a_lagging_robots_commands_never_trigger_the_guard(mode) -> None:
    # a wall-time budget the solves never reach: on a loaded machine a timed-out solve's
    # stop step would end the walk this test needs (the guard's property holds either way)
    values = {'mode': mode, 'robot': 'envelope', 'time_budget': 10.0}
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
        # inside the guard's bounds against the latched command: nothing for it to clamp
        assert _guard(command, latched) == [], (q, command, latched)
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


SLOW = dataclasses.replace(
    ENVELOPE, name='slow', sagittal_velocity=(-0.3, 0.7), velocity_change=0.4,
    lateral_velocity=0.28, lateral_step=0.1, lateral_slow_speed=0.4,
    lateral_slow_velocity=0.71, lateral_slow_step=0.25, lateral_velocity_change=0.3)


def test_the_planners_side_step_bound_falls_with_speed_as_the_guards() -> None:
    lip = LipParams.from_envelope(SLOW)
    v = np.linspace(-0.3, 0.7, 41)
    np.testing.assert_allclose(lip.lateral_velocity_limit(v, np),
                               [SLOW.lateral_bounds(x)[0] for x in v])
    assert lip.lateral_velocity_limit(0.55) == pytest.approx(SLOW.lateral_bounds(0.55)[0])
    # whatever is asked, a clipped step ends inside what the guard lets through
    rng = np.random.default_rng(3)
    for _ in range(300):
        v0, vl0 = rng.uniform(-0.3, 0.7), rng.uniform(-0.7, 0.7) * 0.5
        u = clip_step(lip, (rng.uniform(-0.3, 0.5), 0.0, rng.uniform(-0.5, 0.5)), v0, vl0)
        v1, vl1 = next_velocity(lip, v0, u[0]), next_velocity(lip, vl0, u[2])
        _, notes = SLOW.clamp(v1, 0.0, vl1, last_sagittal=v0, last_lateral=vl0)
        assert notes == [], (v0, vl0, v1, vl1, notes)
    # a plan that side-steps 0.25 m at its top speed is a violation
    X = np.array([[0, 0, 0.7, 0, 0.0], [0, 0, 0.7, 0, 0.5]])
    U = np.array([[foot_for_velocity(lip, 0.7, 0.7), 0.0, foot_for_velocity(lip, 0.0, 0.5)]])
    assert kinematic_violation(lip, X, U) == pytest.approx(0.5 - 0.28)


def test_the_sqp_plans_wide_side_steps_only_when_slow() -> None:
    lip = LipParams.from_envelope(SLOW)
    planner = StepPlanner(MpcConfig(mode='dcbf', lip=lip, time_budget=10.0))
    # a goal to the left: standing, it side-steps wider than the box allows at speed
    plan = planner.solve(EgoState(0.0, 0.0, 0.0, 0.0, 0.0), np.array([0.0, 3.0]),
                         Pedestrians.empty(), 0.3)
    assert kinematic_violation(lip, plan.states, plan.controls) < 1e-6
    assert np.abs(plan.states[1:, 4]).max() > SLOW.lateral_velocity + 0.05
    # at the top speed, the same goal: the side step stays within the bound at each speed
    planner.reset()
    plan = planner.solve(EgoState(0.0, 0.0, 0.7, 0.0, 0.0), np.array([0.5, 3.0]),
                         Pedestrians.empty(), 0.3)
    v, vl = plan.states[1:, 2], plan.states[1:, 4]
    assert np.all(np.abs(vl) <= lip.lateral_velocity_limit(v, np) + 1e-6), (v, vl)
    assert kinematic_violation(lip, plan.states, plan.controls) < 1e-6


def test_the_first_step_window_follows_the_guards_reference() -> None:
    # an envelope of 0.2 m/s per step, so that a robot can lag by more than two changes
    # within the speed bounds (the shipped one changes by 0.4 m/s per step)
    envelope = dataclasses.replace(ENVELOPE, velocity_change=0.2)
    lip = LipParams.from_envelope(envelope)
    dv = envelope.velocity_change
    window = FirstStepWindow.after(lip, 0.5, 0.0)
    # overlapping: the robot lags (0.35 m/s reached, 0.5 commanded): both bounds hold
    lo, hi = next_velocity_range(0.35, lip.v_bounds, dv, window.sagittal)
    assert (lo, hi) == pytest.approx((0.5 - dv, 0.35 + dv))
    # apart (lagging by more than two changes): the window's nearest end, what the
    # guard would hold the command to
    assert next_velocity_range(0.0, lip.v_bounds, dv, window.sagittal) == \
        pytest.approx((0.5 - dv, 0.5 - dv))
    # a robot within two changes of its command: every clipped first step ends where
    # the guard lets it through unchanged (farther apart, the step-length bounds may
    # keep the robot from the window; the guard then holds the command)
    rng = np.random.default_rng(7)
    for _ in range(300):
        vref = rng.uniform(*lip.v_bounds)
        v0 = min(max(vref + rng.uniform(-2.0, 2.0) * dv, lip.v_bounds[0]), lip.v_bounds[1])
        # side steps well inside the lateral bounds (at the bound the step-length bound
        # and the velocity bound of this envelope do not both hold)
        vb = 0.5 * envelope.lateral_velocity
        vlref = rng.uniform(-vb, vb)
        vl0 = min(max(vlref + rng.uniform(-2.0, 2.0) * envelope.lateral_velocity_change,
                      -vb), vb)
        w = FirstStepWindow.after(lip, vref, vlref)
        u = clip_step(lip, (rng.uniform(-0.3, 0.5), 0.0, rng.uniform(-0.3, 0.3)), v0, vl0, w)
        v1, vl1 = next_velocity(lip, v0, u[0]), next_velocity(lip, vl0, u[2])
        _, notes = envelope.clamp(v1, 0.0, vl1, last_sagittal=vref, last_lateral=vlref)
        assert notes == [], (v0, vref, v1, vl0, vlref, vl1, notes)
    # the batch rollout agrees with the single step
    U, X = feasible_rollouts(lip, np.array([0, 0, 0.35, 0, 0]),
                             np.array([[[foot_for_velocity(lip, 0.35, 0.0), 0, 0]] * 3]),
                             window)
    assert X[0, 1, 2] == pytest.approx(0.5 - dv)          # no faster stop than the guard's
    assert kinematic_violation(lip, X[0], U[0], window) < 1e-9
    assert kinematic_violation(lip, X[0], U[0]) < 1e-9     # and inside the state's bound
    # a plan that brakes harder than the window is a violation only with the window
    U2 = np.array([[foot_for_velocity(lip, 0.35, 0.35 - dv), 0.0, 0.0]])     # one step
    X2 = rollout(lip, X[0, 0], U2)
    assert kinematic_violation(lip, X2, U2) < 1e-9
    assert kinematic_violation(lip, X2, U2, window) == pytest.approx(0.5 - dv - (0.35 - dv))


def test_a_step_without_a_command_is_latched_as_the_guards_step_in_place() -> None:
    values = {'mode': 'decoupled', 'robot': 'envelope'}
    loop = pipeline.step_loop(pipeline.load_planner(values), values)
    loop.set_goal((8.0, 0.0))
    for q in range(6):                       # speeds up to 0.6 m/s or more
        loop.on_touchdown(Touchdown(EgoState(0.4 * q, 0.0, 0.2 * q, 0.0, 0.0), q, q % 2),
                          None)
    last = loop.last_command
    dv = ENVELOPE.velocity_change
    assert last.sagittal_velocity > 0.6 and dv < last.sagittal_velocity
    # one and two touchdowns later without an answer in between: the low level stepped in
    # place from the last command, each step a stop held to the envelope
    held = loop._in_place(last.step_index + 1, 0)
    # (the foot bound, rounded in the file, may hold the stop a few micrometres per second
    # short of the speed-change bound)
    assert held.sagittal_velocity == pytest.approx(last.sagittal_velocity - dv, abs=1e-4)
    held = loop._in_place(last.step_index + 2, 0)
    assert held.sagittal_velocity == pytest.approx(max(last.sagittal_velocity - 2 * dv, 0.0),
                                                   abs=1e-4)


def test_the_side_step_stops_as_fast_as_the_guard_lets_it_and_reverses_no_faster() -> None:
    envelope = dataclasses.replace(ENVELOPE, lateral_velocity_change=0.1,
                                   lateral_stop_change=0.3)
    lip = LipParams.from_envelope(envelope)
    vl0 = envelope.lateral_slow_velocity
    # the braking branch: from the slow side step at rest in two steps, each a command
    # the guard passes against the one before (the change bound alone takes five)
    b = brake(lip, [0.0], [vl0])
    assert b.steps[0] == 2
    vls = b.velocities[0, :3, 1]
    assert vls == pytest.approx([vl0, vl0 - 0.3, 0.0])
    for prev, nxt in zip(vls[:-1], vls[1:]):
        assert envelope.clamp(0.0, 0.0, nxt, last_sagittal=0.0, last_lateral=prev)[1] == []
    X = rollout(lip, np.array([0.0, 0.0, 0.0, 0.0, vl0]), b.controls[0, :2])
    assert kinematic_violation(lip, X, b.controls[0, :2]) < 1e-9
    slower = dataclasses.replace(lip, lateral_stop_change_bound=0.0)
    assert brake(slower, [0.0], [vl0]).steps[0] == 5
    # after a latched side step the first step may stop as fast, not reverse faster
    window = FirstStepWindow.after(lip, 0.0, vl0)
    assert window.lateral == pytest.approx((vl0 - 0.3, vl0 + 0.1))
    u = clip_step(lip, (0.0, 0.0, foot_for_velocity(lip, 0.2, -0.3)), 0.0, 0.2)
    assert next_velocity(lip, 0.2, u[2]) == pytest.approx(0.0)
    U = np.array([[0.0, 0.0, foot_for_velocity(lip, 0.2, -0.1)]])
    X = rollout(lip, np.array([0.0, 0.0, 0.0, 0.0, 0.2]), U)
    assert kinematic_violation(lip, X, U) == pytest.approx(0.1)
    assert kinematic_violation(slower, X, U) == pytest.approx(0.2)      # 0.3 against 0.1


@pytest.mark.parametrize('mode', ['decoupled', 'dcbf'])
def test_a_turn_reverses_through_a_straight_step_never_in_one(mode) -> None:
    """The shipped envelope's heading_change_change (0.26 rad, its turn bound): a plan
    after a latched left turn that wants the goal behind it on the right turns right
    only once it has passed through a straight step, every step of it inside the
    bound, and the guard passes its first step as it is."""
    assert ENVELOPE.heading_change_change == pytest.approx(ENVELOPE.heading_change)
    values = {'mode': mode, 'robot': 'envelope', 'time_budget': 10.0}
    planner = pipeline.load_planner(values)
    lip: LipParams = planner.cfg.lip
    d = lip.turn_change_bound
    assert lip.turns_bounded and d == pytest.approx(0.26)
    left = lip.heading_change_bound
    window = FirstStepWindow.after(lip, 0.7, 0.0, left)
    ego = EgoState(0.0, 0.0, 0.7, 0.0, 0.0)
    plan = planner.solve(ego, (-1.0, -3.0), Pedestrians.empty(), window=window)
    turns = plan.controls[:, 1]
    assert turns[0] >= left - d - 1e-6 and turns[0] < left - 0.05      # toward the goal
    assert np.all(np.abs(np.diff(turns)) <= d + 1e-6), turns
    assert turns.min() < -0.1                   # and it does turn right, later
    assert ENVELOPE.clamp(plan.next_velocity, plan.heading_change,
                          plan.next_lateral_velocity, last_sagittal=0.7, last_lateral=0.0,
                          last_heading=left)[1] == []
    # a one-step reversal is refused by every holder of the bound
    U = np.array([[foot_for_velocity(lip, 0.7, 0.7), -left, 0.0]])
    X = rollout(lip, ego.as_array(), U)
    assert kinematic_violation(lip, X, U, window) == pytest.approx(2 * left - d)
    assert kinematic_violation(lip, X, U) < 1e-9           # no latched turn: none known
    assert clip_step(lip, U[0], 0.7, 0.0, window)[1] == pytest.approx(left - d)
    assert clip_step(lip, U[0], 0.7, 0.0, last_turn=-left)[1] == pytest.approx(-left)
    U2, _ = feasible_rollouts(lip, ego.as_array(), np.array([[U[0], U[0]]]), window)
    assert U2[0, :, 1] == pytest.approx([left - d, -left])
    (_, dtheta, _), notes = ENVELOPE.clamp(0.7, -left, 0.0, last_sagittal=0.7,
                                           last_lateral=0.0, last_heading=left)
    assert dtheta == pytest.approx(left - d) and notes == ['dtheta change -0.260 -> 0.000']
