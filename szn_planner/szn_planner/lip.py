"""Step-to-step LIP model of the robot (paper Sec. V-A and appendix A), ROS-free.

State at the q-th foot-contact switch: x_q = (x, y, v, theta, vl): CoM position [m],
sagittal CoM velocity in the heading frame [m/s], heading [rad], and the lateral CoM
velocity to the left of the heading beyond the periodic sway of the gait [m/s].
Control for step q: u_q = (u_f, u_dtheta, u_l): the stance foot's position relative to
the CoM along the heading [m], the heading change [rad], and the lateral offset of the
foot beyond the periodic sway [m]. Both horizontal axes obey the same LIP map; with
omega = sqrt(g / H), step duration T, ch = cosh(omega T), sh = sinh(omega T):

    dx = v sh / omega + (1 - ch) u_f          dy = vl sh / omega + (1 - ch) u_l
    v_{q+1} = ch v - omega sh u_f             vl_{q+1} = ch vl - omega sh u_l
    (x, y)_{q+1} = (x, y)_q + R(theta_q) (dx, dy),   theta_{q+1} = theta_q + u_dtheta

so dx = k (v_q + v_{q+1}) and dy = k (vl_q + vl_{q+1}) with k = tanh(omega T / 2) / omega.
The paper's model has no lateral term: with ``lateral_velocity_bound`` 0 (the paper's
profile) vl stays 0 and the map is the paper's. ``v_{q+1}`` and ``vl_{q+1}`` are what
``szn_msgs/StepCommand.sagittal_velocity`` and ``lateral_velocity`` carry.

Everything here works on floats / numpy arrays; :func:`step` also on CasADi symbols.
"""
from __future__ import annotations

import math as _math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from szn_description.robot_envelope import change_window, RobotEnvelope
from szn_util.stance import LEFT

GRAVITY = 9.81   # [m/s^2]
NX, NU = 5, 3    # state (x, y, v, theta, vl), control (u_f, u_dtheta, u_l)


