"""The launcher's graph time: what the ROS clock advanced, counting only plausible steps.

With ``use_sim_time`` the launcher's clock is the newest ``/clock`` message, and anyone on
the domain can publish one: a single message 100 s ahead would read as 100 s of graph time
and end a run at its ``--duration``. :class:`GraphClock` counts an advance only when it
is forward and no faster than ``max_rate`` times the wall time since the last reading
(plus ``slack``); a jump either way is not elapsed time, is reported once per jump, and
the count goes on from the new reading.
"""
from __future__ import annotations

from dataclasses import dataclass, field

# The fastest a simulation here runs against the wall clock (the lockstep world runs a few
# times real time at most on this machine); a /clock message that says more is a fault.
MAX_RATE = 50.0
SLACK = 1.0               # [s] a first reading after a long pause (a loaded machine)


@dataclass
class GraphClock:
    """Elapsed graph time from (graph time, wall time) readings [s]."""

    max_rate: float = MAX_RATE
    slack: float = SLACK
    elapsed: float = 0.0
    jumps: list[str] = field(default_factory=list)   # one line per jump, in order
    _last: tuple[float, float] | None = None         # the last (graph, wall) reading

    def update(self, graph: float, wall: float) -> str:
        """Take a reading; a line describing a jump it shows ('' none)."""
        if self._last is None:
            self._last = (graph, wall)
            return ''
        last_graph, last_wall = self._last
        self._last = (graph, wall)
        step, wall_step = graph - last_graph, max(0.0, wall - last_wall)
        if 0.0 <= step <= self.slack + self.max_rate * wall_step:
            self.elapsed += step
            return ''
        what = f'went back {-step:.3g} s' if step < 0 else f'jumped ahead {step:.3g} s'
        note = (f'the graph clock {what} in {wall_step:.3g} s of wall time (at {last_graph:.3f} '
                f's): not counted as elapsed time')
        self.jumps.append(note)
        return note
