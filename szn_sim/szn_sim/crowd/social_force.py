"""Social force crowd (Helbing & Molnar 1998, Moussaid et al. 2010) through pysocialforce.

pysocialforce 1.1.2 with its default parameters (lambda 2.0, gamma 0.35, relaxation time
0.5 s; group forces for the scene's groups) except the pedestrians' mutual repulsion,
calibrated against real crowds (:data:`CALIBRATED_FORCES`); ``forces={'social_force':
{'factor': 5.1}}`` (the library's default) and the like override. We drive its
``Simulator`` one sub-step at a time: ``peds.step_width`` is the sub-step [s], the goal
columns of ``peds.state`` are our routes' goals, and a visible robot is the state's last
row, overwritten with the robot's pose before every sub-step.
"""
from __future__ import annotations

import logging
import os
import tempfile
import warnings

import numpy as np

from .base import ABSENT_ROBOT, SimulatedCrowd
from .scene import Scene

_PSF = None
# The force sections of the library's configuration that ``forces`` may override.
FORCE_SECTIONS = ('desired_force', 'social_force', 'obstacle_force', 'group_coherence_force',
                  'group_repulsive_force', 'group_gaze_force')


# The repulsion factor that makes close passes as rare as in the real UNIV crowd:
# ``python -m szn_sim.crowd.measure --sf-factors 5.1,10,20`` (30 pedestrians, 5 trials,
# no robot reaction counted) gave, of the pairs within 2 m that do not walk together,
# closer than 0.5 m: UNIV replay 1.4 %, factor 5.1 (the library's) 2.4 %, 10 1.3 %,
# 20 0.3 %. With the library's value a blind walker was safe in 35 % of the benchmark's
# trials, with 10 in 60 % (the anchor for this floor: ~55 %).
CALIBRATED_FORCES = {'social_force': {'factor': 10.0}}


def import_pysocialforce():
    """Import pysocialforce without its side effects.

    On import it sets the root logger to DEBUG with a stderr handler and opens
    ``file.log`` in the working directory; numba (its jitted helpers) would then log
    every compilation. We import it from a scratch directory with logging disabled,
    remove the handlers it added and restore the root level; numba runs single-threaded
    and its warnings are ignored. The first call also compiles the jitted helpers.
    """
    global _PSF
    if _PSF is not None:
        return _PSF
    os.environ.setdefault('NUMBA_NUM_THREADS', '1')
    root = logging.getLogger()
    level, handlers, disabled = root.level, list(root.handlers), root.manager.disable
    cwd = os.getcwd()
    logging.disable(logging.CRITICAL)
    try:
        with tempfile.TemporaryDirectory() as scratch:
            os.chdir(scratch)
            try:
                import pysocialforce
            finally:
                os.chdir(cwd)
                for h in list(root.handlers):
                    if h not in handlers:
                        root.removeHandler(h)
                        h.close()
    finally:
        root.setLevel(level)
        logging.disable(disabled)
    from numba.core.errors import NumbaWarning
    warnings.filterwarnings('ignore', category=NumbaWarning)
    # Compile the jitted helpers now (~4 s, once per process) rather than in a crowd's
    # first step, where a node or a timed benchmark would see a multi-second stall.
    state = np.array([[0.0, 0.0, 1.0, 0.0, 5.0, 0.0], [3.0, 0.5, -1.0, 0.0, -2.0, 0.0]])
    with np.errstate(all='ignore'):
        pysocialforce.Simulator(state, groups=[[0, 1]]).step(1)
    _PSF = pysocialforce
    return _PSF


class SocialForceCrowd(SimulatedCrowd):
    """Pedestrians pushed by the social force model toward their goals."""

    kind = 'social_force'

    def __init__(self, n_pedestrians: int | None, rng: np.random.Generator, scene: Scene,
                 robot_visible: bool, max_substep: float = 0.1,
                 forces: dict | None = None) -> None:
        super().__init__(n_pedestrians, rng, scene, robot_visible, max_substep)
        psf = import_pysocialforce()
        n = len(self._pos)
        state = np.zeros((n + self.robot_visible, 6))
        state[:n, 0:2], state[:n, 2:4], state[:n, 4:6] = self._pos, self._vel, self.goals
        if self.robot_visible:
            state[n, 0:2] = state[n, 4:6] = ABSENT_ROBOT
        groups = [list(g) for g in scene.groups]
        with np.errstate(all='ignore'):
            self._sim = psf.Simulator(state, groups=groups or None)
        peds = self._sim.peds
        # The library walks at max_speeds = multiplier x the initial speeds: make that
        # our sampled walking speeds (0 for a stationary pedestrian and the robot's row).
        speeds = np.append(self.speeds, np.zeros(int(self.robot_visible)))
        peds.initial_speeds = speeds / peds.max_speed_multiplier
        peds.state = peds.state  # the setter recomputes max_speeds
        self._trim_history()
        merged = {s: dict(v) for s, v in CALIBRATED_FORCES.items()}
        for section, values in (forces or {}).items():
            merged[section] = {**merged.get(section, {}), **values} \
                if isinstance(values, dict) else values
        self._override_forces(merged)

    def _override_forces(self, forces: dict) -> None:
        """Merge ``{section: {key: value}}`` into the library's force parameters."""
        config = self._sim.config.config
        for section, values in forces.items():
            if section not in FORCE_SECTIONS or not isinstance(values, dict):
                raise ValueError(f'forces: {section!r} is not one of {FORCE_SECTIONS} '
                                 'mapped to {parameter: value}')
            for key, value in values.items():
                if key not in config[section]:
                    raise ValueError(f'forces.{section}: unknown parameter {key!r}; it has '
                                     f'{sorted(config[section])}')
                if not isinstance(value, (int, float)) or not np.isfinite(value) or value == 0:
                    # the library's Config reads 0 as "unset" and substitutes its default
                    raise ValueError(f'forces.{section}.{key}: expected a finite non-zero '
                                     f'number, got {value!r}')
                config[section][key] = float(value)
        self._sim.forces = self._sim.make_forces(self._sim.config)

    def _trim_history(self) -> None:
        # PedState appends a copy of the state every step; keep memory flat.
        peds = self._sim.peds
        del peds.ped_states[:-1]
        del peds.group_states[:-1]

    def _move(self, h: float, robot) -> tuple[np.ndarray, np.ndarray]:
        peds = self._sim.peds
        n = len(self._pos)
        s = peds.state  # updated in place by the library
        s[:n, 0:2], s[:n, 2:4], s[:n, 4:6] = self._pos, self._vel, self.goals
        if self.robot_visible:
            p, v = (ABSENT_ROBOT, np.zeros(2)) if robot is None else robot
            s[n, 0:2], s[n, 2:4], s[n, 4:6] = p, v, p + 10.0 * v
        peds.step_width = h
        with np.errstate(all='ignore'):  # 0/0 for pedestrians standing still, handled there
            self._sim.step_once()
        self._trim_history()
        s = peds.state
        return s[:n, 0:2].copy(), s[:n, 2:4].copy()
