"""Whether the planner can trust its view of the crowd, and what it does when it cannot.

ROS-free; the ``szn_mpc`` node feeds it and :class:`szn_planner.step_loop.StepLoop` acts
on it. An empty prediction means "nobody near" only while the detections behind it are
fresh: with the mocap silent, all NaN or in a wrong frame the tracker's tracks coast and
die, and the planner would see an empty room and speed up. So at every touchdown the
:class:`PerceptionMonitor` judges

- the age of the newest detection (the prediction's ``latest_detection_stamp`` against
  the stamp of the touchdown the solve is for): beyond ``max_age`` perception is stale;
- the number of predicted pedestrians: ``vanish_min_tracks`` or more within
  ``vanish_radius`` of the robot dropping to none in one step is what a perception
  failure does (an empty mocap stream ages no stamp, but its tracks all die together
  after the tracker's coasting time); people that near cannot walk out of the sensory
  radius (4 m) in one step, as a group passing the robot at its edge does. The room is
  then unknown, not empty, until someone is predicted again;
- the detections the tracker left untracked (a crowd beyond its ``max_detections``: it
  keeps the ones nearest the robot): when the nearest of them was within
  ``dropped_detection_radius`` of the robot, people the robot may reach are missing from
  the prediction, however fresh its stamp. Farther ones (a large crowd far off) leave
  the view around the robot complete.

Stale perception caps the speed (:func:`speed_capped`, within the robot's speed change
per step, the remembered prediction extrapolated for the check); after ``stop_age`` (for
a vanish: ``stop_age - max_age`` after it) the command is a stop the robot can walk.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from szn_util.parameters import param, validate

from .lip import clip_step, FirstStepWindow, foot_for_velocity, LipParams, rollout, \
    step as lip_step
from .mpc.scene import Plan

# szn_msgs/PlannerStatus values the planner core (mpc.scene) does not produce itself
STATUS_PERCEPTION_STALE = 8
STATUS_ROBOT_FALLEN = 9


@dataclass(frozen=True)
class PerceptionLimits:
    """How old the newest detection may be and what stale perception allows: the
    ``szn_mpc`` parameters ``perception_max_age``, ``perception_stop_age``,
    ``stale_max_velocity``, ``vanish_min_tracks`` and ``vanish_radius``, declared here."""

    # beyond this the command is speed-capped
    max_age: float = param(
        0.5, 'newest pedestrian detection older than this (the solved touchdown'
        "'s stamp against the prediction's latest_detection_stamp), or the tracks vanished "
        'all at once: status PERCEPTION_STALE and the speed capped [s]', (0.05, 10.0),
        live=True, name='perception_max_age')
    # beyond this the command is a stop (max_age < stop_age)
    stop_age: float = param(2.0, 'older than this (a vanish: this less perception_max_age '
                            'after it): stop steps [s]', (0.1, 60.0), live=True,
                            name='perception_stop_age')
    stale_max_velocity: float = param(0.2, 'speed cap while perception is stale, reached '
                                      "within the robot's speed change per step [m/s]",
                                      (0.0, 2.0), live=True)
    # this many near -> none predicted in a step: vanished
    vanish_min_tracks: int = param(3, 'this many pedestrians predicted within vanish_radius, '
                                   'and then none at all in the next step, are vanished '
                                   'tracks (PERCEPTION_STALE): the room is unknown, not '
                                   'empty', (1, 1000), live=True)
    # "near": predicted within this of the robot
    vanish_radius: float = param(3.0, "... within this of the robot: nearer than the "
                                 "prediction's sensory radius by more than a step of "
                                 'walking, so that people leaving it are no vanish [m]',
                                 (0.1, 100.0), live=True)
    # the prediction's sensory radius (4 m) plus a step of walking by the robot and a
    # pedestrian: someone left out farther than this cannot enter a plan's first steps
    dropped_detection_radius: float = param(
        5.0, 'the tracker left detections untracked (more than its max_detections), the '
        'nearest within this of the robot: PERCEPTION_STALE, speed capped [m]',
        (0.0, 1000.0), live=True)

    def __post_init__(self) -> None:
        validate(self)              # the parameters' ranges, declared above
        if not self.max_age < self.stop_age:
            raise ValueError('perception_max_age must be below perception_stop_age, not '
                             f'{self.max_age} >= {self.stop_age}')


@dataclass(frozen=True)
class PerceptionReport:
    """What the node knows about perception at one touchdown."""

    time: float                 # node-clock time of the solve [s]
    detection_age: float        # time minus the newest detection's stamp; inf: none [s]
    pedestrians: int            # pedestrians in this touchdown's prediction [-]
    tracker_note: str = ''      # the tracker's diagnostics message when it is not OK
    near: int | None = None     # pedestrians within vanish_radius of the robot (None: all)
    dropped_detections: int = 0     # detections the tracker left untracked [-]
    nearest_dropped: float = math.inf   # the nearest of them to the robot (0: unknown) [m]


@dataclass(frozen=True)
class PerceptionHealth:
    """The monitor's verdict for one touchdown."""

    stale: bool                 # cap the speed, keep the remembered prediction
    stop: bool                  # send a stop step
    message: str = ''           # why (empty when fresh)


