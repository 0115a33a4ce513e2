"""Where everything lives in the SQP's decision vector (multiple shooting).

z = [x_1 .. x_N (NX each), u_0 .. u_{N-1} (NU each), slacks]; x_0 is the given state.
The slacks are absolute (>= 0) and priced linearly in every QP (an elastic QP, so that a
locally infeasible linearisation still gives a step). Each constraint set owns the
:class:`SlackGroup` its rows are elastic by (how many slacks, which are hard, the price
of each, from the config); :class:`ProblemLayout` gives the groups consecutive ranges
after the controls, in the order of the sets.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..lip import NU, NX
from .config import MpcConfig


@dataclass(frozen=True, eq=False)
class SlackGroup:
    """The slacks of one constraint set: one per step (``per_step``, slack q for step
    q + 1) or one for the whole plan. A hard slack decides feasibility and costs
    ``elastic_weight`` per metre in a QP; a soft one is an exact penalty of
    ``soft_weight`` per metre. Groups are told apart by identity."""

    hard: np.ndarray       # (n,) bool
    price: np.ndarray      # (n,) [1/m]
    per_step: bool

    @classmethod
    def priced(cls, cfg: MpcConfig, hard, per_step: bool = True) -> 'SlackGroup':
        """The group with these hard flags, priced by the config."""
        hard = np.asarray(hard, bool)
        return cls(hard, np.where(hard, cfg.elastic_weight, cfg.soft_weight), per_step)

    @property
    def size(self) -> int:
        return len(self.hard)


class ProblemLayout:
    """Indices into z and the price of each slack, for one horizon and one list of
    constraint sets (each with a ``slack_group``, None for a set whose rows are elastic
    by another set's group)."""

    def __init__(self, cfg: MpcConfig, constraint_sets: list) -> None:
        N = cfg.horizon
        self.horizon = N
        self.n_w = N * (NX + NU)
        self.owners = [s for s in constraint_sets if s.slack_group is not None]
        self._start: dict[SlackGroup, int] = {}
        start = self.n_w
        for s in self.owners:
            self._start[s.slack_group] = start
            start += s.slack_group.size
        self.n_z = start
        self.n_s = self.n_z - self.n_w
        self.hard = np.concatenate([s.slack_group.hard for s in self.owners])
        self.price = np.concatenate([s.slack_group.price for s in self.owners])

    def ix(self, q: int, j: int) -> int:
        """State q (1..N), component j."""
        return (q - 1) * NX + j

    def iu(self, q: int, j: int) -> int:
        """Control q (0..N-1), component j."""
        return self.horizon * NX + q * NU + j

    def slack(self, group: SlackGroup, i: int) -> int:
        """Slack i of ``group``, as an index into z."""
        return self._start[group] + i

    def slacks(self, group: SlackGroup) -> slice:
        """The range of ``group`` in a vector over the slacks (n_s,): a violation or
        the prices."""
        first = self._start[group] - self.n_w
        return slice(first, first + group.size)

    def pack(self, X: np.ndarray, U: np.ndarray) -> np.ndarray:
        """(x_1..x_N, u_0..u_{N-1}) of a plan as the first n_w entries of z."""
        return np.concatenate([X[1:].reshape(-1), U.reshape(-1)])

    def hard_violation(self, violation: np.ndarray) -> float:
        """Largest violation (n_s,) of a hard slack [m]."""
        return float(np.max(violation[self.hard], initial=0.0))

    def soft_violation(self, violation: np.ndarray) -> float:
        """Largest violation of a soft slack [m]."""
        return float(np.max(violation[~self.hard], initial=0.0))
