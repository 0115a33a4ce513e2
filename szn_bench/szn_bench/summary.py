"""Benchmark metrics over trials, and the paper's figures (4-panel, storyboard)."""
from __future__ import annotations

from collections import Counter
from pathlib import Path

import numpy as np

from szn_bench.safety import fallback_rate

from .trial import TrialResult


def _stats(values) -> dict:
    v = np.asarray(values, dtype=float)
    if not len(v):
        return {'n': 0}
    return {'n': int(len(v)), 'median': float(np.median(v)), 'mean': float(v.mean()),
            'p10': float(np.percentile(v, 10)), 'p90': float(np.percentile(v, 90)),
            'p99': float(np.percentile(v, 99)), 'min': float(v.min()), 'max': float(v.max())}


def summarize(trials: list[TrialResult]) -> dict:
    """Metrics of one planner under one condition."""
    reached = [t for t in trials if t.reached]
    solve = [s for t in trials for s in t.solve_times]
    ratio = [t.path_length / max(np.linalg.norm(np.subtract(t.goal, t.start)) - 1.0, 1e-9)
             for t in reached]
    statuses = Counter(int(s) for t in trials for s in t.statuses)
    fallbacks = Counter(int(f) for t in trials for f in t.fallbacks)

    def rate(flags) -> float:
        return float(np.mean(list(flags))) if trials else 0.0
    out = {
        'trials': len(trials),
        'success_rate': len(reached) / max(len(trials), 1),
        'steps_to_goal': _stats([t.steps for t in reached]),
        'velocity': _stats([s for t in trials for s in t.speeds]),
        'solve_time_s': _stats(solve),
        'frequency_hz': (1.0 / float(np.median(solve))) if solve else None,
        # continuous (between touchdowns too); safe: never closer than 0.5 m
        'min_distance_m': _stats([t.min_distance for t in trials]),
        'touchdown_min_distance_m': _stats([t.touchdown_min_distance for t in trials]),
        'safe_rate': rate(t.safe for t in trials),
        # episodes with a step within 0.5 m of someone, the robot walking toward them at
        # > 0.1 m/s (at fault), or only other such steps (passive)
        'at_fault_rate': rate(t.at_fault_intrusions > 0 for t in trials),
        'passive_rate': rate(t.passive_intrusions > 0 for t in trials),
        'at_fault_steps_per_trial': _stats([t.at_fault_intrusions for t in trials]),
        'passive_steps_per_trial': _stats([t.passive_intrusions for t in trials]),
        # episodes with a step toward someone within 0.5 m who was not in the scene at the
        # touchdown before it (not at fault: szn_bench.safety, unseen)
        'unseen_rate': rate(t.unseen_intrusions > 0 for t in trials),
        'freezing_steps_per_trial': _stats([t.freezing_steps for t in trials]),
        # over every solve of every trial; None for the planner-less floors
        'fallback_rate': fallback_rate([f for t in trials for f in t.fallbacks]),
        'intrusions_per_trial': float(np.mean([t.intrusions for t in trials])) if trials else 0,
        'social_metric': _stats([m for t in trials for m in t.social_metric]),
        'path_length_ratio': _stats(ratio),
        'status_counts': {str(k): v for k, v in sorted(statuses.items())},
        'fallback_counts': {str(k): v for k, v in sorted(fallbacks.items())},
    }
    # a full-order robot's trials (szn bench --robot-model) carry ``fell``: a fall ends the
    # trial, which then counts as neither safe (its ``safe``) nor reached
    if trials and all(hasattr(t, 'fell') for t in trials):
        out['fall_rate'] = rate(t.fell for t in trials)
        out['fall_time_s'] = _stats([t.fall_time for t in trials if t.fell])
    return out


def print_table(summary: dict[str, dict], title: str) -> None:
    """The `szn bench` table: one row of :func:`summarize`'s metrics per planner."""
    falls = any('fall_rate' in s for s in summary.values())
    print(f'\n{title}')
    print(f'{"planner":20s} {"success":>7s} {"steps":>6s} {"v med":>6s} {"solve med":>10s} '
          f'{"p99":>8s} {"safe":>5s} {"min d":>6s} {"at-fault":>8s} {"freeze":>6s} '
          f'{"fallb":>5s} {"social":>7s}' + (f' {"falls":>5s}' if falls else ''))
    for p, s in summary.items():
        st, so = s['steps_to_goal'], s['solve_time_s']
        fb = s['fallback_rate']
        print(f'{p:20s} {s["success_rate"]:7.0%} {st.get("median", float("nan")):6.1f} '
              f'{s["velocity"].get("median", float("nan")):6.2f} '
              f'{so.get("median", float("nan")) * 1e3:8.1f}ms '
              f'{so.get("p99", float("nan")) * 1e3:6.1f}ms {s["safe_rate"]:5.0%} '
              f'{s["min_distance_m"].get("median", float("nan")):6.2f} '
              f'{s["at_fault_rate"]:8.0%} '
              f'{s["freezing_steps_per_trial"].get("mean", float("nan")):6.1f} '
              + (f'{"-":>5s} ' if fb is None else f'{fb:5.0%} ')
              + f'{s["social_metric"].get("mean", float("nan")):7.3f}'
              + (f' {s.get("fall_rate", 0.0):5.0%}' if falls else ''))
    unseen = {p: s['unseen_rate'] for p, s in summary.items() if s.get('unseen_rate')}
    if unseen:
        print('not at fault: walked toward someone within 0.5 m who came into the scene '
              'after the touchdown before the step (a recorded track beginning next to the '
              'robot) in ' + ', '.join(f'{r:.0%} of {p}' for p, r in unseen.items())
              + ' trials')


