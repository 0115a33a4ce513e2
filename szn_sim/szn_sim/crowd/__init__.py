"""Benchmark pedestrian crowds, ROS-free: social force, ORCA, the UNIV replay and
kinematic (scripted routes, no reactions).

Used by the ROM benchmark (``szn bench``) and the ``crowd_sim`` node::

    rng = np.random.default_rng(seed)
    crowd = make_crowd('social_force', 30, rng, Scene.paper(), robot_visible=True)
    start, goal = crowd.scene.robot_start, crowd.scene.robot_goal
    for _ in range(100):
        crowd.step(0.4, robot_position, robot_velocity)
        crowd.positions, crowd.velocities, crowd.ids   # (n, 2), (n, 2), (n,)
"""
from __future__ import annotations

import inspect

import numpy as np

from .base import Crowd, SimulatedCrowd
from .scene import CROWD_KINDS, load_scenario, PedestrianSpec, Scene, scenario_names

# Kinds whose pedestrians never react to the robot, whatever robot_visible says.
NON_REACTIVE = ('replay', 'kinematic')

__all__ = ['CROWD_KINDS', 'Crowd', 'make_crowd', 'crowd_class', 'load_scenario',
           'NON_REACTIVE', 'PedestrianSpec', 'Scene', 'scenario_names', 'SimulatedCrowd']


def crowd_class(kind: str) -> type[Crowd]:
    """The class of a crowd kind (imported on demand: social force pulls in numba)."""
    if kind == 'social_force':
        from .social_force import SocialForceCrowd
        return SocialForceCrowd
    if kind == 'orca':
        from .orca import OrcaCrowd
        return OrcaCrowd
    if kind == 'replay':
        from .replay import ReplayCrowd
        return ReplayCrowd
    if kind == 'kinematic':
        from .kinematic import KinematicCrowd
        return KinematicCrowd
    raise ValueError(f'unknown crowd kind {kind!r}; choose one of {CROWD_KINDS}')


def crowd_params(kind: str) -> dict[str, object]:
    """The keyword parameters a kind accepts, with their defaults."""
    sig = inspect.signature(crowd_class(kind).__init__)
    skip = {'self', 'n_pedestrians', 'rng', 'scene', 'robot_visible'}
    return {k: p.default for k, p in sig.parameters.items() if k not in skip}


def make_crowd(kind: str, n_pedestrians: int | None, rng: np.random.Generator,
               scene: Scene | None = None, robot_visible: bool = True,
               **params) -> Crowd:
    """A crowd of ``kind`` in ``scene`` (default: the paper's open space).

    ``n_pedestrians`` may be None for a scene that scripts its pedestrians. If the scene
    has no robot start, one is sampled from ``rng`` first (x = 0, y ~ U[0, 13] in the
    paper's scene): read it back from ``crowd.scene.robot_start``. ``params`` are the
    kind's own (see :func:`crowd_params`); unknown ones raise ValueError. A replay
    requires ``robot_visible=False``; a kinematic crowd ignores it (never reacts).
    """
    cls = crowd_class(kind)
    if not isinstance(rng, np.random.Generator):
        raise ValueError(f'rng: expected a numpy.random.Generator, got {type(rng).__name__}')
    allowed = crowd_params(kind)
    unknown = sorted(set(params) - set(allowed))
    if unknown:
        raise ValueError(f'{kind}: unknown parameters {unknown}; it takes {sorted(allowed)}')
    scene = (scene or Scene.paper()).with_robot_start(rng)
    return cls(n_pedestrians, rng, scene, robot_visible, **params)
