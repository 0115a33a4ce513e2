"""Scenes for the benchmark crowds: the paper's open space and the hardware-like rooms.

A :class:`Scene` is pure data: the walkable area, the robot's start and goal, and how
pedestrians are placed and where they walk. Either ``pedestrians`` lists scripted
pedestrians (start, waypoints, speed), or it is empty and pedestrians are spawned at
random positions with random goals (the paper's protocol, Sec. IX-A "Testing
Environment Setup"). Scenario YAML files (``szn_sim/config/scenarios/``) hold the same
fields; :func:`load_scenario` reads them. Units: metres, metres per second.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field, fields, replace
from pathlib import Path

import numpy as np

from szn_util.safe_yaml import load_yaml, short

ON_ARRIVAL = ('random', 'reverse', 'stop')
# The crowd models (szn_sim.crowd.make_crowd); a scene may name the one it is written for.
CROWD_KINDS = ('social_force', 'orca', 'replay', 'kinematic')
# Keys a scenario file may carry that are not scene fields (read by other tools).
IGNORED_KEYS = ('description', 'launch')
# A scripted pedestrian starting closer than this to the robot touches it at once [m]
# (the 0.5 m of the safety metrics: robot and person radii).
ON_ROBOT = 0.5


@dataclass(frozen=True)
class PedestrianSpec:
    """A scripted pedestrian: walks from ``start`` through ``waypoints`` at ``speed``.

    ``speed`` 0 makes it stationary (it stands at ``start``; waypoints must be empty).
    """

    start: tuple[float, float]
    waypoints: tuple[tuple[float, float], ...] = ()
    speed: float = 1.2  # [m/s]


@dataclass(frozen=True)
class Scene:
    """The area, the robot's task and the pedestrians' behaviour.

    ``robot_start`` None means "sampled per trial": x = 0, y ~ U[robot_start_y_range]
    (use :meth:`with_robot_start`); a crowd needs a concrete start, since no pedestrian
    is spawned within ``spawn_clearance`` of it.
    """

    name: str = 'paper_open_space'
    size: tuple[float, float] = (14.0, 14.0)             # area (w, h) [m]
    origin: tuple[float, float] = (0.0, 0.0)             # its lower-left corner [m]
    robot_goal: tuple[float, float] = (6.0, 12.0)        # [m]
    robot_start: tuple[float, float] | None = None       # [m]
    robot_start_y_range: tuple[float, float] = (0.0, 13.0)  # [m]
    speed_range: tuple[float, float] = (1.0, 1.4)        # random pedestrians' speed [m/s]
    spawn_clearance: float = 1.0     # no spawn closer than this to the robot start [m]
    min_separation: float = 0.8      # spawned pedestrians at least this far apart [m]
    goal_margin: float = 0.5         # random goals at least this far inside the area [m]
    min_goal_distance: float = 3.0   # a new random goal is at least this far away [m]
    goal_tolerance: float = 0.6      # a goal within this distance counts as reached [m]
    on_arrival: str = 'random'       # 'random' new goal | 'reverse' the route | 'stop'
    pedestrians: tuple[PedestrianSpec, ...] = ()
    groups: tuple[tuple[int, ...], ...] = ()  # indices into pedestrians walking together
    # the crowd model the scene is written for ('' = the caller's choice); `szn bench
    # --scenario` uses it unless --crowd is given (crowd_sim takes its `kind` parameter)
    crowd: str = ''
    description: str = field(default='', compare=False)

    def __post_init__(self) -> None:
        _check_pair('size', self.size, positive=True)
        _check_pair('origin', self.origin)
        _check_pair('robot_goal', self.robot_goal)
        if self.robot_start is not None:
            _check_pair('robot_start', self.robot_start)
        lo, hi = _check_pair('robot_start_y_range', self.robot_start_y_range)
        if hi < lo:
            raise ValueError(f'robot_start_y_range {self.robot_start_y_range}: low > high')
        lo, hi = _check_pair('speed_range', self.speed_range)
        if lo <= 0 or hi < lo:
            raise ValueError(f'speed_range {self.speed_range}: need 0 < low <= high [m/s]')
        for name in ('spawn_clearance', 'min_separation', 'goal_margin', 'min_goal_distance'):
            _check_scalar(name, getattr(self, name), minimum=0.0)
        _check_scalar('goal_tolerance', self.goal_tolerance, minimum=1e-3)
        if 2 * self.goal_margin >= min(self.size):
            raise ValueError(f'goal_margin {self.goal_margin} m leaves no room in {self.size}')
        if self.on_arrival not in ON_ARRIVAL:
            raise ValueError(f'on_arrival {self.on_arrival!r}: choose one of {ON_ARRIVAL}')
        if self.crowd not in ('',) + CROWD_KINDS:
            raise ValueError(f'crowd {self.crowd!r}: choose one of {CROWD_KINDS} (or leave '
                             'it out)')
        for i, p in enumerate(self.pedestrians):
            _check_pair(f'pedestrians[{i}].start', p.start)
            for w in p.waypoints:
                _check_pair(f'pedestrians[{i}].waypoints', w)
            _check_scalar(f'pedestrians[{i}].speed', p.speed, minimum=0.0)
            if p.speed == 0 and p.waypoints:
                raise ValueError(f'pedestrians[{i}]: a stationary pedestrian (speed 0) '
                                 'has no waypoints')
            if p.speed > 0 and not p.waypoints:
                raise ValueError(f'pedestrians[{i}]: a walking pedestrian needs waypoints')
        for g in self.groups:
            if len(g) < 2 or any(not 0 <= i < len(self.pedestrians) for i in g):
                raise ValueError(f'group {g}: needs >= 2 indices into the '
                                 f'{len(self.pedestrians)} scripted pedestrians')

    @classmethod
    def paper(cls) -> Scene:
        """The paper's 14 x 14 m open space: goal (6, 12), start (0, U[0, 13])."""
        return cls()

    @property
    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """The area's lower-left and upper-right corners [m]."""
        lo = np.asarray(self.origin, dtype=float)
        return lo, lo + np.asarray(self.size, dtype=float)

    def contains(self, xy: np.ndarray) -> np.ndarray:
        """(n,) whether each of the (n, 2) points is inside the area."""
        lo, hi = self.bounds
        return np.all((xy >= lo) & (xy <= hi), axis=-1)

    @property
    def scripted(self) -> bool:
        """True when the scene lists its pedestrians instead of spawning random ones."""
        return bool(self.pedestrians)

    def with_robot_start(self, rng: np.random.Generator) -> Scene:
        """This scene with a concrete robot start; a sampled one if it has none."""
        if self.robot_start is not None:
            return self
        y = float(rng.uniform(*self.robot_start_y_range))
        return replace(self, robot_start=(0.0, y))

    def random_goal(self, rng: np.random.Generator, away_from: np.ndarray) -> np.ndarray:
        """A uniform goal inside the area, at least ``min_goal_distance`` from a point."""
        lo, hi = self.bounds
        lo, hi = lo + self.goal_margin, hi - self.goal_margin
        reach = min(self.min_goal_distance, 0.5 * float(np.linalg.norm(hi - lo)))
        for _ in range(100):
            goal = rng.uniform(lo, hi)
            if np.linalg.norm(goal - away_from) >= reach:
                return goal
        return goal  # a tiny area: any goal will do

    def spawn(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """``n`` random positions, apart from each other and from the robot start."""
        if self.robot_start is None:
            raise ValueError('the scene has no robot_start: call scene.with_robot_start(rng)')
        start = np.asarray(self.robot_start, dtype=float)
        lo, hi = self.bounds
        lo, hi = lo + self.goal_margin, hi - self.goal_margin
        free = float(np.prod(hi - lo))
        # Random placement fills well under the densest packing: give up early when the
        # discs of diameter min_separation alone would cover 60 % of the area.
        hopeless = n * math.pi * (0.5 * self.min_separation) ** 2 > 0.6 * free
        out: list[np.ndarray] = []
        for _ in range(0 if hopeless else 100 * max(n, 1)):
            if len(out) == n:
                break
            p = rng.uniform(lo, hi)
            if np.linalg.norm(p - start) < self.spawn_clearance:
                continue
            if out and np.min(np.linalg.norm(np.asarray(out) - p, axis=1)) < self.min_separation:
                continue
            out.append(p)
        if len(out) < n:
            raise ValueError(f'cannot place {n} pedestrians {self.min_separation} m apart in '
                             f'{self.size} m: lower n_pedestrians or min_separation')
        return np.asarray(out, dtype=float).reshape(n, 2)


def _check_scalar(name: str, value, minimum: float) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f'{name}: expected a number, got {short(value)}') from None
    if not math.isfinite(v) or v < minimum:
        raise ValueError(f'{name}: expected a finite number >= {minimum}, got {short(value)}')
    return v


