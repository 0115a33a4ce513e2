"""From ETH/UCY samples to the networks' flat input arrays (numpy, float64).

PPN rows are (ego sample, neighbour) pairs: the neighbour is the predicted pedestrian,
the ego's ground-truth next step is the E_next condition. ESN rows are ego samples.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..data.eth_ucy import SampleSet
from ..networks.neighbours import neighbour_input


def midpoints(future):
    """Midpoints of consecutive future points, (..., 8, 2) -> (..., 7, 2) (torch or numpy)."""
    return 0.5 * (future[..., 1:, :] + future[..., :-1, :])


def future_summary(future: np.ndarray) -> np.ndarray:
    """[7 midpoints, endpoint] of (..., 8, 2) futures, flattened to (..., 16).

    The same quantity PPN outputs for a pedestrian (7 zonotope centers and the
    endpoint), so ESN sees one kind of neighbour input in training and online.
    """
    points = np.concatenate([midpoints(future), future[..., -1:, :]], axis=-2)
    return points.reshape(*future.shape[:-2], 16)


@dataclass
class PPNArrays:
    past: np.ndarray       # (P, 16) neighbour past, ego-relative
    ego_next: np.ndarray   # (P, 2) owner's next-step displacement
    future: np.ndarray     # (P, 8, 2) neighbour future, ego-relative
    owner: np.ndarray      # (P,) sample index

    @property
    def endpoint_offset(self) -> np.ndarray:
        """Ground-truth endpoint relative to the pedestrian's position at t."""
        return self.future[:, -1] - self.past[:, 14:16]


@dataclass
class ESNArrays:
    nbr: np.ndarray         # (S, 16 or 20) neighbour input (networks/neighbours.py)
    goal: np.ndarray        # (S, 2)
    ego_next: np.ndarray    # (S, 2)
    future: np.ndarray      # (S, 8, 2)


def ppn_arrays(s: SampleSet) -> PPNArrays:
    return PPNArrays(past=s.nbr_past.reshape(-1, 16), ego_next=s.future[s.nbr_owner, 0],
                     future=s.nbr_future, owner=s.nbr_owner)


def esn_arrays(s: SampleSet, nbr_summary: np.ndarray | None = None,
               neighbours: bool = True, kind: str = 'mean') -> ESNArrays:
    """ESN inputs; ``nbr_summary`` (P, 16) replaces the ground-truth neighbour futures
    (e.g. with PPN predictions) when given; ``neighbours`` False masks the neighbour
    input (zeros, what the ESN gets with nobody around).

    The neighbour input is :func:`szn_planner.networks.neighbours.neighbour_input` of
    kind ``kind`` ('mean', the shipped ESN's, or 'pooled') of the neighbours' positions
    and last displacements at t and their future summaries.
    """
    summary = future_summary(s.nbr_future) if nbr_summary is None else nbr_summary
    nbr = neighbour_input(kind, s.nbr_past[:, -1], s.nbr_past[:, -1] - s.nbr_past[:, -2],
                          summary, s.nbr_owner, len(s))
    if not neighbours:
        nbr = np.zeros_like(nbr)
    return ESNArrays(nbr=nbr, goal=s.goal, ego_next=s.future[:, 0], future=s.future)


def crowded(s: SampleSet, distance: float = 1.5) -> np.ndarray:
    """(S,) bool: a neighbour within ``distance`` of the ego at t or at any step of the
    future window (ground truth)."""
    near = np.zeros(len(s), bool)
    if len(s.nbr_owner):
        gap = np.concatenate([s.nbr_past[:, -1:], s.nbr_future], 1) - np.concatenate(
            [np.zeros((len(s.nbr_owner), 1, 2)), s.future[s.nbr_owner]], 1)
        close = (np.linalg.norm(gap, axis=-1) <= distance).any(-1)
        near[s.nbr_owner[close]] = True
    return near
