"""Crowd density and cost growth (`szn bench --density-sweep 10,30,60,120 --out DIR`).

The paper's 14 x 14 m open space with 10 to 120 social-force pedestrians: for each count
the same trials (seeds ``seed`` .. ``seed + trials - 1``) of one MPC planner through the
robot's pipeline (:func:`szn_bench.episode.run_trial`), and per count the solve time
(p50 / p99 over every solve), the touchdown latency (prediction + solve, what the low
level waits for), the touchdowns whose latency exceeded one walking step (the low level
would have latched no new command at the next touchdown: a touchdown without a command),
the number of pedestrians each solve was given, and safety (safe %, at-fault %),
success and fallbacks, for each planner of ``--planners`` (those that solve: the MPC
planners). Writes ``density.json`` and ``density.png`` into the folder.

How a dense crowd reaches the planner: ``szn_prediction`` predicts at most
``max_pedestrians`` (30) tracks within ``sensory_radius`` (4 m), nearest first, and
``szn_mpc`` plans among at most ``max_predicted_pedestrians`` (30) of them; the rest are
counted, not planned around. At 120 people in 196 m^2 (0.61 /m^2) about 31 are within
4 m, so the cap drops the farthest one or two, ~3.9 m away: farther than a person at
1.4 m/s and the robot at 0.7 m/s close in the 1.6 s horizon plus the 0.5 m safety
distance (3.9 m). The QP's cost therefore stops growing with the crowd at about 30
pedestrians; the sweep measures that.
"""
from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np

from .trial import TrialResult, TrialSpec

COUNTS = (10, 30, 60, 120)
MAX_PEDESTRIANS = 120      # what the 14 x 14 m scene spawns 0.8 m apart without trouble


def parse_counts(text: str) -> list[int]:
    """'10,30,60,120' -> [10, 30, 60, 120]; ValueError (one line) for anything else."""
    try:
        counts = [int(c) for c in text.split(',') if c.strip()]
    except ValueError:
        raise ValueError(f'--density-sweep: expected comma-separated integers, got {text!r}') \
            from None
    if not counts or any(not 1 <= c <= MAX_PEDESTRIANS for c in counts):
        raise ValueError(f'--density-sweep: counts must be 1..{MAX_PEDESTRIANS}, got {text!r}')
    return sorted(set(counts))


def _percentile(values, q: float) -> float | None:
    v = np.asarray(values, float)
    return float(np.percentile(v, q)) if len(v) else None


def summarize_count(trials: list[TrialResult], deadline: float) -> dict:
    """The sweep's metrics of the trials at one crowd size; ``deadline``: one walking
    step [s] (a touchdown whose prediction + solve took longer had no command)."""
    solve = [s for t in trials for s in t.solve_times]
    latency = [s for t in trials for s in t.touchdown_times]
    planned = [n for t in trials for n in t.pedestrians_planned]
    fallbacks = [f for t in trials for f in t.fallbacks]
    n = max(len(trials), 1)
    return {
        'trials': len(trials),
        'solves': len(solve),
        'solve_time_p50_s': _percentile(solve, 50),
        'solve_time_p99_s': _percentile(solve, 99),
        'solve_time_max_s': max(solve) if solve else None,
        'touchdown_latency_p50_s': _percentile(latency, 50),
        'touchdown_latency_p99_s': _percentile(latency, 99),
        'touchdowns_without_command': int(sum(s > deadline for s in latency)),
        'pedestrians_planned_mean': float(np.mean(planned)) if planned else 0.0,
        'pedestrians_planned_max': int(max(planned)) if planned else 0,
        'safe_rate': sum(t.safe for t in trials) / n,
        'at_fault_rate': sum(t.at_fault_intrusions > 0 for t in trials) / n,
        'success_rate': sum(t.reached for t in trials) / n,
        'fallback_rate': (sum(f != 0 for f in fallbacks) / len(fallbacks)) if fallbacks
        else None,
        'min_distance_median_m': _percentile([t.min_distance for t in trials], 50),
    }


