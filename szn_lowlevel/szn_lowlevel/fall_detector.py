"""Fall detection and the fallen robot's safe joint command (ROS-free).

A fall is declared when, for ``confirm_time``, the pelvis is lower than
``min_base_height`` above the ground or tilted more than ``max_tilt`` from the vertical,
or when no foot has been in contact for ``no_contact_duration``. The low level only gets
joint states and odometry, so foot contact comes from the kinematics: a foot counts as in
contact while its sole frame is within ``contact_height`` of the ground.

The defaults have margin over normal walking, measured in-process
(``python -m szn_bench.walking.fall_margins``: 40-step runs at -0.3, 0, 0.4, 0.7 and 1.0 m/s,
+-0.26 rad turns at 0.4 m/s, +-0.1 m side steps at 0 and 0.4 m/s, a turn with a side step,
the walk test's 6 N s pushes and the 30 N s lateral and 40 N s forward pushes the robot
still recovers from): the pelvis stayed above 0.873 m walking and 0.866 m through the
pushes, tilted at most 0.084 rad walking and 0.107 rad through the pushes, and the lower
sole never rose above 0.001 m. Pushes that tilted the pelvis past 0.2 rad ended in falls
(18 and 40 N s lateral, 60 N s either way; 18 N s falls 2.2 s later, 24 and 30 N s do not):
the walk test's own criterion (0.5 rad of roll or pitch, or the CoM below 0.6 m) followed
0.04-0.15 s after 0.2 rad and 0.01-0.04 s after 0.4 rad. So ``max_tilt`` 0.4 rad is 3.7
times the largest recovered tilt and declares the fall just before that criterion;
``min_base_height`` catches a robot whose knees give way without tipping (0.27 m below the
lowest walking height); ``contact_height`` is 50 times the highest the lower sole rose, and
``no_contact_duration`` (a robot lifted off the ground) is half a step.
Once declared, a fall is latched: the low level stops walking and only damps the joints
(:func:`damping_targets`) until it is restarted.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from szn_util.parameters import param, validate


@dataclass(frozen=True)
class FallConfig:
    """Thresholds of :class:`FallDetector` (SI units); see the module docstring. Each is a
    live ``lowlevel_controller`` parameter (``fall_`` + the field's name; the ground's is
    ``ground_height``), declared here and checked against its range."""

    min_base_height: float = param(0.60, 'a pelvis lower than this above the ground is a '
                                   'fall [m]', (0.01, 5.0), live=True,
                                   name='fall_min_base_height')
    max_tilt: float = param(0.40, 'a pelvis z axis further than this from the vertical is a '
                            'fall [rad]', (0.01, 3.14), live=True, name='fall_max_tilt')
    contact_height: float = param(0.05, 'a sole within this of the ground counts as in '
                                  'contact [m]', (1e-3, 1.0), live=True,
                                  name='fall_contact_height')
    no_contact_duration: float = param(0.20, 'no foot in contact for this long is a fall [s]',
                                       (1e-3, 60.0), live=True,
                                       name='fall_no_contact_duration')
    confirm_time: float = param(0.01, 'height or tilt beyond its bound for this long is a '
                                'fall [s]', (0.0, 10.0), live=True, name='fall_confirm_time')
    ground_height: float = param(0.0, 'world z of the ground [m]', (-1e3, 1e3), live=True)

    def __post_init__(self) -> None:
        try:
            validate(self)
        except ValueError as exc:
            raise ValueError(f'fall detector: {exc}') from None


def tilt_of(quat) -> float:
    """Angle [rad] between the z axis of a (w, x, y, z) orientation and the world vertical."""
    w, x, y, z = (float(v) for v in quat)
    n2 = w * w + x * x + y * y + z * z
    # R[2, 2] of the rotation matrix, for a unit quaternion scaled by its norm
    cos_tilt = 1.0 - 2.0 * (x * x + y * y) / n2
    return math.acos(max(-1.0, min(1.0, cos_tilt)))


@dataclass(frozen=True)
class Observation:
    """What the detector looks at in one robot state."""

    t: float                  # robot-state time [s]
    base_height: float        # pelvis above the ground [m]
    tilt: float               # pelvis z axis from the vertical [rad]
    foot_heights: tuple       # (left, right) sole frame above the ground [m]


def observe(t: float, base_pos, base_quat, foot_positions, ground_height: float = 0.0
            ) -> Observation:
    """The detector's view of a state: ``foot_positions`` are the sole frames' world
    positions [m] (``RobotModel.foot_pose``), ``base_pos`` / ``base_quat`` the pelvis."""
    return Observation(t=float(t), base_height=float(base_pos[2]) - ground_height,
                       tilt=tilt_of(base_quat),
                       foot_heights=tuple(float(p[2]) - ground_height for p in foot_positions))


class FallDetector:
    """Latches a fall from a stream of :class:`Observation` (one per control tick)."""

    def __init__(self, config: FallConfig | None = None) -> None:
        self.config = config or FallConfig()
        self.fallen = False
        self.reason = ''
        self.fall_time = math.nan
        self.last: Observation | None = None
        self._beyond_since: float | None = None    # height or tilt beyond its bound since
        self._contact_at: float | None = None      # last time a foot was in contact

    def update(self, obs: Observation) -> bool:
        """Take one observation; True once a fall has been declared (latched)."""
        self.last = obs
        if self.fallen:
            return True
        c = self.config
        if self._contact_at is None or min(obs.foot_heights) <= c.contact_height:
            self._contact_at = obs.t          # the first observation counts as contact
        low = obs.base_height < c.min_base_height
        tilted = obs.tilt > c.max_tilt
        if low or tilted:
            if self._beyond_since is None:
                self._beyond_since = obs.t
        else:
            self._beyond_since = None
        reasons = []
        if self._beyond_since is not None and obs.t - self._beyond_since >= c.confirm_time:
            if low:
                reasons.append(f'pelvis {obs.base_height:.2f} m above the ground '
                               f'(< {c.min_base_height:.2f} m)')
            if tilted:
                reasons.append(f'pelvis tilted {obs.tilt:.2f} rad (> {c.max_tilt:.2f} rad)')
        if obs.t - self._contact_at >= c.no_contact_duration:
            reasons.append(f'no foot within {c.contact_height:.2f} m of the ground for '
                           f'{obs.t - self._contact_at:.2f} s')
        if reasons:
            self.fallen, self.fall_time = True, obs.t
            self.reason = 'fall detected: ' + '; '.join(reasons)
        return self.fallen


def damping_targets(position, kd: float):
    """The fallen robot's joint command: no torque, no stiffness, joint damping ``kd``
    [N m s/rad] toward zero velocity (``position``, the measured angles, is only carried
    so that the command is complete). Returns a ``controller.JointTargets``."""
    from szn_lowlevel.controller import JointTargets   # the controller imports MuJoCo

    if not (math.isfinite(kd) and kd >= 0.0):
        raise ValueError(f'damping must be finite and >= 0, not {kd}')
    q = np.asarray(position, float).copy()
    n = q.size
    return JointTargets(effort=np.zeros(n), position=np.nan_to_num(q), velocity=np.zeros(n),
                        kp=np.zeros(n), kd=np.full(n, float(kd)))


__all__ = ['FallConfig', 'FallDetector', 'Observation', 'damping_targets', 'observe',
           'tilt_of']
