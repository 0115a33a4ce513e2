"""The planners' quadratic objective (paper eq. J): terminal goal, social path and
heading, a little turn smoothing. Linear residuals r = M w - t of the packed plan w,
so J = sum(weights * r^2) and its Hessian is exact."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .config import MpcConfig
from .context import SolveContext
from .layout import ProblemLayout


@dataclass(frozen=True)
class Objective:
    """J(w) = sum(weights * (M w - target)^2) and the QP Hessian over z."""

    M: np.ndarray
    target: np.ndarray
    weights: np.ndarray
    H: np.ndarray

    def value(self, w: np.ndarray) -> float:
        r = self.M @ w - self.target
        return float(np.sum(self.weights * r * r))

    def gradient(self, w: np.ndarray) -> np.ndarray:
        return 2.0 * self.M.T @ (self.weights * (self.M @ w - self.target))


def build_objective(cfg: MpcConfig, layout: ProblemLayout, ctx: SolveContext) -> Objective:
    """The weighted residuals of the paper's cost for this solve."""
    N, L = cfg.horizon, layout
    rows, target, weights = [], [], []

    def add(entries: dict[int, float], t: float, wgt: float) -> None:
        row = np.zeros(L.n_w)
        for i, val in entries.items():
            row[i] += val
        rows.append(row)
        target.append(t)
        weights.append(wgt)

    goal = ctx.goal
    add({L.ix(N, 0): 1.0}, goal[0], cfg.w_goal)
    add({L.ix(N, 1): 1.0}, goal[1], cfg.w_goal)
    add({L.ix(N, 2): 1.0}, cfg.v_terminal, cfg.w_goal)
    add({L.ix(N, 3): 1.0}, ctx.theta_goal, cfg.w_goal_heading)
    if cfg.mode != 'dcbf' and cfg.social_cost:
        for q in range(1, N):       # planned step midpoints against the ESN centers
            for j in range(2):
                add({L.ix(q, j): 0.5, L.ix(q + 1, j): 0.5},
                    ctx.social_centers[q - 1, j], cfg.w_social)
            add({L.ix(q, 3): 1.0}, ctx.theta_social, cfg.w_social_heading)
    for q in range(N):              # a little smoothing of turns
        add({L.iu(q, 1): 1.0}, 0.0, 1e-2)
    if cfg.lip.lateral:             # side steps die out when nothing asks for them
        add({L.ix(N, 4): 1.0}, 0.0, cfg.w_goal)
        for q in range(N):
            add({L.iu(q, 2): 1.0}, 0.0, 1e-2)
    M, target, weights = np.array(rows), np.array(target), np.array(weights)
    H = np.zeros((L.n_z, L.n_z))
    H[:L.n_w, :L.n_w] = 2.0 * M.T @ (weights[:, None] * M)
    # strictly convex for the dual active-set QP: a little proximal weight on every
    # step entry, more on the slacks (their price is the linear elastic weight)
    H += np.diag(np.r_[np.full(L.n_w, 1e-4), np.full(L.n_s, 1e-2)])
    return Objective(M, target, weights, H)


def cost_terms(cfg: MpcConfig, ctx: SolveContext, X) -> dict[str, float]:
    """The named objective terms of a plan (for PlannerStatus and the benchmark)."""
    N = cfg.horizon
    goal = ctx.goal
    terms = {'terminal': float(cfg.w_goal * (np.sum((X[N, :2] - goal) ** 2)
                                             + (X[N, 2] - cfg.v_terminal) ** 2)
                               + cfg.w_goal_heading * (X[N, 3] - ctx.theta_goal) ** 2)}
    if cfg.mode != 'dcbf':
        mid = 0.5 * (X[1:N, :2] + X[2:N + 1, :2])
        terms['social'] = float(cfg.w_social * np.sum((mid - ctx.social_centers[:N - 1])
                                                      ** 2)
                                + cfg.w_social_heading * np.sum(
                                    (X[1:N, 3] - ctx.theta_social) ** 2))
    return terms