def _check_pair(name: str, value, positive: bool = False) -> tuple[float, float]:
    try:
        a, b = (float(v) for v in value)
    except (TypeError, ValueError):
        raise ValueError(f'{name}: expected two numbers [x, y], got {short(value)}') \
            from None
    if not (math.isfinite(a) and math.isfinite(b)) or (positive and min(a, b) <= 0):
        raise ValueError(f'{name}: expected two finite{" positive" if positive else ""} '
                         f'numbers, got {short(value)}')
    return a, b


def _list(name: str, value, what: str) -> list:
    """A YAML list (None: empty); ValueError saying what it should hold."""
    if value is None:
        return []
    if not isinstance(value, (list, tuple)):
        raise ValueError(f'{name}: expected a list of {what}, got {short(value)}')
    return list(value)


def placement_warnings(scene: Scene) -> list[str]:
    """Scripted pedestrians placed where a scene's author cannot have meant them: on the
    robot's start (closer than ON_ROBOT: in contact from the first instant) or far outside
    the area (farther from it than its diagonal)."""
    out = []
    lo, hi = scene.bounds
    far = float(np.hypot(*scene.size))
    start = None if scene.robot_start is None else np.asarray(scene.robot_start, float)
    for i, p in enumerate(scene.pedestrians):
        xy = np.asarray(p.start, float)
        if start is not None and np.linalg.norm(xy - start) < ON_ROBOT:
            out.append(f'pedestrians[{i}] starts {np.linalg.norm(xy - start):.2f} m from '
                       f'the robot start: on the robot')
        for label, point in [('start', xy)] + [(f'waypoint {j}', np.asarray(w, float))
                                               for j, w in enumerate(p.waypoints)]:
            outside = float(np.linalg.norm(point - np.clip(point, lo, hi)))
            if outside > far:
                out.append(f'pedestrians[{i}] {label} ({point[0]:.3g}, {point[1]:.3g}) is '
                           f'{outside:.3g} m outside the {scene.size[0]:g} x '
                           f'{scene.size[1]:g} m area')
    return out


