"""Could the robot have avoided an at-fault step? A search over the robot's envelope, ROS-free.

Given the robot's true LIP state at some touchdown and the pedestrians' true positions at
that and the following touchdowns (a :class:`~szn_bench.trial.FaultWindow`), the search
looks for a sequence of steps inside the robot's bounds (``szn_planner.lip``: speed,
speed change, step length, foot offset, heading change, side step, side-step change) with
no at-fault intrusion in any of them, judged exactly as the bench judges a walk
(``szn_bench.safety``: robot and pedestrians linear between touchdowns, within 0.5 m while
moving toward a person at > 0.1 m/s, against every pedestrian of the window).

What it covers. The search is a tree over the steps, one level per step, and decides the
existence of an escape exactly where it can and on a grid elsewhere:

- a step whose mean speed can be held to <= 0.1 m/s (|displacement| <= 0.04 m) can never
  be at fault (v . rel <= |v| |rel| <= 0.1 |rel|): the displacement of a step is an affine
  image of the box of its feasible (u_f, u_l), so the smallest one is found exactly, and a
  node whose next step can be that slow is an escape for every step left (it can keep
  standing: the slowest step from a slow state is slower still);
- otherwise the controls of a step are tried on a grid: u_f at ``sagittal`` evenly spaced
  levels across its feasible range (its ends included), u_l at ``lateral`` levels across
  its range, the heading change at ``heading`` levels across +-bound; in the last step the
  heading change is irrelevant (a step walks along the heading it starts with), so only
  (u_f, u_l) are gridded there, finer (``final_sagittal`` x ``final_lateral``).

Which way the error goes: the grid under-approximates the feasible sequences, so "no
escape found" (unavoidable) can be wrong where an escape lies between grid points, while
an escape found is a real one (its controls are returned and can be replayed). Unavoidable
is an over-estimate; :data:`FINE` bounds how much it moves with a finer grid.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from szn_bench import safety
from szn_bench.trial import CrowdSnapshot
from szn_planner.lip import LipParams, control_ranges, delta_x, step

# a step this slow is never at fault (a hair under the threshold: rounding) [m/s]
STAND_SPEED = 0.999 * safety.FAULT_SPEED
CHUNK = 200_000                      # candidate rows judged at once (memory)


@dataclass(frozen=True)
class SearchGrid:
    """Levels per step of the search (see the module docstring)."""

    sagittal: int = 5
    heading: int = 3
    lateral: int = 3
    final_sagittal: int = 21
    final_lateral: int = 9

    def __post_init__(self) -> None:
        if min(self.sagittal, self.heading, self.lateral, self.final_sagittal,
               self.final_lateral) < 1:
            raise ValueError(f'SearchGrid: every level count must be >= 1, got {self}')


COARSE = SearchGrid()
FINE = SearchGrid(sagittal=9, heading=5, lateral=5, final_sagittal=41, final_lateral=17)


@dataclass
class SearchResult:
    """Whether an escape exists (found), the controls (u_f, u_dtheta, u_l) per step of the
    one found (empty when none) and how many candidate steps were judged."""

    avoidable: bool
    escape: list[list[float]]
    candidates: int


def _levels(lo: np.ndarray, hi: np.ndarray, n: int) -> np.ndarray:
    """(M, n) evenly spaced values between lo (M,) and hi (M,), both ends included."""
    a = np.linspace(0.0, 1.0, n) if n > 1 else np.array([0.5])
    return lo[:, None] + a[None, :] * (hi - lo)[:, None]


def _slowest_step(lip: LipParams, X: np.ndarray) -> np.ndarray:
    """The smallest |displacement| [m] of a step inside the bounds from each state (M, 5):
    the displacement box's point nearest the origin (delta_x is affine in the foot)."""
    (f_lo, f_hi), (l_lo, l_hi) = control_ranges(lip, X[:, 2], X[:, 4], xp=np)
    dx = np.sort(np.stack([delta_x(lip, X[:, 2], f_lo), delta_x(lip, X[:, 2], f_hi)]), 0)
    dy = np.sort(np.stack([delta_x(lip, X[:, 4], l_lo), delta_x(lip, X[:, 4], l_hi)]), 0)
    return np.hypot(np.clip(0.0, dx[0], dx[1]), np.clip(0.0, dy[0], dy[1]))


