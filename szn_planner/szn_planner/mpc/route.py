"""A route around standing pedestrians: the local goal the horizon aims at.

The step MPC sees 4 steps (1-2 m) ahead. When people stand between the robot and its
goal, its terminal cost pulls straight at them and every plan that goes around first
moves away from the goal: the robot stops in front of the group (it froze there for
50+ steps in ``hw_standing_group_and_oncoming_pair``). Walking pedestrians are the
MPC's business (their predicted sets); standing ones are obstacles a route can go
around. When the straight line to the goal passes within ``route_clearance`` of a
standing pedestrian, the local goal is the point about one horizon ahead on the
shortest 8-connected grid path around them (scipy's Dijkstra on a grid around the robot
and the goal); otherwise it is the goal itself.

A route must hold still from one step to the next, or the robot walks toward one side
of a group, then the other, and stands between them (22.5: 48 freezing steps in 45 s,
4 m short of the goal). With 2 cm of tracking noise, a group straight ahead put the
shortest path on the other side in 18 of 40 consecutive solves. So a
:class:`RouteMemory` (one per planner) keeps what the last solve chose:

- who stands: a pedestrian joins the standing set below ``route_standing_speed`` and
  leaves it only above ``LEAVE_FACTOR`` times that, so a standing person's jittering
  prediction does not switch the route on and off;
- the side: grid edges near the previous path cost ``1 - route_hysteresis`` of their
  length, so the other way round must be that much shorter to take over.

Cells within the clearance are not removed but cost ``BLOCKED_COST`` times their length:
a robot that stands within the clearance of someone (after an evasive step) gets the
shortest way out and on instead of no path (which aimed it straight at the group), and
a way blocked all across is crossed where it is thinnest, for the MPC's sets to judge.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from dataclasses import dataclass, field

from .config import MpcConfig
from .scene import Pedestrians

WINDOW = 8.0          # route at most this far toward the goal [m]
MARGIN = 2.0          # grid beyond the robot and the target [m]
LOOKAHEAD_EXTRA = 0.5  # the local goal lies this far beyond the horizon's reach [m]
LEAVE_FACTOR = 1.5    # a standing pedestrian walks again above this x route_standing_speed
BLOCKED_COST = 50.0   # length factor of grid edges within the clearance
NEAR_PREVIOUS = 0.3   # grid edges this close to the previous path get the hysteresis [m]


@dataclass
class RouteMemory:
    """What the route of the last solve chose: the ids of the standing pedestrians and
    its grid path (empty: the straight line). :meth:`clear` forgets both."""

    standing_ids: set[int] = field(default_factory=set)
    path: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))

    def clear(self) -> None:
        self.standing_ids = set()
        self.path = np.zeros((0, 2))


def standing(cfg: MpcConfig, peds: Pedestrians, memory: RouteMemory | None = None
             ) -> np.ndarray:
    """Positions (S, 2) of the pedestrians predicted to move slower than
    ``route_standing_speed`` over the next step; with a ``memory``, also those it holds
    as standing that are predicted slower than ``LEAVE_FACTOR`` times that (the memory
    is updated)."""
    if not len(peds):
        if memory is not None:
            memory.standing_ids = set()
        return np.zeros((0, 2))
    speed = np.linalg.norm(peds.centers[:, 1] - peds.centers[:, 0], axis=1) \
        / cfg.lip.step_duration
    still = speed < cfg.route_standing_speed
    if memory is not None:
        held = np.array([int(i) in memory.standing_ids for i in peds.ids], bool)
        still |= held & (speed < LEAVE_FACTOR * cfg.route_standing_speed)
        memory.standing_ids = {int(i) for i in peds.ids[still]}
    return peds.positions[still]


def segment_distance(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance of each point (P, 2) to the segment a-b [m]."""
    d = b - a
    t = np.clip(((points - a) @ d) / max(float(d @ d), 1e-12), 0.0, 1.0)
    return np.linalg.norm(points - (a + t[:, None] * d), axis=1)