def run_sweep(specs: list[TrialSpec], counts: list[int], trials: int, workers,
              step_duration: float) -> dict[str, dict[int, dict]]:
    """For each planner of ``specs`` (one spec each) and each count, the
    :func:`summarize_count` of ``trials`` trials with that many pedestrians and seeds
    ``spec.seed`` + i, run on ``workers`` (a :class:`szn_bench.parallel.Workers`)."""
    from .episode import run_trial
    from .parallel import parallel_map

    runs = [replace(spec, pedestrians=n, seed=spec.seed + i)
            for spec in specs for n in counts for i in range(trials)]
    done = iter(parallel_map(run_trial, runs, workers, 'trials', 'trial'))
    return {spec.planner: {n: summarize_count([next(done) for _ in range(trials)],
                                              step_duration) for n in counts}
            for spec in specs}


def plot(results: dict[str, dict[int, dict]], path: Path, title: str) -> None:
    """Solve time p50 / p99 (and the touchdown latency's p99) and safety against the
    number of pedestrians, one colour per planner."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    fig, (ax_t, ax_s) = plt.subplots(1, 2, figsize=(11, 4))
    counts: list[int] = []
    for k, (planner, per_count) in enumerate(results.items()):
        counts = sorted(per_count)
        colour = f'C{k}'

        def series(key: str, scale: float) -> list[float]:
            return [math.nan if per_count[n][key] is None else per_count[n][key] * scale
                    for n in counts]
        ax_t.plot(counts, series('solve_time_p50_s', 1e3), 'o-', color=colour,
                  label=f'{planner} solve p50')
        ax_t.plot(counts, series('solve_time_p99_s', 1e3), 's-', color=colour, alpha=0.6,
                  label=f'{planner} solve p99')
        ax_t.plot(counts, series('touchdown_latency_p99_s', 1e3), '^:', color=colour,
                  alpha=0.6, label=f'{planner} prediction + solve p99')
        ax_s.plot(counts, series('safe_rate', 100), 'o-', color=colour,
                  label=f'{planner} safe')
        ax_s.plot(counts, series('at_fault_rate', 100), 's--', color=colour,
                  label=f'{planner} at fault')
        ax_s.plot(counts, series('success_rate', 100), '^:', color=colour,
                  label=f'{planner} success')
    ax_t.axhline(80, color='tab:red', ls=':', lw=1, label='80 ms')
    ax_t.set_ylabel('time [ms]')
    ax_s.set_ylabel('% of trials')
    ax_s.set_ylim(-5, 105)
    for ax in (ax_t, ax_s):
        ax.set_xlabel('pedestrians in 14 x 14 m')
        ax.set_xscale('log')
        ax.set_xticks(counts, [str(n) for n in counts])
        ax.minorticks_off()
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(title, fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def print_table(results: dict[str, dict[int, dict]], title: str) -> None:
    """One row per planner and crowd size."""
    print(f'\n{title}')
    print(f'{"planner":12s} {"peds":>5s} {"given":>6s} {"solve p50":>10s} {"p99":>8s} '
          f'{"td p99":>8s} {"no cmd":>6s} {"safe":>5s} {"at-fault":>8s} {"success":>7s} '
          f'{"fallb":>5s}')
    for planner, per_count in results.items():
        for n, r in sorted(per_count.items()):
            fb = r['fallback_rate']

            def ms(key: str) -> float:
                return math.nan if r[key] is None else r[key] * 1e3
            print(f'{planner:12s} {n:5d} {r["pedestrians_planned_mean"]:6.1f} '
                  f'{ms("solve_time_p50_s"):8.1f}ms {ms("solve_time_p99_s"):6.1f}ms '
                  f'{ms("touchdown_latency_p99_s"):6.1f}ms '
                  f'{r["touchdowns_without_command"]:6d} {r["safe_rate"]:5.0%} '
                  f'{r["at_fault_rate"]:8.0%} {r["success_rate"]:7.0%} '
                  + ('    -' if fb is None else f'{fb:5.0%}'))


def write(results: dict[str, dict[int, dict]], out: Path, condition: str
          ) -> tuple[Path, Path]:
    """``density.json`` (per planner, per count) and ``density.png`` in ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    js, png = out / 'density.json', out / 'density.png'
    js.write_text(json.dumps(
        {'condition': condition,
         'planners': {p: {str(n): r for n, r in sorted(c.items())}
                      for p, c in results.items()}}, indent=1))
    plot(results, png, condition)
    return js, png
