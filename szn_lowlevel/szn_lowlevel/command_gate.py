"""When the low level applies a new StepCommand in a lockstep simulation (ROS-free).

A lockstep simulation advances only when the low level answers each robot state. Were a
StepCommand used as soon as it arrives, the planning nodes' wall-clock latency would
decide at which tick it starts to shape the swing foot's placement, and two runs of one
scene would walk differently. With this gate the command answering touchdown q (its
``lip_state_stamp`` is touchdown q's stamp; with the planner's delay compensation it is
the command for step q + 1, latched at the next touchdown) is applied at one fixed
instant of step q, ``delay`` seconds of robot time after the touchdown, never earlier;
when it has not arrived by then the low level holds that state unanswered, so the
simulated world waits for the planner. After ``wait_limit`` seconds of wall time without
it the low level goes on with what it has (the command timeout then brings the robot to
stepping in place, the fail-safe of a dead planner) and does not wait again until a
StepCommand arrives, so a dead planner costs one wait, not one per step.

The instant must be late enough for the planner's inputs for touchdown q to exist before
the world stops at it: the tracker completes the snapshot of touchdown q with the first
detection stamped at or after it, so ``delay`` should be at least the mocap period; and
the planner's ``prediction_timeout`` (robot time) must be longer than ``delay``, or it
could fire while the prediction is still on its way.
"""
from __future__ import annotations

import math
from typing import Generic, NamedTuple, TypeVar

C = TypeVar('C')


class Decision(NamedTuple):
    """What to do with the robot state of one tick."""

    proceed: bool       # answer the state now (False: hold it, the world waits)
    command: object     # the command to apply from this tick on (None: keep the current)
    gave_up: bool       # the wait for this step's command ran out of wall time


class StepCommandGate(Generic[C]):
    """The fixed instant of each step at which the command answering its touchdown is
    applied, and the wait for it (see the module docstring)."""

    def __init__(self, delay: float, wait_limit: float) -> None:
        if not (math.isfinite(delay) and delay >= 0.0):
            raise ValueError(f'step_command_delay must be finite and >= 0 s, not {delay}')
        if not (math.isfinite(wait_limit) and wait_limit > 0.0):
            raise ValueError(f'step_command_wait_limit must be finite and > 0 s, not '
                             f'{wait_limit}')
        self.delay = delay              # [s] of robot time after each touchdown
        self.wait_limit = wait_limit    # [s] of wall time
        self.touchdown_stamp: int | None = None   # the current step's touchdown [ns]
        self._due = math.inf            # robot time of its fixed instant; inf: passed [s]
        self._buffered: C | None = None
        self._have_buffered = False
        self._answered = False          # the buffered command answers touchdown_stamp
        self.waiting_since: float | None = None   # wall time the current hold began [s]
        self.suspended = False          # gave up waiting; until the next command arrives
        self.gave_up_count = 0          # waits that ran out of wall time [-]

    @property
    def waiting(self) -> bool:
        """Whether a state is being held for the current step's command."""
        return self.waiting_since is not None

    def touchdown(self, t: float, stamp: int) -> None:
        """A new step starts at robot time ``t`` [s]; its touchdown is stamped ``stamp``
        [ns] (the LipState's stamp, which the planner's answer carries)."""
        self.touchdown_stamp = stamp
        self._due = t + self.delay
        self._answered = False

    def receive(self, command: C | None, answers: int) -> tuple[bool, C | None]:
        """A StepCommand arrived; ``answers`` is its ``lip_state_stamp`` [ns] and
        ``command`` None for one that was refused (it answers all the same, and the
        previous command stays). Returns (apply it now, it): after a wait that gave up
        a command is applied at once and waiting resumes at the next step; otherwise it
        is kept for the current step's fixed instant (False, None)."""
        if self.suspended:
            self.suspended = False
            return command is not None, command
        if answers == self.touchdown_stamp:
            self._answered = True
        elif self._answered:
            return False, None      # an older touchdown's answer, after this one's: stale
        self._buffered, self._have_buffered = command, True
        return False, None

    def tick(self, t: float, wall: float) -> Decision:
        """The state at robot time ``t`` [s], wall time ``wall`` [s]."""
        if t < self._due - 1e-9:
            return Decision(True, None, False)
        if self._answered or self.suspended:
            return self._pass(False)
        if self.waiting_since is None:
            self.waiting_since = wall
        if wall - self.waiting_since >= self.wait_limit:
            self.suspended = True
            self.gave_up_count += 1
            return self._pass(True)
        return Decision(False, None, False)

    def _pass(self, gave_up: bool) -> Decision:
        """The fixed instant is passed: apply what was kept for it."""
        command = self._buffered if self._have_buffered else None
        self._buffered, self._have_buffered = None, False
        self._due, self.waiting_since = math.inf, None
        return Decision(True, command, gave_up)
