"""A recorded run as arrays for rendering, from a bag's decoded messages (ROS-free).

:func:`collect` reads (topic, message, log time) tuples, as ``szn_util.bag.ros.
decoded_messages`` yields them, into a :class:`RecordedRun`; messages are duck-typed, so
tests build them from ``SimpleNamespace``. Every time is the message's header stamp (the
simulation clock in lockstep runs), never the log time: the recorder logs a message some
simulated milliseconds after its stamp.

The robot's MuJoCo qpos is the odometry's base pose (``base_link`` in ``world``, which is
the free joint's position and (w, x, y, z) quaternion) followed by the joint states in
:data:`szn_description.robot.JOINT_NAMES` order, the layout of
``RobotState.qpos``. The two topics are thinned by the recorder independently, so each is
interpolated on its own stamps.

Pedestrians are anonymous detections (``geometry_msgs/PoseArray``). They get ids by
nearest-neighbour association from message to message (Hungarian assignment against
each track's constant-velocity prediction, within a gate), rather than from the
tracker's ``/perception/pedestrian_tracks``: the tracker publishes once per walking step
(2.5 Hz) and only the pedestrians inside its sensory radius, while the video shows every
pedestrian at the mocap rate; a track survives ``max_gap`` seconds of dropouts.
"""
from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field

import numpy as np

from szn_description.robot import JOINT_NAMES

ODOM, JOINTS, MOCAP = '/robot/odom', '/robot/joint_states', '/mocap/pedestrians'
PLAN, SOCIAL, PREDICTIONS = ('/planner/footstep_plan', '/planner/social_zonotopes',
                             '/prediction/pedestrians')
GOAL, STATUS = '/goal_pose', '/planner/status'
# What a frame cannot be drawn without, and what each is (for the error line).
REQUIRED = {ODOM: "the robot's base pose", JOINTS: "the robot's joint angles",
            MOCAP: 'the pedestrians'}
OPTIONAL = (PLAN, SOCIAL, PREDICTIONS, GOAL, STATUS)
TOPICS = tuple(REQUIRED) + OPTIONAL
# PlannerStatus.status / .fallback constants, as the burned-in text names them.
STATUS_NAMES = {0: 'ok', 1: 'infeasible', 2: 'timeout', 3: 'solver error',
                4: 'unsafe solution', 5: 'invalid input', 6: 'no goal', 7: 'goal reached',
                8: 'perception stale', 9: 'robot fallen'}
FALLBACK_NAMES = {0: '', 1: 'shifted plan', 2: 'stop', 3: 'least violation', 4: 'evade'}


class IncompleteRun(ValueError):
    """The messages lack what a frame needs; the text names what is missing."""


def missing_topics(counts: dict[str, int]) -> list[str]:
    """The required topics a bag with these message counts per topic lacks (none: [])."""
    return [t for t in REQUIRED if counts.get(t, 0) == 0]


def describe_missing(topics: list[str]) -> str:
    """One line naming the missing topics and what each holds."""
    return 'it has no ' + ', '.join(f'{t} ({REQUIRED[t]})' for t in topics)


def stamp_s(stamp) -> float:
    """builtin_interfaces/Time -> s."""
    return int(stamp.sec) + 1e-9 * int(stamp.nanosec)


Zonotope = tuple[np.ndarray, np.ndarray]       # center (2,), generators (2, m) [m]


def zonotope(z) -> Zonotope:
    """szn_msgs/Zonotope -> (center, generators); generators are stored column-major."""
    return np.asarray(z.center, float), np.asarray(z.generators, float).reshape(-1, 2).T


def _interp_rows(t: np.ndarray, values: np.ndarray, at: float) -> np.ndarray:
    """Row-wise linear interpolation of values (K, n) sampled at t (K,), held at the ends."""
    if len(t) == 1 or at <= t[0]:
        return values[0].copy()
    if at >= t[-1]:
        return values[-1].copy()
    i = int(np.searchsorted(t, at, side='right')) - 1
    a = (at - t[i]) / (t[i + 1] - t[i])
    return (1.0 - a) * values[i] + a * values[i + 1]


def _nlerp(q0: np.ndarray, q1: np.ndarray, a: float) -> np.ndarray:
    """Normalised linear quaternion interpolation along the shorter arc (samples 33-50 ms
    apart differ by a few degrees, where it equals slerp to the drawing's precision)."""
    if float(np.dot(q0, q1)) < 0.0:
        q1 = -q1
    q = (1.0 - a) * q0 + a * q1
    return q / np.linalg.norm(q)


