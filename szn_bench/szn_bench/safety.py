"""Navigation-safety metrics of a robot walking among pedestrians (ROS-free, numpy only).

One implementation for the benchmarks (`szn bench` with either robot model) and for the
live graph's run summary (`szn launch --summary`, :class:`szn_cli.launch.stats.RunStats`,
the command line above this package).

Between two sample instants the robot and every pedestrian move linearly; the metrics of
such an interval are exact (closed form, no sub-sampling):

- **minimum distance**: the closest approach of two linearly moving points, the time of
  closest approach clamped into the interval;
- **intrusion**: the robot within ``radius`` (0.5 m, the d of navigation safety) of a
  pedestrian at some instant of the interval. It is **at fault** when, at some instant of
  the sub-interval within ``radius``, the robot's own velocity toward that pedestrian
  (its component along the unit vector from robot to pedestrian) exceeds
  ``fault_speed`` (0.1 m/s); otherwise **passive** (the pedestrian walked into it, or
  the robot was backing away / passing sideways);
- **freezing step**: a walking step with robot speed below 0.05 m/s before the goal;
- **fallback rate**: the fraction of planner solves whose fallback is not FALLBACK_NONE.

A step counts once: as at-fault when any pedestrian's intrusion in it is at fault, else
as passive when any intrusion happened.

A judge that knows who was in the scene when (the benchmarks' crowds carry ids) never
blames the robot for walking toward someone who was **unseen**: not in the scene at the
touchdown before the step. A walking robot decides a step one touchdown ahead (the foot
that shapes the step is placed at its start), so nobody can have planned around a
person who came into view after that; the replay's recorded tracks begin and end
mid-scene, and some begin next to the robot. Such an intrusion is passive, and the
steps where the robot moved toward an unseen person within ``radius`` are counted apart
(:attr:`SafetyLog.unseen_intrusions`). The live stream's detections are anonymous and
are all judged.
"""
from __future__ import annotations

import math
from bisect import bisect_right
from collections import deque
from dataclasses import dataclass, field

import numpy as np

SAFE_DISTANCE = 0.5   # d of the navigation-safety definition [m]
FAULT_SPEED = 0.1     # robot speed toward a pedestrian that makes an intrusion its fault [m/s]
FREEZE_SPEED = 0.05   # a step slower than this is a freezing step [m/s]
FALLBACK_NONE = 0     # szn_msgs/PlannerStatus.FALLBACK_NONE
GAIT_WINDOW = 0.8     # two 0.4 s steps: one gait cycle, the period of the lateral sway [s]
HOLD = 2.0            # odometry kept for detections delivered late [s]


@dataclass(frozen=True)
class IntervalSafety:
    """The metrics of one interval, per pedestrian row."""

    distance: np.ndarray    # (n,) closest approach over the interval [m]
    at_fault: np.ndarray    # (n,) bool: an at-fault intrusion
    passive: np.ndarray     # (n,) bool: an intrusion, not at fault

    @property
    def min_distance(self) -> float:
        """Closest approach to any pedestrian [m] (inf without pedestrians)."""
        return float(self.distance.min()) if len(self.distance) else math.inf


def _xy(value, name: str) -> np.ndarray:
    a = np.asarray(value, dtype=float)
    if a.ndim == 1:
        a = a.reshape(-1, 2)
    if a.ndim != 2 or a.shape[1] != 2:
        raise ValueError(f'{name}: expected (n, 2) positions, got shape {a.shape}')
    return a


def _robot(value, n: int, name: str) -> np.ndarray:
    """A robot point or velocity as (n, 2) rows: one (2,) for every row, or (n, 2)."""
    a = np.asarray(value, dtype=float)
    if a.shape == (n, 2):
        return a
    if a.size != 2:
        raise ValueError(f'{name}: expected (2,) or ({n}, 2), got shape {a.shape}')
    return np.broadcast_to(a.reshape(2), (n, 2))


