#!/usr/bin/env python3
"""How well PPN's sets cover a benchmark crowd, with and without the online calibration.

    python tools/prediction_coverage.py [--crowd social_force|orca|replay] [--trials 6]
                                        [--steps 60] [--set-coverage 0.9]

A blind robot walks from the paper's start toward its goal (the crowd sees it unless
``--invisible`` or replay); at every 0.4 s step the pedestrians within 4 m are predicted
from their 8-step histories, exactly as in ``szn bench``. Printed per horizon step h:
the share of later observed positions inside the predicted set (PPN's own, and after
the online calibration when ``--set-coverage`` > 0, and PPN's set moved to the
touchdown position :func:`szn_planner.networks.szn.touchdown_centers` estimates), the
90 % quantile of the distance by which they fell outside PPN's set (the radius the
calibration converges to), and the median error at h = 1 of the set centers (half a step
later than the position by construction), of the touchdown estimate and of a
constant-velocity extrapolation.
It measures and prints; it asserts nothing.
"""
from __future__ import annotations

import argparse

import numpy as np

from szn_planner.geometry.zonotope import margin
from szn_planner.lip import LipParams
from szn_planner.lip import rollout, toward_goal_controls
from szn_planner.networks import szn
from szn_planner.networks.shipped import resolve
from szn_planner.prediction import PedestrianPredictor
from szn_planner.set_calibration import distance_to_zonotope, OnlineSetCalibration
from szn_bench.episode import histories
from szn_sim.crowd import make_crowd
from szn_sim.crowd.scene import Scene

HORIZON = 4      # the planner's N


def run(args: argparse.Namespace) -> None:
    lip, T = LipParams(), 0.4
    inside_raw = [[] for _ in range(HORIZON)]
    inside_cal = [[] for _ in range(HORIZON)]
    inside_td = [[] for _ in range(HORIZON)]
    miss = [[] for _ in range(HORIZON)]
    err_ppn, err_td, err_cv = [], [], []
    for trial in range(args.trials):
        rng = np.random.default_rng(args.seed + trial)
        scene = Scene.paper().with_robot_start(rng)
        params = {} if args.sf_factor is None else {
            'forces': {'social_force': {'factor': args.sf_factor}}}
        crowd = make_crowd(args.crowd, 30, rng, scene,
                           robot_visible=not args.invisible and args.crowd != 'replay',
                           **params)
        calibration = OnlineSetCalibration(args.set_coverage, steps=2) \
            if args.set_coverage > 0 else None
        predictor = PedestrianPredictor(resolve('ppn'), calibration=calibration)
        goal = np.asarray(scene.robot_goal, float)
        x = np.array([*scene.robot_start, 0.0, 0.0, 0.0])
        log = [dict(zip(crowd.ids.tolist(), crowd.positions))]
        # (step made, track id, centers, PPN's generators, used generators, touchdown centers)
        pending = []
        for step in range(args.steps):
            near = crowd.ids[np.linalg.norm(crowd.positions - x[:2], axis=1) <= 4.0]
            tracks = histories(log, near.tolist())
            if tracks:
                res = predictor.predict(x[:2], np.zeros(2), list(tracks.values()),
                                        time=step * T)
                for p in res.predictions:
                    pending.append((step, p.track_id, p.centers, p.generators[..., :szn.N_GEN],
                                    p.generators, szn.touchdown_centers(p.centers)))
            u = toward_goal_controls(lip, x, goal, 1)[0]
            x_next = rollout(lip, x, u[None])[1]
            crowd.step(T, x[:2], (x_next[:2] - x[:2]) / T)
            x = x_next
            log.append(dict(zip(crowd.ids.tolist(), crowd.positions)))
            seen = log[-1]
            keep = []
            for item in pending:
                made, tid, centers, raw, used, touchdown = item
                h = step - made + 1
                if tid in seen:
                    p = seen[tid]
                    if h == 1 and len(log) >= 3 and tid in log[-3]:   # seen when made, before
                        err_ppn.append(np.linalg.norm(p - centers[0]))
                        err_td.append(np.linalg.norm(p - touchdown[0]))
                        err_cv.append(np.linalg.norm(p - (2 * log[-2][tid] - log[-3][tid])))
                    inside_raw[h - 1].append(margin(centers[h - 1], raw[h - 1], p) <= 0)
                    inside_cal[h - 1].append(margin(centers[h - 1], used[h - 1], p) <= 0)
                    inside_td[h - 1].append(margin(touchdown[h - 1], raw[h - 1], p) <= 0)
                    miss[h - 1].append(distance_to_zonotope(centers[h - 1], raw[h - 1], p))
                if h < HORIZON:
                    keep.append(item)
            pending = keep
    label = 'calibrated' if args.set_coverage > 0 else '(no calibration)'
    print(f'{args.crowd}{"" if args.sf_factor is None else f" x{args.sf_factor}"}, '
          f'{"invisible" if args.invisible or args.crowd == "replay" else "visible"} robot, '
          f'{args.trials} trials x {args.steps} steps')
    print(f'{"h":>2} {"samples":>8} {"PPN inside":>11} {label + " inside":>20} '
          f'{"touchdown inside":>17} {"90 % miss radius":>17}')
    for h in range(HORIZON):
        print(f'{h + 1:>2} {len(miss[h]):>8} {100 * np.mean(inside_raw[h]):>10.1f}% '
              f'{100 * np.mean(inside_cal[h]):>19.1f}% {100 * np.mean(inside_td[h]):>16.1f}% '
              f'{np.quantile(miss[h], 0.9):>15.2f} m')
    print(f'h = 1 center error median: PPN set {np.median(err_ppn):.3f} m, its touchdown '
          f'estimate {np.median(err_td):.3f} m, constant velocity {np.median(err_cv):.3f} m')


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--crowd', default='social_force',
                        choices=['social_force', 'orca', 'replay'])
    parser.add_argument('--invisible', action='store_true')
    parser.add_argument('--sf-factor', type=float, default=None,
                        help='social force repulsion (default: the calibrated 10)')
    parser.add_argument('--trials', type=int, default=6)
    parser.add_argument('--steps', type=int, default=60)
    parser.add_argument('--seed', type=int, default=0)
    parser.add_argument('--set-coverage', type=float, default=0.9,
                        help='online calibration target (0: PPN alone)')
    run(parser.parse_args())


if __name__ == '__main__':
    main()
