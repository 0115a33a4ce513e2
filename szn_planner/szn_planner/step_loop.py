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

Given a :class:`~.perception_health.PerceptionReport` (the node; the benchmark's
perception is always fresh) the loop judges whether the prediction can be trusted: stale
perception plans among the last non-empty prediction extrapolated, caps the speed and,
beyond the stop limit, stops (:mod:`.perception_health`). Goals are checked by
:meth:`StepLoop.set_goal`: non-physical ones are refused, ones beyond the workspace
accepted with a warning.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
from szn_util.stance import other

from .lip import LipParams, clip_step, foot_for_velocity, step as lip_step
from .mpc.braking import attach_branch
from .mpc.planner import StepPlanner
from .mpc.scene import EgoState, Pedestrians, Plan, STATUS_INVALID_INPUT, STATUS_NO_GOAL
from .perception_health import PerceptionHealth, PerceptionLimits, PerceptionMonitor, \
    PerceptionReport, speed_capped, STATUS_PERCEPTION_STALE


@dataclass(frozen=True)
class Touchdown:
    """What the low level reports at a contact switch (``szn_msgs/LipState``)."""

    state: EgoState            # achieved x_q
    step_index: int            # q, the step that starts here
    stance: int                # stance foot of step q (szn_util.stance LEFT / RIGHT)


@dataclass(frozen=True)
class Command:
    """One step's command (``szn_msgs/StepCommand``): velocities at the touchdown that
    ends the step [m/s] and the heading change over it [rad]."""

    step_index: int
    sagittal_velocity: float
    lateral_velocity: float
    heading_change: float
    stance: int                # stance foot of the step (szn_util.stance LEFT / RIGHT)
    # the braking branch after this step (mpc.braking): (v, vl, dtheta) of each step until
    # at rest, defined as the three fields above are for this step
    braking: tuple[tuple[float, float, float], ...] = ()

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


def braking_steps(plan: Plan) -> tuple[tuple[float, float, float], ...]:
    """The plan's braking branch as (v, vl, dtheta) per step; () when it is not finite
    (the core never returns one; the robot is guarded all the same)."""
    B, U = plan.braking_states, plan.braking_controls
    if len(U) != len(B) - 1 or not (np.all(np.isfinite(B)) and np.all(np.isfinite(U))):
        return ()
    return tuple((float(b[2]), float(b[4]), float(u[1])) for b, u in zip(B[1:], U))


