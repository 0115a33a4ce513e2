"""Run statistics of a navigation run (ROS-free): fed live by the launcher's monitor or
from a bag's messages by `szn plot`, so both print the same one-line summary.

The safety metrics (continuous minimum distance, at-fault and passive intrusions,
freezing steps, fallback rate) are :mod:`szn_bench.safety`'s, the ones `szn bench` reports.

Arrival is decided from where the robot is, never from the planner's predictions: when the
goal was sent through the planner's navigate_to_goal action, by the action's result (the
measured CoM at a touchdown within the tolerance, :meth:`RunStats.on_goal_result`); in a
process group without the planner (the world of a split run) by the same rule on the
touchdowns, so that both launchers stop at the same touchdown; otherwise (a bag) from its
odometry, or, in a graph without odometry (a mocap replay), the measured CoM at each
touchdown. The planner's
GOAL_REACHED (its predicted next CoM within its own tolerance) is only noted.
A fall is what the low level (LowLevelStatus STATE_FALLEN) or the planner
(STATUS_ROBOT_FALLEN) reports, whichever comes first.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from szn_bench.safety import FALLBACK_NONE, FREEZE_SPEED, SafetyStream
from szn_msgs.msg import LowLevelStatus, PlannerStatus
from szn_util.interfaces import constant_names

STATUS_GOAL_REACHED = PlannerStatus.STATUS_GOAL_REACHED
STATUS_ROBOT_FALLEN = PlannerStatus.STATUS_ROBOT_FALLEN
LOWLEVEL_STATE_FALLEN = LowLevelStatus.STATE_FALLEN
STATUS_NAMES = constant_names(PlannerStatus, 'STATUS_')     # {0: 'ok', 1: 'infeasible', ...}
# statuses of steps that were not solved (their solve_time and fallback say nothing)
NOT_SOLVED = (PlannerStatus.STATUS_INVALID_INPUT, PlannerStatus.STATUS_NO_GOAL,
              PlannerStatus.STATUS_GOAL_REACHED)


@dataclass
class RunStats:
    """What the summary reports; times are of the graph clock [s]."""

    goal: tuple[float, float] | None = None
    tolerance: float = 0.5                      # [m]
    robot: tuple[float, float] | None = None    # latest robot position [m]
    start: tuple[float, float] | None = None    # first robot position [m]
    first_step: int | None = None
    last_step: int | None = None
    touchdowns: int = 0
    commands: int = 0
    solve_times: list[float] = field(default_factory=list)      # [s]
    statuses: dict[str, int] = field(default_factory=dict)
    reached: bool = False
    reached_by: str = ''
    reached_at: float | None = None              # graph time of reaching the goal [s]
    planner_reached_at: float | None = None      # graph time of the planner's GOAL_REACHED
    fell: bool = False
    fell_at: float | None = None                 # graph time the fall was reported [s]
    fall_reason: str = ''                        # who reported it, and their message
    path_length: float = 0.0                     # of the touchdown CoM positions [m]
    fallbacks: int = 0                           # solves that sent a fallback step
    freezing_steps: int = 0                      # steps slower than 0.05 m/s before the goal
    longest_stop: float = 0.0                    # longest run of freezing steps [s]
    _stop_run: float = 0.0                       # the current run of freezing steps [s]
    safety: SafetyStream = field(default_factory=SafetyStream)
    _last_lip: tuple[float, float, float] | None = None     # x, y [m], stamp [s]
    _last_robot_stamp: float | None = None
    _odometry: bool = False                      # an odometry message has arrived
    # what decides arrival: 'position' (odometry, else the touchdowns), 'touchdown' (the
    # CoM at a touchdown, the planner's rule) or 'action' (the navigate_to_goal result)
    arrival_from: str = 'position'
    goal_outcome: str | None = None              # that result: reached, fell, cancelled, ...
    goal_outcome_reason: str = ''

    def on_robot(self, x: float, y: float, t: float, stamp: float | None = None) -> None:
        """A robot position (odometry) at graph time ``t``; ``stamp`` [s] is the message's
        (the safety metrics' time base, shared with the detections; default ``t``)."""
        if not (math.isfinite(x) and math.isfinite(y)):
            return
        self._odometry = True
        self._position(x, y, t, stamp)
        if self.arrival_from == 'position':
            self._check_goal(x, y, t, 'robot odometry')

    def _position(self, x: float, y: float, t: float, stamp: float | None) -> None:
        self.robot = (x, y)
        if self.start is None:
            self.start = (x, y)
        self._last_robot_stamp = t if stamp is None else stamp
        self.safety.robot(self._last_robot_stamp, x, y)

    def on_touchdown(self, step: int, x: float, y: float, t: float,
                     stamp: float | None = None) -> None:
        """A LipState (``stamp``: its touchdown instant [s], default ``t``).

        A step whose CoM moved slower than 0.05 m/s from the previous touchdown, while
        the goal was not yet reached, is a freezing step; consecutive ones make a stop,
        and the longest stop is kept (a robot that yields for a step or two is fine, one
        that stands for seconds in a crowd is frozen).
        """
        stamp = t if stamp is None else stamp
        self.touchdowns += 1
        self.first_step = step if self.first_step is None else min(self.first_step, step)
        self.last_step = step if self.last_step is None else max(self.last_step, step)
        self.safety.touchdown(stamp)
        if math.isfinite(x) and math.isfinite(y):
            if self._last_lip is not None:
                lx, ly, lt = self._last_lip
                moved = math.hypot(x - lx, y - ly)
                self.path_length += moved
                if stamp > lt and not self.reached and moved / (stamp - lt) < FREEZE_SPEED:
                    self.freezing_steps += 1
                    self._stop_run += stamp - lt
                    self.longest_stop = max(self.longest_stop, self._stop_run)
                elif stamp > lt:
                    self._stop_run = 0.0
            self._last_lip = (x, y, stamp)
            if not self._odometry:          # a graph without odometry: the touchdowns
                if self.robot is None:
                    self._position(x, y, t, stamp)
                self.robot = (x, y)
            if self.arrival_from == 'touchdown' or (self.arrival_from == 'position' and
                                                    not self._odometry):
                self._check_goal(x, y, t, 'touchdown CoM')

    def on_status(self, status: int, solve_time: float, t: float,
                  fallback: int = FALLBACK_NONE, message: str = '') -> None:
        """A PlannerStatus (``fallback``: its FALLBACK_* field, ``message`` its text)."""
        name = STATUS_NAMES.get(status, str(status))
        self.statuses[name] = self.statuses.get(name, 0) + 1
        if math.isfinite(solve_time) and status not in NOT_SOLVED:
            self.solve_times.append(solve_time)
            self.fallbacks += int(fallback != FALLBACK_NONE)
        if status == STATUS_GOAL_REACHED and self.planner_reached_at is None:
            self.planner_reached_at = t
        if status == STATUS_ROBOT_FALLEN:
            self.on_fall(t, 'planner' + (f': {message}' if message else ''))

    def on_lowlevel_status(self, state: int, t: float, message: str = '') -> None:
        """A LowLevelStatus (``state``: its STATE_* field, ``message`` its text)."""
        if state == LOWLEVEL_STATE_FALLEN:
            self.on_fall(t, 'low level' + (f': {message}' if message else ''))

    def on_fall(self, t: float, by: str) -> None:
        """The robot fell at graph time ``t`` (the first report counts)."""
        if not self.fell:
            self.fell, self.fell_at, self.fall_reason = True, t, by

    def on_pedestrians(self, xy: np.ndarray, stamp: float | None = None) -> None:
        """Pedestrian detections (N x 2) at ``stamp`` [s] (default: the latest robot
        position's); the distance is measured continuously between frames."""
        stamp = self._last_robot_stamp if stamp is None else stamp
        if stamp is None or len(xy) == 0:
            return
        self.safety.pedestrians(stamp, np.asarray(xy, float).reshape(-1, 2))

    @property
    def min_distance(self) -> float:
        """Closest approach of the robot to any pedestrian so far [m] (inf if none)."""
        self.safety.flush()
        return self.safety.log.min_distance

    @property
    def fallback_rate(self) -> float | None:
        """Fraction of the solves that sent a fallback step (None without solves)."""
        return self.fallbacks / len(self.solve_times) if self.solve_times else None

    def on_goal_result(self, outcome: str, reason: str, t: float) -> None:
        """The navigate_to_goal action's result at graph time ``t``: ``outcome`` (reached,
        fell, cancelled, refused) and its ``reason``."""
        self.goal_outcome, self.goal_outcome_reason = outcome, reason
        if outcome == 'reached' and not self.reached:
            self.reached, self.reached_by, self.reached_at = \
                True, f'navigate_to_goal: {reason}', t
        elif outcome == 'fell':
            self.on_fall(t, f'planner (navigate_to_goal): {reason}')

    def _check_goal(self, x: float, y: float, t: float, by: str) -> None:
        if self.goal is None or self.reached:
            return
        if math.hypot(x - self.goal[0], y - self.goal[1]) <= self.tolerance:
            self.reached, self.reached_by, self.reached_at = True, by, t

    @property
    def steps(self) -> int:
        """Walking steps taken (touchdown indices spanned)."""
        if self.first_step is None:
            return 0
        return self.last_step - self.first_step

    def goal_distance(self) -> float:
        """Distance of the latest robot position to the goal [m] (inf if unknown)."""
        if self.goal is None or self.robot is None:
            return math.inf
        return math.hypot(self.robot[0] - self.goal[0], self.robot[1] - self.goal[1])

    def as_dict(self) -> dict:
        """JSON-ready summary."""
        st = np.asarray(self.solve_times)
        md = self.min_distance                   # evaluates the frames still waiting
        log = self.safety.log
        return {
            'reached_goal': self.reached, 'reached_by': self.reached_by,
            'reached_at_s': self.reached_at,
            'planner_goal_reached_at_s': self.planner_reached_at,
            'fell': self.fell, 'fell_at_s': self.fell_at, 'fall_reported_by': self.fall_reason,
            'steps': self.steps,
            'touchdowns': self.touchdowns, 'step_commands': self.commands,
            'min_pedestrian_distance_m': None if math.isinf(md) else md,
            'safe': None if math.isinf(md) else md >= log.radius,
            'at_fault_intrusions': log.at_fault_intrusions,
            'passive_intrusions': log.passive_intrusions,
            'freezing_steps': self.freezing_steps, 'longest_stop_s': self.longest_stop,
            'fallback_rate': self.fallback_rate, 'fallbacks': self.fallbacks,
            'mocap_frames': self.safety.frames,
            'solve_time_median_s': float(np.median(st)) if len(st) else None,
            'solve_time_p99_s': float(np.percentile(st, 99)) if len(st) else None,
            'solves': int(len(st)), 'planner_statuses': dict(self.statuses),
            'goal': list(self.goal) if self.goal else None,
            'final_goal_distance_m': None if math.isinf(self.goal_distance())
            else self.goal_distance(),
            'start': list(self.start) if self.start else None,
            'path_length_m': self.path_length,
            'goal_outcome': self.goal_outcome, 'goal_outcome_reason': self.goal_outcome_reason}

    def line(self) -> str:
        """The one-line summary."""
        d = self.as_dict()
        md = d['min_pedestrian_distance_m']
        st = d['solve_time_median_s']
        gd = d['final_goal_distance_m']
        fr = d['fallback_rate']
        return (f"reached goal: {'yes' if self.reached else 'no'}"
                + (f' (at {self.reached_at:.1f} s)' if self.reached_at is not None else '')
                + f" | fell: {'yes' if self.fell else 'no'}"
                + (f' (at {self.fell_at:.1f} s)' if self.fell_at is not None else '')
                + f" | steps: {self.steps}"
                + f" | min distance: {'-' if md is None else f'{md:.2f} m'}"
                + f" | intrusions at fault / passive: {d['at_fault_intrusions']} / "
                  f"{d['passive_intrusions']} steps"
                + f" | freezing: {d['freezing_steps']} steps"
                + (f" (longest stop {self.longest_stop:.1f} s)" if self.longest_stop else '')
                + f" | fallbacks: {'-' if fr is None else f'{fr:.0%}'}"
                + f" | median solve: {'-' if st is None else f'{1e3 * st:.1f} ms'}"
                + f" | goal distance: {'-' if gd is None else f'{gd:.2f} m'}")
