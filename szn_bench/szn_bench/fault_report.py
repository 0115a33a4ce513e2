"""`szn bench --fault-report FILE.json`: every at-fault step of a bench decomposed, ROS-free.

Each at-fault step (an *event*: a step within 0.5 m of someone while walking toward them
at > 0.1 m/s, ``szn_bench.safety``) of every trial is put in the first class that fits:

(a) **unavoidable**: from the robot's true state 1, 2 and 3 touchdowns before the step
    (those that exist), no sequence of steps inside the robot's envelope through the
    event step avoids every at-fault intrusion among the pedestrians' true positions
    (``szn_bench.fault_search``: exact where the robot can stand, a grid elsewhere, so
    this class is an over-estimate; the search ignores the planner's one-step command
    delay, so it is the robot's physical floor, not the pipeline's);
(b) **avoided with perfect prediction**: the same trial rerun with the oracle predictor
    (``szn_bench.oracle``: the true future as the sets) has no at-fault step with any of
    the event's pedestrians;
(c) **the rest**: avoidable, and the planner walks into it even knowing the future.

The oracle needs a crowd that does not react to the robot (invisible, replay, kinematic)
and the ROM robot; so does the report.
"""
from __future__ import annotations

import json
import textwrap
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

from szn_bench.parallel import Workers
from szn_bench.fault_search import COARSE, find_escape, SearchGrid
from szn_bench.trial import FAULT_HISTORY, FaultWindow, TrialResult, TrialSpec

CLASSES = ('unavoidable', 'oracle_avoids', 'rest')
# what each class means, as the JSON says it
CLASS_TEXT = {
    'unavoidable': 'no sequence of steps inside the envelope from the true state 1, 2 and 3 '
                   'touchdowns before (each that exists) avoids every at-fault intrusion '
                   'through the event step, among the true pedestrian positions (grid search: '
                   'an over-estimate; the planner\'s command delay ignored)',
    'oracle_avoids': 'avoidable, and the trial rerun with --predictor oracle has no '
                     'at-fault step with any of its pedestrians',
    'rest': 'avoidable, and the oracle rerun still intrudes at fault on one of its '
            'pedestrians'}


@dataclass
class FaultEvent:
    """One at-fault step and its class. ``unavoidable_from``: touchdowns earlier (1, 2, 3;
    0 for step 0, the state it starts from) -> no escape found from there; ``escapes``:
    the controls (u_f, u_dtheta, u_l) per step of the escape found from each."""

    planner: str
    seed: int
    step: int
    pedestrians: list[int]
    unavoidable_from: dict[int, bool]
    escapes: dict[int, list[list[float]]]
    oracle_gone: bool
    category: str
    search_seconds: float


@dataclass
class PlannerFaults:
    """The decomposition of one planner's events (steps), and its oracle reruns."""

    trials: int = 0
    trials_at_fault: int = 0
    events: int = 0
    unavoidable: int = 0
    oracle_avoids: int = 0
    rest: int = 0
    unavoidable_from_1: int = 0          # no escape even with the step before free
    oracle_trials_at_fault: int = 0      # of the trials_at_fault, rerun with the oracle
    oracle_other_events: int = 0         # oracle at-fault steps with other pedestrians


@dataclass
class FaultReport:
    condition: str
    grid: SearchGrid
    planners: dict[str, PlannerFaults] = field(default_factory=dict)
    events: list[FaultEvent] = field(default_factory=list)

    def to_json(self) -> dict:
        return {'condition': self.condition, 'grid': asdict(self.grid),
                'classes': CLASS_TEXT,
                'planners': {p: asdict(s) for p, s in self.planners.items()},
                'events': [asdict(e) for e in self.events]}


def check_options(planners: list[str], predictor: str, fault_report: bool,
                  robot_model: str, visible: bool, crowd: str) -> None:
    """ValueError (one line) unless ``--predictor`` and ``--fault-report`` can run on this
    bench. The floors have no predictor: their oracle rerun is the same walk (so their
    (b) is empty) and they take either predictor."""
    from szn_bench.oracle import check_oracle
    if predictor == 'ppn' and not fault_report:
        return
    if fault_report and predictor != 'ppn':
        raise ValueError('--fault-report compares PPN with the oracle: drop --predictor')
    if robot_model != 'rom':
        raise ValueError('--predictor oracle and --fault-report walk the ROM robot: the '
                         "MuJoCo robot's touchdowns fall between the crowd's sub-steps")
    for p in planners:
        if p not in ('straight', 'orca'):
            check_oracle(p, visible, crowd)


def search_event(item: tuple[TrialSpec, FaultWindow, SearchGrid]
                 ) -> tuple[dict[int, bool], dict[int, list], float]:
    """The escape search of one event from 1, 2 and 3 touchdowns before it (those in its
    window; from its own start at step 0): ({k: unavoidable}, {k: escape}, seconds)."""
    from szn_bench.episode import robot_lip
    spec, w, grid = item
    lip = robot_lip(spec)
    began = time.perf_counter()
    unavoidable, escapes = {}, {}
    for k in [k for k in range(1, FAULT_HISTORY + 1) if w.step - k >= w.first] or [0]:
        j = w.step - k - w.first                      # row of the state k touchdowns before
        res = find_escape(lip, w.states[j], w.crowd[j:w.step - w.first + 2], grid)
        unavoidable[k] = not res.avoidable
        escapes[k] = res.escape
    return unavoidable, escapes, time.perf_counter() - began


