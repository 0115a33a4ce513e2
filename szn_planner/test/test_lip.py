"""The step-to-step LIP model against the closed-form continuous solution."""
import math

import casadi as ca
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from szn_planner.lip import LipParams, delta_x, foot_for_velocity, next_velocity, \
    personal_space_generators, step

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
    state, control = (1.0, 2.0, 0.6, math.radians(30)), (0.1, 0.05)
    nxt = step(P, state, control)
    dx = delta_x(P, 0.6, 0.1)
    assert nxt[0] == pytest.approx(1.0 + dx * math.cos(math.radians(30)))
    assert nxt[3] == pytest.approx(math.radians(30) + 0.05)
    s, u = ca.SX.sym('s', 4), ca.SX.sym('u', 2)
    nxt_sym = step(P, ca.vertsplit(s), ca.vertsplit(u), math=ca)
    f = ca.Function('f', [s, u], [ca.vertcat(*nxt_sym)])
    np.testing.assert_allclose(np.asarray(f(state, control)).ravel(), nxt, atol=1e-12)


def test_personal_space_generators_rotate_with_heading() -> None:
    G = np.array(personal_space_generators(0.0))
    np.testing.assert_allclose(G, [[0.3, 0.0], [0.0, 0.2]])
    G = np.array(personal_space_generators(math.pi / 2))
    np.testing.assert_allclose(G, [[0.0, -0.2], [0.3, 0.0]], atol=1e-12)  # a along +y now