def _children(lip: LipParams, X: np.ndarray, n_f: int, n_h: int, n_l: int):
    """Every grid control from every state: (parent index (C,), controls (C, 3))."""
    (f_lo, f_hi), (l_lo, l_hi) = control_ranges(lip, X[:, 2], X[:, 4], xp=np)
    F, L = _levels(f_lo, f_hi, n_f), _levels(l_lo, l_hi, n_l if lip.lateral else 1)
    b = lip.heading_change_bound
    H = np.linspace(-b, b, n_h) if n_h > 1 else np.zeros(1)
    M = len(X)
    f = np.broadcast_to(F[:, :, None, None], (M, F.shape[1], len(H), L.shape[1]))
    h = np.broadcast_to(H[None, None, :, None], f.shape)
    lat = np.broadcast_to(L[:, None, None, :], f.shape)
    parent = np.broadcast_to(np.arange(M)[:, None, None, None], f.shape).reshape(-1)
    return parent, np.stack([f.reshape(-1), h.reshape(-1), lat.reshape(-1)], 1)


def at_fault_steps(r0: np.ndarray, r1: np.ndarray, a: CrowdSnapshot, b: CrowdSnapshot,
                   duration: float) -> np.ndarray:
    """Whether each candidate step (robot from r0 (M, 2) to r1 (M, 2) in ``duration``)
    intrudes at fault on a pedestrian walking from snapshot ``a`` to ``b``: (M,) bool,
    the judgement of ``safety.SafetyLog`` for each, with everyone in the snapshots judged:
    the search knows the future, so a person the judge counts as unseen (not in the
    scene at the touchdown before the step) is avoided too, and class (a) can only be
    over-counted by it."""
    M = len(r0)
    fault = np.zeros(M, bool)
    p0, p1 = np.asarray(a.positions, float).reshape(-1, 2), \
        np.asarray(b.positions, float).reshape(-1, 2)
    parts = safety.interval_parts(p0, p1, safety.pairs_by_id(a.ids, b.ids))
    vr = (r1 - r0) / duration
    per_chunk = max(1, CHUNK // max(1, len(p0) + len(p1)))
    for part in parts:
        n = len(part.p0)
        if not n:
            continue
        for s in range(0, M, per_chunk):
            e = min(M, s + per_chunk)
            tiled = safety.IntervalPart(part.where, part.rows, np.tile(part.p0, (e - s, 1)),
                                        np.tile(part.p1, (e - s, 1)))
            rows = lambda v: np.repeat(v[s:e], n, axis=0)          # noqa: E731
            res = tiled.safety(rows(r0), rows(r1), duration, rows(vr))
            fault[s:e] |= res.at_fault.reshape(e - s, n).any(1)
    return fault


def near(a: CrowdSnapshot, b: CrowdSnapshot, centre, radius: float
         ) -> tuple[CrowdSnapshot, CrowdSnapshot]:
    """The pedestrians of a step (snapshots ``a``, ``b``) that may come within ``radius``
    of ``centre`` during it, in both snapshots: a straight walk from distance d_a to d_b
    of length L never comes closer than (d_a + d_b - L) / 2."""
    c = np.asarray(centre, float)[:2]
    pa = dict(zip(a.ids, np.asarray(a.positions, float).reshape(-1, 2)))
    pb = dict(zip(b.ids, np.asarray(b.positions, float).reshape(-1, 2)))
    keep = set()
    for i in set(pa) | set(pb):
        ends = [p for p in (pa.get(i), pb.get(i)) if p is not None]
        d = [float(np.linalg.norm(p - c)) for p in ends]
        closest = min(d) if len(ends) == 1 else \
            0.5 * (d[0] + d[1] - float(np.linalg.norm(ends[1] - ends[0])))
        if closest <= radius:
            keep.add(i)

    def only(snap: CrowdSnapshot) -> CrowdSnapshot:
        rows = [k for k, i in enumerate(snap.ids) if i in keep]
        return CrowdSnapshot([snap.ids[k] for k in rows], [snap.positions[k] for k in rows])
    return only(a), only(b)


def find_escape(lip: LipParams, x0, crowd: list[CrowdSnapshot],
                grid: SearchGrid = COARSE) -> SearchResult:
    """Search steps from state ``x0`` (x, y, v, theta, vl) through the touchdowns of
    ``crowd`` (len(crowd) - 1 steps: snapshot j and j + 1 bound step j) for a sequence with
    no at-fault step (see the module docstring for what is covered)."""
    x0 = np.asarray(x0, float).reshape(5)
    n_steps = len(crowd) - 1
    if n_steps < 1:
        raise ValueError('find_escape: need the crowd at >= 2 touchdowns (one step)')
    T = lip.step_duration
    X, U = x0[None], np.zeros((1, 0, 3))
    judged = 0
    for j in range(n_steps):
        slow = np.flatnonzero(_slowest_step(lip, X) <= STAND_SPEED * T)
        for k in slow[:16]:       # it can stand from here on: never at fault again
            tail = _standing(lip, X[k], n_steps - j)
            if tail is not None:
                return SearchResult(True, np.concatenate([U[k], tail]).tolist(), judged)
        last = j == n_steps - 1
        n = (grid.final_sagittal, 1, grid.final_lateral) if last else \
            (grid.sagittal, grid.heading, grid.lateral)
        # only those this step's robot (within j + 1 steps of x0) can come near
        a, b = near(crowd[j], crowd[j + 1], x0, safety.SAFE_DISTANCE
                    + (j + 1) * lip.max_step_length + 1e-6)
        per = n[0] * n[1] * (n[2] if lip.lateral else 1)
        kept_X, kept_U = [], []
        # parents in chunks; the last step stops at the first escape
        for s in range(0, len(X), max(1, CHUNK // per)):
            e = min(len(X), s + max(1, CHUNK // per))
            parent, controls = _children(lip, X[s:e], *n)
            Xn = np.stack(step(lip, X[s:e][parent].T, controls.T, math=np), 1)
            keep = ~at_fault_steps(X[s:e][parent, :2], Xn[:, :2], a, b, T)
            judged += len(controls)
            if last and keep.any():
                k = int(np.flatnonzero(keep)[0])
                return SearchResult(True, np.concatenate(
                    [U[s:e][parent[k]], controls[k][None]]).tolist(), judged)
            kept_X.append(Xn[keep])
            kept_U.append(np.concatenate([U[s:e][parent[keep]], controls[keep][:, None]], 1))
        X, U = np.concatenate(kept_X), np.concatenate(kept_U)
        if not len(X):
            return SearchResult(False, [], judged)
    return SearchResult(False, [], judged)


def _standing(lip: LipParams, x: np.ndarray, n: int) -> np.ndarray | None:
    """n steps from ``x``, each as slow as the bounds allow (the displacement box's point
    nearest 0, axis by axis), when every one is slower than STAND_SPEED (never at fault):
    the tail of an escape that stands; None when one is not."""
    out = []
    b = 1.0 - lip.cosh_wt                     # d(delta_x)/d(foot)
    for _ in range(n):
        (f_lo, f_hi), (l_lo, l_hi) = control_ranges(lip, x[2], x[4])
        u = np.array([min(max(-delta_x(lip, x[2], 0.0) / b, f_lo), f_hi), 0.0,
                      min(max(-delta_x(lip, x[4], 0.0) / b, l_lo), l_hi)])
        xn = np.array(step(lip, x, u))
        if np.hypot(*(xn[:2] - x[:2])) > STAND_SPEED * lip.step_duration:
            return None
        out.append(u)
        x = xn
    return np.array(out).reshape(n, 3)


def replay_escape(lip: LipParams, x0, controls, crowd: list[CrowdSnapshot]) -> np.ndarray:
    """Whether each step of ``controls`` from ``x0`` is at fault among ``crowd`` (the check
    of an escape found: all False)."""
    x = np.asarray(x0, float).reshape(5)
    faults = []
    for j, u in enumerate(np.asarray(controls, float).reshape(-1, 3)):
        xn = np.array(step(lip, x, u))
        faults.append(bool(at_fault_steps(x[None, :2], xn[None, :2], crowd[j], crowd[j + 1],
                                          lip.step_duration)[0]))
        x = xn
    return np.array(faults)


def sample_escape(lip: LipParams, x0, crowd: list[CrowdSnapshot], n: int = 20_000,
                  seed: int = 0) -> SearchResult:
    """The grid's check: ``n`` random step sequences from ``x0`` through ``crowd``, each
    control uniform in its step's feasible box (half of them pushed to the box's corners,
    where escapes tend to lie); an escape if one has no at-fault step. Finds what falls
    between :func:`find_escape`'s grid points, with no guarantee either."""
    rng = np.random.default_rng(seed)
    X = np.repeat(np.asarray(x0, float).reshape(1, 5), n, 0)
    U = np.zeros((n, 0, 3))
    alive = np.ones(n, bool)
    b = lip.heading_change_bound
    for j in range(len(crowd) - 1):
        (f_lo, f_hi), (l_lo, l_hi) = control_ranges(lip, X[:, 2], X[:, 4], xp=np)
        a = rng.uniform(size=(n, 3))
        corner = rng.uniform(size=n) < 0.5
        a[corner] = np.round(a[corner])
        u = np.stack([f_lo + a[:, 0] * (f_hi - f_lo), (2 * a[:, 1] - 1) * b,
                      l_lo + a[:, 2] * (l_hi - l_lo)], 1)
        Xn = np.stack(step(lip, X.T, u.T, math=np), 1)
        alive &= ~at_fault_steps(X[:, :2], Xn[:, :2], crowd[j], crowd[j + 1],
                                 lip.step_duration)
        X, U = Xn, np.concatenate([U, u[:, None]], 1)
    hit = np.flatnonzero(alive)
    return SearchResult(bool(len(hit)), U[hit[0]].tolist() if len(hit) else [],
                        n * (len(crowd) - 1))
