"""Which step command the low level latches at a touchdown (ROS-free).

Each ``szn_msgs/StepCommand`` is for one step (``step_index``) and carries the braking
branch of the solve behind it (``braking_*``: the steps after it that bring the robot to
rest as hard as the envelope allows, checked by the planner like the plan itself). At the
touchdown that starts step s the low level latches:

- the newest command, when it is for step s (the planner answered in time);
- otherwise, when the newest command is for an earlier step q (the answer for s is late,
  or the planner is stopped or dead: a robot does not wait for it), step s - q - 1 of
  that command's braking branch, and once the branch is walked, a step in place at rest.
  The newest command itself is never walked again: its step is over, and a repeat would
  walk on at speed along a plan made for another state;
- a step in place at rest when there is no command, the newest is for a later step (a
  low level restarted under a running planner) or it is older than ``command_timeout``
  on the robot clock without a branch step left.

A command that arrives after its step's latch was decided (the freeze phase of the step
before) is not executed and does not restart the branch being walked; the planner's next
answer, planned from the touchdown that reports what was latched
(``szn_msgs/LipState.latched_*``), takes over at the step it is for. Everything latched
still goes through the envelope's clamp (the node's guard).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from .controller import StepCommand

# what was latched (szn_msgs/LipState LATCHED_*; a test keeps them equal)
LATCHED_UNKNOWN, LATCHED_COMMAND, LATCHED_BRAKING, LATCHED_REST = 0, 1, 2, 3
REST = StepCommand(0.0, 0.0, 0.0)


@dataclass(frozen=True)
class PlannedStep:
    """The newest accepted StepCommand as the low level keeps it."""

    step_index: int                       # the step it is for
    command: StepCommand
    braking: tuple[StepCommand, ...]      # its branch: steps step_index + 1, + 2, ...
    received_at: float                    # robot-clock time it arrived [s]

    @classmethod
    def from_fields(cls, step_index: int, v: float, dtheta: float, vl: float,
                    braking_v, braking_vl, braking_dtheta,
                    received_at: float) -> tuple['PlannedStep', str]:
        """From a message's fields; returns it and why its branch was dropped ('' when
        it was kept): arrays of different lengths or with a non-finite value, where a
        late step brings the robot to rest at once (through the envelope's clamp)."""
        arrays = (list(braking_v), list(braking_vl), list(braking_dtheta))
        problem = ''
        if len({len(a) for a in arrays}) != 1:
            problem = (f'braking branch arrays of different lengths '
                       f'({", ".join(str(len(a)) for a in arrays)})')
        elif not all(math.isfinite(x) for a in arrays for x in a):
            problem = 'braking branch not finite'
        branch = () if problem else tuple(
            StepCommand(bv, bdtheta, bvl) for bv, bvl, bdtheta in zip(*arrays))
        return cls(step_index, StepCommand(v, dtheta, vl), branch, received_at), problem

    def fresh(self, now: float, timeout: float) -> bool:
        """Whether it is at most ``timeout`` old at robot time ``now`` [s]."""
        return now - self.received_at <= timeout


@dataclass(frozen=True)
class Latch:
    """The command to latch for one step and where it comes from."""

    command: StepCommand
    source: int           # LATCHED_COMMAND, LATCHED_BRAKING or LATCHED_REST
    message: str          # why it is not the planner's command ('' when it is)


def latch_for(newest: PlannedStep | None, step: int, now: float, timeout: float) -> Latch:
    """What to latch at the touchdown that starts ``step`` at robot time ``now`` [s]
    (module docstring); ``timeout``: the command timeout [s]."""
    if newest is None:
        return Latch(REST, LATCHED_REST, 'no StepCommand yet: stepping in place')
    if newest.step_index > step:
        return Latch(REST, LATCHED_REST,
                     f'the newest StepCommand is for step {newest.step_index}, the next step '
                     f'is {step}: stepping in place')
    fresh = newest.fresh(now, timeout)
    if newest.step_index == step and fresh:
        return Latch(newest.command, LATCHED_COMMAND, '')
    i = max(step - newest.step_index - 1, 0)
    why = (f'no StepCommand for step {step} (the newest is for step {newest.step_index}'
           + ('' if fresh else f', {now - newest.received_at:.2f} s old') + ')')
    if i < len(newest.braking):
        return Latch(newest.braking[i], LATCHED_BRAKING,
                     f'{why}: braking branch step {i + 1} of {len(newest.braking)}')
    return Latch(REST, LATCHED_REST, f'{why}: braking branch walked, stepping in place')


class StepSchedule:
    """The newest accepted command and the latch of the coming step, tick by tick.

    Until the swing foot's freeze phase the answer for the coming step may still come,
    and meanwhile the foot follows the newest command when it is the one for the step
    before (the normal wait for an answer); from the freeze on, :func:`latch_for` is
    decided once for the step and kept, so an answer after the freeze does not move the
    foot or change what is latched, and the branch being walked goes on (:meth:`receive`)."""

    def __init__(self, timeout: float) -> None:
        self.timeout = timeout                   # the command timeout [s]
        self.newest: PlannedStep | None = None
        self.latch: Latch | None = None          # of the last tick
        self._decided: tuple[int, Latch] | None = None

    def receive(self, planned: PlannedStep) -> bool:
        """A finite command from the paired planner; returns whether it is kept. One for
        a step whose latch is decided already is too late and dropped: its branch starts
        from a step the robot does not walk, and a planner late at every step would
        otherwise hold the robot at the branch's first speed instead of bringing it to
        rest."""
        if self._decided is not None and planned.step_index <= self._decided[0]:
            return False
        self.newest = planned
        return True

    def pending(self, step: int, frozen: bool, now: float) -> Latch:
        """The latch for ``step`` at robot time ``now`` [s]; ``frozen``: whether the swing
        foot's target is frozen (the decision is due)."""
        newest = self.newest
        if frozen:
            if self._decided is None or self._decided[0] != step:
                self._decided = (step, latch_for(newest, step, now, self.timeout))
            latch = self._decided[1]
        else:
            latch = latch_for(newest, step, now, self.timeout)
            if latch.source != LATCHED_COMMAND and newest is not None and \
                    newest.step_index == step - 1 and newest.fresh(now, self.timeout):
                latch = Latch(newest.command, LATCHED_COMMAND, '')
        self.latch = latch
        return latch