@dataclass(frozen=True)
class LipParams:
    """LIP constants and the kinematic bounds the planner keeps (SI units).

    The defaults are the paper's table (no side steps); :meth:`from_envelope` takes the
    bounds a robot was walk-tested within (:mod:`szn_description.robot_envelope`)."""

    com_height: float = 0.95            # H [m]; set to the simulated robot's CoM height
    step_duration: float = 0.4          # T [s]
    v_bounds: tuple[float, float] = (-0.1, 1.0)          # v_loc [m/s]
    dx_bounds: tuple[float, float] = (-0.2, 0.2)         # Delta x_loc [m] (paper table)
    foot_bounds: tuple[float, float] = (-0.1, 0.4)       # u_f [m]
    heading_change_bound: float = _math.radians(15.0)    # |u_dtheta| [rad]
    # |u_dtheta_{q+1} - u_dtheta_q| [rad] (RobotEnvelope.heading_change_change; inf: none,
    # else at least heading_change_bound, so that a straight stop may follow any turn)
    turn_change_bound: float = _math.inf
    # |v_{q+1} - v_q| [m/s]: not in the paper's table (inf); a low level walk-tested only
    # within some speed change per step sets it
    velocity_change_bound: float = _math.inf
    lateral_velocity_bound: float = 0.0                  # |vl| [m/s]; 0: no side steps
    lateral_step_bound: float = 0.0                      # |dy| per step [m]
    lateral_velocity_change_bound: float = _math.inf     # |vl_{q+1} - vl_q| [m/s]
    # how far |vl| may fall toward 0 in a step [m/s] (RobotEnvelope.lateral_stop_change;
    # at most to 0, never less than the change bound: :attr:`lateral_stop_bound`)
    lateral_stop_change_bound: float = 0.0
    # slow walking side-steps wider (RobotEnvelope.lateral_bounds): |vl_{q+1}| <= the slow
    # bound at |v_{q+1}| <= lateral_slow_speed, falling linearly to lateral_velocity_bound
    # at the top speed (0: the box of the bounds above)
    lateral_slow_speed: float = 0.0                      # [m/s]
    lateral_slow_velocity_bound: float = 0.0             # |vl| [m/s]
    lateral_slow_step_bound: float = 0.0                 # |dy| [m]
    # the robot envelope these bounds were taken from (:meth:`from_envelope`): the one
    # whose clamp the low level's guard applies, and so the one :meth:`hold_command`
    # applies (None: an envelope of these very bounds)
    envelope: RobotEnvelope | None = field(default=None, compare=False, repr=False)

    def __post_init__(self) -> None:
        for name in ('com_height', 'step_duration'):
            if not (_math.isfinite(getattr(self, name)) and getattr(self, name) > 0):
                raise ValueError(f'LipParams.{name} must be finite and > 0')
        for name in ('v_bounds', 'dx_bounds', 'foot_bounds'):
            lo, hi = getattr(self, name)
            if not (_math.isfinite(lo) and _math.isfinite(hi) and lo <= hi):
                raise ValueError(f'LipParams.{name} must be a finite (low, high) pair')
        if self.turn_change_bound < self.heading_change_bound:
            raise ValueError('LipParams.turn_change_bound must be at least '
                             'heading_change_bound (the braking branch walks straight after '
                             f'any turn), not {self.turn_change_bound}')
        for name in ('heading_change_bound', 'velocity_change_bound',
                     'lateral_velocity_bound', 'lateral_step_bound',
                     'lateral_velocity_change_bound', 'lateral_stop_change_bound',
                     'lateral_slow_speed', 'lateral_slow_velocity_bound',
                     'lateral_slow_step_bound'):
            value = getattr(self, name)
            if _math.isnan(value) or value < 0:
                raise ValueError(f'LipParams.{name} must be >= 0, not {value}')

    @classmethod
    def from_envelope(cls, envelope) -> 'LipParams':
        """The bounds of a :class:`szn_description.robot_envelope.RobotEnvelope`."""
        return cls(com_height=envelope.com_height, step_duration=envelope.step_duration,
                   v_bounds=tuple(envelope.sagittal_velocity),
                   dx_bounds=tuple(envelope.sagittal_step),
                   foot_bounds=tuple(envelope.sagittal_foot),
                   heading_change_bound=envelope.heading_change,
                   turn_change_bound=envelope.heading_change_change,
                   velocity_change_bound=envelope.velocity_change,
                   lateral_velocity_bound=envelope.lateral_velocity,
                   lateral_step_bound=envelope.lateral_step,
                   lateral_velocity_change_bound=envelope.lateral_velocity_change,
                   lateral_stop_change_bound=envelope.lateral_stop_change,
                   lateral_slow_speed=envelope.lateral_slow_speed,
                   lateral_slow_velocity_bound=envelope.lateral_slow_velocity,
                   lateral_slow_step_bound=envelope.lateral_slow_step,
                   envelope=envelope)

    @cached_property
    def robot_envelope(self) -> RobotEnvelope:
        """The envelope the low level holds this planner's commands to: the one these
        bounds came from, else one of these bounds."""
        if self.envelope is not None:
            return self.envelope
        return RobotEnvelope(
            name='lip', step_duration=self.step_duration, com_height=self.com_height,
            sagittal_velocity=self.v_bounds, sagittal_step=self.dx_bounds,
            sagittal_foot=self.foot_bounds, velocity_change=self.velocity_change_bound,
            heading_change=self.heading_change_bound,
            heading_change_change=self.turn_change_bound,
            lateral_velocity=self.lateral_velocity_bound if self.lateral else 0.0,
            lateral_step=self.lateral_step_bound if self.lateral else 0.0,
            lateral_velocity_change=self.lateral_velocity_change_bound,
            lateral_stop_change=self.lateral_stop_change_bound,
            lateral_slow_speed=self.lateral_slow_speed,
            lateral_slow_velocity=self.lateral_slow_velocity_bound if self.lateral else 0.0,
            lateral_slow_step=self.lateral_slow_step_bound if self.lateral else 0.0)

    def hold_command(self, sagittal_velocity: float, heading_change: float,
                     lateral_velocity: float, last_sagittal: float | None,
                     last_lateral: float | None, last_heading: float | None = None
                     ) -> tuple[tuple[float, float, float], list[str]]:
        """A step command held to the robot envelope exactly as the low level's guard
        holds it (:meth:`RobotEnvelope.clamp`, the same function, bounds and reference:
        the command latched for the step before): ((v, dtheta, vl), what was clamped)."""
        return self.robot_envelope.clamp(sagittal_velocity, heading_change, lateral_velocity,
                                         last_sagittal=last_sagittal,
                                         last_lateral=last_lateral, last_heading=last_heading)

    # cached: the LIP map runs thousands of times a solve on plain floats
    @cached_property
    def omega(self) -> float:
        """sqrt(g / H) [1/s]."""
        return _math.sqrt(GRAVITY / self.com_height)

    @cached_property
    def cosh_wt(self) -> float:
        """cosh(omega T) [-]."""
        return _math.cosh(self.omega * self.step_duration)

    @cached_property
    def sinh_wt(self) -> float:
        """sinh(omega T) [-]."""
        return _math.sinh(self.omega * self.step_duration)

    @cached_property
    def lateral_stop_bound(self) -> float:
        """How far |vl| may fall toward rest in one step [m/s] (never less than the change
        bound; :func:`szn_description.robot_envelope.change_window`)."""
        return max(self.lateral_stop_change_bound, self.lateral_velocity_change_bound)

    @property
    def turns_bounded(self) -> bool:
        """Whether the heading change's change per step binds (below a full reversal)."""
        return self.turn_change_bound < 2.0 * self.heading_change_bound

    def turn_range(self, last, xp=None):
        """(lo, hi) of a step's heading change after one of ``last`` [rad] (None: the
        previous step's is not known, only the bound applies). On floats, or on arrays
        with ``xp`` = numpy."""
        b = self.heading_change_bound
        if last is None or not self.turns_bounded:
            return -b, b
        mx, mn = (max, min) if xp is None else (xp.maximum, xp.minimum)
        d = self.turn_change_bound
        return mx(-b, last - d), mn(b, last + d)

    @property
    def lateral(self) -> bool:
        """Whether the robot may side-step (both lateral bounds > 0)."""
        return (max(self.lateral_velocity_bound, self.lateral_slow_velocity_bound) > 0
                and max(self.lateral_step_bound, self.lateral_slow_step_bound) > 0)

    @property
    def top_speed(self) -> float:
        """max |v| of the speed bounds [m/s]."""
        return max(abs(self.v_bounds[0]), abs(self.v_bounds[1]))

    @cached_property
    def lateral_slope(self) -> float:
        """How fast the |vl| bound falls with |v| above ``lateral_slow_speed`` [-] (0: a
        box). The robot envelope's top speed, not a tightened ``v_bounds``', sets it."""
        return self.robot_envelope.lateral_slope if self.lateral else 0.0

    @property
    def lateral_peak_bounds(self) -> tuple[float, float]:
        """(|vl|, |dy|) bounds at the slowest speed: the widest side step [m/s, m]."""
        if not self.lateral:
            return 0.0, 0.0
        return (max(self.lateral_velocity_bound, self.lateral_slow_velocity_bound),
                max(self.lateral_step_bound, self.lateral_slow_step_bound))

    def lateral_velocity_limit(self, v, xp=None):
        """|vl_{q+1}| bound [m/s] for a step ending at sagittal velocity ``v`` (floats, or
        arrays with ``xp`` = numpy): :meth:`RobotEnvelope.lateral_bounds`, written as the
        min of the peak and the line through the box's bound at the top speed."""
        peak = self.lateral_peak_bounds[0]
        slope = self.lateral_slope
        if slope == 0.0:
            return peak if xp is None else xp.full_like(xp.asarray(v, float), peak)
        top = self.robot_envelope.top_speed
        speed = abs(v) if xp is None else xp.abs(v)
        line = self.lateral_velocity_bound + slope * (top - speed)
        return min(peak, line) if xp is None else xp.minimum(peak, line)

    @property
    def step_gain(self) -> float:
        """k of dx = k (v_q + v_{q+1}): tanh(omega T / 2) / omega [s]."""
        return _math.tanh(0.5 * self.omega * self.step_duration) / self.omega

    @property
    def max_step_length(self) -> float:
        """The farthest the CoM can move in one step under the bounds [m]."""
        return _math.hypot(max(abs(b) for b in self.dx_bounds), self.lateral_peak_bounds[1])


