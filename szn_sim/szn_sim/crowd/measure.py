"""Measure the benchmark crowds: cost per step and how human-like they walk.

``python -m szn_sim.crowd.measure [--pedestrians 30] [--trials 5] [--seed 0]
[--sf-factors 5.1,10]`` runs each kind in the paper's scene for 100 steps of 0.4 s with a
robot standing in the middle of the area, (7, 7), and prints per kind and robot
condition: the mean step cost [ms], the pedestrians' median speed [m/s], the mean number
in the area, the smallest pedestrian-pedestrian distance [m] (over all trials), the
median over trials of the smallest distance to the robot [m], the share of steps with a
pedestrian within 0.5 m of the robot, and the close passes: of the pedestrian pairs
within 2 m of each other that do not walk together (relative speed > 0.8 m/s), the share
closer than 0.5 m (per 0.4 s frame). The last one is how the social force's repulsion is
calibrated against the real UNIV replay. It measures and prints; it asserts nothing.
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from . import CROWD_KINDS, make_crowd, Scene

STEP = 0.4     # [s] one walking step
STEPS = 100    # the paper's episode length
PASS_RANGE, PASS_SPEED, PASS_CLOSE = 2.0, 0.8, 0.5   # close passes: [m], [m/s], [m]


def close_passes(pos: np.ndarray, vel: np.ndarray) -> tuple[int, int]:
    """(pairs within PASS_RANGE whose relative speed exceeds PASS_SPEED, i.e. not walking
    together; of them, those closer than PASS_CLOSE) in one frame."""
    if len(pos) < 2:
        return 0, 0
    iu = np.triu_indices(len(pos), 1)
    d = np.linalg.norm(pos[:, None] - pos[None], axis=2)[iu]
    rel = np.linalg.norm(vel[:, None] - vel[None], axis=2)[iu]
    passing = (rel > PASS_SPEED) & (d < PASS_RANGE)
    return int(passing.sum()), int((passing & (d < PASS_CLOSE)).sum())


def measure(kind: str, n: int, seed: int, visible: bool, **params) -> dict[str, float]:
    """One episode's statistics (see the module docstring); ``params`` go to make_crowd."""
    crowd = make_crowd(kind, n, np.random.default_rng(seed), Scene.paper(), visible, **params)
    robot = 0.5 * np.sum(crowd.scene.bounds, axis=0)
    cost, speeds, counts, pair, to_robot = [], [], [], [], []
    passes = np.zeros(2, int)
    for _ in range(STEPS):
        t = time.perf_counter()
        crowd.step(STEP, robot, (0.0, 0.0))
        cost.append(time.perf_counter() - t)
        pos = crowd.positions
        speeds.append(np.linalg.norm(crowd.velocities, axis=1))
        passes += close_passes(pos, crowd.velocities)
        counts.append(len(pos))
        if len(pos) > 1:
            d = np.linalg.norm(pos[:, None] - pos[None], axis=2)
            pair.append(d[np.triu_indices(len(pos), 1)].min())
        if len(pos):
            to_robot.append(np.linalg.norm(pos - robot, axis=1).min())
    return {'step_ms': 1e3 * float(np.mean(cost)),
            'median_speed': float(np.median(np.concatenate(speeds))),
            'mean_count': float(np.mean(counts)),
            'min_pair_distance': float(np.min(pair)) if pair else float('nan'),
            'min_robot_distance': float(np.min(to_robot)) if to_robot else float('nan'),
            'close_share': float(np.mean(np.asarray(to_robot) < 0.5)) if to_robot else 0.0,
            'passes': int(passes[0]), 'close_passes': int(passes[1])}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--pedestrians', type=int, default=30, help='crowd size')
    parser.add_argument('--trials', type=int, default=5, help='episodes per condition')
    parser.add_argument('--seed', type=int, default=0, help='seed of the first episode')
    parser.add_argument('--sf-factors', default='',
                        help='comma-separated social_force factors to compare (default: the '
                             "crowd's calibrated one)")
    args = parser.parse_args(argv)
    print(f'{"kind":<20}{"robot":<10}{"step ms":>8}{"speed":>7}{"count":>7}'
          f'{"min ped-ped":>12}{"min robot":>10}{"< 0.5 m":>9}{"close passes":>14}')
    factors = [float(f) for f in args.sf_factors.split(',') if f.strip()] or [None]
    runs = [(kind, {}) for kind in CROWD_KINDS if kind != 'social_force'] + [
        ('social_force', {} if f is None else {'forces': {'social_force': {'factor': f}}})
        for f in factors]
    for kind, params in runs:
        label = kind if not params else f'{kind} x{params["forces"]["social_force"]["factor"]}'
        for visible in ((False,) if kind == 'replay' else (True, False)):
            rows = [measure(kind, args.pedestrians, args.seed + k, visible, **params)
                    for k in range(args.trials)]
            mean = {key: np.mean([r[key] for r in rows]) for key in rows[0]}
            low = min(r['min_pair_distance'] for r in rows)
            near = np.median([r['min_robot_distance'] for r in rows])
            close = sum(r['close_passes'] for r in rows) / max(1, sum(r['passes'] for r in rows))
            print(f'{label:<20}{"visible" if visible else "invisible":<10}'
                  f'{mean["step_ms"]:>8.2f}{mean["median_speed"]:>7.2f}'
                  f'{mean["mean_count"]:>7.1f}{low:>12.2f}{near:>10.2f}'
                  f'{100 * mean["close_share"]:>8.1f}%{100 * close:>13.1f}%')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
