#!/usr/bin/env python3
"""How much of a fault report's "unavoidable" is the search grid's doing.

    python tools/fault_grid_check.py out/fault/envelope_invisible.json \
        out/fault/envelope_invisible_faults.json [--samples 20000]

The first file is the bench JSON of a ``szn bench ... --fault-report`` run (its trials
hold the fault windows), the second that report. For every event of class (a) and every k
(touchdowns before it) it searches again: the finer
grid ``szn_bench.fault_search.FINE`` for k <= 2 (it grows as the grid's size to the power
k + 1: k = 3 takes minutes), and ``--samples`` random sequences in the envelope for every
k. Printed: the (event, k) pairs checked, the escapes each way found, and the events of
class (a) that have an escape from some k (the over-estimate the report's (a) carries at
least). It measures and prints; it asserts nothing.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from tqdm import tqdm

from szn_bench.episode import robot_lip
from szn_bench.fault_search import find_escape, FINE, sample_escape
from szn_bench.trial import CrowdSnapshot, TrialSpec


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('bench', type=Path, help='the bench JSON (--json) of the run')
    parser.add_argument('report', type=Path, help='its --fault-report JSON')
    parser.add_argument('--samples', type=int, default=20_000)
    args = parser.parse_args()
    bench, report = json.loads(args.bench.read_text()), json.loads(args.report.read_text())
    windows = {(p, t['spec']['seed'], w['step']): (t['spec'], w)
               for p, trials in bench['trials'].items() for t in trials
               for w in t.get('fault_windows', [])}
    pairs = fine = sampled = 0
    flipped = []
    for e in tqdm([e for e in report['events'] if e['category'] == 'unavoidable'],
                  desc='class (a) events'):
        spec, w = windows[(e['planner'], e['seed'], e['step'])]
        lip = robot_lip(TrialSpec(**spec))
        crowd = [CrowdSnapshot(**c) for c in w['crowd']]
        escaped = False
        for k, unavoidable in e['unavoidable_from'].items():
            if not unavoidable:
                continue
            j = e['step'] - int(k) - w['first']
            x0, snaps = w['states'][j], crowd[j:e['step'] - w['first'] + 2]
            pairs += 1
            by_grid = int(k) <= 2 and find_escape(lip, x0, snaps, FINE).avoidable
            by_samples = sample_escape(lip, x0, snaps, args.samples).avoidable
            fine += by_grid
            sampled += by_samples
            escaped |= by_grid or by_samples
        if escaped:
            flipped.append((e['planner'], e['seed'], e['step']))
    n_a = sum(e['category'] == 'unavoidable' for e in report['events'])
    print(f'{args.report}: {pairs} (event, k) pairs of class (a); the fine grid '
          f'(k <= 2) found {fine}, {args.samples} samples found {sampled}; '
          f'{len(flipped)} of {n_a} class (a) events have an escape: {flipped}')


if __name__ == '__main__':
    main()