def delta_x(p: LipParams, v, u_f):
    """CoM displacement over one step along one axis of the heading frame [m]."""
    return v * p.sinh_wt / p.omega + (1.0 - p.cosh_wt) * u_f


def next_velocity(p: LipParams, v, u_f):
    """CoM velocity along the same axis at the next contact switch [m/s]."""
    return p.cosh_wt * v - p.omega * p.sinh_wt * u_f


def foot_for_velocity(p: LipParams, v, v_next):
    """The foot offset that takes v to v_next in one step (inverse of next_velocity) [m]."""
    return (p.cosh_wt * v - v_next) / (p.omega * p.sinh_wt)


def step(p: LipParams, state, control, math=_math):
    """x_{q+1} = Phi(x_q, u_q) for state (x, y, v, theta, vl) and control
    (u_f, u_dtheta, u_l)."""
    x, y, v, theta, vl = state
    u_f, u_dtheta, u_l = control
    dx, dy = delta_x(p, v, u_f), delta_x(p, vl, u_l)
    c, s = math.cos(theta), math.sin(theta)
    return (x + dx * c - dy * s, y + dx * s + dy * c, next_velocity(p, v, u_f),
            theta + u_dtheta, next_velocity(p, vl, u_l))


def rollout(p: LipParams, x0, controls) -> np.ndarray:
    """States (N+1, 5) from x0 under controls (N, 3) with the exact LIP map."""
    controls = np.asarray(controls, dtype=np.float64)
    states = np.empty((len(controls) + 1, NX))
    states[0] = x0
    for q, u in enumerate(controls):
        states[q + 1] = step(p, states[q], u)
    return states


