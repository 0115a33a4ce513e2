"""Experiment 1 metrics of the SZN (paper Sec. IX-B) on a held-out split.

Predictions run on the numpy backend; STL robustness reuses the training definition
(torch) so that evaluation and the loss cannot drift apart.

Displacement errors are over the 7 midpoints of the 8-step future (paper footnote: the
zonotope centers target the midpoints of T_[1,8]); FDE is the last midpoint's error.
Coverage is the fraction of ground-truth midpoints inside their own zonotope.
"""
from __future__ import annotations

import numpy as np

from ..data.eth_ucy import SampleSet
from ..geometry.zonotope import area, margin
from ..networks import szn
from ..networks.backends import NUMPY
from .losses import stl_robustness
from .tensors import ESNArrays, PPNArrays, crowded, esn_arrays, midpoints, ppn_arrays


def ppn_predict(params, a: PPNArrays, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Endpoints (..., 2) and 70 outputs (..., 70); z broadcasts against the rows."""
    past = np.broadcast_to(a.past, z.shape[:-1] + (16,))
    nxt = np.broadcast_to(a.ego_next, z.shape[:-1] + (2,))
    return szn.ppn_decode(params, NUMPY, past, nxt, z)


def ppn_predict_mean(params, a: PPNArrays) -> tuple[np.ndarray, np.ndarray]:
    """The planner's prediction (:func:`szn.ppn_mean`): endpoints and 70 outputs."""
    return szn.ppn_mean(params, NUMPY, a.past, a.ego_next)


def esn_predict(params, a: ESNArrays, z: np.ndarray | None = None) -> np.ndarray:
    z = np.zeros((len(a.goal), szn.N_Z)) if z is None else z
    return szn.esn_decode(params, NUMPY, a.nbr, a.goal, a.ego_next, z)


def point_metrics(centers: np.ndarray, future: np.ndarray) -> dict:
    """ADE/FDE and the per-horizon mean error of centers (N, 7, 2) against midpoints."""
    err = np.linalg.norm(centers - midpoints(future), axis=-1)
    return {'ade': float(err.mean()), 'fde': float(err[:, -1].mean()),
            'per_horizon': err.mean(0).tolist(), 'n': int(len(err))}


def zonotope_metrics(centers, gens, future) -> dict:
    inside = margin(centers, gens, midpoints(future)) <= 0
    areas = area(gens)
    return {'coverage': float(inside.mean()), 'coverage_per_horizon': inside.mean(0).tolist(),
            'mean_area_m2': float(areas.mean()), 'area_per_horizon_m2': areas.mean(0).tolist()}


def constant_velocity(past: np.ndarray) -> np.ndarray:
    """Future positions (N, 8, 2) at the last observed velocity."""
    v = past[:, -1] - past[:, -2]
    k = np.arange(1, 9)[None, :, None]
    return past[:, -1, None, :] + k * v[:, None, :]


def stl_robustness_np(centers: np.ndarray) -> dict[str, np.ndarray]:
    """STL robustness per sample (losses.stl_robustness, the training definition)."""
    import torch
    rho = stl_robustness(torch.from_numpy(np.ascontiguousarray(centers, dtype=np.float64)))
    return {k: v.numpy() for k, v in rho.items()}


def stl_summary(rho: dict[str, np.ndarray]) -> dict:
    out = {}
    for k, r in rho.items():
        out[k] = {'violation_rate': float((r < 0).mean()), 'mean_violation': float(
            np.maximum(-r, 0).mean()), 'quantiles': np.quantile(r, [0.05, 0.25, 0.5, 0.75,
                                                                    0.95]).tolist()}
    return out


def evaluate_ppn(params, samples: SampleSet, n_best_of: int = 20, seed: int = 0,
                 progress: bool = False) -> tuple:
    """Metrics and per-row predictions of PPN on every (ego, neighbour) pair."""
    from tqdm import tqdm
    a = ppn_arrays(samples)
    endpoint, out = ppn_predict_mean(params, a)
    centers, gens = szn.decode_numpy(out)
    mid = midpoints(a.future)
    rng = np.random.default_rng(seed)
    best_ade = np.full(len(a.past), np.inf)
    best_fde = np.full(len(a.past), np.inf)
    best_end = np.full(len(a.past), np.inf)
    cover_any = np.zeros(len(a.past))
    center_sum = np.zeros_like(centers)
    for _ in tqdm(range(n_best_of), desc='PPN best-of-%d' % n_best_of, unit='sample',
                  disable=not progress):
        e_k, out_k = ppn_predict(params, a, rng.standard_normal((len(a.past), szn.N_Z)))
        c_k, g_k = szn.decode_numpy(out_k)
        center_sum += c_k
        err = np.linalg.norm(c_k - mid, axis=-1)
        best_ade = np.minimum(best_ade, err.mean(-1))
        best_fde = np.minimum(best_fde, err[:, -1])
        best_end = np.minimum(best_end, np.linalg.norm(e_k - a.future[:, -1], axis=-1))
        cover_any = np.maximum(cover_any, (margin(c_k, g_k, mid) <= 0).mean(-1))
    cv = constant_velocity(a.past.reshape(-1, 8, 2))
    metrics = {
        'z0': {**point_metrics(centers, a.future), **zonotope_metrics(centers, gens, a.future),
               'endpoint_fde': float(np.linalg.norm(endpoint - a.future[:, -1], axis=-1).mean())},
        f'best_of_{n_best_of}': {'ade': float(best_ade.mean()), 'fde': float(best_fde.mean()),
                                 'endpoint_fde': float(best_end.mean()),
                                 'coverage_best_sample': float(cover_any.mean())},
        # the mean of the same samples, a deterministic alternative to z = 0 (issue 15)
        f'sample_mean_of_{n_best_of}': point_metrics(center_sum / max(n_best_of, 1),
                                                     a.future),
        'constant_velocity': point_metrics(midpoints(cv), a.future),
    }
    if 'P_point.0.W' in params:     # 'z0' is the point head's; the CVAE's own z = 0 too
        cvae_end, cvae_out = ppn_predict(params, a, np.zeros((len(a.past), szn.N_Z)))
        metrics['cvae_z0'] = {
            **point_metrics(szn.decode_numpy(cvae_out)[0], a.future),
            'endpoint_fde': float(np.linalg.norm(cvae_end - a.future[:, -1], axis=-1).mean())}
    dump = {'centers': centers, 'generators': gens, 'endpoint': endpoint,
            'gt_future': a.future, 'owner': a.owner, 'nbr_ped_id': samples.nbr_ped_id}
    return metrics, dump


def ppn_summaries(ppn_params, samples: SampleSet) -> np.ndarray:
    """PPN's z = 0 [7 centers, endpoint] (P, 16) of every neighbour: the neighbour
    futures the planner gives the ESN online."""
    endpoint, out = ppn_predict_mean(ppn_params, ppn_arrays(samples))
    c_p, _ = szn.decode_numpy(out)
    return np.concatenate([c_p, endpoint[:, None, :]], axis=1).reshape(-1, 16)


def neighbour_use(params, samples: SampleSet, centers: np.ndarray) -> dict:
    """ADE/FDE of the same weights with the neighbour input masked (zeros), overall and
    on the crowded samples (a neighbour within 1.5 m at t or in the future window),
    next to the unmasked ``centers``."""
    masked, _ = szn.decode_numpy(esn_predict(params, esn_arrays(
        samples, neighbours=False, kind=szn.nbr_input_of(params))))
    near = crowded(samples)
    out = {'crowded_fraction': float(near.mean())}
    for name, rows in (('all', slice(None)), ('crowded', near)):
        used = point_metrics(centers[rows], samples.future[rows])
        off = point_metrics(masked[rows], samples.future[rows])
        out[name] = {'n': used['n'], 'ade_used': used['ade'], 'ade_masked': off['ade'],
                     'fde_used': used['fde'], 'fde_masked': off['fde'],
                     'ade_reduction': 1.0 - used['ade'] / off['ade'] if off['ade'] else 0.0}
    return out


def evaluate_esn(params, samples: SampleSet, ppn_params=None, neighbours: bool = True) -> tuple:
    """ESN metrics at z = 0, conditioned on ground-truth neighbour futures and, when
    ``ppn_params`` is given, on PPN's z = 0 predictions (what the planner has online);
    the neighbour use (:func:`neighbour_use`) with each. ``neighbours`` False: an ESN
    trained without neighbours, whose z = 0 rows then get the masked input it was
    trained on (the ablation row)."""
    kind = szn.nbr_input_of(params)
    a = esn_arrays(samples, kind=kind, neighbours=neighbours)
    centers, gens = szn.decode_numpy(esn_predict(params, a))
    rho = stl_robustness_np(centers)
    cv = constant_velocity(samples.past)
    metrics = {
        'z0_gt_neighbours': {**point_metrics(centers, a.future),
                             **zonotope_metrics(centers, gens, a.future)},
        'neighbour_use_gt': neighbour_use(params, samples, centers),
        'stl': stl_summary(rho),
        'stl_ground_truth': stl_summary(stl_robustness_np(midpoints(a.future))),
        'constant_velocity': point_metrics(midpoints(cv), a.future),
    }
    if ppn_params is not None and neighbours:
        online = esn_arrays(samples, ppn_summaries(ppn_params, samples), kind=kind)
        c_online, g_online = szn.decode_numpy(esn_predict(params, online))
        metrics['z0_ppn_neighbours'] = {**point_metrics(c_online, a.future),
                                        **zonotope_metrics(c_online, g_online, a.future)}
        metrics['neighbour_use_ppn'] = neighbour_use(params, samples, c_online)
    dump = {'centers': centers, 'generators': gens, 'gt_future': a.future,
            'stl_rho_vel': rho['vel'], 'stl_rho_heading': rho['heading']}
    return metrics, dump
