"""What the planner sends when a solve fails: the shifted previous plan if it is still
safe, else by ``on_infeasible``: the evasive step, a stop step, or the least-violation
plan's first step. Every fallback is finite and inside the kinematic bounds, its first
step inside the window of the latched command when one is given
(:class:`~szn_planner.lip.FirstStepWindow`)."""
from __future__ import annotations

import numpy as np

from ..geometry.zonotope import facet_values, halfspace
from ..lip import clip_step, control_ranges, feasible_controls, feasible_rollouts, \
    FirstStepWindow, LipParams, NU, rollout, stop_controls
from . import shapes
from .config import MpcConfig
from .braking import branch_violation, rest_steps
from .context import least_approach
from .scene import EgoState, FALLBACK_EVADE, FALLBACK_STOP, Pedestrians, Plan

# the evasive fallback's candidate first steps: fractions of the feasible u_f range, of
# the heading-change bound and (when the robot can side-step) of the feasible u_l range;
# the stop step is always added
EVADE_FOOT = np.linspace(0.0, 1.0, 7)
EVADE_TURN = np.linspace(-1.0, 1.0, 5)
EVADE_SIDE = np.linspace(0.0, 1.0, 3)
EVADE_CLEARANCE_CAP = 0.3           # clearance beyond this earns nothing [m]
EVADE_GOAL_WEIGHT = 0.3             # score per metre closer to the goal (0.05: 45 steps, 0.3: 38)
# score per metre of approach toward a person near now: 1 mm of it weighs as much as the
# first step 1 m deep in a predicted set, so the fallback approaches someone near only
# where every candidate does (at 10 per metre, 24 of the 79 at-fault steps among 200
# invisible crowds were evasive steps that approached a person near the robot:
# docs/results.md, "Where the at-fault steps come from")
EVADE_PRESENT_WEIGHT = 1e4
EVADE_BRAKING_BATCH = 16            # braking branches checked at a time, best score first


def stop_plan(lip: LipParams, horizon: int, ego: EgoState, status: int,
              message: str, window: FirstStepWindow | None = None) -> Plan:
    """A plan of stop steps from ``ego`` (finite even for a non-finite state)."""
    x0 = ego.as_array() if ego.is_finite() else np.array(
        [np.nan_to_num(ego.x), np.nan_to_num(ego.y), 0.0, np.nan_to_num(ego.theta), 0.0])
    U = stop_controls(lip, x0[2], x0[4], horizon, window)
    return Plan(rollout(lip, x0, U), U, status, FALLBACK_STOP, message)


def shifted_controls(lip: LipParams, previous: Plan, ego: EgoState,
                     window: FirstStepWindow | None = None) -> np.ndarray:
    """The previous plan's controls one step on (the last repeated), clipped for ego."""
    return feasible_controls(lip, np.vstack([previous.controls[1:], previous.controls[-1:]]),
                             ego.v, ego.vl, window)


def clearance(cfg: MpcConfig, X: np.ndarray, peds: Pedestrians) -> np.ndarray:
    """Clearance of plans X (C, N+1, 5) from every pedestrian's predicted set, per step:
    min over pedestrians (and over the step's end and, with check_midpoints, its middle)
    of the collision facet value (C, N) [m], > 0 clear."""
    C, N = len(X), cfg.horizon
    if not len(peds):
        return np.full((C, N), np.inf)
    a, b = cfg.personal_space
    d = cfg.safety_distance
    K = len(peds)
    centers, gens = peds.centers[:, :N], peds.generators[:, :N]
    # the points ZonotopeAvoidRows checks: each step's end against its set, its middle
    # against the previous step's set (the pedestrian over the same step)
    points = [(X[:, 1:, :2], np.arange(N))]
    if cfg.check_midpoints:
        points.append((0.5 * (X[:, :-1, :2] + X[:, 1:, :2]), np.maximum(np.arange(N) - 1, 0)))
    out = np.full((C, N), np.inf)
    if d > 0 and np.hypot(a, b) <= d:
        # the robot's set is the octagon alone, whatever the heading: one half-space
        # form per (pedestrian, step) serves every candidate
        ego = shapes.ego_shape(np.zeros(N), np.zeros((N, 2, 0)), None, a, b, d)
        G = np.concatenate([gens, np.broadcast_to(ego, (K,) + ego.shape)], -1)
        A, bb = halfspace(centers, G)                                  # (K, N, m, 2)
        for p, j in points:
            vals = facet_values(A[None, :, j], bb[None, :, j], G[None, :, j], p[:, None])
            out = np.minimum(out, vals.max(-1).min(1))
        return out
    ego = shapes.ego_shape(X[:, 1:, 3], np.zeros((C, N, 2, 0)), None, a, b, d)
    ego_k = np.broadcast_to(ego[:, None], (C, K) + ego.shape[1:])
    for p, j in points:
        point = np.broadcast_to(p[:, None], (C, K, N, 2))
        vals, _ = shapes.avoid_faces(np.broadcast_to(centers[:, j], (C,) + centers.shape),
                                     np.broadcast_to(gens[:, j], (C,) + gens.shape), ego_k,
                                     point)
        out = np.minimum(out, vals.max(-1).min(1))
    return out