def wrap(angle):
    """Angle to (-pi, pi]."""
    return (angle + np.pi) % (2 * np.pi) - np.pi


@dataclass(frozen=True)
class FirstStepWindow:
    """Where the velocities at the end of the first planned step may lie because of the
    command the low level executes before it: its guard holds each command's speed and
    lateral-velocity change against the command latched for the step before
    (:meth:`szn_description.robot_envelope.RobotEnvelope.clamp`), not against the
    velocities the robot reached. A plan whose first step ends inside this window (and
    inside the bounds from the state it starts at) is a command the guard passes as it
    is. [m/s]"""

    sagittal: tuple[float, float]
    lateral: tuple[float, float]
    latched: tuple[float, float]        # the latched command's (v, vl)
    heading: float | None = None        # ... and its heading change [rad] (None: unknown)

    @classmethod
    def after(cls, p: 'LipParams', sagittal_velocity: float,
              lateral_velocity: float, heading_change: float | None = None
              ) -> 'FirstStepWindow':
        """The window after a latched command of these velocities [m/s] and heading
        change [rad]."""
        dv = p.velocity_change_bound
        return cls((sagittal_velocity - dv, sagittal_velocity + dv),
                   change_window(lateral_velocity, p.lateral_velocity_change_bound,
                                 p.lateral_stop_bound),
                   (sagittal_velocity, lateral_velocity), heading_change)


def next_velocity_range(v, v_bounds, dv: float, window: tuple[float, float] | None,
                        xp=None, stop: float | None = None):
    """(lo, hi) of one axis' velocity at the end of a step that starts at ``v``: inside
    ``v_bounds``, within ``dv`` of v (toward 0 by up to ``stop`` when given:
    :func:`szn_description.robot_envelope.change_window`) and inside ``window`` when given.
    Where the window and v's range are apart (a robot lagging its command by more than two
    changes) it is the window's end nearest v's range: the low level's guard would hold
    the command there."""
    mx, mn = (max, min) if xp is None else (xp.maximum, xp.minimum)
    c_lo, c_hi = change_window(v, dv, stop, xp)
    v_lo, v_hi = mx(v_bounds[0], c_lo), mn(v_bounds[1], c_hi)
    if window is None:
        return v_lo, v_hi
    w_lo, w_hi = mx(window[0], v_bounds[0]), mn(window[1], v_bounds[1])
    if xp is None:
        if max(v_lo, w_lo) <= min(v_hi, w_hi):
            return max(v_lo, w_lo), min(v_hi, w_hi)
        end = w_hi if w_hi < v_lo else w_lo
        return end, end
    apart = xp.maximum(v_lo, w_lo) > xp.minimum(v_hi, w_hi)
    end = xp.where(w_hi < v_lo, w_hi, w_lo)
    return (xp.where(apart, end, xp.maximum(v_lo, w_lo)),
            xp.where(apart, end, xp.minimum(v_hi, w_hi)))


