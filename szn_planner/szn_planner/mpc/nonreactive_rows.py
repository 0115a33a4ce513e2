"""The plan's first steps clear of where people go who ignore the robot.

PPN's sets are conditioned on the robot's next step: they say where a person goes who
sees the robot and yields. A person who does not (on a phone, a replayed crowd) walks
on, and the at-fault steps of the invisible and replay benchmarks are those the oracle
predictor avoids (docs/results.md, "The at-fault decomposition"). These rows keep the
CoM of the first ``nonreactive_steps`` planned steps, at the middle and the end of each,
``safety_distance`` away from each pedestrian's non-reactive disc at that time
(:mod:`szn_planner.nonreactive`, at ``NOMINAL`` coverage: the constant-velocity walk of
the track, grown as ETH/UCY walkers deviate from it), wherever the robot walks toward
the disc's center faster than ``braking_fault_speed``: a person who walks into a robot
standing or walking away is not an intrusion the robot moved into, so the rows never
keep the robot from stepping back or aside. They share the collision rows' slack of their
step (hard for the first ``hard_steps``, soft after), like the approach rows.
"""
from __future__ import annotations

import numpy as np

from ..nonreactive import NonReactiveSets
from .config import MpcConfig
from .layout import ProblemLayout

# the disc profile of the nominal plan's rows: the UNIV split's 90 % calibration
# (`python -m szn_planner.nonreactive --coverage 0.9`; held-out coverage 93.2 % at 0.4 s,
# 91.7 % at 0.8 s; radius 0.11 m at 0.4 s, 0.23 m at 0.8 s). The braking branch, a
# contingency that must hold against nearly everyone, takes the 99 % profile.
NOMINAL = NonReactiveSets(base_radius=0.0002, speed_error=0.2374, acceleration=0.1276,
                          coverage=0.9)


class NonReactiveRows:
    """Rows n' (p_j(X) - c_j) >= radius_j + d for the (pedestrian, point) pairs of the
    first ``nonreactive_steps`` steps that walk toward the disc (module docstring)."""

    slack_group = None

    def __init__(self, cfg: MpcConfig, collision, sets: NonReactiveSets = NOMINAL) -> None:
        self.cfg = cfg
        self.group = collision.slack_group
        self.sets = sets

    def clearance(self, ctx, X, q: int):
        """For step q (1-based): the clearance (K, 2) of its middle and end points from
        each disc grown by the safety distance [m] (+inf where the step does not walk
        toward the disc's center), and the unit vectors (K, 2, 2) from the centers."""
        cfg, T = self.cfg, self.cfg.lip.step_duration
        start, end = X[q - 1, :2], X[q, :2]
        points = np.stack([0.5 * (start + end), end])                 # (2, 2)
        times = T * np.array([q - 0.5, q])
        centers, radii = self.sets.discs(ctx.peds.history, times, ctx.peds.lead)
        rel = points[None] - centers                                   # (K, 2, 2)
        dist = np.linalg.norm(rel, axis=-1)
        unit = rel / np.maximum(dist, 1e-9)[..., None]
        toward = -unit @ ((end - start) / T)                           # (K, 2)
        clear = dist - (radii + cfg.safety_distance)
        return np.where(toward > cfg.braking_fault_speed, clear, np.inf), unit

    def evaluate(self, ctx, L: ProblemLayout, X, jacobian: bool, blocks: list,
                 violation: np.ndarray) -> None:
        steps = min(self.cfg.nonreactive_steps, self.cfg.horizon)
        if not steps or not len(ctx.peds):
            return
        shared = violation[L.slacks(self.group)]
        for q in range(1, steps + 1):
            clear, unit = self.clearance(ctx, X, q)
            shared[q - 1] = max(shared[q - 1], float(-clear.min()), 0.0)
            if not jacobian:
                continue
            near = clear < self.cfg.row_activity_margin + 2 * self.cfg.max_step_length
            k_idx, p_idx = np.nonzero(near)
            if not len(k_idx):
                continue
            n = unit[k_idx, p_idx]                                     # (R, 2)
            # the middle point moves with x_q and x_{q-1} at half the rate, the end with x_q
            w_end = np.where(p_idx == 1, 1.0, 0.5)
            A = np.zeros((len(k_idx), L.n_z))
            for j in range(2):
                A[:, L.ix(q, j)] = -w_end * n[:, j]
                if q > 1:
                    A[:, L.ix(q - 1, j)] = -np.where(p_idx == 1, 0.0, 0.5) * n[:, j]
            A[:, L.slack(self.group, q - 1)] = -1.0
            blocks.append((A, np.full(len(k_idx), -np.inf), clear[k_idx, p_idx]))