def present_approach(cfg: MpcConfig, X: np.ndarray, peds: Pedestrians,
                     window: FirstStepWindow | None = None) -> np.ndarray:
    """How far each plan's first step (C,) approaches, beyond the allowance, the nearest
    pedestrians who are within safety_distance + present_margin now [m] (0: none)."""
    if not len(peds):
        return np.zeros(len(X))
    x0 = X[0, 0, :2]
    rel = peds.positions - x0
    dist = np.linalg.norm(rel, axis=1)
    near = dist < cfg.safety_distance + cfg.present_margin
    if not near.any():
        return np.zeros(len(X))
    u = rel[near] / np.maximum(dist[near], 1e-9)[:, None]
    limit = np.maximum(cfg.present_approach_speed * cfg.lip.step_duration,
                       least_approach(cfg.lip, X[0, 0], u, window) + 1e-6)
    toward = (X[:, 1, :2] - x0) @ u.T - limit                          # (C, P)
    return np.maximum(toward.max(1), 0.0)


def no_safe_stop_step(cfg: MpcConfig, x0: np.ndarray, X: np.ndarray, peds: Pedestrians,
                      n_firsts: int, braking: np.ndarray) -> int:
    """Of the candidates X (C, N+1, 5) whose later steps brake (the second block of
    ``n_firsts``), the one whose braking branch enters the non-reactive sets least
    (``braking`` (C,): :func:`.braking.branch_violation` of every candidate, all
    evaluated, to the centimetre: the depth the robot would walk toward someone who
    ignores it), then that comes to rest in the fewest steps and, among those, whose first
    step moves farthest away from the person nearest the robot now. The intrusion comes
    first: the rest count ties wherever the side step's slower braking sets it, and "away"
    from the nearest person alone would take the fastest forward step, toward the next."""
    stopping = np.arange(n_firsts, 2 * n_firsts)
    rest = rest_steps(cfg.lip, X[stopping, 1])
    away = np.zeros(len(stopping))
    if len(peds):
        rel = x0[:2] - peds.positions
        nearest = rel[int(np.argmin(np.linalg.norm(rel, axis=1)))]
        u = nearest / max(float(np.linalg.norm(nearest)), 1e-9)
        away = (X[stopping, 1, :2] - x0[:2]) @ u
    order = np.lexsort((-away, rest, np.round(braking[stopping], 2)))
    return int(stopping[order[0]])


def best_with_safe_stop(cfg: MpcConfig, peds: Pedestrians, x0: np.ndarray, X1: np.ndarray,
                        score: np.ndarray) -> tuple[int | None, np.ndarray]:
    """The highest-scoring candidate (the first of equals) whose first step, ending in
    X1 (C, NX), leaves a safe braking branch, or None; and the branch violations [m]
    (NaN where not evaluated). The branches are evaluated in score order,
    ``EVADE_BRAKING_BATCH`` candidates at a time, and only until one is safe: the check
    is about half of the fallback's time in a dense crowd (120 people: 7.9 of 17 ms per
    call), and the best few usually pass. The answer is the full evaluation's."""
    braking = np.full(len(X1), np.nan)
    order = np.argsort(-score, kind='stable')
    for lo in range(0, len(order), EVADE_BRAKING_BATCH):
        idx = order[lo:lo + EVADE_BRAKING_BATCH]
        braking[idx] = branch_violation(cfg, peds, x0, X1[idx])
        safe = idx[braking[idx] <= cfg.constraint_tolerance]
        if len(safe):
            return int(safe[0]), braking
    return None, braking


