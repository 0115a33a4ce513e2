"""What the low level did with the newest StepCommand (ROS-free), for its status topic.

The actions match ``szn_msgs/LowLevelStatus.COMMAND_*`` (a test keeps them equal):
none (no command for the step: stepping in place at rest), accepted (inside the robot
envelope), clamped (held to the envelope and executed), refused (not finite, or the robot
has fallen) and braking (no command for the step in time: a step of the newest one's
braking branch, :mod:`.step_schedule`). A command that was clamped once stays
clamped until the next one arrives: the clamp is re-evaluated at every tick against the
command latched for the current step, which changes at each touchdown. A clamp is a
fault of the planner (it plans inside the same envelope with the same clamp): it is
counted and reported once per command (:meth:`CommandLedger.held` says when), and the
status keeps saying it until the next command. A stretch of steps without a command is
reported when it starts and when its braking branch is walked, not at every step.
"""
from __future__ import annotations

import math

from .step_schedule import Latch, LATCHED_BRAKING, LATCHED_COMMAND, LATCHED_REST

COMMAND_NONE, COMMAND_ACCEPTED, COMMAND_CLAMPED, COMMAND_REFUSED, COMMAND_BRAKING = \
    0, 1, 2, 3, 4


class CommandLedger:
    """The action taken on the newest StepCommand and the counts since start."""

    def __init__(self, timeout: float) -> None:
        self.timeout = timeout          # a command older than this is not executed [s]
        self.action = COMMAND_NONE
        self.message = 'no StepCommand yet: stepping in place'
        self.clamped = 0                # StepCommands held to the envelope [-]
        self.refused = 0                # StepCommands refused [-]
        self.braking_steps = 0          # steps walked from a braking branch [-]
        self._received_at = -math.inf   # robot-clock time of the newest command [s]
        self._newest_refused = False
        self._newest_clamped = False
        self._stretch = LATCHED_REST    # the source of the last latch reported (start: rest)
        self._fall_reason = ''

    def receive(self, now: float, problem: str = '') -> bool:
        """A new StepCommand at robot time ``now`` [s]; ``problem`` says why it cannot be
        executed ('' when it can). Returns whether it is to be executed."""
        self._received_at = now
        self._newest_clamped = False
        reason = self._fall_reason or problem
        self._newest_refused = bool(reason)
        if reason:
            self.refused += 1
            self.action, self.message = COMMAND_REFUSED, f'StepCommand refused: {reason}'
            return False
        self.action, self.message = COMMAND_ACCEPTED, ''
        return True

    def fresh(self, now: float) -> bool:
        """Whether the newest command is recent enough to be executed at ``now``."""
        return now - self._received_at <= self.timeout

    def held(self, latch: Latch, notes: list[str]) -> str:
        """The command for the next step is ``latch`` (:func:`.step_schedule.latch_for`),
        held to the envelope with ``notes`` (empty: nothing clamped). Returns what to
        report now ('' when nothing new): the first clamp of each command; the start of a
        stretch without a command for the step, and its end at rest."""
        if self._fall_reason:
            return ''
        if latch.source != LATCHED_COMMAND:
            self.action = COMMAND_BRAKING if latch.source == LATCHED_BRAKING else COMMAND_NONE
            self.message = latch.message
            if notes:
                self.message += ', held within the envelope: ' + '; '.join(notes)
            if latch.source != self._stretch:
                self._stretch = latch.source
                return self.message
            return ''
        self._stretch = LATCHED_COMMAND
        if self._newest_refused:
            return ''       # the previous command is still executed; the newest was refused
        if notes:
            self.action = COMMAND_CLAMPED
            self.message = 'StepCommand held to the robot envelope: ' + '; '.join(notes)
            if not self._newest_clamped:
                self.clamped += 1
                self._newest_clamped = True
                return self.message
        elif not self._newest_clamped:
            self.action, self.message = COMMAND_ACCEPTED, ''
        return ''

    def latched(self, latch: Latch) -> None:
        """``latch`` was latched at a touchdown: a braking step is counted."""
        self.braking_steps += latch.source == LATCHED_BRAKING

    def fall(self, now: float, reason: str) -> None:
        """The robot fell at ``now``: the current command is dropped and every later one
        is refused with ``reason``."""
        self._fall_reason = reason
        self.action = COMMAND_REFUSED if self.fresh(now) else COMMAND_NONE
        self.message = f'{reason}: StepCommands are refused'


def step_mismatch(step_index: int, stance: int, width: float, current_step: int,
                  current_stance: int, gait_width: float, width_tolerance: float = 0.01) -> str:
    """Why a StepCommand does not fit the walking state ('' when it does).

    A command received during step q is latched at the touchdown that ends it, so it is
    for step q + 1, whose stance foot is the other one (``stance`` / ``current_stance``:
    0 left, 1 right: ``szn_util.stance``, as ``szn_msgs`` STANCE_*). The
    planner's ``step_width`` should be the gait's: the low level walks its own width.
    A mismatch is worth a warning (the planner planned another step than the one the
    robot will take), not a refusal: the envelope already bounds what is executed."""
    notes = []
    if step_index != current_step + 1:
        notes.append(f'for step {step_index}, the next step is {current_step + 1}')
    elif stance != 1 - current_stance:
        notes.append(f"stance {'right' if stance else 'left'}, step {step_index} stands on "
                     f"the {'left' if current_stance else 'right'} foot")
    if width > 0 and abs(width - gait_width) > width_tolerance:
        notes.append(f'step_width {width:g} m, the gait walks {gait_width:g} m')
    return '; '.join(notes)