def _oracle_trial(spec: TrialSpec) -> TrialResult:
    from szn_bench.episode import run_trial
    return run_trial(replace(spec, predictor='oracle', fault_windows=True))


def decompose(specs: list[TrialSpec], results: list[TrialResult], condition: str,
              workers: Workers = Workers(), grid: SearchGrid = COARSE) -> FaultReport:
    """The report of bench trials run with ``fault_windows`` (``results[i]`` of
    ``specs[i]``): the oracle reruns of the trials with an event, then the searches, on
    ``workers`` (default: in this process)."""
    from szn_bench.parallel import parallel_map
    report = FaultReport(condition, grid)
    faulty = [i for i, r in enumerate(results) if r.fault_windows]
    oracle = dict(zip(faulty, parallel_map(_oracle_trial, [specs[i] for i in faulty], workers,
                                           'oracle reruns', 'trial')))
    items = [(i, w) for i in faulty for w in results[i].fault_windows]
    searched = parallel_map(search_event, [(specs[i], w, grid) for i, w in items], workers,
                            'escape searches', 'event')
    for spec, res in zip(specs, results):
        s = report.planners.setdefault(spec.planner, PlannerFaults())
        s.trials += 1
        s.trials_at_fault += bool(res.fault_windows)
    for i in faulty:
        s, again = report.planners[specs[i].planner], oracle[i]
        s.oracle_trials_at_fault += bool(again.fault_windows)
        mine = {p for w in results[i].fault_windows for p in w.pedestrians}
        s.oracle_other_events += sum(1 for w in again.fault_windows
                                     if not set(w.pedestrians) & mine)
    for (i, w), (unavoidable, escapes, seconds) in zip(items, searched):
        spec = specs[i]
        hit = {p for v in oracle[i].fault_windows for p in v.pedestrians}
        gone = not set(w.pedestrians) & hit
        category = 'unavoidable' if all(unavoidable.values()) else \
            'oracle_avoids' if gone else 'rest'
        report.events.append(FaultEvent(spec.planner, spec.seed, w.step, w.pedestrians,
                                        unavoidable, escapes, gone, category, seconds))
        s = report.planners[spec.planner]
        s.events += 1
        setattr(s, category, getattr(s, category) + 1)
        s.unavoidable_from_1 += unavoidable.get(1, unavoidable.get(0, False))
    return report


def report_bench(specs: list[TrialSpec], results: list[TrialResult], condition: str,
                 workers: Workers, path: Path, plots: Path | None = None) -> FaultReport:
    """:func:`decompose` a bench's trials, print the table, write the JSON to ``path``
    and, with ``plots``, the figure ``fault_decomposition.png`` there."""
    report = decompose(specs, results, condition, workers)
    print_report(report)
    write_report(report, path)
    print(f'wrote {path}')
    if plots is not None:
        plots.mkdir(parents=True, exist_ok=True)
        plot_report(report, plots / 'fault_decomposition.png')
    return report


def print_report(report: FaultReport) -> None:
    """The decomposition as a table: counts and shares of the events per planner."""
    print(f'\nat-fault decomposition: {report.condition}')
    print(f'{"planner":20s} {"trials":>6s} {"w/fault":>7s} {"events":>6s} '
          f'{"(a) unavoid.":>13s} {"(b) oracle":>11s} {"(c) rest":>10s} '
          f'{"unavoid. from 1":>15s} {"oracle w/fault":>14s}')

    def cell(n: int, of: int, width: int) -> str:
        return f'{n:d} ({n / of:.0%})'.rjust(width) if of else '-'.rjust(width)
    for p, s in report.planners.items():
        print(f'{p:20s} {s.trials:6d} {s.trials_at_fault:7d} {s.events:6d} '
              f'{cell(s.unavoidable, s.events, 13)} {cell(s.oracle_avoids, s.events, 11)} '
              f'{cell(s.rest, s.events, 10)} {cell(s.unavoidable_from_1, s.events, 15)} '
              f'{s.oracle_trials_at_fault:14d}')


def write_report(report: FaultReport, path: Path) -> None:
    """The report as JSON at ``path`` (its folder created)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(report.to_json(), indent=1))


def plot_report(report: FaultReport, path: Path) -> None:
    """Stacked bars: each planner's events split into (a), (b), (c)."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    names = list(report.planners)
    fig, ax = plt.subplots(figsize=(6.4, 1.2 + 0.5 * len(names)))
    left = [0] * len(names)
    labels = {'unavoidable': '(a) unavoidable', 'oracle_avoids': '(b) oracle avoids',
              'rest': '(c) rest'}
    for c, colour in zip(CLASSES, ('tab:red', 'tab:blue', 'tab:gray')):
        n = [getattr(report.planners[p], c) for p in names]
        ax.barh(names, n, left=left, color=colour, label=labels[c])
        left = [a + b for a, b in zip(left, n)]
    ax.set_xlabel('at-fault steps')
    ax.set_title('\n'.join(textwrap.wrap(report.condition, 110)), fontsize=7)
    ax.legend(fontsize=7, loc='lower right')
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