FRESH = PerceptionHealth(False, False)


class PerceptionMonitor:
    """One :meth:`assess` per touchdown; remembers a vanish until people reappear."""

    def __init__(self, limits: PerceptionLimits) -> None:
        self.limits = limits
        self._last_near = 0
        self._last_time = -math.inf
        self._vanished_at: float | None = None     # node time of the vanish [s]
        self._vanished_count = 0

    def assess(self, report: PerceptionReport) -> PerceptionHealth:
        """The verdict for the touchdown ``report`` describes."""
        lim = self.limits
        if report.time < self._last_time:          # the clock went back: a new run
            self._vanished_at, self._last_near = None, 0
        self._last_time = report.time
        if report.pedestrians > 0:
            self._vanished_at = None
        elif self._last_near >= lim.vanish_min_tracks and self._vanished_at is None:
            self._vanished_at, self._vanished_count = report.time, self._last_near
        self._last_near = report.pedestrians if report.near is None else report.near
        age = report.detection_age if not math.isnan(report.detection_age) else math.inf
        reasons, effective = [], age
        if age > lim.max_age:
            reasons.append('no detection received' if math.isinf(age) else
                           f'newest detection {age:.2f} s old (limit {lim.max_age:g} s)')
        if report.dropped_detections and \
                not report.nearest_dropped > lim.dropped_detection_radius:
            where = (f'the nearest {report.nearest_dropped:.1f} m from the robot (limit '
                     f'{lim.dropped_detection_radius:g} m)' if report.nearest_dropped > 0
                     else "which ones unknown: the tracker had no robot position")
            reasons.append(f'the tracker left {report.dropped_detections} detections '
                           f'untracked, {where}')
        if self._vanished_at is not None:
            since = report.time - self._vanished_at
            effective = max(effective, lim.max_age + since)
            reasons.append(f'{self._vanished_count} tracks near the robot and all others '
                           f'vanished at once {since:.1f} s ago: the room is unknown, not '
                           'empty')
        if not reasons:
            return FRESH
        if report.tracker_note:
            reasons.append(f'tracker: {report.tracker_note}')
        stop = effective > lim.stop_age
        action = 'stopping' if stop else f'speed capped at {lim.stale_max_velocity:g} m/s'
        return PerceptionHealth(True, stop, f"perception stale: {'; '.join(reasons)}: {action}")


def speed_capped(lip: LipParams, plan: Plan, v_cap: float,
                 window: FirstStepWindow | None = None) -> Plan:
    """``plan`` walked no faster than ``v_cap``: each step's speed is the plan's or the
    cap, whichever is lower, reached no faster than the robot's speed change per step
    (the first step's end inside ``window`` when given); headings and side steps are the
    plan's."""
    X, U = plan.states, plan.controls
    if not len(U):
        return plan
    dv = lip.velocity_change_bound
    controls = np.array(U, dtype=np.float64)
    state = X[0]
    for q in range(len(U)):
        v, vl = float(state[2]), float(state[4])
        target = min(float(X[q + 1, 2]), max(v_cap, v - dv))
        u = (foot_for_velocity(lip, v, target), U[q, 1],
             foot_for_velocity(lip, vl, float(X[q + 1, 4])))
        controls[q] = clip_step(lip, u, v, vl, window if q == 0 else None)
        state = lip_step(lip, state, controls[q], math=np)
    return dataclasses.replace(plan, states=rollout(lip, X[0], controls), controls=controls)