def _axis_range(p: LipParams, v, v_bounds, dv: float, d_bounds, foot_bounds, xp=None,
                window: tuple[float, float] | None = None, stop: float | None = None):
    """The foot offsets of one axis that keep the step, the next velocity and its change
    inside their bounds, given the velocity v the step starts with (lo <= hi, or the
    nearest single value when the bounds cannot all hold), the next velocity also inside
    ``window`` when given (a :class:`FirstStepWindow` axis); ``stop``: the change toward
    rest when it may be larger (:func:`next_velocity_range`). On floats, or on arrays with
    ``xp`` = numpy."""
    mx, mn = (max, min) if xp is None else (xp.maximum, xp.minimum)
    b = 1.0 - p.cosh_wt                                         # d(dx)/d(u) < 0
    a = delta_x(p, v, 0.0)
    v_lo, v_hi = next_velocity_range(v, v_bounds, dv, window, xp, stop)
    lo = mx(mx(foot_bounds[0], (d_bounds[1] - a) / b), foot_for_velocity(p, v, v_hi))
    hi = mn(mn(foot_bounds[1], (d_bounds[0] - a) / b), foot_for_velocity(p, v, v_lo))
    return lo, mx(lo, hi)


def _lateral_range(p: LipParams, vl, v_next, xp=None,
                   window: FirstStepWindow | None = None):
    """The lateral foot offsets (lo, hi) for a step starting at vl and ending at the
    sagittal velocity ``v_next`` (its |vl| bound, :meth:`LipParams.lateral_velocity_limit`).
    Without side steps vl goes to 0."""
    if not p.lateral:
        u0 = foot_for_velocity(p, vl, 0.0)       # no side steps: vl goes to 0
        return u0, u0
    vb, db = p.lateral_velocity_limit(v_next, xp), p.lateral_peak_bounds[1]
    return _axis_range(p, vl, (-vb, vb), p.lateral_velocity_change_bound, (-db, db),
                       (-_math.inf, _math.inf), xp,
                       window.lateral if window is not None else None, p.lateral_stop_bound)


def axis_range(p: LipParams, v, lateral: bool, xp=None):
    """(lo, hi) of u_f (``lateral`` False) or u_l for a step starting at velocity v on
    that axis, each axis on its own. The lateral range takes the |vl| bound of a robot at
    rest, the widest: the braking branch, its caller, only ever lowers |vl|, so of the
    lateral bounds only the change per step and the step's offset bind there."""
    if not lateral:
        return _axis_range(p, v, p.v_bounds, p.velocity_change_bound, p.dx_bounds,
                           p.foot_bounds, xp)
    return _lateral_range(p, v, 0.0, xp)


def control_ranges(p: LipParams, v, vl=0.0, xp=None, window: FirstStepWindow | None = None):
    """((u_f lo, hi), (u_l lo, hi)) inside the bounds for a step starting at (v, vl)
    (floats, or arrays with ``xp`` = numpy), ending inside ``window`` when given (the
    first step after a latched command). The lateral range holds for every u_f of the
    sagittal one (its |vl| bound at the fastest v_{q+1} they reach); :func:`clip_step`
    takes it at the v_{q+1} of the chosen u_f."""
    sag = _axis_range(p, v, p.v_bounds, p.velocity_change_bound, p.dx_bounds, p.foot_bounds,
                      xp, window.sagittal if window is not None else None)
    if p.lateral_slope == 0.0:
        fastest = 0.0
    else:
        ends = (next_velocity(p, v, sag[0]), next_velocity(p, v, sag[1]))
        fastest = (max(abs(ends[0]), abs(ends[1])) if xp is None
                   else xp.maximum(xp.abs(ends[0]), xp.abs(ends[1])))
    return sag, _lateral_range(p, vl, fastest, xp, window)


def clip_step(p: LipParams, control, v: float, vl: float = 0.0,
              window: FirstStepWindow | None = None, last_turn: float | None = None
              ) -> np.ndarray:
    """One control (u_f, u_dtheta, u_l) inside the bounds, given the velocities it meets
    (and ending inside ``window`` when given) and the heading change of the step before
    (``last_turn``; default: the window's latched one)."""
    f_lo, f_hi = _axis_range(p, v, p.v_bounds, p.velocity_change_bound, p.dx_bounds,
                             p.foot_bounds, None,
                             window.sagittal if window is not None else None)
    # plain floats: np.clip on scalars costs ~5 us a call, and this runs per candidate step
    u_f = min(max(float(control[0]), f_lo), f_hi)
    l_lo, l_hi = _lateral_range(p, vl, next_velocity(p, v, u_f), None, window)
    u_l = float(control[2]) if len(control) > 2 else 0.0
    if last_turn is None and window is not None:
        last_turn = window.heading
    t_lo, t_hi = p.turn_range(last_turn)
    return np.array([u_f, min(max(float(control[1]), t_lo), t_hi),
                     min(max(u_l, l_lo), l_hi)])


