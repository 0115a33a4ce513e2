"""Step-to-step LIP model of the robot (paper Sec. V-A and appendix A), ROS-free.

State at the q-th foot-contact switch: x_q = (x, y, v, theta): CoM position in the world
[m], sagittal CoM velocity in the heading frame at the switch [m/s], heading [rad].
Control for step q: u_q = (u_f, u_dtheta): sagittal stance-foot position relative to the
CoM [m] and heading change [rad]. With omega = sqrt(g / H) and step duration T:

    dx      = v sinh(omega T) / omega + (1 - cosh(omega T)) u_f
    x_{q+1} = x + dx cos(theta),  y_{q+1} = y + dx sin(theta)
    v_{q+1} = cosh(omega T) v - omega sinh(omega T) u_f
    theta_{q+1} = theta + u_dtheta

Works on floats / numpy arrays and on CasADi symbols (pass ``casadi`` as ``math``).
``v_{q+1}`` is what ``szn_msgs/StepCommand.sagittal_velocity`` carries.
"""
from __future__ import annotations

import math as _math
from dataclasses import dataclass

GRAVITY = 9.81   # [m/s^2]


@dataclass(frozen=True)
class LipParams:
    """LIP constants and the kinematic bounds of the paper's parameter table."""

    com_height: float = 0.95            # H [m]; set to the simulated robot's CoM height
    step_duration: float = 0.4          # T [s]
    v_bounds: tuple[float, float] = (-0.1, 1.0)          # v_loc [m/s]
    dx_bounds: tuple[float, float] = (-0.2, 0.2)         # Delta x_loc [m] (paper table)
    foot_bounds: tuple[float, float] = (-0.1, 0.4)       # u_f [m]
    heading_change_bound: float = _math.radians(15.0)    # |u_dtheta| [rad]
    # |v_{q+1} - v_q| [m/s]: not in the paper's table (inf); a low level walk-tested only
    # within some speed change per step sets it (szn_mpc.yaml: our MuJoCo robot's 0.2)
    velocity_change_bound: float = _math.inf

    @property
    def omega(self) -> float:
        """sqrt(g / H) [1/s]."""
        return _math.sqrt(GRAVITY / self.com_height)


def delta_x(p: LipParams, v, u_f):
    """Sagittal CoM displacement over one step in the heading frame [m]."""
    wT = p.omega * p.step_duration
    return v * _math.sinh(wT) / p.omega + (1.0 - _math.cosh(wT)) * u_f


def next_velocity(p: LipParams, v, u_f):
    """Sagittal CoM velocity at the next contact switch, v_{q+1} [m/s]."""
    wT = p.omega * p.step_duration
    return _math.cosh(wT) * v - p.omega * _math.sinh(wT) * u_f


def foot_for_velocity(p: LipParams, v, v_next):
    """The u_f that takes v to v_next in one step (inverse of next_velocity) [m]."""
    wT = p.omega * p.step_duration
    return (_math.cosh(wT) * v - v_next) / (p.omega * _math.sinh(wT))


def step(p: LipParams, state, control, math=_math):
    """x_{q+1} = Phi(x_q, u_q) for state (x, y, v, theta) and control (u_f, u_dtheta)."""
    x, y, v, theta = state
    u_f, u_dtheta = control
    dx = delta_x(p, v, u_f)
    return (x + dx * math.cos(theta), y + dx * math.sin(theta), next_velocity(p, v, u_f),
            theta + u_dtheta)


def personal_space_generators(theta: float, a: float = 0.3, b: float = 0.2, math=_math):
    """Personal-space generators (paper Sec. VII-A): a [m] along the heading, b [m] across.

    Returned as rows [[g0_x, g1_x], [g0_y, g1_y]] (columns are generators). The paper
    writes diag(a, b) R(theta), whose set does not turn with the heading (at theta = 90 deg
    it is the same world-axis a x b box as at 0); we use R(theta) diag(a, b), the set its
    text describes: a along the walking direction, b sideways.
    """
    c, s = math.cos(theta), math.sin(theta)
    return [[a * c, -b * s], [a * s, b * c]]
