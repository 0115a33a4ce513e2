"""What stays fixed during one solve: the goal heading, the social path, the pedestrian
pairs that can matter, the model-error generators and the pedestrians near the robot now.
Built once per solve (and once more, over every pedestrian, by the independent check)."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from ..lip import control_ranges, delta_x, FirstStepWindow, LipParams, wrap
from ..networks import szn
from . import shapes
from .config import MpcConfig
from .scene import Pedestrians

ModelError = Callable[[float, float, float], tuple[float, float]]


@dataclass(frozen=True)
class SolveContext:
    """Per-solve constants, world frame (m, rad)."""

    x0: np.ndarray                     # (5,) the state the plan starts from
    goal: np.ndarray                   # (2,)
    peds: Pedestrians
    theta_goal: float                  # heading toward the goal, unwrapped near x0's
    nbr: np.ndarray | None             # shapes.neighbour_summary (K, 20), None: no pedestrian
    model_error: np.ndarray | None     # G_mu (N, 2, 2) or None
    active: np.ndarray                 # (K, N) bool: (pedestrian, step) pairs that can bind
    present: np.ndarray                # (P, 2) unit vectors from x0 to pedestrians near it
    present_ids: np.ndarray            # (P,) their ids
    # how far the first step may move toward each of them [m]: the allowance of
    # present_approach_speed, or the least approach the bounds allow when the robot cannot
    # brake or step aside that much within one step
    present_allowance: np.ndarray = field(default_factory=lambda: np.zeros(0))
    social_centers: np.ndarray | None = None      # ESN's 7 centers (world) at the warm start
    social_generators: np.ndarray | None = None   # (7, 2, 4)
    theta_social: float = 0.0          # heading toward the social path's step N
    ppn_past: np.ndarray | None = None  # (K, 16) PPN's input, coupled mode
    # where the first step's velocities must end after the latched command (the low
    # level's guard holds each command against it); None: no command latched
    window: FirstStepWindow | None = None


def model_error_generators(cfg: MpcConfig, model_error: ModelError | None, X, U):
    """G_mu = diag(|mu_x|, |mu_y|) (N, 2, 2), world axes (paper Sec. VII-B), from the
    GP's mean error at the warm start (fixed within a solve)."""
    if model_error is None:
        return None
    G = np.zeros((cfg.horizon, 2, 2))
    for q in range(cfg.horizon):
        sag, lat = model_error(float(X[q, 2]), float(X[q + 1, 2]), float(U[q, 1]))
        c, s = math.cos(X[q, 3]), math.sin(X[q, 3])
        G[q] = np.diag(np.abs([c * sag - s * lat, s * sag + c * lat]))
    return G


def build_context(cfg: MpcConfig, esn, model_error: ModelError | None, x0, goal,
                  peds: Pedestrians, X, U, prune: bool = True,
                  G_mu: np.ndarray | None = None,
                  window: FirstStepWindow | None = None) -> SolveContext:
    """The context of a solve from ``x0`` with warm start (X, U); ``prune`` False keeps
    every (pedestrian, step) pair (the independent check); ``G_mu`` given: the
    model-error generators a solve used (the check re-uses them), else from (X, U)."""
    N = cfg.horizon
    theta_goal = x0[3] + wrap(math.atan2(goal[1] - x0[1], goal[0] - x0[0]) - x0[3])
    nbr = shapes.neighbour_summary(peds.centers, peds.endpoints, peds.history)
    if G_mu is None:
        G_mu = model_error_generators(cfg, model_error, X, U)
    social: dict = {}
    if cfg.mode != 'dcbf':
        _, _, out = shapes.esn_first_zonotope(esn, x0[None, :2], X[1:2, :2] - x0[:2], goal, nbr)
        centers, gens = szn.decode_numpy(out[0])
        social['social_centers'] = centers + x0[:2]
        social['social_generators'] = gens
        d = social['social_centers'][N - 1] - x0[:2]
        social['theta_social'] = x0[3] + wrap(math.atan2(d[1], d[0]) - x0[3])
    # (pedestrian, step) pairs a plan can reach (others cannot be active): the CoM moves
    # at most max_step_length a step; a zonotope reaches at most the sum of its
    # generators' lengths from its center (the robot's personal-space box or safety
    # octagon: shapes.shape_extent; its social generators, when used, are bounded by 1 m)
    if len(peds) and prune:
        reach = cfg.max_step_length * np.arange(1, N + 1) + cfg.prune_distance
        ego_extent = shapes.shape_extent(*cfg.personal_space, cfg.safety_distance) \
            + (1.0 if cfg.avoid_with_social_generators else 0)
        if G_mu is not None:
            ego_extent += float(np.linalg.norm(G_mu, axis=1).sum(-1).max())
        dist = np.linalg.norm(peds.centers[:, :N] - x0[:2], axis=-1)      # (K, N)
        extent = np.linalg.norm(peds.generators[:, :N], axis=-2).sum(-1)  # (K, N)
        active = dist - extent - ego_extent < reach
    else:
        active = np.ones((len(peds), N), bool)
    rel = peds.positions - x0[:2] if len(peds) else np.zeros((0, 2))
    dist_now = np.linalg.norm(rel, axis=1)
    near = dist_now < cfg.safety_distance + cfg.present_margin
    present = rel[near] / np.maximum(dist_now[near], 1e-9)[:, None]
    allowance = np.maximum(cfg.present_approach_speed * cfg.lip.step_duration,
                           least_approach(cfg.lip, x0, present, window) + 1e-6)
    ppn_past = (peds.history - x0[:2]).reshape(len(peds), 16) \
        if cfg.mode == 'coupled' and len(peds) else None
    return SolveContext(x0=x0, goal=goal, peds=peds, theta_goal=float(theta_goal), nbr=nbr,
                        model_error=G_mu, active=active, present=present,
                        present_ids=peds.ids[near], present_allowance=allowance,
                        ppn_past=ppn_past, window=window, **social)


def least_approach(lip: LipParams, x0, directions: np.ndarray,
                   window: FirstStepWindow | None = None) -> np.ndarray:
    """The least a first step from x0 can move along each unit vector (P, 2) [m]: the
    step's displacement spans a box in the heading frame (its sagittal and lateral
    ranges under the bounds), and a linear function is least at one of its corners."""
    if not len(directions):
        return np.zeros(0)
    (f_lo, f_hi), (l_lo, l_hi) = control_ranges(lip, float(x0[2]), float(x0[4]),
                                                window=window)
    dx = np.array([delta_x(lip, x0[2], f_hi), delta_x(lip, x0[2], f_lo)])   # low, high
    dy = np.array([delta_x(lip, x0[4], l_hi), delta_x(lip, x0[4], l_lo)])
    c, s = math.cos(x0[3]), math.sin(x0[3])
    along = directions @ [c, s]
    across = directions @ [-s, c]
    return np.where(along > 0, along * dx[0], along * dx[1]) \
        + np.where(across > 0, across * dy[0], across * dy[1])
