"""A route around standing pedestrians: the local goal the horizon aims at.

The step MPC sees 4 steps (1-2 m) ahead. When people stand between the robot and its
goal, its terminal cost pulls straight at them and every plan that goes around first
moves away from the goal: the robot stops in front of the group (it froze there for
50+ steps in ``hw_standing_group_and_oncoming_pair``). Walking pedestrians are the
MPC's business (their predicted sets); standing ones are obstacles a route can go
around. When the straight line to the goal passes within ``route_clearance`` of a
standing pedestrian, the local goal is the point about one horizon ahead on the
shortest 8-connected grid path that keeps that clearance (scipy's Dijkstra on a grid
around the robot and the goal); otherwise, and when no such path exists, it is the
goal itself.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from .config import MpcConfig
from .scene import Pedestrians

WINDOW = 8.0          # route at most this far toward the goal [m]
MARGIN = 2.0          # grid beyond the robot and the target [m]
LOOKAHEAD_EXTRA = 0.5  # the local goal lies this far beyond the horizon's reach [m]


def standing(cfg: MpcConfig, peds: Pedestrians) -> np.ndarray:
    """Positions (S, 2) of the pedestrians predicted to move slower than
    ``route_standing_speed`` over the next step."""
    if not len(peds):
        return np.zeros((0, 2))
    speed = np.linalg.norm(peds.centers[:, 1] - peds.centers[:, 0], axis=1) \
        / cfg.lip.step_duration
    return peds.positions[speed < cfg.route_standing_speed]


def segment_distance(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance of each point (P, 2) to the segment a-b [m]."""
    d = b - a
    t = np.clip(((points - a) @ d) / max(float(d @ d), 1e-12), 0.0, 1.0)
    return np.linalg.norm(points - (a + t[:, None] * d), axis=1)


def local_goal(cfg: MpcConfig, start, goal, peds: Pedestrians) -> np.ndarray:
    """The point the horizon should aim at from ``start`` (x, y) toward ``goal``."""
    goal = np.asarray(goal, dtype=np.float64)
    start = np.asarray(start, dtype=np.float64)[:2]
    if cfg.route_clearance <= 0:
        return goal
    obstacles = standing(cfg, peds)
    if not len(obstacles):
        return goal
    to_goal = goal - start
    dist = float(np.linalg.norm(to_goal))
    target = goal if dist <= WINDOW else start + to_goal * (WINDOW / dist)
    r = cfg.route_clearance
    if np.all(segment_distance(obstacles, start, target) >= r):
        return goal
    path = _grid_path(start, target, obstacles, r, cfg.route_cell)
    if path is None:
        return goal
    lookahead = cfg.horizon * cfg.max_step_length + LOOKAHEAD_EXTRA
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))])
    if arc[-1] <= lookahead:
        return goal if dist <= WINDOW else path[-1]
    i = int(np.searchsorted(arc, lookahead))
    w = (lookahead - arc[i - 1]) / max(arc[i] - arc[i - 1], 1e-12)
    return path[i - 1] + w * (path[i] - path[i - 1])


def _grid_path(start, target, obstacles, clearance: float, cell: float):
    """Shortest 8-connected path (M, 2) from start to target on a grid whose cells
    within ``clearance`` of an obstacle are blocked (the start and target cells never
    are), or None."""
    lo = np.minimum(start, target) - MARGIN
    hi = np.maximum(start, target) + MARGIN
    nx, ny = (np.ceil((hi - lo) / cell).astype(int) + 1)
    xs, ys = lo[0] + cell * np.arange(nx), lo[1] + cell * np.arange(ny)
    gx, gy = np.meshgrid(xs, ys, indexing='ij')
    cells = np.stack([gx.ravel(), gy.ravel()], 1)
    d = np.min(np.linalg.norm(cells[:, None] - obstacles[None], axis=-1), axis=1)
    free = d >= clearance

    def index(p) -> int:
        return int(round((p[0] - lo[0]) / cell)) * ny + int(round((p[1] - lo[1]) / cell))
    s, t = index(start), index(target)
    free[s] = free[t] = True
    rows, cols, weights = [], [], []
    ii, jj = np.meshgrid(np.arange(nx), np.arange(ny), indexing='ij')
    for di, dj in ((1, 0), (0, 1), (1, 1), (1, -1)):
        a_i, a_j = ii[max(0, -di):nx - max(0, di), max(0, -dj):ny - max(0, dj)], \
            jj[max(0, -di):nx - max(0, di), max(0, -dj):ny - max(0, dj)]
        a = (a_i * ny + a_j).ravel()
        b = ((a_i + di) * ny + (a_j + dj)).ravel()
        ok = free[a] & free[b]
        rows.append(a[ok])
        cols.append(b[ok])
        weights.append(np.full(int(ok.sum()), cell * math.hypot(di, dj)))
    n = nx * ny
    graph = coo_matrix((np.concatenate(weights), (np.concatenate(rows), np.concatenate(cols))),
                       shape=(n, n)).tocsr()
    dist, pred = dijkstra(graph, directed=False, indices=s, return_predecessors=True)
    if not np.isfinite(dist[t]):
        return None
    path = [t]
    while path[-1] != s:
        path.append(int(pred[path[-1]]))
    pts = cells[path[::-1]]
    pts[0], pts[-1] = start, target
    return pts