def closest_approach(rel0, rel_velocity, duration: float) -> tuple[np.ndarray, np.ndarray]:
    """Closest approach of points whose relative position is ``rel0 + rel_velocity t``.

    ``rel0`` and ``rel_velocity`` are (n, 2) [m], [m/s] (or (2,)); t runs over
    [0, ``duration``] [s]. Returns the (n,) minimum distances [m] and the (n,) times of
    closest approach [s]: t* = -rel0 . v / |v|^2 clamped into the interval.
    """
    a, b = _xy(rel0, 'rel0'), _xy(rel_velocity, 'rel_velocity')
    bb = np.einsum('ij,ij->i', b, b)
    ab = np.einsum('ij,ij->i', a, b)
    t = np.where(bb > 0, np.clip(-ab / np.where(bb > 0, bb, 1.0), 0.0, duration), 0.0)
    return np.linalg.norm(a + b * t[:, None], axis=1), t


def interval_safety(r0, r1, p0, p1, duration: float, robot_velocity=None,
                    radius: float = SAFE_DISTANCE,
                    fault_speed: float = FAULT_SPEED) -> IntervalSafety:
    """Exact metrics of one interval of linear motion.

    The robot moves from ``r0`` to ``r1`` (2,) and pedestrian i from ``p0[i]`` to
    ``p1[i]`` ((n, 2), same rows) in ``duration`` seconds. The velocity tested for fault
    is ``robot_velocity`` if given, else (r1 - r0) / duration; ``duration`` 0 evaluates
    the single instant (then give ``robot_velocity``, else the robot counts as standing).
    ``r0``, ``r1`` and ``robot_velocity`` may also be (n, 2), one robot per row: the
    fault search (``szn_bench.fault_search``) judges many candidate steps at once.

    At fault: f(t) = v_r . rel(t) - fault_speed |rel(t)| > 0 somewhere on the sub-interval
    where |rel(t)| <= radius (rel = pedestrian - robot; f > 0 is the velocity condition
    times |rel|). f is concave in t (linear minus a norm of an affine function), so its
    maximum over that sub-interval is at its ends or at the stationary point, which is
    closed form: with s = rel(t) . b, f' = 0 where s |b| / sqrt(s^2 + h^2) = v_r . b /
    fault_speed, h = |rel0 x b|.
    """
    p0, p1 = _xy(p0, 'p0'), _xy(p1, 'p1')
    if p0.shape != p1.shape:
        raise ValueError(f'p0 {p0.shape} and p1 {p1.shape} must hold the same rows')
    n = len(p0)
    r0, r1 = _robot(r0, n, 'r0'), _robot(r1, n, 'r1')
    if not duration >= 0:
        raise ValueError(f'duration {duration}: expected >= 0 s')
    if duration > 0:
        b = ((p1 - p0) - (r1 - r0)) / duration
        vr = (r1 - r0) / duration
    else:
        b = np.zeros((n, 2))
        vr = np.zeros((n, 2))
    if robot_velocity is not None:
        vr = _robot(robot_velocity, n, 'robot_velocity')
    a = p0 - r0
    dist, _ = closest_approach(a, b, duration)
    inside = dist <= radius
    # the sub-interval [lo, hi] where |a + b t| <= radius
    aa = np.einsum('ij,ij->i', a, a)
    bb = np.einsum('ij,ij->i', b, b)
    ab = np.einsum('ij,ij->i', a, b)
    moving = bb > 0
    safe_bb = np.where(moving, bb, 1.0)
    root = np.sqrt(np.maximum(ab * ab - bb * (aa - radius * radius), 0.0))
    lo = np.where(moving, np.clip((-ab - root) / safe_bb, 0.0, duration), 0.0)
    hi = np.where(moving, np.clip((-ab + root) / safe_bb, 0.0, duration), duration)

    def f(t: np.ndarray) -> np.ndarray:
        rel = a + b * t[:, None]
        return np.einsum('ij,ij->i', rel, vr) - fault_speed * np.linalg.norm(rel, axis=1)

    best = np.maximum(f(lo), f(hi))
    if fault_speed > 0:
        c = np.einsum('ij,ij->i', b, vr) / fault_speed
        h = np.sqrt(np.maximum(aa * bb - ab * ab, 0.0))
        ok = moving & (c * c < bb)
        s = np.where(ok, c * h / np.sqrt(np.where(ok, bb - c * c, 1.0)), 0.0)
        ts = np.clip((s - ab) / safe_bb, lo, hi)
        best = np.where(ok, np.maximum(best, f(ts)), best)
    at_fault = inside & (best > 0.0)
    return IntervalSafety(dist, at_fault, inside & ~at_fault)


