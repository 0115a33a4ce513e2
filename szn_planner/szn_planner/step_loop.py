"""The planner's step loop, ROS-free: what happens at each touchdown.

The ``szn_mpc`` node and ``szn bench`` both run this, so the benchmark measures the
pipeline the robot runs. At the touchdown that starts step q the low level reports the
achieved state; it latches the newest command only at the NEXT touchdown, so the
command solved now is for step q + 1 and is planned from the LIP prediction of
x_{q+1} under the command already sent for step q (``delay_compensation``; without it
the command is for step q itself, for a low level that waits for it). The pedestrian
prediction made at touchdown q covers the motion from there on; planning from x_{q+1}
it is advanced by a step. PPN is conditioned on the robot's step q as the plan sent at
the previous touchdown has it (:meth:`StepLoop.conditioning_step`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .lip import LipParams, clip_step, foot_for_velocity, step as lip_step
from .mpc.planner import StepPlanner
from .mpc.scene import EgoState, Pedestrians, Plan, STATUS_INVALID_INPUT, STATUS_NO_GOAL


@dataclass(frozen=True)
class Touchdown:
    """What the low level reports at a contact switch (``szn_msgs/LipState``)."""

    state: EgoState            # achieved x_q
    step_index: int            # q, the step that starts here
    stance_left: bool          # stance foot of step q


@dataclass(frozen=True)
class Command:
    """One step's command (``szn_msgs/StepCommand``): velocities at the touchdown that
    ends the step [m/s] and the heading change over it [rad]."""

    step_index: int
    sagittal_velocity: float
    lateral_velocity: float
    heading_change: float
    stance_left: bool

    def control(self, lip: LipParams, v: float, vl: float) -> np.ndarray:
        """The LIP control (u_f, u_dtheta, u_l) that executes this command from a step
        starting at velocities (v, vl), inside the bounds."""
        return clip_step(lip, (foot_for_velocity(lip, v, self.sagittal_velocity),
                               self.heading_change,
                               foot_for_velocity(lip, vl, self.lateral_velocity)), v, vl)


@dataclass
class StepResult:
    command: Command
    plan: Plan


class StepLoop:
    """One :meth:`on_touchdown` per touchdown; holds the goal and the last command."""

    def __init__(self, planner: StepPlanner, delay_compensation: bool = True,
                 goal_tolerance: float = 0.3) -> None:
        self.planner = planner
        self.delay_compensation = delay_compensation
        self.goal_tolerance = goal_tolerance
        self.goal: np.ndarray | None = None
        self.last_command: Command | None = None
        self._plan: Plan | None = None
        self._plan_first_step = 0

    def planning_state(self, td: Touchdown) -> tuple[EgoState, int, bool]:
        """The state the plan starts from, the index and the stance foot of the step the
        command is for (see ``delay_compensation``)."""
        if not self.delay_compensation:
            return td.state, td.step_index, td.stance_left
        sent = self.last_command
        if sent is None or sent.step_index != td.step_index:
            # no command for this step: the low level steps in place
            sent = Command(td.step_index, 0.0, 0.0, 0.0, td.stance_left)
        lip = self.planner.cfg.lip
        now = td.state
        if not now.is_finite():
            return now, td.step_index + 1, not td.stance_left
        x1 = lip_step(lip, now.as_array(), sent.control(lip, now.v, now.vl), math=np)
        return EgoState(*(float(c) for c in x1)), td.step_index + 1, not td.stance_left

    def conditioning_step(self, step_index: int) -> tuple[np.ndarray, bool]:
        """The robot's CoM step for step ``step_index`` in the last plan sent (PPN's
        E_next input), and whether there was one."""
        plan = self._plan
        if plan is not None:
            i = step_index - self._plan_first_step
            if 0 <= i < len(plan.states) - 1:
                d = plan.states[i + 1, :2] - plan.states[i, :2]
                if np.all(np.isfinite(d)):
                    return d, True
        return np.zeros(2), False

    def on_touchdown(self, td: Touchdown, pedestrians: Pedestrians | None,
                     invalid: str = '') -> StepResult:
        """The command for the next step to execute and the plan behind it.
        ``pedestrians``: the prediction made at this touchdown (None: none came);
        ``invalid``: why the inputs cannot be used (a stop step is sent)."""
        ego, step_index, stance_left = self.planning_state(td)
        if self.goal is None:
            plan = self.planner.stop_plan(ego, STATUS_NO_GOAL, 'no goal received')
        elif invalid:
            plan = self.planner.stop_plan(ego, STATUS_INVALID_INPUT, invalid)
        else:
            peds = pedestrians if pedestrians is not None else Pedestrians.empty()
            if step_index != td.step_index:
                peds = peds.advanced()
            plan = self.planner.solve(ego, self.goal, peds, self.goal_tolerance)
        v, vl, turn = plan.next_velocity, plan.next_lateral_velocity, plan.heading_change
        if not all(math.isfinite(c) for c in (v, vl, turn)):
            # the core never returns NaN; this guards the robot all the same
            v, vl, turn = 0.0, 0.0, 0.0
        command = Command(step_index, v, vl, turn, stance_left)
        self.last_command = command
        self._plan, self._plan_first_step = plan, step_index
        return StepResult(command, plan)

    def set_goal(self, goal) -> None:
        """A new goal (x, y) [m]; raises ValueError if it is not finite."""
        goal = np.asarray(goal, dtype=np.float64)
        if goal.shape != (2,) or not np.all(np.isfinite(goal)):
            raise ValueError('goal must be a finite (x, y)')
        self.goal = goal