def feasible_controls(p: LipParams, U, v0: float, vl0: float = 0.0,
                      window: FirstStepWindow | None = None) -> np.ndarray:
    """Controls clipped step by step into the bounds, given the velocities they meet
    (the first step's end inside ``window`` when given)."""
    U = np.array(U, dtype=np.float64)
    v, vl = v0, vl0
    for q in range(len(U)):
        U[q] = clip_step(p, U[q], v, vl, window if q == 0 else None,
                         float(U[q - 1, 1]) if q > 0 else None)
        v, vl = next_velocity(p, v, U[q, 0]), next_velocity(p, vl, U[q, 2])
    return U


def feasible_rollouts(p: LipParams, x0, U, window: FirstStepWindow | None = None
                      ) -> tuple[np.ndarray, np.ndarray]:
    """:func:`feasible_controls` and :func:`rollout` for a batch of plans from one state:
    controls (C, N, 3) -> (clipped controls, states (C, N+1, 5)), vectorised over C. A
    NaN u_f or u_l asks for that axis' velocity to go to 0 (a stop step on it)."""
    U = np.array(U, dtype=np.float64)
    C, N = U.shape[:2]
    X = np.empty((C, N + 1, NX))
    X[:, 0] = x0
    for q in range(N):
        v, vl = X[:, q, 2], X[:, q, 4]
        first = window if q == 0 else None
        f_lo, f_hi = _axis_range(p, v, p.v_bounds, p.velocity_change_bound, p.dx_bounds,
                                 p.foot_bounds, np,
                                 first.sagittal if first is not None else None)
        for j, vel in ((0, v), (2, vl)):
            stop = np.isnan(U[:, q, j])
            U[stop, q, j] = foot_for_velocity(p, vel[stop], 0.0)
        U[:, q, 0] = np.minimum(np.maximum(U[:, q, 0], f_lo), f_hi)
        # the side step's range at the speed the sagittal control ends the step with
        l_lo, l_hi = _lateral_range(p, vl, next_velocity(p, v, U[:, q, 0]), np, first)
        last = U[:, q - 1, 1] if q > 0 else (window.heading if window is not None else None)
        t_lo, t_hi = p.turn_range(last, np)
        U[:, q, 1] = np.minimum(np.maximum(U[:, q, 1], t_lo), t_hi)
        U[:, q, 2] = np.minimum(np.maximum(U[:, q, 2], l_lo), l_hi)
        X[:, q + 1] = np.stack(step(p, X[:, q].T, U[:, q].T, math=np), 1)
    return U, X


def stop_controls(p: LipParams, v: float, vl: float, horizon: int,
                  window: FirstStepWindow | None = None) -> np.ndarray:
    """Steps that bring v and vl toward 0 as fast as the bounds allow (the first one's
    end inside ``window`` when given), no turning."""
    v = v if _math.isfinite(v) else 0.0
    vl = vl if _math.isfinite(vl) else 0.0
    U = np.zeros((horizon, NU))
    for q in range(horizon):
        U[q] = clip_step(p, (foot_for_velocity(p, v, 0.0), 0.0, foot_for_velocity(p, vl, 0.0)),
                         v, vl, window if q == 0 else None)
        v, vl = next_velocity(p, v, U[q, 0]), next_velocity(p, vl, U[q, 2])
    return U


def toward_goal_controls(p: LipParams, x0, goal, horizon: int, v_desired: float = 0.5,
                         accel: float = 0.2) -> np.ndarray:
    """Turn toward the goal as fast as allowed, speed up toward ``v_desired`` and let any
    side step die out: the SQP's first guess and the benchmark's blind walker."""
    U = np.zeros((horizon, NU))
    state = np.asarray(x0, dtype=np.float64)
    for q in range(horizon):
        x, y, v, theta, vl = state
        bearing = _math.atan2(goal[1] - y, goal[0] - x)
        U[q] = clip_step(p, (foot_for_velocity(p, v, min(v + accel, v_desired)),
                             wrap(bearing - theta), foot_for_velocity(p, vl, 0.0)), v, vl,
                         last_turn=float(U[q - 1, 1]) if q > 0 else None)
        state = np.array(step(p, state, U[q]))
    return U


