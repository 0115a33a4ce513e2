"""Evaluate SZN weights on the held-out scene (the paper's Experiment 1).

Reports, on every test sample: ADE/FDE over the 7 midpoints at z = 0 (and best-of-20 for
PPN), the per-horizon displacement error, zonotope coverage of the ground-truth
midpoints and mean zonotope area, a constant-velocity baseline on the same samples,
and for ESN the STL robustness distributions (with vs without the STL losses when both
shipped ESNs are evaluated).

--model: 'ppn', 'esn' (the shipped weights; 'esn' also evaluates the shipped no-STL ESN
for the comparison and the ESN trained without neighbours, the ablation row) or a path
to a weight file. ESN reports include the neighbour use: ADE/FDE of the same weights with
the neighbour input masked, overall and on crowded samples (a neighbour within 1.5 m at t
or in the future window), with ground-truth and with PPN neighbour futures.
--dump: per-sample predictions (centers, generators) with the sample keys (scene file,
frame id at t, pedestrian id, neighbour id for PPN) and the ground truth, so every
number can be recomputed from the raw files.

Example:
  szn eval --heldout univ --model esn --json out/esn_eval.json --plots out/plots
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

HELP = 'evaluate SZN weights on a held-out scene (ADE/FDE, coverage, STL violations)'


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from .common import add_data_arguments
    add_data_arguments(parser)
    parser.add_argument('--model', required=True, help="'ppn', 'esn' or a weight file")
    parser.add_argument('--split', default='test', choices=['val', 'test'])
    parser.add_argument('--json', type=Path, default=None, help='write the metrics here')
    parser.add_argument('--dump', type=Path, default=None, help='per-sample predictions (.npz)')
    parser.add_argument('--plots', type=Path, default=None, help='folder for PNG figures')
    parser.add_argument('--seed', type=int, default=0, help='seed of the best-of-20 samples')
    parser.add_argument('--ppn', default='ppn',
                        help="ESN: the PPN whose predictions are the neighbour futures the "
                             "planner has online ('ppn': the shipped one, or a weight file)")


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from ..data.eth_ucy import DataError, load_split
    from ..learning import evaluate as ev
    from ..networks.shipped import resolve
    from ..networks.weights import WeightFileError, load_weights
    from .common import default_data_dir

    data_dir = args.data_dir or default_data_dir()
    try:
        model, params, card = load_weights(resolve(args.model))
        samples, report = load_split(data_dir, args.heldout, args.split)
        ppn_path = resolve(args.ppn)
        # the shipped PPN may be absent (a source tree without weights); a named one not
        ppn = load_weights(ppn_path)[1] if model == 'esn' and (
            ppn_path.is_file() or args.ppn != 'ppn') else None
    except (WeightFileError, DataError) as exc:
        print(f'szn eval: {exc}', file=sys.stderr)
        return 2
    result = {'model': model, 'weights': str(resolve(args.model)), 'split': args.split,
              'heldout': args.heldout, 'data': report.as_dict(),
              'trained_on': card.get('config', {}).get('heldout'),
              'ppn_weights': str(ppn_path) if ppn is not None else None}
    keys = {'scene': samples.scene, 'frame': samples.frame, 'ped_id': samples.ped_id}
    compare = None
    if model == 'ppn':
        metrics, dump = ev.evaluate_ppn(params, samples, seed=args.seed, progress=True)
    else:
        metrics, dump = ev.evaluate_esn(params, samples, ppn,
                                        card.get('config', {}).get('neighbours', True))
        if args.model == 'esn' and resolve('esn_nostl').is_file():
            metrics['without_stl_losses'], compare = ev.evaluate_esn(
                load_weights(resolve('esn_nostl'))[1], samples)
        if args.model == 'esn' and resolve('esn_nonbr').is_file():
            metrics['without_neighbours'] = ev.evaluate_esn(
                load_weights(resolve('esn_nonbr'))[1], samples, neighbours=False)[0]
    result['metrics'] = metrics
    print(json.dumps(_headline(model, metrics), indent=1))
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(result, indent=1))
    if args.dump:
        args.dump.parent.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(args.dump, **keys, **{k: np.asarray(v, dtype=np.float32)
                                                  if np.asarray(v).dtype.kind == 'f' else v
                                                  for k, v in dump.items()})
    if args.plots:
        from ..learning.plots import plot_eval
        for path in plot_eval(args.plots, model, metrics, dump, samples, compare):
            print(f'szn eval: wrote {path}')
    return 0


def _headline(model: str, m: dict) -> dict:
    if model == 'ppn':
        return {'ppn_z0': {k: m['z0'][k] for k in ('ade', 'fde', 'coverage', 'mean_area_m2')},
                'ppn_best_of_20': m['best_of_20'],
                'ppn_sample_mean_of_20': {k: m['sample_mean_of_20'][k] for k in ('ade', 'fde')},
                'constant_velocity': {k: m['constant_velocity'][k] for k in ('ade', 'fde')}}
    out = {'esn_z0': {k: m['z0_gt_neighbours'][k] for k in ('ade', 'fde', 'coverage')},
           'stl_violation_rate': {k: v['violation_rate'] for k, v in m['stl'].items()},
           'constant_velocity': {k: m['constant_velocity'][k] for k in ('ade', 'fde')}}
    use = m['neighbour_use_gt']['crowded']
    out['esn_crowded_ade_used_masked'] = [use['ade_used'], use['ade_masked']]
    if 'z0_ppn_neighbours' in m:
        out['esn_z0_ppn_neighbours'] = {k: m['z0_ppn_neighbours'][k] for k in ('ade', 'fde')}
    if 'without_neighbours' in m:
        out['esn_z0_trained_without_neighbours'] = {
            k: m['without_neighbours']['z0_gt_neighbours'][k] for k in ('ade', 'fde')}
    if 'without_stl_losses' in m:
        out['stl_violation_rate_without_stl_losses'] = {
            k: v['violation_rate'] for k, v in m['without_stl_losses']['stl'].items()}
    return out
