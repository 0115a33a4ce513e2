"""The NavigateToGoal action's logic, ROS-free: which goals are taken, what each
touchdown reports and how a goal ends (:mod:`szn_planner.goal_server` serves it).

A goal is judged from where the robot is, not from the plan: it is reached at the first
touchdown whose measured CoM (the low level's LipState) is within the goal's tolerance.
The planner itself stops stepping toward the goal once its predicted next CoM is within
the smaller of that tolerance and its ``goal_tolerance`` parameter, so it never aims
looser than the action asks. The clearance reported is the distance from the CoM at
each touchdown to the nearest pedestrian position the planner had for that instant (the
tracks' positions in coupled mode, PPN's first set centers otherwise), the minimum over
the touchdowns of the goal.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

# szn_msgs/action/NavigateToGoal Result.OUTCOME_* (test_goal_action checks they agree)
OUTCOME_REACHED, OUTCOME_FELL, OUTCOME_CANCELLED, OUTCOME_REFUSED = 0, 1, 2, 3
OUTCOME_NAMES = {OUTCOME_REACHED: 'reached', OUTCOME_FELL: 'fell',
                 OUTCOME_CANCELLED: 'cancelled', OUTCOME_REFUSED: 'refused'}


def goal_problem(pose: Sequence[float], frame_id: str, tolerance: float,
                 expected_frame: str, tolerance_range: tuple[float, float]) -> str:
    """Why a goal request is refused ('' when it is taken, as far as this can tell; the
    step loop checks the position against the workspace). ``pose``: position x, y, z [m]
    and orientation quaternion x, y, z, w [-]; ``frame_id``: the goal's frame ('' means
    ``expected_frame``); ``tolerance`` [m]: 0 for the planner's own, else inside
    ``tolerance_range`` [m]."""
    bad = [name for name, v in zip(('x', 'y', 'z', 'qx', 'qy', 'qz', 'qw'), pose)
           if not math.isfinite(v)]
    if bad:
        return f'non-finite pose ({", ".join(bad)})'
    if frame_id and frame_id != expected_frame:
        return f'frame {frame_id!r}, expected {expected_frame!r}'
    lo, hi = tolerance_range
    if not math.isfinite(tolerance) or (tolerance != 0.0 and not lo <= tolerance <= hi):
        return (f'tolerance {tolerance:g} m out of range: 0 (the planner\'s goal_tolerance) '
                f'or {lo:g}..{hi:g} m')
    return ''


@dataclass(frozen=True)
class Ending:
    """How a goal ended: a Result's fields."""

    outcome: int                 # OUTCOME_*
    reason: str
    distance: float              # CoM at the last touchdown to the goal [m]; inf: none
    steps: int                   # touchdowns while the goal was active [-]
    min_clearance: float         # [m]; inf: no pedestrian


@dataclass(frozen=True)
class Progress:
    """One touchdown's feedback."""

    distance: float              # CoM to the goal [m]
    steps: int
    min_clearance: float         # so far [m]


class GoalProgress:
    """An accepted goal (x, y) [m] with its ``tolerance`` [m] (> 0), followed touchdown
    by touchdown until it ends."""

    def __init__(self, goal: tuple[float, float], tolerance: float) -> None:
        if not tolerance > 0.0:
            raise ValueError(f'tolerance must be > 0 m, got {tolerance!r}')
        self.goal = (float(goal[0]), float(goal[1]))
        self.tolerance = float(tolerance)
        self.steps = 0
        self.distance = math.inf
        self.min_clearance = math.inf
        self.cancelling = False      # a cancel was accepted: ends at the next touchdown

    def same_place(self, x: float, y: float) -> bool:
        """Whether (x, y) [m] names this goal (a copy of it on ``goal_pose``, say)."""
        return math.isclose(x, self.goal[0], abs_tol=1e-6) and \
            math.isclose(y, self.goal[1], abs_tol=1e-6)

    def touchdown(self, x: float, y: float, pedestrians: np.ndarray | None,
                  command_step: int) -> tuple[Progress, Ending | None]:
        """A touchdown with the CoM at (x, y) [m], the pedestrians' positions then (K x 2
        [m]; None: not known this step) and the index of the step the command sent in
        answer is for: the feedback and, when the goal ends here, how. A cancelled goal
        ends at the first touchdown after the cancel (its command is a stop step)."""
        self.steps += 1
        if math.isfinite(x) and math.isfinite(y):
            self.distance = math.hypot(x - self.goal[0], y - self.goal[1])
            if pedestrians is not None and len(pedestrians):
                d = np.hypot(*(np.asarray(pedestrians, float).reshape(-1, 2) - (x, y)).T)
                d = d[np.isfinite(d)]
                if len(d):
                    self.min_clearance = min(self.min_clearance, float(d.min()))
        progress = Progress(self.distance, self.steps, self.min_clearance)
        if self.cancelling:
            return progress, self.end(OUTCOME_CANCELLED,
                                      f'a stop step was sent for step {command_step}')
        if self.distance <= self.tolerance:
            return progress, self.end(
                OUTCOME_REACHED, f'the CoM at a touchdown is {self.distance:.2f} m from the '
                f'goal (tolerance {self.tolerance:g} m)')
        return progress, None

    def end(self, outcome: int, reason: str) -> Ending:
        """This goal's ending with ``outcome`` (OUTCOME_*) and ``reason``."""
        return Ending(outcome, reason, self.distance, self.steps, self.min_clearance)


def refused(reason: str) -> Ending:
    """The ending of a goal refused at once."""
    return Ending(OUTCOME_REFUSED, reason, math.inf, 0, math.inf)