def pairs_by_id(ids0, ids1) -> tuple[np.ndarray, np.ndarray]:
    """Row indices (i0, i1) of the ids present in both frames."""
    ids0, ids1 = np.asarray(ids0).reshape(-1), np.asarray(ids1).reshape(-1)
    _, i0, i1 = np.intersect1d(ids0, ids1, assume_unique=True, return_indices=True)
    return i0, i1


def pairs_by_nearest(p0, p1, gate: float) -> tuple[np.ndarray, np.ndarray]:
    """Row indices (i0, i1) pairing anonymous detections of two frames: greedily the
    closest remaining pair, up to ``gate`` metres apart (pedestrians are far more than a
    gate apart while they move less than one between mocap frames)."""
    p0, p1 = _xy(p0, 'p0'), _xy(p1, 'p1')
    if not len(p0) or not len(p1):
        return np.zeros(0, int), np.zeros(0, int)
    d = np.linalg.norm(p0[:, None] - p1[None], axis=2)
    i0, i1 = [], []
    used0, used1 = np.zeros(len(p0), bool), np.zeros(len(p1), bool)
    for k in np.argsort(d, axis=None):
        i, j = divmod(int(k), len(p1))
        if d[i, j] > gate:
            break
        if not used0[i] and not used1[j]:
            used0[i] = used1[j] = True
            i0.append(i)
            i1.append(j)
    return np.array(i0, int), np.array(i1, int)


@dataclass(frozen=True)
class IntervalPart:
    """Pedestrians of one interval judged alike: ``where`` 'both' (seen in both frames:
    moving from ``p0`` to ``p1`` over the interval), 'start' or 'end' (seen in that frame
    only: judged at its instant alone, ``p0`` = ``p1``). ``rows``: their rows in the
    first frame ('both', 'start') or the second ('end')."""

    where: str
    rows: np.ndarray
    p0: np.ndarray
    p1: np.ndarray

    def safety(self, r0, r1, duration: float, robot_velocity, radius: float = SAFE_DISTANCE,
               fault_speed: float = FAULT_SPEED) -> IntervalSafety:
        """:func:`interval_safety` of these pedestrians and a robot moving from ``r0`` to
        ``r1`` at ``robot_velocity`` over ``duration`` (each (2,) or one row per
        pedestrian row)."""
        if self.where == 'both':
            return interval_safety(r0, r1, self.p0, self.p1, duration, robot_velocity,
                                   radius, fault_speed)
        r = r0 if self.where == 'start' else r1
        return interval_safety(r, r, self.p0, self.p1, 0.0, robot_velocity, radius,
                               fault_speed)


def interval_parts(p0, p1, pairs=None) -> list[IntervalPart]:
    """The pedestrians of an interval between two frames (rows of ``p0`` and ``p1``) as
    the judge evaluates them: those ``pairs`` (i0, i1) make the same pedestrian (default:
    the same row index, equal row counts) move between their rows; one seen in a single
    frame is judged at that frame's instant alone."""
    p0, p1 = _xy(p0, 'p0'), _xy(p1, 'p1')
    if pairs is None:
        if len(p0) != len(p1):
            raise ValueError('frames of different sizes need pairs')
        pairs = (np.arange(len(p0)), np.arange(len(p1)))
    i0, i1 = (np.asarray(i, int) for i in pairs)
    parts = [IntervalPart('both', i0, p0[i0], p1[i1])]
    for where, p, rows in (('start', p0, i0), ('end', p1, i1)):
        alone = np.setdiff1d(np.arange(len(p)), rows)
        if len(alone):
            parts.append(IntervalPart(where, alone, p[alone], p[alone]))
    return parts