@dataclass
class Pedestrians:
    """Mocap detections with association ids: ``xy[i]`` (N_i, 2) and ``ids[i]`` (N_i,) at
    ``t[i]``, stamps increasing."""

    t: np.ndarray
    xy: list[np.ndarray]
    ids: list[np.ndarray]

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """(ids, positions) at time t: the last message at or before t, each pedestrian
        moved linearly toward its position in the next message when it is there too."""
        if not len(self.t) or t < self.t[0]:
            return np.zeros(0, int), np.zeros((0, 2))
        i = int(np.searchsorted(self.t, t, side='right')) - 1
        ids, xy = self.ids[i], self.xy[i].copy()
        if i + 1 < len(self.t):
            a = (t - self.t[i]) / (self.t[i + 1] - self.t[i])
            nxt = {int(k): j for j, k in enumerate(self.ids[i + 1])}
            for j, k in enumerate(ids):
                n = nxt.get(int(k))
                if n is not None:
                    xy[j] = (1.0 - a) * xy[j] + a * self.xy[i + 1][n]
        return ids, xy


def associate(times: np.ndarray, detections: list[np.ndarray], gate: float = 0.5,
              max_gap: float = 1.0) -> list[np.ndarray]:
    """Ids for each message's detections, by minimum-distance assignment to the live
    tracks' constant-velocity predictions; a detection farther than ``gate`` [m] from
    every prediction starts a new track, a track unseen for ``max_gap`` [s] ends."""
    from scipy.optimize import linear_sum_assignment
    tracks: dict[int, tuple[float, np.ndarray, np.ndarray]] = {}   # id -> (t, xy, v)
    next_id, out = 0, []
    for t, det in zip(times, detections):
        tracks = {k: v for k, v in tracks.items() if t - v[0] <= max_gap}
        keys = list(tracks)
        ids = np.full(len(det), -1, int)
        if keys and len(det):
            pred = np.array([tracks[k][1] + tracks[k][2] * (t - tracks[k][0]) for k in keys])
            cost = np.linalg.norm(det[:, None, :] - pred[None, :, :], axis=2)
            rows, cols = linear_sum_assignment(cost)
            for r, c in zip(rows, cols):
                if cost[r, c] <= gate:
                    ids[r] = keys[c]
        for j in range(len(det)):
            k = ids[j]
            if k < 0:
                ids[j] = k = next_id
                next_id += 1
                tracks[k] = (t, det[j], np.zeros(2))
            else:
                t0, xy0, _ = tracks[k]
                v = (det[j] - xy0) / (t - t0) if t > t0 else np.zeros(2)
                tracks[k] = (t, det[j], v)
        out.append(ids)
    return out


@dataclass
class Status:
    """One PlannerStatus, as burned into the frames."""

    t: float                  # when the solve finished [s]
    step: int
    status: int
    fallback: int
    solve_time: float         # [s]

    def text(self) -> str:
        """e.g. 'planner: ok, 44 ms' or 'planner: infeasible -> evade, 120 ms'."""
        out = f'planner: {STATUS_NAMES.get(self.status, str(self.status))}'
        fb = FALLBACK_NAMES.get(self.fallback, str(self.fallback))
        if fb:
            out += f' -> {fb}'
        if math.isfinite(self.solve_time) and self.status not in (5, 6, 7):
            out += f', {1e3 * self.solve_time:.0f} ms'
        return out


@dataclass
class RecordedRun:
    """A run as arrays, times in s of the run's clock, positions in world [m]."""

    base_t: np.ndarray                         # odometry stamps (K,)
    base_pos: np.ndarray                       # base_link position (K, 3)
    base_quat: np.ndarray                      # base_link orientation (w, x, y, z) (K, 4)
    joint_t: np.ndarray                        # joint-state stamps (J,)
    joint_q: np.ndarray                        # JOINT_NAMES order (J, 12) [rad]
    pedestrians: Pedestrians
    goal: tuple[float, float] | None = None
    plans: list[tuple[float, np.ndarray]] = field(default_factory=list)  # (t, (n, 3) x y yaw)
    social: list[tuple[float, list[Zonotope]]] = field(default_factory=list)
    predictions: list[tuple[float, list[list[Zonotope]]]] = field(default_factory=list)
    statuses: list[Status] = field(default_factory=list)

    @property
    def span(self) -> tuple[float, float]:
        """The interval over which both the base pose and the joints are known [s]."""
        return (max(self.base_t[0], self.joint_t[0]), min(self.base_t[-1], self.joint_t[-1]))

    def qpos(self, t: float) -> np.ndarray:
        """MuJoCo qpos at t: base position, base quaternion, joints (19,)."""
        pos = _interp_rows(self.base_t, self.base_pos, t)
        bt = self.base_t
        if len(bt) == 1 or t <= bt[0] or t >= bt[-1]:
            quat = self.base_quat[0 if len(bt) == 1 or t <= bt[0] else -1]
        else:
            i = int(np.searchsorted(bt, t, side='right')) - 1
            quat = _nlerp(self.base_quat[i], self.base_quat[i + 1],
                          (t - bt[i]) / (bt[i + 1] - bt[i]))
        return np.concatenate([pos, quat, _interp_rows(self.joint_t, self.joint_q, t)])

    def base_track(self, t: float) -> np.ndarray:
        """The base's (x, y) path up to t, one point per odometry message (M, 2)."""
        n = int(np.searchsorted(self.base_t, t, side='right'))
        return self.base_pos[:n, :2]

    @staticmethod
    def _latest(items: list, t: float):
        """The newest (t_i, value) item with t_i <= t (items sorted by t_i), else None."""
        i = bisect.bisect_right([it[0] if isinstance(it, tuple) else it.t for it in items], t)
        return items[i - 1] if i else None

    def plan_at(self, t: float) -> np.ndarray | None:
        """Planned footsteps (n, 3: x, y, yaw) of the newest plan at t."""
        it = self._latest(self.plans, t)
        return None if it is None else it[1]

    def social_at(self, t: float) -> list[Zonotope]:
        """The robot's social zonotopes (the ESN path) of the newest plan at t."""
        it = self._latest(self.social, t)
        return [] if it is None else it[1]

    def predictions_at(self, t: float) -> list[list[Zonotope]]:
        """PPN's zonotopes per predicted pedestrian, of the newest prediction at t."""
        it = self._latest(self.predictions, t)
        return [] if it is None else it[1]

    def status_at(self, t: float) -> Status | None:
        """The newest planner status at t."""
        return self._latest(self.statuses, t)


