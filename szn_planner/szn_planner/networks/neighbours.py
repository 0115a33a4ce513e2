"""ESN's neighbour input (the table's E_future input), built here for training and online.

Training (:func:`szn_planner.learning.tensors.esn_arrays`) and the planner
(:func:`szn_planner.mpc.shapes.esn_first_zonotope`) both call
:func:`pooled_neighbours`, so the network sees one definition of its social input.

Per neighbour j of an ego row, everything relative to the ego's position at t (world
axes, metres):

- ``p_j`` (2): the neighbour's position at t;
- ``v_j`` (2): its last displacement (t-1 -> t), one step of motion;
- ``f_j`` (16): its future summary [7 step midpoints (PPN: zonotope centers), endpoint],
  as offsets from ``p_j`` (ground truth in training, PPN's z = 0 prediction online).

The row's input is sum_j w_j [p_j, v_j, f_j] / (1 + sum_j w_j) with
w_j = exp(-|p_j| / POOL_LENGTH): a person next to the ego weighs about 1, one 4 m away
0.02; no neighbour gives zeros (the same as masking the input), a lone person near the
ego about half its features, a dense crowd the weighted mean of the nearest. The "1 +"
keeps the input bounded in crowds denser than the training scenes: UNIV (the test
scene) has a mean weight sum of 1.67 against 0.71 in training, and an unnormalised
sum trained to validation ADE 0.182 m gave 0.258 m on UNIV. Every feature is a 2-D
vector in world axes, so a rotation of a whole sample rotates the input too (the
training augmentation).

The paper's E_future takes the sum of the neighbours' future paths (16); its mean,
equally weighted over everyone within 4 m, was nearly ignored by the trained ESN
(test ADE changed by < 1e-6 m when the futures were replaced by PPN's).
"""
from __future__ import annotations

import numpy as np

from .szn import N_NBR, NBR_INPUTS

POOL_LENGTH = 1.0     # [m] decay length of the neighbour weights


def pooled_neighbours(position, velocity, summary, owner, n_rows: int) -> np.ndarray:
    """ESN's neighbour input for ``n_rows`` ego rows, (n_rows, N_NBR): the soft-normalised
    weighted sum of [p_j, v_j, f_j] of the module docstring.

    ``position`` (P, 2), ``velocity`` (P, 2), ``summary`` (P, 16): one row per
    (ego row, neighbour) pair, ego-relative as described in the module docstring;
    ``owner`` (P,): the ego row of each pair (rows without a pair get zeros).
    """
    position = np.asarray(position, dtype=np.float64).reshape(-1, 2)
    velocity = np.asarray(velocity, dtype=np.float64).reshape(-1, 2)
    summary = np.asarray(summary, dtype=np.float64).reshape(-1, 16)
    owner = np.asarray(owner, dtype=np.int64).reshape(-1)
    if not len(position) == len(velocity) == len(summary) == len(owner):
        raise ValueError('position, velocity, summary and owner need one row per pair')
    weight = np.exp(-np.linalg.norm(position, axis=-1) / POOL_LENGTH)[:, None]
    feats = np.concatenate([position, velocity, summary - np.tile(position, 8)], axis=-1)
    out = np.zeros((n_rows, N_NBR))
    np.add.at(out, owner, weight * feats)
    mass = np.ones(n_rows)
    np.add.at(mass, owner, weight[:, 0])
    return out / mass[:, None]


def neighbour_input(kind: str, position, velocity, summary, owner, n_rows: int) -> np.ndarray:
    """ESN's neighbour input of kind ``kind`` (szn.NBR_INPUTS) for ``n_rows`` ego rows:
    'pooled' is :func:`pooled_neighbours`; 'mean' the paper's kind, the plain mean over
    the neighbours of their ego-relative future summaries (16; zeros with nobody)."""
    if kind == 'pooled':
        return pooled_neighbours(position, velocity, summary, owner, n_rows)
    if kind != 'mean':
        raise ValueError(f'neighbour input {kind!r} is not one of {sorted(NBR_INPUTS)}')
    summary = np.asarray(summary, dtype=np.float64).reshape(-1, 16)
    owner = np.asarray(owner, dtype=np.int64).reshape(-1)
    total = np.zeros((n_rows, 16))
    np.add.at(total, owner, summary)
    count = np.maximum(np.bincount(owner, minlength=n_rows), 1)[:, None]
    return total / count