def kinematic_violation(p: LipParams, states, controls,
                        window: FirstStepWindow | None = None) -> float:
    """Largest violation of the bounds by a plan (0 when inside) [m, m/s, rad]; with
    ``window``, the first step's end outside it counts too (where the window and the
    state's range are apart, the window's nearest end is the one feasible value, and the
    state's change bound is not counted for that step)."""
    states, controls = np.asarray(states), np.asarray(controls)
    v, vl = states[:, 2], states[:, 4]
    u_f, u_dth = controls[:, 0], controls[:, 1]
    dx = delta_x(p, v[:-1], u_f)
    dy = delta_x(p, vl[:-1], controls[:, 2])
    vb = p.lateral_velocity_limit(v[1:], np) if p.lateral else 0.0
    db = p.lateral_peak_bounds[1]
    dv = np.abs(np.diff(v)) - p.velocity_change_bound
    c_lo, c_hi = change_window(vl[:-1], p.lateral_velocity_change_bound,
                               p.lateral_stop_bound, np)
    dvl = np.maximum(c_lo - vl[1:], vl[1:] - c_hi)
    viol = [p.v_bounds[0] - v[1:], v[1:] - p.v_bounds[1],
            p.foot_bounds[0] - u_f, u_f - p.foot_bounds[1],
            np.abs(u_dth) - p.heading_change_bound,
            p.dx_bounds[0] - dx, dx - p.dx_bounds[1],
            np.abs(vl[1:]) - vb, np.abs(dy) - db]
    if window is not None and len(controls):
        # the first step's change is bounded by the window as well as by the state (and
        # by the window alone where they are apart): its change rows are replaced
        lo, hi = next_velocity_range(v[0], p.v_bounds, p.velocity_change_bound,
                                     window.sagittal)
        dv = np.r_[lo - v[1], v[1] - hi, dv[1:]]
        if p.lateral:
            vb1 = p.lateral_velocity_limit(v[1])
            lo, hi = next_velocity_range(vl[0], (-vb1, vb1),
                                         p.lateral_velocity_change_bound, window.lateral,
                                         stop=p.lateral_stop_bound)
            dvl = np.r_[lo - vl[1], vl[1] - hi, dvl[1:]]
    if p.turns_bounded and len(controls):
        turns = np.abs(np.diff(u_dth))
        if window is not None and window.heading is not None:
            turns = np.r_[abs(u_dth[0] - window.heading), turns]
        viol.append(turns - p.turn_change_bound)
    viol += [dv, dvl]
    return float(max(0.0, max(np.max(x, initial=0.0) for x in viol)))


def foot_positions(states, controls, step_width: float, first_stance: int) -> np.ndarray:
    """World positions (N, 2) of the stance feet the plan's steps are taken on: the CoM
    at each contact switch plus u_f along the heading, and across it the periodic sway's
    half spacing (to the stance side) plus u_l. ``first_stance``: the first step's stance
    foot (:mod:`szn_util.stance`)."""
    states, controls = np.asarray(states), np.asarray(controls)
    n = len(controls)
    side = np.where(np.arange(n) % 2 == 0, 1.0, -1.0) * (1.0 if first_stance == LEFT else -1.0)
    th = states[:n, 3]
    along, across = controls[:, 0], 0.5 * step_width * side + controls[:, 2]
    c, s = np.cos(th), np.sin(th)
    return np.stack([states[:n, 0] + along * c - across * s,
                     states[:n, 1] + along * s + across * c], 1)


def personal_space_generators(theta: float, a: float = 0.3, b: float = 0.2, math=_math):
    """Personal-space generators (paper Sec. VII-A): a [m] along the heading, b [m] across.

    Returned as rows [[g0_x, g1_x], [g0_y, g1_y]] (columns are generators). The paper
    writes diag(a, b) R(theta), whose set does not turn with the heading (at theta = 90 deg
    it is the same world-axis a x b box as at 0); we use R(theta) diag(a, b), the set its
    text describes: a along the walking direction, b sideways.
    """
    c, s = math.cos(theta), math.sin(theta)
    return [[a * c, -b * s], [a * s, b * c]]
