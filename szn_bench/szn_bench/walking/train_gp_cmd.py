"""Collect LIP model-error data from simulated walking and fit the GP the planner uses.

Walks random-command runs (speed random walk in [0, 1] m/s, |dv| <= 0.2 per step, turns up
to +-0.2 rad per step) in the in-process loop; per step the input is (v at the touchdown,
commanded v, commanded heading change) and the output the actual next CoM position minus
the planner's LIP prediction (szn_planner.lip), in the heading frame. Fits a scikit-learn
GP per output on the training runs and reports its error on separate held-out runs
(other seeds). Writes OUT (npz arrays only, no pickle) and a JSON card beside it.

Example:
  szn train-gp                                     # -> out/gp/model_error_gp.npz
  szn train-gp --out szn_description/config/model_error_gp.npz   # the shipped GP
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

HELP = 'fit the LIP model-error GP from simulated walking (safe npz + JSON card)'


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument('--out', type=Path, default=Path('out/gp/model_error_gp.npz'))
    parser.add_argument('--runs', type=int, default=4, help='training runs')
    parser.add_argument('--heldout-runs', type=int, default=1, help='held-out runs')
    parser.add_argument('--steps', type=int, default=150, help='steps per run')
    parser.add_argument('--max-train', type=int, default=400,
                        help='subsample the training steps to at most this many')
    parser.add_argument('--seed', type=int, default=0)
    parser.add_argument('--data', type=Path, default=None,
                        help='also write the collected samples (npz) here')
    parser.add_argument('--quiet', action='store_true', help='no progress bar')


def run(args: argparse.Namespace) -> int:
    import numpy as np
    from tqdm import tqdm

    from szn_planner.model_error import INPUTS, ModelErrorGP, OUTPUTS

    from .model_error_fit import collect, fit, save_gp
    if min(args.runs, args.heldout_runs) < 1 or args.steps < 10 or args.max_train < 10:
        print('szn train-gp: need --runs, --heldout-runs >= 1, --steps, --max-train >= 10',
              file=sys.stderr)
        return 2
    t0 = time.time()
    total = (args.runs + args.heldout_runs) * args.steps
    with tqdm(total=total, unit='step', disable=args.quiet, file=sys.stderr) as bar:
        def tick(k: int) -> None:
            bar.update(1)
        X, Y, falls = collect(args.runs, args.steps, seed=2 * args.seed + 1, on_step=tick)
        Xh, Yh, falls_h = collect(args.heldout_runs, args.steps, seed=2 * args.seed + 2,
                                  on_step=tick)
    if args.data is not None:
        args.data.parent.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(args.data, X=X, Y=Y, X_heldout=Xh, Y_heldout=Yh)
    rng = np.random.default_rng(args.seed)
    keep = np.sort(rng.permutation(len(X))[:args.max_train])
    arrays = fit(X[keep], Y[keep], seed=args.seed)
    gp = ModelErrorGP(arrays)
    mean, std = gp.predict(Xh)
    err = Yh - mean
    card = {
        'inputs': list(INPUTS), 'outputs': list(OUTPUTS), 'units': 'inputs m/s, m/s, rad; '
        'outputs m, heading frame of step q (sagittal, lateral)',
        'training_samples': int(len(keep)), 'collected_training_samples': int(len(X)),
        'heldout_samples': int(len(Xh)), 'falls': int(falls + falls_h),
        'seed': args.seed, 'runs': args.runs, 'heldout_runs': args.heldout_runs,
        'steps_per_run': args.steps,
        'heldout': {name: {
            'rmse_gp_mean': float(np.sqrt(np.mean(err[:, j] ** 2))),
            'rmse_zero': float(np.sqrt(np.mean(Yh[:, j] ** 2))),
            'mean_std': float(np.mean(std[:, j])),
            'coverage_2std': float(np.mean(np.abs(err[:, j]) <= 2 * std[:, j]))}
            for j, name in enumerate(OUTPUTS)},
        'kernels': {name: {'constant': float(arrays[f'{name}/constant']),
                           'length_scale': arrays[f'{name}/length_scale'].tolist(),
                           'noise': float(arrays[f'{name}/noise'])} for name in OUTPUTS},
        'wall_time_s': round(time.time() - t0, 1),
    }
    save_gp(args.out, arrays, card)
    for name, h in card['heldout'].items():
        print(f'{name}: held-out RMSE {h["rmse_gp_mean"]:.4f} m (zero model '
              f'{h["rmse_zero"]:.4f} m), mean std {h["mean_std"]:.4f} m, '
              f'|err| <= 2 std on {100 * h["coverage_2std"]:.0f} %')
    print(f'{card["training_samples"]} training / {card["heldout_samples"]} held-out steps, '
          f'{card["falls"]} falls; wrote {args.out} and {args.out.with_suffix(".json")}')
    return 0
