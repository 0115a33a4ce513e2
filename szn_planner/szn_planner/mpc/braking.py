"""The braking branch of every plan (contingency MPC, passive safety).

The plan and a stopping sequence share the first step: from x_1, the state the first step
ends in, the branch brakes as hard as the robot's bounds allow (the envelope's speed
change per step, both axes, no turning) until the robot is at rest. The branch must keep
the robot's safety disc (``safety_distance``) outside every pedestrian's non-reactive set
(:mod:`szn_planner.nonreactive`: where a person goes who ignores the robot) at the end
and the middle of every step, the first included, up to and including the touchdown at
which the robot comes to rest, wherever the robot moves faster than
``braking_fault_speed`` toward that set (``braking_intrusion``: toward its nearest
point, or toward any point of it within the safety distance, where the person may be
as well); a person who walks into the robot after that walks into a robot at rest, one
who walks into it while it moves away is not an intrusion the robot moved into. With
``braking`` on (the default), :class:`BrakingRows` is the hard condition on the first
step (one hard slack per plan), the same in every planner mode, and the independent check
evaluates it like every other set; off, the branch is computed all the same. Every
StepCommand carries it (``braking_*``): the low level walks it when the next command is
late (``szn_lowlevel.step_schedule``).

The branch is a function of x_1 alone: its CoM positions are p_1 + R(theta_1) s_j, with
s_j the displacement after j braking steps, a function of (v_1, vl_1) on each axis. The
rows are linearised in x_1 (exactly in position and heading, by a forward difference in
the two velocities).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..lip import axis_range, delta_x, foot_for_velocity, LipParams, next_velocity, NX
from ..nonreactive import NonReactiveSets
from .config import MpcConfig
from .layout import ProblemLayout, SlackGroup

REST_SPEED = 1e-6            # |v|, |vl| below this at a touchdown: at rest [m/s]
MAX_BRAKING_STEPS = 12       # a branch that has not stopped by then is judged as it is
FD_VELOCITY = 1e-6           # forward-difference step of the branch in v_1, vl_1 [m/s]


@dataclass
class Braking:
    """Braking from a batch of touchdown velocities: every step as hard as the bounds
    allow on both axes, no turning, until at rest (then standing still)."""

    controls: np.ndarray       # (C, MAX_BRAKING_STEPS, 3) (u_f, 0, u_l); 0 once at rest
    velocities: np.ndarray     # (C, MAX_BRAKING_STEPS + 1, 2) (v, vl) at the touchdowns
    offsets: np.ndarray        # (C, MAX_BRAKING_STEPS + 1, 2) heading-frame CoM [m]
    steps: np.ndarray          # (C,) braking steps until at rest


SCALAR_BATCH = 4              # batches up to this size are braked in plain floats


def _brake_axis(lip: LipParams, v: float, lateral: bool) -> list[tuple[float, float, float]]:
    """(foot, displacement, velocity after) of each braking step of one axis from
    velocity v, in plain floats, until at rest."""
    out = []
    while abs(v) >= REST_SPEED and len(out) < MAX_BRAKING_STEPS:
        lo, hi = axis_range(lip, v, lateral)
        u = min(max(foot_for_velocity(lip, v, 0.0), lo), hi)
        out.append((u, delta_x(lip, v, u), next_velocity(lip, v, u)))
        v = out[-1][2]
    return out


def _brake_floats(lip: LipParams, v: float, vl: float, out: Braking, i: int,
                  memo: dict) -> None:
    """Row ``i`` of ``out``: :func:`brake` in plain floats, axis by axis (the SQP brakes
    one plan and its two velocity variants, which share an axis each, at every
    evaluation: numpy's per-call cost would dominate)."""
    axes = []
    for j, (speed, lateral) in enumerate(((v, False), (vl, True))):
        key = (speed, lateral)
        if key not in memo:
            memo[key] = _brake_axis(lip, speed, lateral)
        axes.append(memo[key])
    steps = max(len(axes[0]), len(axes[1]))
    for j, (speed, rows) in enumerate(zip((v, vl), axes)):
        x = 0.0
        for k, (u, dx, speed) in enumerate(rows):
            x += dx
            out.controls[i, k, 2 * j] = u
            out.velocities[i, k + 1, j], out.offsets[i, k + 1, j] = speed, x
        out.velocities[i, len(rows) + 1:, j], out.offsets[i, len(rows) + 1:, j] = speed, x
    out.steps[i] = steps


def brake(lip: LipParams, v, vl) -> Braking:
    """:class:`Braking` from velocities ``v``, ``vl`` (C,) [m/s]: per step the foot that
    stops each axis, clipped into the bounds (:func:`szn_planner.lip.control_ranges`),
    vectorised over large batches (the evasive fallback brakes every candidate)."""
    v = np.array(v, dtype=np.float64).reshape(-1)
    vl = np.array(vl, dtype=np.float64).reshape(-1)
    C, M = len(v), MAX_BRAKING_STEPS
    out = Braking(np.zeros((C, M, 3)), np.zeros((C, M + 1, 2)), np.zeros((C, M + 1, 2)),
                  np.zeros(C, np.int64))
    out.velocities[:, 0, 0], out.velocities[:, 0, 1] = v, vl
    if C <= SCALAR_BATCH:
        memo: dict = {}
        for i in range(C):
            _brake_floats(lip, float(v[i]), float(vl[i]), out, i, memo)
        return out
    U, vel, off, steps = out.controls, out.velocities, out.offsets, out.steps
    for j in range(M):
        moving = (np.abs(v) >= REST_SPEED) | (np.abs(vl) >= REST_SPEED)
        if not moving.any():
            vel[:, j + 1:], off[:, j + 1:] = vel[:, j:j + 1], off[:, j:j + 1]
            break
        steps += moving
        (f_lo, f_hi), (l_lo, l_hi) = axis_range(lip, v, False, np), axis_range(lip, vl, True, np)
        u_f = np.minimum(np.maximum(foot_for_velocity(lip, v, 0.0), f_lo), f_hi)
        u_l = np.minimum(np.maximum(foot_for_velocity(lip, vl, 0.0), l_lo), l_hi)
        u_f, u_l = np.where(moving, u_f, 0.0), np.where(moving, u_l, 0.0)
        U[:, j, 0], U[:, j, 2] = u_f, u_l
        dx = np.where(moving, delta_x(lip, v, u_f), 0.0)
        dy = np.where(moving, delta_x(lip, vl, u_l), 0.0)
        v = np.where(moving, next_velocity(lip, v, u_f), v)
        vl = np.where(moving, next_velocity(lip, vl, u_l), vl)
        vel[:, j + 1, 0], vel[:, j + 1, 1] = v, vl
        off[:, j + 1] = off[:, j] + np.stack([dx, dy], 1)
    return out


def braking_controls(lip: LipParams, v: float, vl: float) -> np.ndarray:
    """The braking steps (M, 3) from one touchdown at velocities (v, vl) until at rest
    (M = 0 when already at rest)."""
    b = brake(lip, [v], [vl])
    return b.controls[0, :int(b.steps[0])]


@dataclass
class Branch:
    """The checked points of a braking branch: CoM positions (P, 2) at times (P,) [s]
    after the plan starts, the average velocity (P, 2) of the step each lies on, and the
    positions' derivative (P, 2, NX) with respect to x_1."""

    points: np.ndarray
    times: np.ndarray
    velocities: np.ndarray
    jacobian: np.ndarray
    steps: int                  # braking steps after the first step


def _points(T: float, x0: np.ndarray, touch: np.ndarray):
    """Middle and end points (C, 2 (M + 1), 2) of the steps x0 -> touch[:, 0] -> ...
    (C, M + 1, 2), their steps' average velocities and their times (2 (M + 1),)."""
    C, n = touch.shape[:2]
    starts = np.concatenate([np.broadcast_to(x0[:2], (C, 1, 2)), touch[:, :-1]], 1)
    points = np.stack([0.5 * (starts + touch), touch], 2).reshape(C, -1, 2)
    vel = np.repeat((touch - starts) / T, 2, axis=1)
    times = T * (np.arange(n)[:, None] + np.array([0.5, 1.0])).reshape(-1)
    return points, vel, times


def branch_points(lip: LipParams, x0: np.ndarray, x1: np.ndarray) -> Branch:
    """The points the braking branch of a plan from x0 through x1 is checked at: the
    middle and the end of the first step, then of every braking step, up to the
    touchdown at rest."""
    T, h = lip.step_duration, FD_VELOCITY
    v1, th1, vl1 = float(x1[2]), float(x1[3]), float(x1[4])
    b = brake(lip, [v1, v1 + h, v1], [vl1, vl1, vl1 + h])
    M = int(b.steps[0])
    s = b.offsets[0, :M + 1]                                     # (M + 1, 2)
    ds_v = (b.offsets[1, :M + 1, 0] - s[:, 0]) / h
    ds_vl = (b.offsets[2, :M + 1, 1] - s[:, 1]) / h
    c, sn = math.cos(th1), math.sin(th1)
    R = np.array([[c, -sn], [sn, c]])
    dR = np.array([[-sn, -c], [c, -sn]])
    touch = x1[:2] + s @ R.T                                    # (M + 1, 2)
    J = np.zeros((M + 1, 2, NX))
    J[:, :, 0], J[:, :, 1] = (1.0, 0.0), (0.0, 1.0)
    J[:, :, 3] = s @ dR.T
    J[:, :, 2] = ds_v[:, None] * R[:, 0]
    J[:, :, 4] = ds_vl[:, None] * R[:, 1]
    # the first step's start is x0, fixed: its middle moves with x_1 at half the rate
    J_starts = np.concatenate([np.zeros((1, 2, NX)), J[:-1]])
    jac = np.stack([0.5 * (J_starts + J), J], 1).reshape(-1, 2, NX)
    points, vel, times = _points(T, x0, touch[None])
    return Branch(points[0], times, vel[0], jac, M)


def branch_clearance(cfg: MpcConfig, nonreactive: NonReactiveSets, peds, points,
                     velocities, times) -> tuple[np.ndarray, np.ndarray]:
    """Clearance (..., K, P) of branch points (..., P, 2) from each pedestrian's
    non-reactive disc grown by the safety distance [m], > 0 clear, +inf where the robot
    does not move faster than ``braking_fault_speed`` toward the disc (no intrusion the
    robot moves into): with ``braking_intrusion`` 'nearest', toward its nearest point
    (the bearing of its center); 'any', toward any point of it within the safety
    distance d (that bearing widened by the half-angle of the lens the disc and the d-disc
    share, seen from the point: the tangent's where the tangent points are within d,
    else the circles' crossing's); and the unit vectors (..., K, P, 2) from the centers
    to the points."""
    K, P = len(peds), len(times)
    lead = points.shape[:-2]
    if not K or not P:
        return np.full(lead + (K, P), np.inf), np.zeros(lead + (K, P, 2))
    centers, radii = nonreactive.discs(peds.history, times, peds.lead)   # (K, P, 2)
    rel = points[..., None, :, :] - centers                          # (..., K, P, 2)
    dist = np.linalg.norm(rel, axis=-1)
    unit = rel / np.maximum(dist, 1e-9)[..., None]
    toward = -np.einsum('...kpj,...pj->...kp', unit, velocities)    # to the nearest point
    d = cfg.safety_distance
    if cfg.braking_intrusion == 'any':
        # the disc's points within d of the robot seen from it: a lens, as wide as the
        # tangents where they touch the disc within d, else as the two circles' crossing
        speed = np.linalg.norm(velocities, axis=-1)[..., None, :]      # (..., 1, P)
        bearing = np.arccos(np.clip(toward / np.maximum(speed, 1e-12), -1.0, 1.0))
        D = np.maximum(dist, 1e-9)
        tangent = np.arcsin(np.clip(radii / D, 0.0, 1.0))
        crossing = np.arccos(np.clip((D * D + d * d - radii * radii) /
                                     (2 * D * max(d, 1e-9)), -1.0, 1.0))
        half = np.where(dist <= radii, np.pi,
                        np.where(D * D - radii * radii <= d * d, tangent, crossing))
        toward = speed * np.cos(np.maximum(bearing - half, 0.0))
    clear = dist - (radii + d)
    return np.where(toward > cfg.braking_fault_speed, clear, np.inf), unit


class BrakingRows:
    """The braking branch outside every non-reactive set (module docstring): rows
    n' J dx_1 + s >= -clearance for the (pedestrian, point) pairs near binding, one
    hard slack for the whole plan."""

    def __init__(self, cfg: MpcConfig) -> None:
        self.cfg = cfg
        self.nonreactive = cfg.nonreactive
        self.slack_group = SlackGroup.priced(cfg, [True], per_step=False)

    def label(self, i: int) -> str:
        return 'braking branch inside a non-reactive set'

    def clearance(self, ctx, X) -> tuple[np.ndarray, np.ndarray, Branch]:
        """(K, P) clearance of the plan's branch, the unit vectors and the branch."""
        b = branch_points(self.cfg.lip, ctx.x0, X[1])
        clear, unit = branch_clearance(self.cfg, self.nonreactive, ctx.peds, b.points,
                                       b.velocities, b.times)
        return clear, unit, b

    def problem(self, ctx, X, i: int, amount: float) -> str:
        clear, _, branch = self.clearance(ctx, X)
        k, p = np.unravel_index(int(np.argmin(clear)), clear.shape)
        return (f'the braking branch enters pedestrian {int(ctx.peds.ids[k])}\'s '
                f'non-reactive set by {amount:.3g} m at t = {branch.times[p]:.1f} s')

    def evaluate(self, ctx, L: ProblemLayout, X, jacobian: bool, blocks: list,
                 violation: np.ndarray) -> None:
        if not self.cfg.braking or not len(ctx.peds):
            return
        clear, unit, branch = self.clearance(ctx, X)
        if not clear.size:
            return
        own = violation[L.slacks(self.slack_group)]
        own[0] = max(own[0], float(-clear.min()), 0.0)
        if not jacobian:
            return
        near = clear < self.cfg.row_activity_margin + 2 * self.cfg.max_step_length
        k_idx, p_idx = np.nonzero(near)
        if not len(k_idx):
            return
        grad = np.einsum('nj,njx->nx', unit[k_idx, p_idx], branch.jacobian[p_idx])
        A = np.zeros((len(k_idx), L.n_z))
        A[:, L.ix(1, 0):L.ix(1, 0) + NX] = -grad
        A[:, L.slack(self.slack_group, 0)] = -1.0
        blocks.append((A, np.full(len(k_idx), -np.inf), clear[k_idx, p_idx]))


def branch_violation(cfg: MpcConfig, peds, x0: np.ndarray, X1: np.ndarray) -> np.ndarray:
    """How far (C,) the braking branches of first steps ending in X1 (C, NX) enter a
    non-reactive set [m] (0: clear): :func:`branch_points` and :func:`branch_clearance`
    for a batch of candidates (the evasive fallback's), without the derivative."""
    C = len(X1)
    if not cfg.braking or not len(peds) or not C:
        return np.zeros(C)
    b = brake(cfg.lip, X1[:, 2], X1[:, 4])
    c, sn = np.cos(X1[:, 3])[:, None], np.sin(X1[:, 3])[:, None]
    off = b.offsets                                              # (C, M + 1, 2)
    touch = X1[:, None, :2] + np.stack([c * off[..., 0] - sn * off[..., 1],
                                        sn * off[..., 0] + c * off[..., 1]], -1)
    points, vel, times = _points(cfg.lip.step_duration, x0, touch)
    clear, _ = branch_clearance(cfg, cfg.nonreactive, peds, points, vel, times)
    # points after the touchdown at rest do not move: their velocity is 0, never counted
    return np.maximum(-clear.min(axis=(1, 2)), 0.0)


def attach_branch(lip: LipParams, plan) -> None:
    """Set ``plan.braking_states`` and ``braking_controls``: the braking branch from the
    state its first step ends in (left empty for a plan without a finite first step)."""
    from ..lip import rollout
    if len(plan.states) > 1 and np.all(np.isfinite(plan.states[1])):
        x1 = plan.states[1]
        plan.braking_controls = braking_controls(lip, float(x1[2]), float(x1[4]))
        plan.braking_states = rollout(lip, x1, plan.braking_controls)
    else:
        plan.braking_states, plan.braking_controls = np.zeros((0, NX)), np.zeros((0, 3))


def rest_steps(lip: LipParams, X1: np.ndarray) -> np.ndarray:
    """Braking steps (C,) after first steps ending in X1 (C, NX) until at rest."""
    return brake(lip, X1[:, 2], X1[:, 4]).steps
