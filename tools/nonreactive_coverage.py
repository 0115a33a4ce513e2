#!/usr/bin/env python3
"""How often the bench's crowds stay inside the shipped non-reactive sets.

    python tools/nonreactive_coverage.py [--crowd social_force | replay] [--seeds 20]
        [--steps 100]

The non-reactive sets (``szn_planner.nonreactive``) are calibrated on ETH/UCY to hold 99 %
of real people's positions 0.4-3.2 s ahead. The braking branch keeps out of them, so a
crowd whose people leave them more often voids the branch more often. This walks the
crowd of each ``szn bench`` seed (the robot invisible and far away) for ``--steps``
walking steps of 0.4 s, takes every pedestrian seen at 6 consecutive samples (two for
the velocity, four ahead), and prints, per horizon step, the shipped radius, the share of
true positions inside it and the quantiles of the distance to the constant-velocity
extrapolation. It measures and prints; it asserts nothing.
"""
from __future__ import annotations

import argparse

import numpy as np
from tqdm import tqdm

from szn_bench.episode import trial_scene
from szn_bench.trial import TrialSpec
from szn_planner.nonreactive import errors, SHIPPED

AHEAD = 4                   # horizon steps evaluated (0.4 .. 1.6 s: the braking branch)
SUBSTEPS = 4                # crowd steps of 0.1 s per walking step
FAR = np.array([1e3, 1e3])  # where the (invisible) robot stands [m]


def samples(crowd_kind: str, seed: int, steps: int) -> tuple[np.ndarray, np.ndarray]:
    """(past (S, 2, 2), future (S, AHEAD, 2)) of the crowd of one bench seed [m]."""
    spec = TrialSpec(planner='decoupled', seed=seed, crowd=crowd_kind, visible=False)
    _, crowd = trial_scene(spec)
    frames = []
    for _ in range(steps):
        frames.append(dict(zip(crowd.ids.tolist(), crowd.positions.copy())))
        for _ in range(SUBSTEPS):
            crowd.step(0.1, FAR, np.zeros(2))
    past, future = [], []
    for k in range(1, len(frames) - AHEAD):
        for i in frames[k]:
            if all(i in frames[j] for j in range(k - 1, k + AHEAD + 1)):
                past.append([frames[k - 1][i], frames[k][i]])
                future.append([frames[j][i] for j in range(k + 1, k + AHEAD + 1)])
    return np.array(past).reshape(-1, 2, 2), np.array(future).reshape(-1, AHEAD, 2)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--crowd', choices=('social_force', 'replay'), default='social_force')
    parser.add_argument('--seeds', type=int, default=20, help='bench seeds 0..N-1')
    parser.add_argument('--steps', type=int, default=100, help='walking steps per seed')
    args = parser.parse_args()
    if args.seeds < 1 or args.steps < AHEAD + 2:
        parser.error(f'--seeds must be >= 1 and --steps >= {AHEAD + 2}')
    parts = [samples(args.crowd, s, args.steps)
             for s in tqdm(range(args.seeds), desc='seeds', unit='seed')]
    past = np.concatenate([p for p, _ in parts])
    future = np.concatenate([f for _, f in parts])
    err = errors(past, future, SHIPPED.step_duration)
    t = SHIPPED.step_duration * np.arange(1, AHEAD + 1)
    radius = SHIPPED.radius(t)
    print(f'{args.crowd}, seeds 0-{args.seeds - 1}, {len(past)} samples')
    print('ahead [s]      ' + ''.join(f'{x:8.1f}' for x in t))
    print('radius [m]     ' + ''.join(f'{x:8.2f}' for x in radius))
    print('inside         ' + ''.join(f'{x:8.1%}' for x in (err <= radius).mean(0)))
    for q in (0.9, 0.99, 0.999):
        print(f'q{q:<6} [m]    ' + ''.join(f'{x:8.2f}' for x in np.quantile(err, q, 0)))


if __name__ == '__main__':
    main()
