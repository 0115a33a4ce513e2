"""The rows of the robot-envelope search walked once each (``envelope_search.Search``
climbs its ladders on them): in this process or on a pool's workers, started ahead of
need, cached by name, and reused from an earlier search's file."""
from __future__ import annotations

from typing import Callable

from szn_bench.parallel import Lookahead
from szn_bench.walking.envelope_rows import STEPS, Case, evaluate, stop_case
from szn_bench.walking.walk_test import simulate
from szn_planner.lip import LipParams


def walk_row(case: Case, on_step: Callable[[int], None] | None = None) -> dict:
    """Walk one row in this process and :func:`evaluate` it (``on_step(k)`` after each
    step k); the work item the search runs, in this process or on its pool's workers."""
    return evaluate(case, simulate(case.name, case.command, case.steps, on_step=on_step))


class Rows:
    """Walks the rows of an envelope search, each once, and remembers them.

    With a ``pool`` (an executor of :meth:`szn_bench.parallel.Workers.pool`) the rows walk
    on its workers, and the search starts the rows it may ask for next before it needs
    them (the rungs of a ladder ahead, every row of a check); it records only the rows it
    asks for, in the order it asks, so the rows and the envelope are those of the search
    in one process."""

    def __init__(self, steps: int = STEPS, on_row: Callable[[Case, dict], None] | None = None,
                 on_steps: Callable[[int], None] | None = None, pool=None) -> None:
        self.steps = steps
        self.rows: dict[str, tuple[Case, dict]] = {}
        self.on_row = on_row
        self.on_steps = on_steps          # n more steps walked (of the rows recorded)
        self.ahead = None if pool is None else Lookahead(walk_row, pool, lambda c: c.name)

    def preload(self, measured: dict) -> int:
        """Take the rows of an earlier search (an envelope file's ``measured``, walked by
        the same controller with as many steps per row) as walked; returns how many.
        ValueError when its rows have another length."""
        if measured.get('steps_per_row') != self.steps:
            raise ValueError(f"the earlier rows have {measured.get('steps_per_row')} steps "
                             f'each, this search {self.steps}')
        n = 0
        for row in measured.get('rows', []):
            c = row['command']
            # a stop row was braked on that search's bounds (and one of a file without
            # judged_steps is walked again: run() finds another case under its name)
            if 'stop_change' in c:
                case = Case(row['condition'], row['kind'], c['v'], c['dtheta'],
                            c['side_step'], steps=self.steps,
                            stop=tuple(tuple(float(x) for x in pair) for pair in c['stop']),
                            stop_change=float(c['stop_change']),
                            judged_steps=int(c.get('judged_steps', 0)))
            else:
                case = self.case(row['kind'], c['v'], c['dtheta'], c['side_step'],
                                 c.get('v_other'), c.get('side_step_other'),
                                 dtheta_other=c.get('dtheta_other'))
            if case.name == row['condition'] and case.name not in self.rows:
                self.rows[case.name] = (case, row)
                n += 1
        return n

    def run(self, case: Case) -> bool:
        """Walk one row (cached by name; a stop row braked on other bounds is walked
        again); True when it passes."""
        known = self.rows.get(case.name)
        # the same commands under another kind are the same walk; a stop is the same walk
        # only when braked and judged alike
        if known is None or (known[0].stop, known[0].judged_steps) != (case.stop,
                                                                       case.judged_steps):
            if self.ahead is None:
                step = None if self.on_steps is None else (lambda k: self.on_steps(1))
                row = walk_row(case, step)
            else:
                row = self.ahead.get(case)
                if self.on_steps is not None:
                    self.on_steps(case.steps)
            self.rows[case.name] = (case, row)
            if self.on_row is not None:
                self.on_row(case, row)
        return self.rows[case.name][1]['pass']

    def passes(self, cases: list[Case]) -> bool:
        """Whether every row passes (started together; stops at the first miss)."""
        self.start_ahead([cases], idle=False)
        return all(self.run(c) for c in cases)

    def start_ahead(self, groups: list[list[Case]], idle: bool = True) -> None:
        """Start walking the groups' rows not yet recorded on the pool (``idle``: in
        order, while it has idle workers); nothing without a pool."""
        if self.ahead is not None:
            new = [[c for c in cases if c.name not in self.rows] for cases in groups]
            if idle:
                self.ahead.start_ahead(new)
            else:
                self.ahead.start(c for cases in new for c in cases)

    def case(self, kind: str, v: float, dtheta: float = 0.0, d: float = 0.0,
             v_other: float | None = None, d_other: float | None = None,
             stop: tuple[LipParams, float] | None = None,
             dtheta_other: float | None = None) -> Case:
        """A row named by its commands (so that the same commands run once, whichever
        part of the search asks for them first); ``stop``: (the bounds, D), a stop row
        braking vl by D per step toward rest from (v, d); ``dtheta_other``: the heading
        change before and between the jumps to ``dtheta``."""
        if stop is not None:
            return stop_case(*stop, kind, v, dtheta, d, self.steps)
        name = f'v{v:+.2f}'
        if v_other is not None:
            name += f'_from{v_other:+.2f}'
        if dtheta or dtheta_other is not None:
            name += f'_turn{dtheta:+.2f}'
        if dtheta_other is not None:
            name += f'_from{dtheta_other:+.2f}'
        if d or d_other is not None:
            name += f'_side{d:+.2f}'
        if d_other is not None:
            name += f'_from{d_other:+.2f}'
        return Case(name, kind, v, dtheta, d, v_other, d_other, self.steps,
                    heading_other=dtheta_other)

    def ladder(self, values, make: Callable[[float], list[Case]]) -> float | None:
        """The last value of an ascending ladder whose rows all pass (None: the first
        misses); stops at the first miss."""
        best = None
        values = list(values)
        for i, x in enumerate(values):
            self.start_ahead([make(y) for y in values[i:]])
            if not self.passes(make(x)):    # stops at the first miss
                break
            best = x
        return best


__all__ = ['Rows', 'walk_row']
