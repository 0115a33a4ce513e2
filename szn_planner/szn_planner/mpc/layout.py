"""Where everything lives in the SQP's decision vector (multiple shooting).

z = [x_1 .. x_N (NX each), u_0 .. u_{N-1} (NU each), slacks]; x_0 is the given state.
The slacks are absolute (>= 0) and priced linearly in every QP (an elastic QP, so that a
locally infeasible linearisation still gives a step): one per step for the reach rows,
one per step for the collision rows (zonotope avoidance or DCBF), and one for the
present rows of the first step. Which slacks are hard (they decide feasibility) and what
each costs is :class:`ProblemLayout`'s too, from the config.
"""
from __future__ import annotations

import numpy as np

from ..lip import NU, NX
from .config import MpcConfig


class ProblemLayout:
    """Indices into z and the price of each slack, for one horizon."""

    def __init__(self, cfg: MpcConfig) -> None:
        N = cfg.horizon
        self.horizon = N
        self.n_w = N * (NX + NU)
        self.n_s = 2 * N + 1
        self.n_z = self.n_w + self.n_s
        hard = np.zeros(self.n_s, bool)
        hard[:N] = not cfg.soft_reach
        hard[N:N + cfg.hard_steps] = True
        hard[2 * N] = True
        self.hard = hard
        self.price = np.where(hard, cfg.elastic_weight, cfg.soft_weight)

    def ix(self, q: int, j: int) -> int:
        """State q (1..N), component j."""
        return (q - 1) * NX + j

    def iu(self, q: int, j: int) -> int:
        """Control q (0..N-1), component j."""
        return self.horizon * NX + q * NU + j

    def reach_slack(self, q: int) -> int:
        """Slack of the reach rows of step q (0..N-1), as an index into z."""
        return self.n_w + q

    def avoid_slack(self, q: int) -> int:
        """Slack of the collision rows of step q (0..N-1)."""
        return self.n_w + self.horizon + q

    @property
    def present_slack(self) -> int:
        """Slack of the present rows (first step)."""
        return self.n_w + 2 * self.horizon

    def pack(self, X: np.ndarray, U: np.ndarray) -> np.ndarray:
        """(x_1..x_N, u_0..u_{N-1}) of a plan as the first n_w entries of z."""
        return np.concatenate([X[1:].reshape(-1), U.reshape(-1)])

    def hard_violation(self, violation: np.ndarray) -> float:
        """Largest violation (n_s,) of a hard slack group [m]."""
        return float(np.max(violation[self.hard], initial=0.0))

    def soft_violation(self, violation: np.ndarray) -> float:
        """Largest violation of a soft slack group [m]."""
        return float(np.max(violation[~self.hard], initial=0.0))