@dataclass
class SafetyLog:
    """Accumulates interval metrics over a run, by walking step."""

    radius: float = SAFE_DISTANCE
    fault_speed: float = FAULT_SPEED
    min_distance: float = math.inf                        # continuous, whole run [m]
    at_fault_steps: set[int] = field(default_factory=set)
    intrusion_steps: set[int] = field(default_factory=set)
    # steps where the robot moved toward an unseen pedestrian within radius
    unseen_steps: set[int] = field(default_factory=set)

    def add(self, step: int, r0, r1, p0, p1, duration: float, pairs=None,
            robot_velocity=None, unseen=None) -> None:
        """One interval of step ``step``: the robot from ``r0`` to ``r1``, the pedestrians
        from the rows of ``p0`` to those of ``p1`` in ``duration`` seconds.

        ``pairs`` (i0, i1) says which rows are the same pedestrian (default: the same row
        index, equal row counts). A pedestrian seen in only one frame is evaluated at that
        frame's instant alone. ``unseen`` (two boolean masks, over the rows of ``p0`` and
        of ``p1``; :func:`unseen_rows`) marks the pedestrians who were not in the scene at
        the touchdown before the step: moving toward them is never at fault.
        """
        r0, r1 = np.asarray(r0, float).reshape(2), np.asarray(r1, float).reshape(2)
        vr = (r1 - r0) / duration if duration > 0 else np.zeros(2)
        if robot_velocity is not None:
            vr = np.asarray(robot_velocity, float).reshape(2)
        for part in interval_parts(p0, p1, pairs):
            res = part.safety(r0, r1, duration, vr, self.radius, self.fault_speed)
            self.min_distance = min(self.min_distance, res.min_distance)
            hidden = np.zeros(len(part.rows), bool) if unseen is None else \
                np.asarray(unseen[1 if part.where == 'end' else 0], bool)[part.rows]
            if (res.at_fault & ~hidden).any():
                self.at_fault_steps.add(int(step))
            if (res.at_fault & hidden).any():
                self.unseen_steps.add(int(step))
            if res.at_fault.any() or res.passive.any():
                self.intrusion_steps.add(int(step))

    @property
    def at_fault_intrusions(self) -> int:
        """Steps with an at-fault intrusion."""
        return len(self.at_fault_steps)

    @property
    def passive_intrusions(self) -> int:
        """Steps with an intrusion and none at fault (the unseen ones included)."""
        return len(self.intrusion_steps - self.at_fault_steps)

    @property
    def unseen_intrusions(self) -> int:
        """Steps, none at fault, where the robot moved toward an unseen pedestrian
        within ``radius`` (at fault had the robot been able to see them)."""
        return len(self.unseen_steps - self.at_fault_steps)


def unseen_rows(ids0, ids1, seen) -> tuple[np.ndarray, np.ndarray]:
    """The ``unseen`` masks of :meth:`SafetyLog.add`: which rows of two frames (their ids
    ``ids0``, ``ids1``) are pedestrians not among ``seen``, the ids in the scene at the
    touchdown before the step."""
    seen = np.asarray(list(seen)).reshape(-1)
    return (~np.isin(np.asarray(ids0).reshape(-1), seen),
            ~np.isin(np.asarray(ids1).reshape(-1), seen))


def freezing_steps(speeds, threshold: float = FREEZE_SPEED) -> int:
    """Steps whose robot speed [m/s] is below ``threshold`` (pass those before the goal)."""
    return int(np.sum(np.asarray(speeds, dtype=float) < threshold))


def fallback_rate(fallbacks) -> float | None:
    """Fraction of solves whose fallback is not FALLBACK_NONE; None without solves."""
    f = np.asarray(list(fallbacks), dtype=int)
    return float(np.mean(f != FALLBACK_NONE)) if len(f) else None


def nearest_distance(robot_xy, pedestrians) -> float:
    """Distance of the robot to the nearest pedestrian at one instant [m] (inf if none)."""
    p = _xy(pedestrians, 'pedestrians')
    return float(np.min(np.linalg.norm(p - np.asarray(robot_xy, float)[:2], axis=1))) \
        if len(p) else math.inf


def personal_space_intrusions(robot_xy, heading: float, pedestrians, a: float,
                              b: float) -> int:
    """Pedestrians inside twice the robot's a x b personal-space box (both agents' personal
    space), the box aligned with ``heading`` [rad]."""
    rel = _xy(pedestrians, 'pedestrians') - np.asarray(robot_xy, float)[:2]
    c, s = math.cos(heading), math.sin(heading)
    along, across = rel @ [c, s], rel @ [-s, c]
    return int(np.sum((np.abs(along) <= 2 * a) & (np.abs(across) <= 2 * b)))


