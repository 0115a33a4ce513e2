"""How long one solve may run, and what that is in wall time on simulated time.

A solve's SQP iterations end when the solve's :class:`SolveBudget` says so: after its wall
time, or at once when the process is asked to stop (a solve does not hold up a Ctrl-C).
The ``szn_mpc`` node builds one per touchdown; :func:`wall_budget` turns the node's
``time_budget`` into the wall time of the solve.

The budget is time of the node's clock. On the robot (wall time) it is the wall time
itself. With ``use_sim_time`` the deadline that matters is in simulated time: the command
has to be there before the simulated robot reaches its next touchdown. The node cannot
read /clock inside a solve (its executor runs one callback at a time), so the simulated
time a solve may take is converted to wall time at the pace of the last simulated step:
the wall time between the last two touchdowns over their stamps' difference. A lockstep
world waits for the planner, and a loaded machine runs it slower than real time; either
way the simulated step took longer than its period in wall time, and the solve gets as
much more wall time (the wall-clock 0.2 s budget timed out every solve of a lockstep run
on a loaded machine). Never less than ``time_budget`` of wall time, since a simulation
faster than real time is in lockstep (it waits for the command) or not a robot's timing;
never more than ``wall_limit``, so that a world that has stopped cannot hold a solve.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Callable


def _never() -> bool:
    return False


@dataclass(frozen=True)
class SolveBudget:
    """``seconds`` of wall time (``time.perf_counter``) from the solve's start, and
    ``stop``: a predicate that ends the solve at its next iteration when true (the
    process is stopping)."""

    seconds: float
    stop: Callable[[], bool] = _never
    label: str = ''               # the budget in the timeout message ('' : the seconds)

    def __post_init__(self) -> None:
        if not self.seconds > 0:
            raise ValueError(f'a solve budget must be > 0 s, not {self.seconds}')

    def exceeded(self, t0: float) -> str:
        """Why a solve started at ``t0`` (perf_counter) must end now ('' if it need not)."""
        if self.stop():
            return 'stopping: the process was asked to stop'
        if time.perf_counter() - t0 > self.seconds:
            return f'time budget {self.label or f"{self.seconds:.3g} s"} exceeded'
        return ''


def wall_budget(time_budget: float, sim_step: float | None = None,
                wall_step: float | None = None, wall_limit: float = math.inf) -> float:
    """The wall time [s] of a solve whose budget is ``time_budget`` [s] of the node's clock.

    ``sim_step``, ``wall_step``: the simulated and the wall time between the last two
    touchdowns [s], with ``use_sim_time`` (None: wall time, or no pace measured yet). The
    simulated budget at that pace, at least ``time_budget`` and at most ``wall_limit``."""
    if sim_step is None or wall_step is None or not sim_step > 0 or not wall_step >= 0:
        return time_budget
    paced = time_budget * wall_step / sim_step
    return max(time_budget, min(paced, wall_limit))


class SolveBudgets:
    """The budgets of one node's solves. ``sim_time``: the node runs on simulated time
    (its ``use_sim_time``), whose pace :meth:`touchdown` measures; ``stop``: the stop
    request every budget carries."""

    def __init__(self, sim_time: bool, stop: Callable[[], bool] = _never) -> None:
        self.sim_time, self.stop = sim_time, stop
        self.pace: tuple[float, float] | None = None   # [simulated, wall] s, last step
        self._last: tuple[int, float] | None = None    # newest touchdown (stamp, wall)

    def touchdown(self, stamp_ns: int, wall: float | None = None) -> None:
        """A new newest touchdown stamped ``stamp_ns`` [ns] arrived at ``wall``
        (perf_counter [s], default now)."""
        wall = time.perf_counter() if wall is None else wall
        last, self._last = self._last, (stamp_ns, wall)
        if last is not None:
            self.pace = ((stamp_ns - last[0]) * 1e-9, wall - last[1])

    def budget(self, time_budget: float, wall_limit: float) -> SolveBudget:
        """The next solve's: ``time_budget`` [s] of the node's clock (:func:`wall_budget`)."""
        if not self.sim_time:
            return SolveBudget(time_budget, self.stop)
        sim, wall = self.pace if self.pace is not None else (None, None)
        seconds = wall_budget(time_budget, sim, wall, wall_limit)
        return SolveBudget(seconds, self.stop, f"{time_budget:g} s of simulated time "
                           f"({seconds:.3g} s of wall time at the simulation's pace)")
