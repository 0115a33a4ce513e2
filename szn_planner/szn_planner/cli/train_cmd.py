"""Train PPN or ESN on an ETH/UCY leave-one-out split and write the weights.

Writes DIR/<model>_<heldout>[_nostl].npz (float64 arrays, no pickle) and a JSON card
beside it with the full config, the SHA-256 of every data file read, the bad-data
counts, the validation metrics of the selected checkpoint and the wall time. The
checkpoint with the lowest validation ADE (z = 0) is kept; test data is never read.

Example:
  szn train --model esn --heldout univ --out out/weights
  szn train --model esn --no-stl --out out/weights     # the ablation without STL losses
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
    parser.add_argument('--out', type=Path, required=True, help='output folder')
    parser.add_argument('--seed', type=int, default=0)
    parser.add_argument('--epochs', type=int, default=None,
                        help='default: 500 (esn) / 150 (ppn), about 8 min each here')
    parser.add_argument('--coverage', type=float, default=0.9,
                        help='PPN: size each horizon step\'s calibration box so that this '
                             'fraction of the validation ground-truth midpoints lies in the '
                             'z = 0 zonotopes (0 turns the calibration off)')
    parser.add_argument('--quiet', action='store_true', help='no progress bar')


def run(args: argparse.Namespace) -> int:
    from ..data.eth_ucy import DataError, load_split
    from ..learning.calibrate import calibrate_generators
    from ..learning.train import TrainConfig, train
    from ..networks.weights import save_weights
    from .common import default_data_dir, limit_threads

    limit_threads()
    data_dir = args.data_dir or default_data_dir()
    epochs = args.epochs or (500 if args.model == 'esn' else 150)
    if epochs < 1:
        print('szn train: --epochs must be at least 1', file=sys.stderr)
        return 2
    if args.no_stl and args.model != 'esn':
        print('szn train: --no-stl applies to the ESN only', file=sys.stderr)
        return 2
    if not 0 <= args.coverage < 1:
        print('szn train: --coverage must be in [0, 1)', file=sys.stderr)
        return 2
    cfg = TrainConfig(model=args.model, heldout=args.heldout, stl=not args.no_stl,
                      epochs=epochs, seed=args.seed)
    start = time.monotonic()
    try:
        train_set, train_report = load_split(data_dir, args.heldout, 'train')
        val_set, val_report = load_split(data_dir, args.heldout, 'val')
    except DataError as exc:
        print(f'szn train: {exc}', file=sys.stderr)
        return 2
    print(f'szn train: {args.model} on {args.heldout}-held-out: {len(train_set)} train / '
          f'{len(val_set)} val samples from {data_dir}')
    params, metrics = train(cfg, train_set, val_set, progress=not args.quiet)
    calibration = None
    if args.model == 'ppn' and args.coverage > 0:
        params, calibration = calibrate_generators(params, val_set, args.coverage)
        print(f'szn train: box half-widths for {args.coverage:.0%} validation coverage: '
              + ', '.join(f'{r:.2f}' for r in calibration['box_half_width_m']) + ' m')
    name = f'{args.model}_{args.heldout}' + ('_nostl' if args.model == 'esn' and args.no_stl
                                             else '')
    card = {'model': args.model, 'config': cfg.as_dict(),
            'data': {'dir': str(data_dir), 'train': train_report.as_dict(),
                     'val': val_report.as_dict()},
            'validation': {k: v for k, v in metrics.items() if k != 'history'},
            'calibration': calibration,
            'history': metrics['history'], 'wall_time_s': time.monotonic() - start}
    out = Path(args.out)
    save_weights(out / f'{name}.npz', args.model, params, card)
    (out / f'{name}.json').write_text(json.dumps(card, indent=1))
    print(f'szn train: wrote {out / name}.npz (val ADE z=0 {metrics["val_ade_z0"]:.3f} m at '
          f'epoch {metrics["best_epoch"]}, {card["wall_time_s"]:.0f} s)')
    return 0
