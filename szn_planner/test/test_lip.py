"""The step-to-step LIP model against the closed-form continuous solution."""
import math

import casadi as ca
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from szn_planner.lip import LipParams, clip_step, delta_x, feasible_controls, \
    feasible_rollouts, foot_for_velocity, kinematic_violation, next_velocity, \
    personal_space_generators, rollout, step

P = LipParams(com_height=0.9)


@pytest.mark.parametrize('v, u_f', [(0.5, 0.1), (0.0, -0.05), (1.0, 0.3)])
def test_step_matches_integrating_the_pendulum(v: float, u_f: float) -> None:
    w2 = P.omega ** 2
    # x'' = -(g/H) u_f(t) with u_f(t) = p_foot - x(t) the foot relative to the CoM,
    # u_f(0) = u_f: taking x(0) = 0, x'' = w^2 (x - u_f)
    sol = solve_ivp(lambda t, s: [s[1], w2 * (s[0] - u_f)], (0, P.step_duration), [0.0, v],
                    rtol=1e-11, atol=1e-12)
    assert delta_x(P, v, u_f) == pytest.approx(sol.y[0, -1], abs=1e-8)
    assert next_velocity(P, v, u_f) == pytest.approx(sol.y[1, -1], abs=1e-8)


def test_inverse_foot_placement() -> None:
    u = foot_for_velocity(P, 0.4, 0.7)
    assert next_velocity(P, 0.4, u) == pytest.approx(0.7)


def test_world_frame_step_and_casadi_agree() -> None:
    th = math.radians(30)
    state, control = (1.0, 2.0, 0.6, th, 0.2), (0.1, 0.05, -0.03)
    nxt = step(P, state, control)
    dx, dy = delta_x(P, 0.6, 0.1), delta_x(P, 0.2, -0.03)
    assert nxt[0] == pytest.approx(1.0 + dx * math.cos(th) - dy * math.sin(th))
    assert nxt[1] == pytest.approx(2.0 + dx * math.sin(th) + dy * math.cos(th))
    assert nxt[3] == pytest.approx(th + 0.05)
    assert nxt[4] == pytest.approx(next_velocity(P, 0.2, -0.03))
    s, u = ca.SX.sym('s', 5), ca.SX.sym('u', 3)
    nxt_sym = step(P, ca.vertsplit(s), ca.vertsplit(u), math=ca)
    f = ca.Function('f', [s, u], [ca.vertcat(*nxt_sym)])
    np.testing.assert_allclose(np.asarray(f(state, control)).ravel(), nxt, atol=1e-12)


def test_personal_space_generators_rotate_with_heading() -> None:
    G = np.array(personal_space_generators(0.0))
    np.testing.assert_allclose(G, [[0.3, 0.0], [0.0, 0.2]])
    G = np.array(personal_space_generators(math.pi / 2))
    np.testing.assert_allclose(G, [[0.0, -0.2], [0.3, 0.0]], atol=1e-12)  # a along +y now


def test_displacement_is_the_step_gain_times_the_two_velocities() -> None:
    # the definition StepCommand's velocities rest on: d = k (v_q + v_{q+1}), each axis
    for v, u in [(0.5, 0.1), (-0.1, 0.0), (0.3, -0.2)]:
        assert delta_x(P, v, u) == pytest.approx(P.step_gain * (v + next_velocity(P, v, u)))
    assert LipParams().step_gain == pytest.approx(0.1764, abs=1e-4)   # H 0.95 m, T 0.4 s


SIDE = LipParams(lateral_velocity_bound=0.4, lateral_step_bound=0.12,
                 lateral_velocity_change_bound=0.2, velocity_change_bound=0.2)


def test_clipped_steps_keep_every_bound_and_the_batch_agrees() -> None:
    rng = np.random.default_rng(3)
    U = rng.uniform(-1, 1, (50, 4, 3))
    x0 = np.array([0.0, 0.0, 0.45, 0.3, -0.25])
    Ub, Xb = feasible_rollouts(SIDE, x0, U)
    for c in range(len(U)):
        Uc = feasible_controls(SIDE, U[c], x0[2], x0[4])
        np.testing.assert_allclose(Ub[c], Uc, atol=1e-12)
        np.testing.assert_allclose(Xb[c], rollout(SIDE, x0, Uc), atol=1e-12)
        assert kinematic_violation(SIDE, Xb[c], Ub[c]) <= 1e-9
    assert np.max(np.abs(np.diff(Xb[..., 4], axis=1))) > 0.19     # the bounds were reached


def test_without_side_steps_the_lateral_velocity_goes_to_zero() -> None:
    u = clip_step(P, (0.0, 0.0, 0.3), 0.4, 0.0)
    assert u[2] == 0.0
    x1 = step(P, (0.0, 0.0, 0.4, 0.0, 0.0), u)
    assert x1[1] == 0.0 and x1[4] == 0.0
    assert kinematic_violation(P, np.array([[0, 0, 0.4, 0, 0], x1]), u[None]) <= 1e-12
    assert kinematic_violation(P, np.array([[0, 0, 0.4, 0, 0], [0.1, 0.05, 0.4, 0, 0.3]]),
                               np.array([[0.0, 0.0, -0.1]])) > 0.2