def evasive_plan(cfg: MpcConfig, ego: EgoState, peds: Pedestrians, goal, status: int,
                 message: str, failed: Plan | None = None,
                 window: FirstStepWindow | None = None) -> Plan:
    """The fallback ``on_infeasible: evade``. Candidates inside the bounds: a grid of
    first steps (forward, turning and, on a robot that can, side steps; the stop step
    among them), each followed by stop steps or held for the horizon, and the solver's
    least-violation plan. Sent: the one that keeps the most clearance from the
    pedestrians' predicted sets, first at step 1 (and without approaching a person who
    is near now), then over the horizon (capped), then progress toward the goal, among
    the first steps whose braking branch is safe (:mod:`.braking`); when none is, the
    step whose branch enters the non-reactive sets least, then comes to rest fastest,
    away from the nearest person (:func:`no_safe_stop_step`). A robot stopped in a
    crowd's path is walked into; this one steps out of the way when it can."""
    lip, N = cfg.lip, cfg.horizon
    x0 = ego.as_array()
    v, vl = ego.v, ego.vl
    (f_lo, f_hi), (l_lo, l_hi) = control_ranges(lip, v, vl, window=window)
    sides = EVADE_SIDE if lip.lateral else np.zeros(1)
    firsts = [stop_controls(lip, v, vl, 1, window)[0]] + [
        clip_step(lip, (f_lo + f * (f_hi - f_lo), t * lip.heading_change_bound,
                        l_lo + s * (l_hi - l_lo)), v, vl, window)
        for f in EVADE_FOOT for t in EVADE_TURN for s in sides]
    firsts = np.array(firsts)
    # each first step held for the horizon, or followed by steps that aim v and vl at 0
    # (NaN: feasible_rollouts stops that axis as fast as the bounds allow)
    held = np.repeat(firsts[:, None], N, axis=1)
    stopping = held.copy()
    stopping[:, 1:, 0], stopping[:, 1:, 1], stopping[:, 1:, 2] = np.nan, 0.0, np.nan
    plans = [held, stopping]
    if failed is not None and failed.controls.shape == (N, NU) \
            and np.all(np.isfinite(failed.controls)):
        plans.append(failed.controls[None])
    U, X = feasible_rollouts(lip, x0, np.concatenate(plans), window)
    clear = clearance(cfg, X, peds)                                        # (C, N)
    approach = present_approach(cfg, X, peds, window)                     # (C,)
    to_goal = np.linalg.norm(X[:, -1, :2] - np.asarray(goal, float), axis=1)
    score = 10.0 * np.minimum(clear[:, 0], 0.0) - EVADE_PRESENT_WEIGHT * approach \
        + np.minimum(clear, EVADE_CLEARANCE_CAP).sum(1) - EVADE_GOAL_WEIGHT * to_goal
    # the braking branch is a hard condition here too: only first steps that leave a
    # safe stop compete on the score
    best, braking = best_with_safe_stop(cfg, peds, x0, X[:, 1], score)
    if best is not None:
        note = f'{message}; evasive step, clearance {clear[best, 0]:.2f} m at step 1'
    else:
        best = no_safe_stop_step(cfg, x0, X, peds, len(firsts), braking)
        note = (f'{message}; no first step has a safe stop: the step whose braking branch '
                f'enters a non-reactive set least ({braking[best]:.2f} m), then rests '
                f'fastest, away from the nearest person; clearance {clear[best, 0]:.2f} m '
                f'at step 1')
    if clear[best, 0] <= 0.0:
        note += ' (no candidate step is clear of every predicted set)'
    if approach[best] > 0.0:
        note += f' (approaches a person near the robot by {approach[best]:.2f} m)'
    return Plan(X[best], U[best], status, FALLBACK_EVADE, note)
