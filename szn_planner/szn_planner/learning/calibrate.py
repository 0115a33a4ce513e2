"""Coverage calibration of PPN's and ESN's zonotopes on the validation split.

The shaping losses keep the generators near their target lengths d = (0.1, 0.1, 0.005,
0.005) m, so the learned sets cover the ground truth only where the mean prediction is
close. For the planner a predicted set must hold the pedestrian with a known
probability, and the ESN's social set should hold where people actually go. So, per
horizon step i, the two near-degenerate generators (3 and 4) are replaced by an
axis-aligned box of half-width r_i, the smallest for which the chosen fraction of
validation ground-truth midpoints lies in the z = 0 zonotope (the prediction the
planner uses: PPN's :func:`szn.ppn_mean`, centred on its point head where it has one;
ESN with the ground-truth neighbour input it was trained on). The box is
baked into the bias of the output layer (P_future's or D_latent's last, its weight rows
zeroed), so the same weight file gives calibrated sets in torch, numpy and CasADi.
Centers are untouched, so calibration leaves ADE / FDE as they were.
"""
from __future__ import annotations

import numpy as np

from ..data.eth_ucy import SampleSet
from ..geometry.zonotope import margin
from ..networks import szn
from .evaluate import esn_predict, ppn_predict_mean
from .tensors import esn_arrays, midpoints, ppn_arrays

BOX_GENERATORS = (2, 3)   # generator columns replaced by the calibrated box
OUTPUT_BLOCK = {'ppn': 'P_future', 'esn': 'D_latent'}   # the block whose last layer emits


def with_box(gens: np.ndarray, r: float) -> np.ndarray:
    """Generators (..., 2, 4) with columns 3 and 4 set to (r, 0) and (0, r)."""
    out = gens.copy()
    out[..., :, BOX_GENERATORS[0]] = (r, 0.0)
    out[..., :, BOX_GENERATORS[1]] = (0.0, r)
    return out


def smallest_box(centers, gens, points, coverage: float, tol: float = 1e-4) -> float:
    """Bisection on r: coverage of ``points`` by Z(c, [g1 g2 r e_x r e_y]) is monotone."""
    lo, hi = 0.0, 1.0
    while (margin(centers, with_box(gens, hi), points) <= 0).mean() < coverage:
        hi *= 2
        if hi > 1e3:
            raise RuntimeError('coverage target unreachable')
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if (margin(centers, with_box(gens, mid), points) <= 0).mean() >= coverage:
            hi = mid
        else:
            lo = mid
    return hi


def z0_sets(model: str, params, samples: SampleSet, nbr_summary=None):
    """z = 0 centers (R, 7, 2), generators (R, 7, 2, 4) and ground-truth midpoints of
    every row of ``model`` (PPN: (ego, neighbour) pairs; ESN: egos, with the neighbour
    futures ``nbr_summary``, default the ground truth)."""
    if model == 'ppn':
        a = ppn_arrays(samples)
        out = ppn_predict_mean(params, a)[1]
    else:
        a = esn_arrays(samples, nbr_summary, kind=szn.nbr_input_of(params))
        out = esn_predict(params, a)
    centers, gens = szn.decode_numpy(out)
    return centers, gens, midpoints(a.future)


def calibrate_generators(params: dict[str, np.ndarray], val_set: SampleSet,
                         coverage: float, model: str = 'ppn', nbr_summary=None
                         ) -> tuple[dict[str, np.ndarray], dict]:
    """Calibrated copy of ``model``'s ``params`` and a report (box sizes, coverage);
    ``nbr_summary``: ESN's neighbour futures (:func:`z0_sets`)."""
    centers, gens, mid = z0_sets(model, params, val_set, nbr_summary)
    before = (margin(centers, gens, mid) <= 0).mean(0)
    radii = [smallest_box(centers[:, i], gens[:, i], mid[:, i], coverage)
             for i in range(szn.N_ZONO)]
    scaled = {k: v.copy() for k, v in params.items()}
    block = OUTPUT_BLOCK[model]
    last = len(szn.ARCHITECTURES[model][block]) - 2
    W, b = scaled[f'{block}.{last}.W'], scaled[f'{block}.{last}.b']
    for i, r in enumerate(radii):
        for col, value in zip(BOX_GENERATORS, ((r, 0.0), (0.0, r))):
            row = i * szn.ZONO_WIDTH + 2 + 2 * col
            W[row:row + 2] = 0.0
            b[row:row + 2] = value
    after = [float((margin(centers[:, i], with_box(gens[:, i], r), mid[:, i]) <= 0).mean())
             for i, r in enumerate(radii)]
    return scaled, {'target_coverage': coverage, 'box_half_width_m': radii,
                    'val_coverage_before': before.tolist(), 'val_coverage_after': after,
                    'rows': int(len(mid))}
