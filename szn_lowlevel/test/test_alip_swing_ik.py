"""ALIP maths, swing trajectory and leg inverse kinematics."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from szn_lowlevel import alip
from szn_lowlevel.kinematics import RobotModel, rot_z
from szn_lowlevel.swing import swing_point
from szn_description.robot import load_model, standing_joint_positions
from szn_util.stance import LEFT, RIGHT, other

M, H, T = 48.0, 0.95, 0.4


def test_predict_matches_the_integrated_pendulum() -> None:
    lam2 = alip.GRAVITY / H

    def f(_, s):            # x_c' = L / (m H), L' = m g x_c
        return [s[1] / (M * H), M * alip.GRAVITY * s[0]]
    sol = solve_ivp(f, (0, 0.3), [0.05, 10.0], rtol=1e-10, atol=1e-12)
    x, L = alip.predict(0.05, 10.0, 0.3, M, H)
    assert x == pytest.approx(sol.y[0, -1], rel=1e-6)
    assert L == pytest.approx(sol.y[1, -1], rel=1e-6)
    assert lam2 == pytest.approx(alip.lam(H) ** 2)


def test_placement_reaches_the_desired_momentum_one_step_later() -> None:
    L_td, L_des = 30.0, M * H * 0.6
    x0 = alip.placement(L_td, L_des, T, M, H)
    _, L_end = alip.predict(x0, L_td, T, M, H)
    assert L_end == pytest.approx(L_des)


def test_lateral_momentum_gives_a_periodic_gait_of_width_w() -> None:
    W = 0.4
    # left stance: CoM W/2 to the right of the foot, moving left with the periodic momentum
    L0 = -alip.lateral_momentum(W, T, M, H, stance=RIGHT)   # = + at a right stance end
    L_end_target = alip.lateral_momentum(W, T, M, H, stance=LEFT)
    x_end, L_end = alip.predict(-W / 2, -L_end_target, T, M, H)
    assert L_end == pytest.approx(L_end_target)
    assert x_end == pytest.approx(-W / 2)
    assert L0 == pytest.approx(L_end_target)


def test_to_heading_signs_momentum_as_m_h_v() -> None:
    # a point mass at height H moving +x, seen in a frame turned by 90 degrees: lateral -v
    L = alip.contact_momentum(np.zeros(3), [0, 0, H], [1.0, 0, 0], np.zeros(3), M)
    x_h, L_h = alip.to_heading(math.pi / 2, [0.1, 0.0], L)
    assert L_h == pytest.approx([0.0, -M * H])
    assert x_h == pytest.approx([0.0, -0.1])


def test_swing_trajectory_ends_and_apex() -> None:
    start, target = np.array([0.0, -0.2, 0.0]), np.array([0.3, -0.2, 0.0])
    p0, v0 = swing_point(0.0, start, target, 0.1)
    p1, v1 = swing_point(1.0, start, target, 0.1, land_depth=0.0)
    pm, _ = swing_point(0.5, start, target, 0.1, land_depth=0.0)
    np.testing.assert_allclose(p0, start, atol=1e-12)
    np.testing.assert_allclose(p1, target, atol=1e-12)
    np.testing.assert_allclose(v0, 0.0, atol=1e-12)          # lifts and lands softly
    np.testing.assert_allclose(v1, 0.0, atol=1e-12)
    assert pm[2] == pytest.approx(0.1)
    # the analytic derivative agrees with a finite difference
    a, _ = swing_point(0.3, start, target, 0.1)
    b, _ = swing_point(0.3 + 1e-6, start, target, 0.1)
    _, d = swing_point(0.3, start, target, 0.1)
    np.testing.assert_allclose((b - a) / 1e-6, d, atol=1e-4)


def test_leg_ik_recovers_a_reachable_foot_pose() -> None:
    import mujoco
    mj = load_model()
    data = mujoco.MjData(mj)
    rng = np.random.default_rng(0)
    q_true = standing_joint_positions() + rng.uniform(-0.2, 0.2, 12)
    data.qpos[:7] = (0, 0, 0, 1, 0, 0, 0)
    data.qpos[7:] = q_true
    mujoco.mj_kinematics(mj, data)
    model = RobotModel()
    for side, name in enumerate(('left_foot', 'right_foot')):
        p = data.site(name).xpos.copy()
        R = data.site(name).xmat.reshape(3, 3).copy()
        q, dq, res = model.leg_ik(side, p, R, standing_joint_positions()[6 * side:6 * side + 6],
                                  np.array([0.1, 0, 0]), np.zeros(3), iterations=15)
        assert res < 1e-6
        np.testing.assert_allclose(q, q_true[6 * side:6 * side + 6], atol=1e-5)
        assert np.all(np.isfinite(dq))
    assert rot_z(0.3) @ np.array([1, 0, 0]) == pytest.approx([math.cos(0.3), math.sin(0.3), 0])


def test_drift_spacing_matches_a_lip_walk_with_sway_and_drift() -> None:
    """Step a lateral LIP (unit mass) with the controller's placement rule, sway of W plus
    a ramped drift, and compare each new foot spacing with W +- drift_spacing."""
    W = 0.4
    vl = [0.0, 0.15, 0.3, 0.3, 0.3, -0.1, -0.1, -0.1]      # beyond the sway, per touchdown
    # step 0: left stance, its foot placed (with the sway's momentum at its start) for vl[1]
    stance, com = LEFT, 0.0
    L = alip.lateral_momentum(W, T, 1.0, H, stance=RIGHT) + H * vl[0]
    foot = com - alip.placement(L, alip.lateral_momentum(W, T, 1.0, H, stance=LEFT)
                                + H * vl[1], T, 1.0, H)
    for q in range(len(vl) - 2):
        # the swing foot lands at the end of step q; placed for vl[q + 2] one step later
        x_end, L_end = alip.predict(com - foot, L, T, 1.0, H)
        L_next = alip.lateral_momentum(W, T, 1.0, H, stance=other(stance)) + H * vl[q + 2]
        com = foot + x_end
        new_foot = com - alip.placement(L_end, L_next, T, 1.0, H)
        drift = alip.drift_spacing(vl[q], vl[q + 1], vl[q + 2], T, H)
        # the foot that lands is the right one after a left stance: W to the right
        expected = -W + drift if stance == LEFT else W + drift
        assert new_foot - foot == pytest.approx(expected, abs=1e-9)
        # and the touchdown velocity beyond the sway is the commanded one
        v_sway = alip.sway_velocity(W, T, H, stance=stance)
        assert L_end / H - v_sway == pytest.approx(vl[q + 1], abs=1e-9)
        foot, L, stance = new_foot, L_end, other(stance)
    k = alip.step_gain(T, H)
    assert alip.drift_spacing(0.3, 0.3, 0.3, T, H) == pytest.approx(2 * k * 0.3)
    assert k == pytest.approx(0.176, abs=1e-3)


def _turning_lip_spacings(v: float, dtheta: float, steps: int, W: float = 0.4):
    """Walk a 2-D LIP (unit mass) at ``v`` with the controller's placement rule in each
    step's heading frame, turning ``dtheta`` per step; returns per landing foot its side,
    and the spacing across the two feet's mean yaw (the walk test's ``step_width``)."""
    from szn_lowlevel.controller import step_width
    theta, stance = 0.0, LEFT
    foot = np.zeros(2)
    sway_l = alip.sway_velocity(W, T, H, stance=RIGHT)       # the step before ended right
    com = foot + np.array([-alip.foot_offset(v, v, T, H), -W / 2])
    vel = np.array([v, sway_l])
    out = []
    for _ in range(steps):
        R = alip.heading_frame(theta)
        x_end, L_end = alip.predict(R.T @ (com - foot), H * (R.T @ vel), T, 1.0, H)
        com, vel = foot + R @ x_end, R @ (L_end / H)
        # the heading turns at the touchdown; the landing foot is placed in the new frame
        # from the momentum there, for v and the sway one step later (its own placement)
        landing = other(stance)
        R_new = alip.heading_frame(theta + dtheta)
        L_new = H * (R_new.T @ vel)
        L_des = np.array([H * v, alip.lateral_momentum(W, T, 1.0, H, stance=landing)])
        new_foot = com - R_new @ alip.placement(L_new, L_des, T, 1.0, H)
        out.append((landing, step_width(foot, theta, new_foot, theta + dtheta)))
        foot, theta, stance = new_foot, theta + dtheta, landing
    return out


@pytest.mark.parametrize('v,dtheta', [(0.7, -0.26), (0.7, 0.26), (0.4, 0.2), (0.8, 0.26)])
def test_turned_drift_spacing_explains_the_spacing_of_a_turn(v: float, dtheta: float) -> None:
    """A steady turn alternates the spacing by itself: the forward velocity's component
    across each new heading (``turned_start``) is a drift of every foot outward. The
    drift spacing of the turned start velocities is a turning LIP's alternation of the
    spacing (wide after one foot, narrow after the other) to within 10 %; what is left is
    a common narrowing of a few millimetres, the one offset the width integrator learns."""
    start = alip.turned_start(0.0, v, dtheta)
    assert start == pytest.approx(-v * math.sin(dtheta))
    drift = alip.drift_spacing(start, 0.0, 0.0, T, H, vl_landing=start)
    assert abs(drift) == pytest.approx(alip.step_gain(T, H) * v * abs(math.sin(dtheta)),
                                       rel=0.01)
    walk = _turning_lip_spacings(v, dtheta, 12)[6:]
    left = np.mean([w for side, w in walk if side == LEFT])
    right = np.mean([w for side, w in walk if side == RIGHT])
    assert 0.5 * (left - right) == pytest.approx(drift, rel=0.1)
    assert abs(0.5 * (left + right) - 0.4) < 0.01
    # straight, the turned start is the plain drift spacing
    assert alip.drift_spacing(0.1, 0.2, 0.3, T, H, vl_landing=0.2) == pytest.approx(
        alip.drift_spacing(0.1, 0.2, 0.3, T, H))
