"""Train PPN or ESN on an ETH/UCY leave-one-out split and write the weights.

Writes DIR/<model>_<heldout>[_nostl][_nonbr].npz (float64 arrays, no pickle) and a JSON card
beside it with the full config, the SHA-256 of every data file read, the bad-data
counts, the validation metrics of the selected checkpoint and the wall time. The
checkpoint with the lowest validation ADE (z = 0) is kept; test data is never read.

Example:
  szn train --model esn --heldout univ --out out/weights
  szn train --model esn --no-stl --out out/weights     # the ablation without STL losses
  szn train --model esn --no-neighbours --out out/weights  # the ablation without neighbours
  szn train --model ppn --point-head --out out/weights  # CVAE + point head (not shipped)
  szn train --model ppn --point-head --cvae szn_planner/weights/ppn_univ.npz --out DIR
                                             # only a point head, on a trained PPN's CVAE
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

HELP = 'train the PPN or ESN network (writes .npz weights and a JSON card)'


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from .common import add_data_arguments
    parser.add_argument('--model', required=True, choices=['ppn', 'esn'])
    add_data_arguments(parser)
    parser.add_argument('--no-stl', action='store_true',
                        help='ESN: train without the STL locomotion losses')
    parser.add_argument('--no-neighbours', action='store_true',
                        help='ESN: train with the neighbour input masked (the ablation row '
                             'of szn eval)')
    parser.add_argument('--nbr-input', default='mean', choices=['mean', 'pooled'],
                        help="ESN: E_future's neighbour input, 'mean' (the paper's, the "
                             "neighbours' mean future path) or 'pooled' (distance-weighted "
                             "positions, velocities and futures, networks/neighbours.py)")
    parser.add_argument('--linear-skip', action='store_true',
                        help='predict residuals on a learned linear extrapolation (PPN: of '
                             'the past, P_cv; ESN: of the next step, S_cv; both initialised '
                             'to constant velocity; docs/experiments, issue 15)')
    parser.add_argument('--finetune', type=Path, default=None,
                        help='start from these weights and train only a linear skip added '
                             'at zero (PPN P_cv / ESN S_cv); the latent and the rest stay')
    parser.add_argument('--point-head', action='store_true',
                        help='PPN: train a deterministic point head (P_point) after the CVAE '
                             'for the z = 0 centers and endpoint the planner uses (not in '
                             'the shipped PPN; docs/experiments, issue 15)')
    parser.add_argument('--cvae', type=Path, default=None,
                        help='PPN with --point-head: take the CVAE from this trained PPN file '
                             'instead of training it; only the point head is trained')
    parser.add_argument('--kl-warmup', type=int, default=0,
                        help='epochs over which the KL weight ramps up from 0 (0: none)')
    parser.add_argument('--z0-weight', type=float, default=None,
                        help='weight of the z = 0 prediction\'s error in the loss, relative '
                             'to the posterior sample\'s (default 0, the plain CVAE loss; '
                             'docs/experiments, issue 15)')
    parser.add_argument('--neighbour-futures', default='ground_truth',
                        choices=['ground_truth', 'ppn'],
                        help='ESN: train on the neighbours\' true futures or on PPN\'s z = 0 '
                             'predictions of them (what the planner has online)')
    parser.add_argument('--ppn', type=Path, default=None,
                        help='PPN weights for --neighbour-futures ppn (default: OUT/'
                             'ppn_HELDOUT.npz, else the shipped PPN)')
    parser.add_argument('--out', type=Path, required=True, help='output folder')
    parser.add_argument('--seed', type=int, default=0)
    parser.add_argument('--epochs', type=int, default=None,
                        help='default: 500 (esn, about 7 min here) / 150 (ppn, 5.5 min)')
    parser.add_argument('--coverage', type=float, default=None,
                        help='size each horizon step\'s calibration box so that this '
                             'fraction of the validation ground-truth midpoints lies in the '
                             'z = 0 zonotopes (0 turns the calibration off; default 0.9, '
                             'the shipped nets\' level)')
    parser.add_argument('--quiet', action='store_true', help='no progress bar')


def run(args: argparse.Namespace) -> int:
    from ..data.eth_ucy import DataError, load_split, sha256_file
    from ..learning.calibrate import calibrate_generators
    from ..learning.losses import ZonotopeLossConfig
    from ..learning.point_head import PointHeadConfig, train_point_head
    from ..learning.train import TrainConfig, esn_neighbour_futures, train
    from ..networks.weights import WeightFileError, save_weights
    from .common import default_data_dir, limit_threads

    limit_threads()
    data_dir = args.data_dir or default_data_dir()
    epochs = args.epochs or (500 if args.model == 'esn' else 150)
    if epochs < 1:
        print('szn train: --epochs must be at least 1', file=sys.stderr)
        return 2
    if (args.no_stl or args.no_neighbours) and args.model != 'esn':
        print('szn train: --no-stl and --no-neighbours apply to the ESN only', file=sys.stderr)
        return 2
    esn = args.model == 'esn'
    if (args.point_head or args.cvae) and esn:
        print('szn train: --point-head and --cvae apply to the PPN only', file=sys.stderr)
        return 2
    if args.cvae and not args.point_head:
        print('szn train: --cvae needs --point-head (it trains only the point head)',
              file=sys.stderr)
        return 2
    z0_weight = args.z0_weight if args.z0_weight is not None else 0.0
    if not z0_weight >= 0:
        print('szn train: --z0-weight must be >= 0', file=sys.stderr)
        return 2
    coverage = args.coverage if args.coverage is not None else 0.9
    if not 0 <= coverage < 1:
        print('szn train: --coverage must be in [0, 1)', file=sys.stderr)
        return 2
    cfg = TrainConfig(model=args.model, heldout=args.heldout, stl=not args.no_stl,
                      neighbours=not args.no_neighbours, nbr_input=args.nbr_input,
                      linear_skip=args.linear_skip, kl_warmup=args.kl_warmup,
                      finetune=str(args.finetune or ''),
                      z0_weight=z0_weight,
                      neighbour_futures=args.neighbour_futures, epochs=epochs, seed=args.seed)
    start = time.monotonic()
    ppn = None
    try:
        train_set, train_report = load_split(data_dir, args.heldout, 'train')
        val_set, val_report = load_split(data_dir, args.heldout, 'val')
        if args.model == 'esn' and args.neighbour_futures == 'ppn':
            ppn = _load_ppn(args.ppn or _default_ppn(args.out, args.heldout))
        cvae = _load_ppn(args.cvae) if args.cvae else None
    except (DataError, WeightFileError) as exc:
        print(f'szn train: {exc}', file=sys.stderr)
        return 2
    print(f'szn train: {args.model} on {args.heldout}-held-out: {len(train_set)} train / '
          f'{len(val_set)} val samples from {data_dir}')
    if cvae is None:
        params, metrics = train(cfg, train_set, val_set, progress=not args.quiet,
                                ppn_params=ppn and ppn[1])
    else:       # the CVAE as trained into that file: its config and metrics go on
        source = cvae[2]
        cfg = TrainConfig(**{**source['config'], 'alpha': tuple(source['config']['alpha']),
                             'zonotope': ZonotopeLossConfig(**source['config']['zonotope'])})
        params = {k: v for k, v in cvae[1].items() if not k.startswith('P_point.')}
        metrics = {**source['validation'], 'history': source.get('history', [])}
    point_head = None
    if args.point_head:
        params, point_head = train_point_head(PointHeadConfig(seed=args.seed), params,
                                              train_set, val_set, progress=not args.quiet)
        print(f'szn train: point head val ADE {point_head["val_ade"]:.4f} m at epoch '
              f'{point_head["best_epoch"]}')
    calibration = None
    if coverage > 0:
        params, calibration = calibrate_generators(
            params, val_set, coverage, args.model,
            esn_neighbour_futures(cfg, val_set, ppn and ppn[1]) if args.model == 'esn' else None)
        print(f'szn train: box half-widths for {coverage:.0%} validation coverage: '
              + ', '.join(f'{r:.2f}' for r in calibration['box_half_width_m']) + ' m')
    name = f'{args.model}_{args.heldout}' + ('_nostl' if args.no_stl else '') \
        + ('_nonbr' if args.no_neighbours else '')
    card = {'model': args.model, 'config': cfg.as_dict(),
            'data': {'dir': str(data_dir), 'train': train_report.as_dict(),
                     'val': val_report.as_dict()},
            'validation': {k: v for k, v in metrics.items() if k != 'history'},
            'calibration': calibration,
            'neighbour_ppn': ppn and {'file': str(ppn[0]), 'sha256': sha256_file(ppn[0])},
            'cvae_from': cvae and {'file': str(cvae[0]), 'sha256': sha256_file(cvae[0])},
            'point_head': point_head,
            'history': metrics['history'], 'wall_time_s': time.monotonic() - start}
    out = Path(args.out)
    save_weights(out / f'{name}.npz', args.model, params, card)
    (out / f'{name}.json').write_text(json.dumps(card, indent=1))
    head = f', point head {point_head["val_ade"]:.3f} m' if point_head else ''
    print(f'szn train: wrote {out / name}.npz (val ADE z=0 {metrics["val_ade_z0"]:.3f} m at '
          f'epoch {metrics["best_epoch"]}{head}, {card["wall_time_s"]:.0f} s)')
    return 0


def _default_ppn(out: Path, heldout: str) -> Path:
    """The PPN trained into the same folder (make weights trains it first), else the
    shipped one."""
    from ..networks.shipped import resolve
    here = Path(out) / f'ppn_{heldout}.npz'
    return here if here.is_file() else resolve('ppn')


def _load_ppn(path: Path):
    """(path, PPN parameters, card); WeightFileError when the file holds no PPN."""
    from ..networks.weights import WeightFileError, load_weights
    model, params, card = load_weights(path)
    if model != 'ppn':
        raise WeightFileError(f'{path} holds an {model!r} network, not a PPN')
    return path, params, card