def scenario_dirs() -> list[Path]:
    """Where scenario names are looked up: every ament prefix's share, then the source."""
    dirs = [Path(prefix) / 'share' / 'szn_sim' / 'config' / 'scenarios'
            for prefix in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep) if prefix]
    dirs.append(Path(__file__).resolve().parents[2] / 'config' / 'scenarios')
    return [d for d in dirs if d.is_dir()]


def scenario_names() -> list[str]:
    """The names of the shipped scenarios."""
    return sorted({p.stem for d in scenario_dirs() for p in d.glob('*.yaml')})


def resolve_scenario(name_or_path: str | Path) -> Path:
    """A scenario file from a path, or from a shipped name such as ``hw_stationary_group``."""
    path = Path(name_or_path)
    if path.suffix in ('.yaml', '.yml') or path.is_file():
        if not path.is_file():
            raise ValueError(f'scenario file {path} not found')
        return path
    for d in scenario_dirs():
        if (d / f'{name_or_path}.yaml').is_file():
            return d / f'{name_or_path}.yaml'
    raise ValueError(f'unknown scenario {name_or_path!r}; shipped: {scenario_names()}')


def scene_from_dict(data: dict, name: str = '') -> Scene:
    """A :class:`Scene` from the mapping a scenario file holds; unknown keys are errors."""
    if not isinstance(data, dict):
        raise ValueError(f'a scenario is a mapping of scene fields, got {type(data).__name__}')
    known = {f.name for f in fields(Scene)}
    unknown = sorted(map(str, set(data) - known - set(IGNORED_KEYS)))
    if unknown:
        raise ValueError(f'unknown scenario keys {short(unknown)}; known: {sorted(known)}')
    kwargs = {k: v for k, v in data.items() if k in known}
    kwargs.setdefault('name', name or Scene.name)
    for key in ('size', 'origin', 'robot_goal', 'robot_start', 'robot_start_y_range',
                'speed_range'):
        if isinstance(kwargs.get(key), list):
            kwargs[key] = tuple(kwargs[key])
    peds = []
    for i, p in enumerate(_list('pedestrians', kwargs.get('pedestrians'),
                                'pedestrians {start, waypoints, speed}')):
        if not isinstance(p, dict) or 'start' not in p:
            raise ValueError(f'pedestrians[{i}]: expected a mapping with start (and '
                             f'waypoints, speed), got {short(p)}')
        extra = sorted(map(str, set(p) - {'start', 'waypoints', 'speed'}))
        if extra:
            raise ValueError(f'pedestrians[{i}]: unknown keys {short(extra)}')
        where = f'pedestrians[{i}].waypoints'
        peds.append(PedestrianSpec(
            start=_check_pair(f'pedestrians[{i}].start', p['start']),
            waypoints=tuple(_check_pair(f'{where}[{j}] (a list of [x, y] points)', w)
                            for j, w in enumerate(_list(where, p.get('waypoints'),
                                                        '[x, y] points'))),
            speed=p.get('speed', PedestrianSpec.speed)))
    kwargs['pedestrians'] = tuple(peds)
    groups = []
    for k, g in enumerate(_list('groups', kwargs.get('groups'), 'index lists')):
        members = _list(f'groups[{k}]', g, 'pedestrian indices')
        if not all(isinstance(i, int) and not isinstance(i, bool) for i in members):
            raise ValueError(f'groups[{k}]: expected pedestrian indices, got {short(g)}')
        groups.append(tuple(members))
    kwargs['groups'] = tuple(groups)
    return Scene(**kwargs)


def load_scenario(name_or_path: str | Path) -> Scene:
    """Read a scenario YAML (a path, or a shipped name) into a :class:`Scene`."""
    path = resolve_scenario(name_or_path)
    data = load_yaml(path)      # bounded safe_load: a ValueError of one line
    try:
        return scene_from_dict(data or {}, name=path.stem)
    except ValueError as exc:
        raise ValueError(f'{path}: {exc}') from None
