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
accepted with a warning. A goal may bring its own tolerance (the NavigateToGoal action's):
the planner then stops within the smaller of it and ``goal_tolerance``.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
from szn_util.stance import other

from .lip import clip_step, FirstStepWindow, foot_for_velocity, LipParams, step as lip_step
from .mpc.budget import SolveBudget
from .mpc.braking import attach_branch, brake
from .mpc.planner import StepPlanner
from .mpc.scene import EgoState, Pedestrians, Plan, STATUS_INVALID_INPUT, STATUS_NO_GOAL
from .perception_health import PerceptionHealth, PerceptionLimits, PerceptionMonitor, \
    PerceptionReport, speed_capped, STATUS_PERCEPTION_STALE

# how far the guard's clamp may move a command planned inside its bounds (the rounding of
# the LIP map between foot placement and velocity) before the planner reports it [m/s]
GUARD_ROUNDING = 1e-6


@dataclass(frozen=True)
class Touchdown:
    """What the low level reports at a contact switch (``szn_msgs/LipState``)."""

    state: EgoState            # achieved x_q
    step_index: int            # q, the step that starts here
    stance: int                # stance foot of step q (szn_util.stance LEFT / RIGHT)
    # what the low level latched for step q as it reports it (v, vl, dtheta) [m/s, rad]:
    # its own answer, a braking step or a stand-still; None: not reported (this loop's
    # memory of what it sent is used)
    latched: tuple[float, float, float] | None = None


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
        return clip_step(lip, self.executed_control(lip, v, vl), v, vl)

    def executed_control(self, lip: LipParams, v: float, vl: float) -> np.ndarray:
        """The LIP control that reaches this command's velocities from (v, vl), as the low
        level executes it: its guard holds a command to the envelope against the command
        before it, not against the velocities the robot reached, so nothing here is
        clipped (a lagging robot still aims at the command)."""
        return np.array([foot_for_velocity(lip, v, self.sagittal_velocity),
                         self.heading_change,
                         foot_for_velocity(lip, vl, self.lateral_velocity)])


@dataclass
class StepResult:
    command: Command
    plan: Plan


def braking_steps(lip: LipParams, v: float, vl: float) -> tuple[tuple[float, float, float], ...]:
    """The braking branch after a step commanded to end at (v, vl) [m/s]: (v, vl, dtheta)
    of each braking step until at rest (:func:`.mpc.braking.brake`, the branch the plan's
    rows and check hold; from the command as sent, so that the low level's guard, which
    bounds each step's change against the step before, passes the branch as it is)."""
    b = brake(lip, [v], [vl])
    steps = int(b.steps[0])
    return tuple((float(a), float(c), 0.0) for a, c in b.velocities[0, 1:steps + 1])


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
        self.goal_own_tolerance: float | None = None   # the goal's tolerance [m], if any
        self.no_goal_reason = 'no goal received'        # the stop step's message without one
        self.last_command: Command | None = None
        self._plan: Plan | None = None
        self._plan_first_step = 0
        # the last non-empty prediction and the step it was made at (stale perception
        # plans among it, extrapolated, rather than in an empty room)
        self._remembered: tuple[Pedestrians, int] | None = None

    def planning_state(self, td: Touchdown
                       ) -> tuple[EgoState, int, int, FirstStepWindow | None]:
        """The state the plan starts from, the index and the stance foot of the step the
        command is for (see ``delay_compensation``), and where the first planned step must
        end after the command the low level executes before it (None: not known)."""
        if not self.delay_compensation:
            return td.state, td.step_index, td.stance, None
        if td.latched is not None and all(math.isfinite(c) for c in td.latched):
            # what the robot walks, as it says: a late answer of ours was not latched
            sent = Command(td.step_index, td.latched[0], td.latched[1], td.latched[2],
                           td.stance)
        else:
            sent = self.latched_before(td.step_index + 1)
        if sent is None:
            # no command for this step: the low level walks the last one's braking branch
            sent = self._in_place(td.step_index, td.stance)
        lip = self.planner.cfg.lip
        # the guard holds the outgoing command's speed changes against the latched one,
        # whatever the robot reached: the plan keeps inside them (issue 24 item 5)
        window = FirstStepWindow.after(lip, sent.sagittal_velocity, sent.lateral_velocity,
                                       sent.heading_change)
        now = td.state
        if not now.is_finite():
            return now, td.step_index + 1, other(td.stance), window
        # x_{q+1} from the measured state with the sent command's feasible step: a robot
        # that lags its command is predicted where it will be (predicting the command's
        # velocities exactly put hw_oncoming_pair's robot 2 at-fault steps into the pair)
        x1 = lip_step(lip, now.as_array(), sent.control(lip, now.v, now.vl), math=np)
        return EgoState(*(float(c) for c in x1)), td.step_index + 1, other(td.stance), window

    def _in_place(self, step_index: int, stance: int) -> Command:
        """The command the low level latches for ``step_index`` when none came for it: the
        next step of the braking branch of the last command this loop sent (at rest once
        the branch is walked; a stand-still if it sent none)."""
        last = self.last_command
        if last is None or last.step_index >= step_index:
            return Command(step_index, 0.0, 0.0, 0.0, stance)
        i = step_index - last.step_index - 1
        v, vl, turn = last.braking[i] if i < len(last.braking) else (0.0, 0.0, 0.0)
        return Command(step_index, v, vl, turn, stance)

    def latched_before(self, step_index: int) -> Command | None:
        """The command this loop sent for the step before ``step_index``, which the low
        level executes then and bounds the next one's change against (None: none was
        sent; the low level steps in place from a command this loop does not know)."""
        sent = self.last_command
        if sent is not None and sent.step_index == step_index - 1:
            return sent
        return None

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
                     invalid: str = '', perception: PerceptionReport | None = None,
                     budget: SolveBudget | None = None) -> StepResult:
        """The command for the next step to execute and the plan behind it.
        ``pedestrians``: the prediction made at this touchdown (None: none came);
        ``invalid``: why the inputs cannot be used (a stop step is sent);
        ``perception``: how fresh that prediction is (None: trusted as it is);
        ``budget``: the solve's (None: the planner's ``time_budget`` of wall time)."""
        ego, step_index, stance, window = self.planning_state(td)
        health = None
        if perception is not None:
            health = self.monitor.assess(self._with_near(perception, td, pedestrians))
        if self.goal is None:
            plan = self.planner.stop_plan(ego, STATUS_NO_GOAL, self.no_goal_reason, window)
        elif invalid:
            plan = self.planner.stop_plan(ego, STATUS_INVALID_INPUT, invalid, window)
        elif health is not None and health.stop:
            plan = self.planner.stop_plan(ego, STATUS_PERCEPTION_STALE, health.message,
                                          window)
        else:
            peds = pedestrians if pedestrians is not None else Pedestrians.empty()
            if len(peds):
                self._remembered = (peds, td.step_index)
            elif health is not None and health.stale:
                peds = self._extrapolated(td.step_index)
            if step_index != td.step_index:
                peds = peds.advanced()
            plan = self.planner.solve(ego, self.goal, peds, self.stop_tolerance, budget,
                                      window)
            if health is not None and health.stale:
                plan = self._stale_plan(ego, plan, peds, health, window)
        v, vl, turn = plan.next_velocity, plan.next_lateral_velocity, plan.heading_change
        if not all(math.isfinite(c) for c in (v, vl, turn)):
            # the core never returns NaN; this guards the robot all the same
            v, vl, turn = 0.0, 0.0, 0.0
        if window is not None:
            # planned inside the window of the latched command, so the guard's own clamp
            # changes it by rounding at most; sent clamped, the guard has nothing to hold
            (v, turn, vl), notes = self.planner.cfg.lip.hold_command(
                v, turn, vl, *window.latched, last_heading=window.heading)
            moved = abs(v - plan.next_velocity) + abs(vl - plan.next_lateral_velocity) + \
                abs(turn - plan.heading_change)
            if notes and moved > GUARD_ROUNDING:
                plan.message = (plan.message + '; ' if plan.message else '') + \
                    "command held to the guard's bounds: " + ', '.join(notes)
        command = Command(step_index, v, vl, turn, stance,
                          braking_steps(self.planner.cfg.lip, v, vl))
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
                    health: PerceptionHealth, window: FirstStepWindow | None = None
                    ) -> Plan:
        """The solved plan at the stale speed cap, if it still passes the check."""
        capped = speed_capped(self.planner.cfg.lip, plan,
                              self.monitor.limits.stale_max_velocity, window)
        detail = f' (solve: {plan.message})' if plan.message else ''
        if self.planner.verify(capped, peds, self.goal, check_reach=False, window=window):
            return self.planner.stop_plan(ego, STATUS_PERCEPTION_STALE, health.message +
                                          '; the capped plan failed the check: stop' + detail,
                                          window)
        capped.status, capped.message = STATUS_PERCEPTION_STALE, health.message + detail
        attach_branch(self.planner.cfg.lip, capped)     # the branch of the capped step
        self.planner.previous = capped         # the warm start of the next solve: what ran
        return capped

    @property
    def stop_tolerance(self) -> float:
        """The planner stops when its predicted CoM is within this of the goal [m]: the
        ``goal_tolerance``, or the goal's own tolerance when that is smaller."""
        own = self.goal_own_tolerance
        return self.goal_tolerance if own is None else min(own, self.goal_tolerance)

    def clear_goal(self, reason: str) -> None:
        """No goal from now on: the next commands are stop steps, their message
        ``reason``."""
        self.goal, self.goal_own_tolerance, self.no_goal_reason = None, None, reason

    def set_goal(self, goal, tolerance: float | None = None) -> str:
        """A new goal (x, y) [m], with its own ``tolerance`` [m] (None: ``goal_tolerance``
        alone). Raises ValueError (one line) for a goal that is not a physical place (not
        finite, a coordinate beyond ``max_goal_coordinate``) and keeps the previous one;
        returns a warning for a goal beyond the workspace ('' when none)."""
        goal = np.asarray(goal, dtype=np.float64)
        if goal.shape != (2,) or not np.all(np.isfinite(goal)):
            raise ValueError('goal must be a finite (x, y)')
        if np.max(np.abs(goal)) > self.max_goal_coordinate:
            raise ValueError(f'goal ({goal[0]:.3g}, {goal[1]:.3g}) has a coordinate beyond '
                             f'max_goal_coordinate {self.max_goal_coordinate:g} m: not a '
                             'physical place')
        self.goal, self.goal_own_tolerance = goal, tolerance
        distance = float(np.hypot(*goal))
        if distance > self.workspace_radius:
            return (f'goal ({goal[0]:.2f}, {goal[1]:.2f}) is {distance:.1f} m from the origin, '
                    f'beyond workspace_radius {self.workspace_radius:g} m: accepted')
        return ''
