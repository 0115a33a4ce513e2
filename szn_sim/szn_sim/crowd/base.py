"""The interface every benchmark crowd implements, and the goal logic of simulated crowds."""
from __future__ import annotations

import math
from abc import ABC, abstractmethod

import numpy as np

from .scene import Scene

# Where a visible robot's agent waits while the caller gives no robot pose: far enough
# that no pedestrian reacts to it (social force decays as exp(-d / 0.35 m), ORCA only
# looks at neighbours within neighbor_dist).
ABSENT_ROBOT = np.array([-1.0e4, -1.0e4])


def check_positive(name: str, value, integer: bool = False) -> float:
    """``value`` as a finite positive number; a clear ValueError otherwise."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f'{name}: expected a number, got {value!r}') from None
    if not math.isfinite(v) or v <= 0 or (integer and v != int(v)):
        kind = 'integer' if integer else 'number'
        raise ValueError(f'{name}: expected a finite positive {kind}, got {value!r}')
    return v


def _as_point(name: str, value) -> np.ndarray:
    p = np.asarray(value, dtype=float).reshape(-1)
    if p.shape != (2,) or not np.all(np.isfinite(p)):
        raise ValueError(f'{name}: expected two finite numbers, got {value!r}')
    return p


class Crowd(ABC):
    """Pedestrians in a :class:`Scene`, advanced by :meth:`step`.

    ``positions`` and ``velocities`` are (n, 2) arrays [m], [m/s] in the scene frame and
    ``ids`` the (n,) stable integer ids of the rows (the rows of a replay come and go;
    a simulated crowd keeps its n rows). ``time`` is the simulated time [s]. Subclasses
    keep the current rows in ``_pos``, ``_vel`` and ``_ids``.
    """

    kind = ''

    def __init__(self, scene: Scene, robot_visible: bool) -> None:
        self.scene = scene
        self.robot_visible = bool(robot_visible)
        self.time = 0.0
        self._pos = np.zeros((0, 2))
        self._vel = np.zeros((0, 2))
        self._ids = np.zeros(0, dtype=np.int64)

    @property
    def positions(self) -> np.ndarray:
        """(n, 2) pedestrian positions [m]."""
        return self._pos.copy()

    @property
    def velocities(self) -> np.ndarray:
        """(n, 2) pedestrian velocities [m/s]."""
        return self._vel.copy()

    @property
    def ids(self) -> np.ndarray:
        """(n,) stable pedestrian ids (int64), one per row of ``positions``."""
        return self._ids.copy()

    def step(self, dt: float, robot_position=None, robot_velocity=None) -> None:
        """Advance the crowd by ``dt`` seconds (internally in sub-steps where it needs).

        The robot is at ``robot_position`` at the start of the interval and moves with the
        constant ``robot_velocity`` (default zero) through it. A visible robot is one more
        agent the pedestrians react to; an invisible one (or ``robot_position`` None, "no
        robot pose known") is ignored.
        """
        dt = check_positive('dt', dt)
        robot = None
        if self.robot_visible and robot_position is not None:
            p = _as_point('robot_position', robot_position)
            v = np.zeros(2) if robot_velocity is None else _as_point('robot_velocity',
                                                                     robot_velocity)
            robot = (p, v)
        self._advance(dt, robot)
        self.time += dt

    @abstractmethod
    def _advance(self, dt: float, robot: tuple[np.ndarray, np.ndarray] | None) -> None:
        """Advance by ``dt`` seconds; the robot starts at (position, velocity), or is absent."""


class SimulatedCrowd(Crowd):
    """A reactive crowd with routes: random goals, or the scene's scripted waypoints.

    Subclasses provide the motion model (:meth:`_move`); this class sub-steps it (at most
    ``max_substep`` seconds [s]), keeps each pedestrian's route and re-targets it when it
    reaches its goal (``scene.on_arrival``).
    """

    def __init__(self, n_pedestrians: int | None, rng: np.random.Generator, scene: Scene,
                 robot_visible: bool, max_substep: float) -> None:
        super().__init__(scene, robot_visible)
        self.max_substep = check_positive('max_substep', max_substep)
        self.rng = rng
        if scene.scripted:
            if n_pedestrians is not None and int(n_pedestrians) != len(scene.pedestrians):
                raise ValueError(f'scene {scene.name!r} scripts {len(scene.pedestrians)} '
                                 f'pedestrians; pass n_pedestrians=None or that number, '
                                 f'not {n_pedestrians}')
            specs = scene.pedestrians
            self._routes = [np.array((p.start,) + p.waypoints, dtype=float).reshape(-1, 2)
                            for p in specs]
            self.speeds = np.array([p.speed for p in specs], dtype=float)
        else:
            n = int(check_positive('n_pedestrians', n_pedestrians, integer=True))
            starts = scene.spawn(n, rng)
            self._routes = [np.stack([s, scene.random_goal(rng, s)]) for s in starts]
            self.speeds = rng.uniform(*scene.speed_range, size=n)
        n = len(self._routes)
        self._leg = np.where(self.speeds > 0, 1, 0)  # index of the current goal in the route
        self._stopped = self.speeds == 0
        self._pos = np.array([r[0] for r in self._routes], dtype=float).reshape(n, 2)
        self._vel = self.preferred_velocities(self._pos)
        self._ids = np.arange(n, dtype=np.int64)
        self.nonfinite_resets = 0  # sub-steps where the model returned NaN for someone

    @property
    def goals(self) -> np.ndarray:
        """(n, 2) each pedestrian's current goal [m]."""
        return np.array([r[min(k, len(r) - 1)] for r, k in zip(self._routes, self._leg)])

    def preferred_velocities(self, positions: np.ndarray) -> np.ndarray:
        """Walking speed toward the current goal; zero once stopped or stationary."""
        delta = self.goals - positions
        dist = np.linalg.norm(delta, axis=1, keepdims=True)
        v = self.speeds[:, None] * delta / np.maximum(dist, 1e-9)
        v[self._stopped] = 0.0
        return v

    def _advance(self, dt: float, robot) -> None:
        n = max(1, math.ceil(dt / self.max_substep - 1e-9))
        h = dt / n
        for k in range(n):
            here = None if robot is None else (robot[0] + robot[1] * (k * h), robot[1])
            self._substep(h, here)

    def _substep(self, h: float, robot) -> None:
        pos, vel = self._move(h, robot)
        bad = ~(np.all(np.isfinite(pos), axis=1) & np.all(np.isfinite(vel), axis=1))
        if np.any(bad):  # keep the crowd usable: freeze the affected pedestrians this step
            self.nonfinite_resets += 1
            pos[bad] = self._pos[bad]
            vel[bad] = 0.0
        self._pos, self._vel = pos, vel
        self._retarget()

    @abstractmethod
    def _move(self, h: float, robot) -> tuple[np.ndarray, np.ndarray]:
        """The model's new (positions, velocities) after ``h`` seconds."""

    def _retarget(self) -> None:
        reached = np.linalg.norm(self.goals - self._pos, axis=1) < self.scene.goal_tolerance
        for i in np.flatnonzero(reached & ~self._stopped):
            route = self._routes[i]
            if self._leg[i] + 1 < len(route):
                self._leg[i] += 1
            elif self.scene.on_arrival == 'random':
                self._routes[i] = np.stack([self._pos[i],
                                            self.scene.random_goal(self.rng, self._pos[i])])
                self._leg[i] = 1
            elif self.scene.on_arrival == 'reverse':
                self._routes[i] = route[::-1].copy()
                self._leg[i] = 1
            else:
                self._stopped[i] = True