class SafetyStream:
    """The same metrics from timestamped live streams (the launcher's monitor).

    Feed robot positions (odometry), anonymous pedestrian detections (mocap PoseArrays)
    and touchdowns, each with its stamp [s], in any interleaving. Consecutive detection
    frames make one interval each: the robot's positions at the two stamps are
    interpolated from the odometry, the pedestrians are paired by nearest neighbour
    (``gate``), and one seen in a single frame is evaluated at that instant. The velocity
    tested for fault is the robot's mean velocity over one gait cycle (``gait_window``,
    two steps) centred on the interval: the base's instantaneous velocity carries the
    gait's lateral sway, which would make a robot stepping in place "walk into" a
    neighbour; averaged over the cycle it is the CoM's progress, the counterpart of the
    ROM's (x_next - x) / T. A frame is evaluated once odometry reaches half a window past
    it (or at :meth:`flush`). Steps are numbered by the touchdowns before the interval.
    """

    def __init__(self, gait_window: float = GAIT_WINDOW, gate: float = 0.5,
                 radius: float = SAFE_DISTANCE, fault_speed: float = FAULT_SPEED) -> None:
        self.gait_window = gait_window
        self.gate = gate
        self.log = SafetyLog(radius, fault_speed)
        self._robot: deque[tuple[float, float, float]] = deque()
        self._frames: deque[tuple[float, np.ndarray]] = deque()
        self._previous: tuple[float, np.ndarray] | None = None
        self._touchdowns: list[float] = []
        self.frames = 0          # detection frames evaluated

    def robot(self, t: float, x: float, y: float) -> None:
        """A robot position [m] at stamp ``t``; out-of-order samples are dropped."""
        if not (math.isfinite(t) and math.isfinite(x) and math.isfinite(y)):
            return
        if self._robot and t <= self._robot[-1][0]:
            return
        self._robot.append((t, x, y))
        self._process(final=False)

    def pedestrians(self, t: float, xy) -> None:
        """Detections (n, 2) [m] at stamp ``t``; non-finite rows are dropped."""
        xy = _xy(xy, 'xy')
        xy = xy[np.all(np.isfinite(xy), axis=1)]
        if not math.isfinite(t) or (self._frames and t <= self._frames[-1][0]) \
                or (self._previous is not None and t <= self._previous[0]):
            return
        self._frames.append((t, xy))
        self._process(final=False)

    def touchdown(self, t: float) -> None:
        """A touchdown at stamp ``t`` (starts a new step)."""
        if math.isfinite(t):
            self._touchdowns.insert(bisect_right(self._touchdowns, t), t)

    def flush(self) -> None:
        """Evaluate the frames still waiting for odometry with the samples so far."""
        self._process(final=True)

    def _at(self, t: float) -> np.ndarray:
        """The robot position at ``t``, interpolated (held past the samples' ends)."""
        ts = [s[0] for s in self._robot]
        return np.array([np.interp(t, ts, [s[1] for s in self._robot]),
                         np.interp(t, ts, [s[2] for s in self._robot])])

    def _velocity(self, t: float) -> np.ndarray:
        """Mean robot velocity over the gait window centred on ``t`` (clipped to the
        samples) [m/s]."""
        first, last = self._robot[0][0], self._robot[-1][0]
        lo = max(first, t - 0.5 * self.gait_window)
        hi = min(last, t + 0.5 * self.gait_window)
        if hi - lo < 1e-6:
            return np.zeros(2)
        return (self._at(hi) - self._at(lo)) / (hi - lo)

    def _process(self, final: bool) -> None:
        while self._frames and self._robot:
            t, xy = self._frames[0]
            if t < self._robot[0][0]:       # before any odometry: where was the robot?
                self._frames.popleft()
                continue
            if not final and self._robot[-1][0] < t + 0.5 * self.gait_window:
                break
            self._frames.popleft()
            step = bisect_right(self._touchdowns, t)
            if self._previous is None:
                r = self._at(t)
                self.log.add(step, r, r, xy, xy, 0.0, robot_velocity=self._velocity(t))
            else:
                t0, xy0 = self._previous
                step = bisect_right(self._touchdowns, t0)
                self.log.add(step, self._at(t0), self._at(t), xy0, xy, t - t0,
                             pairs_by_nearest(xy0, xy, self.gate),
                             robot_velocity=self._velocity(0.5 * (t0 + t)))
            self._previous = (t, xy)
            self.frames += 1
        # keep the odometry the next interval and its velocity window need, and at least
        # the last HOLD seconds for frames that arrive later than the odometry
        ref = self._previous[0] if self._previous else \
            self._frames[0][0] if self._frames else math.inf
        keep = min(ref - self.gait_window, self._robot[-1][0] - HOLD) if self._robot \
            else -math.inf
        while len(self._robot) > 2 and self._robot[1][0] < keep:
            self._robot.popleft()
