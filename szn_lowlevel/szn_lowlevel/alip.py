"""ALIP foot placement (Gong and Grizzle 2022), as small pure functions.

State about the stance contact point, per horizontal axis of the heading frame: the CoM
offset from the contact ``x_c`` [m] and the angular momentum about the contact ``L``
[kg m^2/s], signed so that ``L = m H v`` for a point mass at height H moving at v (the
sagittal L is L_y; the lateral one is -L_x). With l = sqrt(g / H):

    x_c(t + tau) = cosh(l tau) x_c + sinh(l tau) / (m H l) L
    L(t + tau)   = m H l sinh(l tau) x_c + cosh(l tau) L
"""
from __future__ import annotations

import math

import numpy as np

from szn_util.stance import LEFT

GRAVITY = 9.81   # [m/s^2]


def lam(com_height: float) -> float:
    """l = sqrt(g / H) [1/s]."""
    return math.sqrt(GRAVITY / com_height)


def predict(x_c, L, tau: float, mass: float, com_height: float):
    """ALIP state after ``tau`` [s] of stance (works on scalars or arrays)."""
    lt = lam(com_height) * tau
    mhl = mass * com_height * lam(com_height)
    return (math.cosh(lt) * x_c + math.sinh(lt) / mhl * L,
            mhl * math.sinh(lt) * x_c + math.cosh(lt) * L)


def placement(L_touchdown, L_desired, step_duration: float, mass: float, com_height: float):
    """CoM offset from the new stance foot at touchdown that makes L = ``L_desired`` one
    full step later, given the momentum ``L_touchdown`` at the touchdown (L is continuous
    across an impact about the new contact in the ALIP approximation). The swing foot
    goes to CoM - offset."""
    lT = lam(com_height) * step_duration
    mhl = mass * com_height * lam(com_height)
    return (L_desired - math.cosh(lT) * L_touchdown) / (mhl * math.sinh(lT))


def lateral_momentum(step_width: float, step_duration: float, mass: float,
                     com_height: float, stance: int) -> float:
    """Lateral L at the end of a periodic step of foot spacing ``step_width`` [m]:
    +-(1/2) m H W l tanh(l T / 2); negative at the end of a left stance (``stance``
    LEFT, :mod:`szn_util.stance`: the CoM then moves toward the right foot)."""
    lm = lam(com_height)
    mag = 0.5 * mass * com_height * step_width * lm * math.tanh(0.5 * lm * step_duration)
    return -mag if stance == LEFT else mag


def sway_velocity(step_width: float, step_duration: float, com_height: float,
                  stance: int) -> float:
    """Lateral CoM velocity [m/s] (to the left) at the end of a periodic step of foot
    spacing ``step_width``: the momentum of :func:`lateral_momentum` over m H."""
    return lateral_momentum(step_width, step_duration, 1.0, com_height, stance) / com_height


def step_gain(step_duration: float, com_height: float) -> float:
    """k = tanh(l T / 2) / l [s]: one LIP step moves the CoM k (v_q + v_{q+1}) along an
    axis whose touchdown velocities are v_q and v_{q+1} (``szn_planner.lip``)."""
    lm = lam(com_height)
    return math.tanh(0.5 * lm * step_duration) / lm


def foot_offset(v: float, v_next: float, step_duration: float, com_height: float) -> float:
    """Stance-foot offset from the CoM at touchdown [m] (along the axis of v) that takes
    the touchdown velocity v to v_next one step later (the LIP's u_f)."""
    lT = lam(com_height) * step_duration
    return (math.cosh(lT) * v - v_next) / (lam(com_height) * math.sinh(lT))


def turned_start(lateral: float, sagittal: float, heading_change: float) -> float:
    """The lateral velocity [m/s] at the start of a step in that step's frame, from the
    touchdown velocities ``lateral`` and ``sagittal`` measured in the frame of the step
    that ended there, which the heading then turned by ``heading_change`` [rad]: in a turn
    the forward velocity has a component across the new heading, - v sin dtheta (0.18 m/s
    at 0.7 m/s and 0.26 rad)."""
    return lateral * math.cos(heading_change) - sagittal * math.sin(heading_change)


def drift_spacing(vl_prev: float, vl: float, vl_next: float, step_duration: float,
                  com_height: float, vl_landing: float | None = None) -> float:
    """How far [m] (to the left) a lateral drift moves the foot that lands at the end of a
    step beyond the periodic sway's spacing, when the touchdown velocities beyond the sway
    are ``vl_prev`` (start of the step), ``vl`` (its end) and ``vl_next`` (the end of the
    step the landing foot supports). The LIP is linear, so the drift superposes on the
    sway: the CoM moves k (vl_prev + vl) across during the step, and the landing foot's
    offset from the CoM differs from the stance foot's by the change of :func:`foot_offset`.
    A steady drift vl gives 2 k vl: the spacing alternates W + 2 k vl and W - 2 k vl.

    In a turn the start velocities are the turned ones (:func:`turned_start`):
    ``vl_prev`` the step's own, ``vl_landing`` (default ``vl``) the one the landing foot's
    step starts with. A steady turn at speed is then a drift by itself: the forward
    velocity's component across each new heading moves every foot outward by the same
    amount, so the spacing alternates (+-0.032 m at 0.7 m/s and 0.26 rad per step)."""
    k = step_gain(step_duration, com_height)
    landing = vl if vl_landing is None else vl_landing
    return (k * (vl_prev + vl) + foot_offset(landing, vl_next, step_duration, com_height)
            - foot_offset(vl_prev, vl, step_duration, com_height))


def heading_frame(theta: float) -> np.ndarray:
    """2x2 rotation whose columns are the heading (sagittal) and its left (lateral) axes."""
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])


def contact_momentum(L_com, com, com_vel, contact, mass: float):
    """Angular momentum about ``contact`` [kg m^2/s] from the one about the CoM."""
    return np.asarray(L_com) + mass * np.cross(np.asarray(com) - contact, com_vel)


def to_heading(theta: float, offset_xy, L_xyz):
    """(x_c, L) in the heading frame: arrays (sagittal, lateral) each, L signed as m H v."""
    R = heading_frame(theta)
    x_h = R.T @ np.asarray(offset_xy)[:2]
    L_h = R.T @ np.asarray(L_xyz)[:2]          # (L along heading, L along left)
    return x_h, np.array([L_h[1], -L_h[0]])
