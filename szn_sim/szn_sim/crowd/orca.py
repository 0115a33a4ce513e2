"""ORCA crowd (van den Berg et al. 2011) through pyrvo, the Python bindings of RVO2.

Each pedestrian is an RVO2 agent whose preferred velocity points at its goal at its
walking speed; a visible robot is one more agent of radius ``robot_radius`` whose
position and velocity we overwrite before every sub-step (the pedestrians assume it
shares the avoidance, as they assume of each other).
"""
from __future__ import annotations

import numpy as np
import pyrvo

from .base import ABSENT_ROBOT, check_positive, SimulatedCrowd
from .scene import Scene


class OrcaCrowd(SimulatedCrowd):
    """Pedestrians choosing collision-free velocities with ORCA."""

    kind = 'orca'

    def __init__(self, n_pedestrians: int | None, rng: np.random.Generator, scene: Scene,
                 robot_visible: bool, max_substep: float = 0.1, radius: float = 0.3,
                 robot_radius: float = 0.3, neighbor_dist: float = 5.0,
                 max_neighbors: int = 10, time_horizon: float = 2.0,
                 max_speed_factor: float = 1.3) -> None:
        super().__init__(n_pedestrians, rng, scene, robot_visible, max_substep)
        radius = check_positive('radius', radius)           # [m]
        robot_radius = check_positive('robot_radius', robot_radius)  # [m]
        neighbor_dist = check_positive('neighbor_dist', neighbor_dist)  # [m]
        max_neighbors = int(check_positive('max_neighbors', max_neighbors, integer=True))
        time_horizon = check_positive('time_horizon', time_horizon)  # [s]
        factor = check_positive('max_speed_factor', max_speed_factor)
        if factor < 1.0:
            raise ValueError(f'max_speed_factor {factor} < 1 would cap the walking speed')
        self._sim = pyrvo.RVOSimulator()
        self._sim.set_time_step(self.max_substep)
        for p, v, s in zip(self._pos, self._vel, self.speeds):
            self._sim.add_agent(tuple(p), neighbor_dist, max_neighbors, time_horizon,
                                time_horizon, radius, float(s * factor), tuple(v))
        if self.robot_visible:
            # A robot faster than any pedestrian, so its given velocity is never clipped.
            self._robot_agent = self._sim.add_agent(
                tuple(ABSENT_ROBOT), neighbor_dist, max_neighbors, time_horizon,
                time_horizon, robot_radius, 10.0, (0.0, 0.0))

    def _move(self, h: float, robot) -> tuple[np.ndarray, np.ndarray]:
        sim = self._sim
        sim.set_time_step(h)
        for i, v in enumerate(self.preferred_velocities(self._pos)):
            sim.set_agent_pref_velocity(i, tuple(v))
        if self.robot_visible:
            p, v = (ABSENT_ROBOT, np.zeros(2)) if robot is None else robot
            k = self._robot_agent
            sim.set_agent_position(k, tuple(p))
            sim.set_agent_velocity(k, tuple(v))
            sim.set_agent_pref_velocity(k, tuple(v))
        sim.do_step()
        n = len(self._pos)
        pos = np.array([sim.get_agent_position(i).to_tuple() for i in range(n)], dtype=float)
        vel = np.array([sim.get_agent_velocity(i).to_tuple() for i in range(n)], dtype=float)
        return pos.reshape(n, 2), vel.reshape(n, 2)