def four_panel(results: dict[str, list[TrialResult]], path: Path, title: str) -> None:
    """Velocity, steps to goal, solve frequency and minimum distance per planner."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    names = list(results)
    fig, axes = plt.subplots(1, 4, figsize=(16, 4))
    panels = [
        ('CoM velocity [m/s]', [[s for t in results[n] for s in t.speeds] for n in names]),
        ('steps to goal', [[t.steps for t in results[n] if t.reached] for n in names]),
        ('solve frequency [Hz]', [[1.0 / s for t in results[n] for s in t.solve_times
                                   if s > 0] for n in names]),
        ('min pedestrian distance [m]', [[t.min_distance for t in results[n]]
                                         for n in names]),
    ]
    for ax, (label, data) in zip(axes, panels):
        pos = [i for i, d in enumerate(data) if len(d)]
        if pos:
            ax.boxplot([data[i] for i in pos], positions=pos, widths=0.6)
        ax.set_xticks(range(len(names)), names, rotation=30, ha='right')
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[2].axhspan(0, 2.5, color='tab:red', alpha=0.1, label='< 2.5 Hz (too slow)')
    axes[2].set_yscale('log')
    axes[2].legend(fontsize=8)
    axes[3].axhline(0.5, color='tab:red', ls='--', label='0.5 m')
    axes[3].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def social_violins(results: dict[str, list[TrialResult]], path: Path, title: str) -> None:
    """The paper's Experiment 1 (c): the social metric (the plan's deviation from the ESN
    path, cost_terms['social'], one value per solve) per MPC planner, as violins, clipped
    at the 99th percentile of all values (a few solves far from the path would flatten
    the rest); the means over every value are in the labels."""
    import textwrap

    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    data = {n: np.asarray([m for t in r for m in t.social_metric], float)
            for n, r in results.items()}
    data = {n: d for n, d in data.items() if len(d)}
    if not data:
        return
    top = float(np.quantile(np.concatenate(list(data.values())), 0.99))
    fig, ax = plt.subplots(figsize=(1.8 + 1.8 * len(data), 4.2))
    ax.violinplot([np.minimum(d, top) for d in data.values()], showmedians=True)
    ax.set_xticks(range(1, len(data) + 1),
                  [f'{n}\nmean {d.mean():.3f}' for n, d in data.items()], fontsize=8)
    ax.set_ylabel('social metric (deviation from the ESN path),\nclipped at the 99th percentile')
    ax.set_title(textwrap.fill(title, 70), fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def storyboard(trial: TrialResult, path: Path, panels: int = 4) -> None:
    """Snapshots of one trial like the paper's: robot (cyan) and its path, ROM CoM plan
    (blue), foot placements (x), ESN social zonotopes (red), pedestrians (green, faded
    outside the sensory radius) with PPN's zonotope for the next step."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Polygon

    from szn_planner.zonotope_vertices import vertices

    from szn_sim.crowd.scene import load_scenario, Scene

    frames = trial.frames
    if not frames:
        raise ValueError('the trial was run without keep_frames')
    scenario = trial.spec.get('scenario') if isinstance(trial.spec, dict) else ''
    lo, hi = (load_scenario(scenario) if scenario else Scene.paper()).bounds
    picks = np.linspace(0, len(frames) - 1, panels).round().astype(int)
    fig, axes = plt.subplots(1, panels, figsize=(4.2 * panels, 4.4))
    path_xy = np.array([f['robot'][:2] for f in frames])
    for ax, i in zip(np.atleast_1d(axes), picks):
        f = frames[i]
        rx, ry = f['robot'][:2]
        ax.plot(path_xy[:i + 1, 0], path_xy[:i + 1, 1], color='tab:cyan', lw=1.5)
        peds = np.asarray(f['pedestrians']).reshape(-1, 2)
        near = np.linalg.norm(peds - [rx, ry], axis=1) <= 4.0
        ax.scatter(*peds[near].T, s=25, color='tab:green', label='observed pedestrian')
        ax.scatter(*peds[~near].T, s=25, color='tab:green', alpha=0.3, label='unobserved')
        ax.add_patch(Circle((rx, ry), 4.0, fill=False, ls='--', color='grey'))
        if 'plan' in f:
            plan = np.asarray(f['plan'])
            ax.plot(plan[:, 0], plan[:, 1], 'o', color='tab:blue', ms=3, label='ROM CoM')
            feet = np.asarray(f['feet'])
            ax.plot(feet[:, 0], feet[:, 1], 'x', color='k', ms=5, label='foot placement')
            for c, g in zip(f['social_centers'], f['social_generators']):
                verts = vertices(np.asarray(c), np.asarray(g))
                ax.add_patch(Polygon(verts, fill=False, color='tab:red', lw=0.8))
        for c, g in zip(f.get('ped_centers', []), f.get('ped_generators', [])):
            verts = vertices(np.asarray(c), np.asarray(g))
            ax.add_patch(Polygon(verts, fill=False, color='tab:green', lw=0.8))
        ax.scatter([rx], [ry], s=60, color='tab:cyan', edgecolor='k', zorder=5)
        ax.plot(*trial.goal, '*', color='gold', ms=14, mec='k')
        ax.set_xlim(lo[0] - 0.5, hi[0] + 0.5)
        ax.set_ylim(lo[1] - 0.5, hi[1] + 0.5)
        ax.set_aspect('equal')
        ax.set_title(f'step {i}')
    np.atleast_1d(axes)[0].legend(fontsize=7, loc='lower right')
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