def collect(messages, joint_names: tuple[str, ...] = JOINT_NAMES) -> RecordedRun:
    """A RecordedRun from (topic, message, log time) tuples; raises IncompleteRun naming
    the missing topics or joints."""
    base, joints, mocap = [], [], []
    plans, social, preds, statuses = [], [], [], []
    goal = None
    seen, order, absent = None, [], set()
    for topic, msg, _ in messages:
        if topic == ODOM:
            p, q = msg.pose.pose.position, msg.pose.pose.orientation
            base.append((stamp_s(msg.header.stamp), (p.x, p.y, p.z), (q.w, q.x, q.y, q.z)))
        elif topic == JOINTS:
            names = tuple(msg.name)
            if names != seen:               # the order is looked up once per name list
                index = {n: i for i, n in enumerate(names)}
                lacking = {n for n in joint_names if n not in index}
                if lacking:
                    absent |= lacking
                    continue
                seen, order = names, [index[n] for n in joint_names]
            joints.append((stamp_s(msg.header.stamp),
                           np.asarray(msg.position, float)[order]))
        elif topic == MOCAP:
            xy = np.array([(p.position.x, p.position.y) for p in msg.poses], float)
            xy = xy.reshape(-1, 2)
            mocap.append((stamp_s(msg.header.stamp), xy[np.all(np.isfinite(xy), axis=1)]))
        elif topic == GOAL:
            goal = (float(msg.pose.position.x), float(msg.pose.position.y))
        elif topic == PLAN:
            plans.append((stamp_s(msg.header.stamp), np.array(
                [(s.position.x, s.position.y, s.yaw) for s in msg.footsteps],
                float).reshape(-1, 3)))
        elif topic == SOCIAL:
            social.append((stamp_s(msg.header.stamp), [zonotope(z) for z in msg.zonotopes]))
        elif topic == PREDICTIONS:
            preds.append((stamp_s(msg.header.stamp),
                          [[zonotope(z) for z in seq.zonotopes] for seq in msg.predictions]))
        elif topic == STATUS:
            statuses.append(Status(stamp_s(msg.header.stamp), int(msg.step_index),
                                   int(msg.status), int(msg.fallback),
                                   float(msg.solve_time)))
    missing = [t for t, got in ((ODOM, base), (JOINTS, joints), (MOCAP, mocap)) if not got]
    if absent:
        raise IncompleteRun(f'{JOINTS} lacks the joints {", ".join(sorted(absent))}')
    if missing:
        raise IncompleteRun(describe_missing(missing))
    base.sort(key=lambda b: b[0])
    joints.sort(key=lambda j: j[0])
    mocap.sort(key=lambda m: m[0])
    mocap_t = np.array([m[0] for m in mocap])
    dets = [m[1] for m in mocap]
    peds = Pedestrians(mocap_t, dets, associate(mocap_t, dets))
    for items in (plans, social, preds):
        items.sort(key=lambda it: it[0])
    statuses.sort(key=lambda s: s.t)
    return RecordedRun(
        base_t=np.array([b[0] for b in base]), base_pos=np.array([b[1] for b in base]),
        base_quat=np.array([b[2] for b in base]), joint_t=np.array([j[0] for j in joints]),
        joint_q=np.array([j[1] for j in joints]), pedestrians=peds, goal=goal, plans=plans,
        social=social, predictions=preds, statuses=statuses)