def local_goal(cfg: MpcConfig, start, goal, peds: Pedestrians,
               memory: RouteMemory | None = None) -> np.ndarray:
    """The point the horizon should aim at from ``start`` (x, y) toward ``goal``; a
    ``memory`` keeps the route stable over consecutive solves (and is updated)."""
    goal = np.asarray(goal, dtype=np.float64)
    start = np.asarray(start, dtype=np.float64)[:2]
    previous = memory.path if memory is not None else np.zeros((0, 2))
    if memory is not None:
        memory.path = np.zeros((0, 2))
    if cfg.route_clearance <= 0:
        return goal
    obstacles = standing(cfg, peds, memory)
    if not len(obstacles):
        return goal
    to_goal = goal - start
    dist = float(np.linalg.norm(to_goal))
    target = goal if dist <= WINDOW else start + to_goal * (WINDOW / dist)
    r = cfg.route_clearance
    if np.all(segment_distance(obstacles, start, target) >= r):
        return goal
    path = _grid_path(start, target, obstacles, r, cfg.route_cell, previous,
                      cfg.route_hysteresis)
    if memory is not None:
        memory.path = path
    lookahead = cfg.horizon * cfg.max_step_length + LOOKAHEAD_EXTRA
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))])
    if arc[-1] <= lookahead:
        return goal if dist <= WINDOW else path[-1]
    i = int(np.searchsorted(arc, lookahead))
    w = (lookahead - arc[i - 1]) / max(arc[i] - arc[i - 1], 1e-12)
    return path[i - 1] + w * (path[i] - path[i - 1])


def _grid_path(start, target, obstacles, clearance: float, cell: float,
               previous: np.ndarray, hysteresis: float) -> np.ndarray:
    """Shortest 8-connected path (M, 2) from start to target on a grid whose edges
    within ``clearance`` of an obstacle cost ``BLOCKED_COST`` times their length and
    whose edges within ``NEAR_PREVIOUS`` of the ``previous`` path (P, 2) cost
    ``1 - hysteresis`` times it."""
    lo = np.minimum(start, target) - MARGIN
    hi = np.maximum(start, target) + MARGIN
    nx, ny = (np.ceil((hi - lo) / cell).astype(int) + 1)
    xs, ys = lo[0] + cell * np.arange(nx), lo[1] + cell * np.arange(ny)
    gx, gy = np.meshgrid(xs, ys, indexing='ij')
    cells = np.stack([gx.ravel(), gy.ravel()], 1)
    d = np.min(np.linalg.norm(cells[:, None] - obstacles[None], axis=-1), axis=1)
    factor = np.where(d >= clearance, 1.0, BLOCKED_COST)
    if len(previous) and hysteresis > 0:
        near = np.min(np.linalg.norm(cells[:, None] - previous[None], axis=-1), axis=1) \
            <= NEAR_PREVIOUS
        factor = np.where(near, factor * (1.0 - hysteresis), factor)

    def index(p) -> int:
        return int(round((p[0] - lo[0]) / cell)) * ny + int(round((p[1] - lo[1]) / cell))
    s, t = index(start), index(target)
    rows, cols, weights = [], [], []
    ii, jj = np.meshgrid(np.arange(nx), np.arange(ny), indexing='ij')
    for di, dj in ((1, 0), (0, 1), (1, 1), (1, -1)):
        a_i, a_j = ii[max(0, -di):nx - max(0, di), max(0, -dj):ny - max(0, dj)], \
            jj[max(0, -di):nx - max(0, di), max(0, -dj):ny - max(0, dj)]
        a = (a_i * ny + a_j).ravel()
        b = ((a_i + di) * ny + (a_j + dj)).ravel()
        rows.append(a)
        cols.append(b)
        # an edge costs its length times the larger factor of its two cells
        weights.append(cell * math.hypot(di, dj) * np.maximum(factor[a], factor[b]))
    n = nx * ny
    graph = coo_matrix((np.concatenate(weights), (np.concatenate(rows), np.concatenate(cols))),
                       shape=(n, n)).tocsr()
    _, pred = dijkstra(graph, directed=False, indices=s, return_predecessors=True)
    path = [t]
    while path[-1] != s:
        path.append(int(pred[path[-1]]))
    pts = cells[path[::-1]]
    pts[0], pts[-1] = start, target
    return pts
