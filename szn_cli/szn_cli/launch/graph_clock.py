"""The launcher's graph time: what the ROS clock advanced, counting only plausible steps.

With ``use_sim_time`` the launcher's clock is the newest ``/clock`` message, and anyone on
the domain can publish one: a single message 100 s ahead would read as 100 s of graph time
and end a run at its ``--duration``. :class:`GraphClock` counts a reading only when it is
a plausible advance from the last trusted one: forward, and no faster than ``max_rate``
times the wall time between them (plus ``slack``). Any other reading is a jump, reported
once and not counted; the count goes on from the trusted reading when the clock comes
back to it, or from a clock that has run on consistently elsewhere (``RESET_READINGS``
advancing readings: a simulation that restarted) without counting the jump.
"""
from __future__ import annotations

from dataclasses import dataclass, field

# The fastest a simulation here runs against the wall clock (the lockstep world runs a few
# times real time at most on this machine); a /clock message that says more is a fault.
MAX_RATE = 50.0
SLACK = 1.0               # [s] a first reading after a long pause (a loaded machine)
RESET_READINGS = 3        # advancing readings of a clock elsewhere that make it trusted


@dataclass
class GraphClock:
    """Elapsed graph time from (graph time, wall time) readings [s]."""

    max_rate: float = MAX_RATE
    slack: float = SLACK
    elapsed: float = 0.0
    jumps: list[str] = field(default_factory=list)   # one line per jump, in order
    _trusted: tuple[float, float] | None = None      # the last counted (graph, wall)
    _elsewhere: list[tuple[float, float]] = field(default_factory=list)

    def _follows(self, before: tuple[float, float], graph: float, wall: float) -> bool:
        step, wall_step = graph - before[0], max(0.0, wall - before[1])
        return 0.0 <= step <= self.slack + self.max_rate * wall_step

    def update(self, graph: float, wall: float) -> str:
        """Take a reading; a line describing the jump it starts ('' none)."""
        if self._trusted is None:
            self._trusted = (graph, wall)
            return ''
        if self._follows(self._trusted, graph, wall):
            self.elapsed += graph - self._trusted[0]
            self._trusted, self._elsewhere = (graph, wall), []
            return ''
        note = ''
        if not self._elsewhere:
            step, wall_step = graph - self._trusted[0], max(0.0, wall - self._trusted[1])
            what = f'went back {-step:.3g} s' if step < 0 else f'jumped ahead {step:.3g} s'
            note = (f'the graph clock {what} in {wall_step:.3g} s of wall time (from '
                    f'{self._trusted[0]:.3f} s): not counted as elapsed time')
            self.jumps.append(note)
            self._elsewhere = [(graph, wall)]
        elif graph > self._elsewhere[-1][0] and self._follows(self._elsewhere[-1], graph, wall):
            self._elsewhere.append((graph, wall))
            if len(self._elsewhere) >= RESET_READINGS:   # it runs on there: count from it
                self._trusted, self._elsewhere = (graph, wall), []
        elif graph != self._elsewhere[-1][0]:
            self._elsewhere = [(graph, wall)]            # yet another clock: start over
        return note
