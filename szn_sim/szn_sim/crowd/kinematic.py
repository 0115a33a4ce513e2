"""Kinematic crowd: scripted pedestrians that react to nobody.

Each pedestrian walks its route (the scene's waypoints, or random goals) in straight
lines at its constant speed, ignoring the robot and the other pedestrians: the
"walks straight at the robot" test scenes, where the social force or ORCA would steer
an oncoming pair apart or around the robot even with ``robot_visible=False`` (they
still avoid each other, and the social force keeps groups together). It never overshoots
a goal within a sub-step; it turns toward the next waypoint once within the scene's
``goal_tolerance`` of the current one, like the other simulated crowds.
"""
from __future__ import annotations

import numpy as np

from .base import SimulatedCrowd
from .scene import Scene


class KinematicCrowd(SimulatedCrowd):
    """Pedestrians on rails: constant speed along their routes, no reactions.

    ``robot_visible`` is accepted for the common interface and ignored: the robot is
    always invisible to them (``crowd.robot_visible`` is False).
    """

    kind = 'kinematic'

    def __init__(self, n_pedestrians: int | None, rng: np.random.Generator, scene: Scene,
                 robot_visible: bool = False, max_substep: float = 0.05) -> None:
        super().__init__(n_pedestrians, rng, scene, False, max_substep)

    def _move(self, h: float, robot) -> tuple[np.ndarray, np.ndarray]:
        v = self.preferred_velocities(self._pos)
        # stop at the goal rather than step past it (speed x h may exceed the distance)
        dist = np.linalg.norm(self.goals - self._pos, axis=1)
        speed = np.linalg.norm(v, axis=1)
        scale = np.where(speed * h > dist, dist / np.maximum(speed * h, 1e-12), 1.0)
        return self._pos + h * v * scale[:, None], v * scale[:, None]