class StepLoop:
    """One :meth:`on_touchdown` per touchdown; holds the goal and the last command.

    ``max_goal_coordinate``: goals with a coordinate beyond this are refused [m];
    ``workspace_radius``: goals farther than this from the origin are accepted with a
    warning [m]; ``perception``: the limits stale perception is judged by.
    """

    def __init__(self, planner: StepPlanner, delay_compensation: bool = True,
                 goal_tolerance: float = 0.3, max_goal_coordinate: float = 1e4,
                 workspace_radius: float = math.inf,
                 perception: PerceptionLimits | None = None) -> None:
        self.planner = planner
        self.delay_compensation = delay_compensation
        self.goal_tolerance = goal_tolerance
        self.max_goal_coordinate = max_goal_coordinate
        self.workspace_radius = workspace_radius
        self.monitor = PerceptionMonitor(perception or PerceptionLimits())
        self.goal: np.ndarray | None = None
        self.last_command: Command | None = None
        self._plan: Plan | None = None
        self._plan_first_step = 0
        # the last non-empty prediction and the step it was made at (stale perception
        # plans among it, extrapolated, rather than in an empty room)
        self._remembered: tuple[Pedestrians, int] | None = None

    def planning_state(self, td: Touchdown) -> tuple[EgoState, int, int]:
        """The state the plan starts from, the index and the stance foot of the step the
        command is for (see ``delay_compensation``)."""
        if not self.delay_compensation:
            return td.state, td.step_index, td.stance
        sent = self.last_command
        if sent is None or sent.step_index != td.step_index:
            # no command for this step: the low level steps in place
            sent = Command(td.step_index, 0.0, 0.0, 0.0, td.stance)
        lip = self.planner.cfg.lip
        now = td.state
        if not now.is_finite():
            return now, td.step_index + 1, other(td.stance)
        x1 = lip_step(lip, now.as_array(), sent.control(lip, now.v, now.vl), math=np)
        return EgoState(*(float(c) for c in x1)), td.step_index + 1, other(td.stance)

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
                     invalid: str = '', perception: PerceptionReport | None = None
                     ) -> StepResult:
        """The command for the next step to execute and the plan behind it.
        ``pedestrians``: the prediction made at this touchdown (None: none came);
        ``invalid``: why the inputs cannot be used (a stop step is sent);
        ``perception``: how fresh that prediction is (None: trusted as it is)."""
        ego, step_index, stance = self.planning_state(td)
        health = None
        if perception is not None:
            health = self.monitor.assess(self._with_near(perception, td, pedestrians))
        if self.goal is None:
            plan = self.planner.stop_plan(ego, STATUS_NO_GOAL, 'no goal received')
        elif invalid:
            plan = self.planner.stop_plan(ego, STATUS_INVALID_INPUT, invalid)
        elif health is not None and health.stop:
            plan = self.planner.stop_plan(ego, STATUS_PERCEPTION_STALE, health.message)
        else:
            peds = pedestrians if pedestrians is not None else Pedestrians.empty()
            if len(peds):
                self._remembered = (peds, td.step_index)
            elif health is not None and health.stale:
                peds = self._extrapolated(td.step_index)
            if step_index != td.step_index:
                peds = peds.advanced()
            plan = self.planner.solve(ego, self.goal, peds, self.goal_tolerance)
            if health is not None and health.stale:
                plan = self._stale_plan(ego, plan, peds, health)
        v, vl, turn = plan.next_velocity, plan.next_lateral_velocity, plan.heading_change
        if not all(math.isfinite(c) for c in (v, vl, turn)):
            # the core never returns NaN; this guards the robot all the same
            v, vl, turn = 0.0, 0.0, 0.0
        command = Command(step_index, v, vl, turn, stance, braking_steps(plan))
        self.last_command = command
        self._plan, self._plan_first_step = plan, step_index
        return StepResult(command, plan)

    def _with_near(self, report: PerceptionReport, td: Touchdown,
                   pedestrians: Pedestrians | None) -> PerceptionReport:
        """``report`` with the number of pedestrians predicted within vanish_radius."""
        if pedestrians is None or not len(pedestrians) or not td.state.is_finite():
            return report
        d = np.hypot(*(pedestrians.positions - [td.state.x, td.state.y]).T)
        near = int(np.count_nonzero(d <= self.monitor.limits.vanish_radius))
        return dataclasses.replace(report, near=near)

    def _extrapolated(self, step_index: int) -> Pedestrians:
        """The remembered prediction seen at ``step_index`` (its last set repeats)."""
        if self._remembered is None:
            return Pedestrians.empty()
        peds, made_at = self._remembered
        for _ in range(max(0, step_index - made_at)):
            peds = peds.advanced()
        return peds

    def _stale_plan(self, ego: EgoState, plan: Plan, peds: Pedestrians,
                    health: PerceptionHealth) -> Plan:
        """The solved plan at the stale speed cap, if it still passes the check."""
        capped = speed_capped(self.planner.cfg.lip, plan,
                              self.monitor.limits.stale_max_velocity)
        detail = f' (solve: {plan.message})' if plan.message else ''
        if self.planner.verify(capped, peds, self.goal, check_reach=False):
            return self.planner.stop_plan(ego, STATUS_PERCEPTION_STALE, health.message +
                                          '; the capped plan failed the check: stop' + detail)
        capped.status, capped.message = STATUS_PERCEPTION_STALE, health.message + detail
        attach_branch(self.planner.cfg.lip, capped)     # the branch of the capped step
        self.planner.previous = capped         # the warm start of the next solve: what ran
        return capped

    def set_goal(self, goal) -> str:
        """A new goal (x, y) [m]. Raises ValueError (one line) for a goal that is not a
        physical place (not finite, a coordinate beyond ``max_goal_coordinate``) and
        keeps the previous one; returns a warning for a goal beyond the workspace (''
        when none)."""
        goal = np.asarray(goal, dtype=np.float64)
        if goal.shape != (2,) or not np.all(np.isfinite(goal)):
            raise ValueError('goal must be a finite (x, y)')
        if np.max(np.abs(goal)) > self.max_goal_coordinate:
            raise ValueError(f'goal ({goal[0]:.3g}, {goal[1]:.3g}) has a coordinate beyond '
                             f'max_goal_coordinate {self.max_goal_coordinate:g} m: not a '
                             'physical place')
        self.goal = goal
        distance = float(np.hypot(*goal))
        if distance > self.workspace_radius:
            return (f'goal ({goal[0]:.2f}, {goal[1]:.2f}) is {distance:.1f} m from the origin, '
                    f'beyond workspace_radius {self.workspace_radius:g} m: accepted')
        return ''
