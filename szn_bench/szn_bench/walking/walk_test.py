"""The walking benchmark core (ROS-free): the controller and the MuJoCo model in one loop.

``simulate`` walks the robot through one command schedule and records every touchdown;
``metrics`` turns a record into the numbers of the issue's table, checked against
``TARGETS``. ``szn walk-test`` (in-process and graph modes) prints and plots them, and the
GP model-error data (``szn_bench.walking.model_error_fit``) comes from the same loop.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from szn_lowlevel import alip
from szn_lowlevel.controller import (LEFT, ControllerParams, StepCommand, WalkingController,
                                     step_width, wrap)
from szn_lowlevel.kinematics import quat_to_mat
from szn_description.robot import RobotState
from szn_sim.digit_sim import DigitSim

CONTROL_PERIOD = 0.002          # controller tick [s] (500 Hz)
FALL_COM_HEIGHT = 0.6           # a fall: CoM below this [m] ...
FALL_TILT = 0.5                 # ... or torso roll / pitch beyond this [rad]
SETTLE_STEPS = 4                # velocity error counts from this many steps after a change
HEADING_LAG_STEPS = 2           # heading error counts from this many steps after a command
RAMP = 0.2                      # commanded speed change per step when a condition starts [m/s]
# (the same ramp for the side step's lateral velocity)
TURN_START = 4                  # first step with a heading change in the turn conditions
PUSH_IMPULSE = 6.0              # [N s]

# The targets: (metric key, comparison, bound).
TARGETS = {
    'falls': ('==', 0),
    'velocity_rms': ('<=', 0.05),           # [m/s]
    'heading_error_max': ('<=', 0.05),      # [rad]
    'step_duration_error_max': ('<=', 0.02),  # [s]
    'spacing_error_max': ('<=', 0.05),      # [m] around 0.40 m (+- a side step's drift)
    'lateral_error_rms': ('<=', 0.03),      # [m] per step, against k (vl_q + vl_{q+1})
    'saturation_fraction': ('<', 0.05),     # [-]
    'tick_median_ms': ('<', 1.0),           # [ms]
    'real_time_factor': ('>=', 1.0),        # [-]
}

GRAPH_REPORTED = ('tick_median_ms', 'real_time_factor')   # measured, no target, in graph mode


def lateral_gain(step_duration: float = 0.4, com_height: float = 0.95) -> float:
    """k [s] of the planner's step-to-step LIP: a step moves the CoM k (vl_q + vl_{q+1})
    across the heading, so a steady side step of d metres per step is vl = d / (2 k)."""
    return alip.step_gain(step_duration, com_height)


@dataclass
class Condition:
    """One benchmark condition: a constant command after a ramp, optionally a push."""

    name: str
    velocity: float                    # commanded v [m/s]
    heading_change: float = 0.0        # per step, from step TURN_START [rad]
    steps: int = 150
    push: tuple | None = None          # (step index, impulse in the heading frame [N s])
    lateral_step: float = 0.0          # side step d per step, to the left [m]

    @property
    def lateral_velocity(self) -> float:
        """The steady commanded vl = d / (2 k) [m/s]."""
        return self.lateral_step / (2.0 * lateral_gain())

    def command(self, k: int) -> StepCommand:
        """The command of step k: speed and side step ramped up from the start."""
        v = math.copysign(min(abs(self.velocity), RAMP * (k + 1)), self.velocity)
        vl = self.lateral_velocity
        vl = math.copysign(min(abs(vl), RAMP * (k + 1)), vl)
        return StepCommand(v, self.heading_change if k >= TURN_START else 0.0, vl)


SPEEDS = (0.0, 0.2, 0.4, 0.6, 0.8, 1.0)     # [m/s]
TURNS = (0.1, -0.1, 0.2, -0.2)              # [rad/step]
SIDE_STEPS = (0.1, -0.1, 0.2, -0.2)         # [m/step]
SIDE_SPEEDS = (0.0, 0.4)                    # [m/s]
SIDE_TURNS = (0.2, -0.2)                    # [rad/step], with side steps of +-0.1 m


def default_conditions(steps: int = 150, grid: bool = False) -> list[Condition]:
    """The issue's conditions: six speeds, four turn rates at 0.4 m/s, two 6 N s pushes,
    side steps of +-0.1 and +-0.2 m per step at 0 and 0.4 m/s and +-0.1 m ones while
    turning +-0.2 rad per step at 0.4 m/s; with ``grid`` also every speed x turn-rate
    pair."""
    out = [Condition(f'v{v:.1f}', v, steps=steps) for v in SPEEDS]
    out += [Condition(f'turn{d:+.1f}', 0.4, d, steps=steps) for d in TURNS]
    if grid:
        out += [Condition(f'v{v:.1f}_turn{d:+.1f}', v, d, steps=steps)
                for v in SPEEDS for d in TURNS if v != 0.4]
    mid = min(steps // 2, 40)
    out += [Condition('push_forward', 0.4, steps=steps, push=(mid, (PUSH_IMPULSE, 0.0))),
            Condition('push_lateral', 0.4, steps=steps, push=(mid, (0.0, PUSH_IMPULSE)))]
    out += [Condition(f'v{v:.1f}_side{d:+.1f}', v, steps=steps, lateral_step=d)
            for v in SIDE_SPEEDS for d in SIDE_STEPS]
    out += [Condition(f'v0.4_turn{t:+.1f}_side{d:+.1f}', 0.4, t, steps=steps, lateral_step=d)
            for t in SIDE_TURNS for d in SIDE_STEPS if abs(d) < 0.15]
    return out


@dataclass
class Record:
    """Everything one run measured; arrays have one row per touchdown (index k >= 1)."""

    name: str
    mode: str = 'inprocess'      # or 'graph' (the nodes in lockstep)
    touchdown_t: list = field(default_factory=list)     # [s]
    velocity: list = field(default_factory=list)        # v at the touchdown [m/s]
    velocity_cmd: list = field(default_factory=list)    # commanded v for it [m/s]
    lateral_velocity: list = field(default_factory=list)      # vl at the touchdown [m/s]
    lateral_velocity_cmd: list = field(default_factory=list)  # commanded vl for it [m/s]
    heading_change_cmd: list = field(default_factory=list)  # dtheta of the step ended [rad]
    heading: list = field(default_factory=list)         # torso heading [rad]
    heading_ref: list = field(default_factory=list)     # integrated commanded heading [rad]
    com: list = field(default_factory=list)             # CoM (x, y, z) [m]
    foot: list = field(default_factory=list)            # stance foot (x, y, yaw, side)
    contact_delay: list = field(default_factory=list)   # swing contact time in the step [s]
    changed: list = field(default_factory=list)         # steps since the command last changed
    turning_since: list = field(default_factory=list)   # steps since turning began (-1: no)
    push_step: int = -1
    fell: bool = False
    fall_time: float = float('nan')
    tick_s: list = field(default_factory=list)          # controller tick wall times [s]
    sim_time: float = 0.0
    wall_time: float = 0.0
    saturation_fraction: float = 0.0

    def arrays(self) -> dict:
        """Numpy view of the per-touchdown lists."""
        keys = ('touchdown_t', 'velocity', 'velocity_cmd', 'lateral_velocity',
                'lateral_velocity_cmd', 'heading_change_cmd', 'heading', 'heading_ref',
                'com', 'foot', 'contact_delay', 'changed', 'turning_since')
        out = {k: np.asarray(getattr(self, k), float) for k in keys}
        (out['lateral_step'], out['lateral_step_model'],
         out['lateral_step_model_lip']) = lateral_steps(self)
        return out


def lateral_steps(rec: Record, step_duration: float = 0.4,
                  com_height: float = 0.95) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per touchdown i >= 1: the CoM displacement [m] since touchdown i - 1 across the
    heading of that step's start (its stance foot's yaw); the planner's LIP value from the
    commanded velocities, k (vl_cmd_q + vl_cmd_{q+1}); and the LIP's value with the start
    velocity turned into step q's frame, k (vl_q cos dth - v_q sin dth + vl_{q+1}) with dth
    the previous step's heading change (v_q and vl_q live in that step's frame: in a turn
    the forward velocity has a component across the new heading, k v sin dth per step,
    0.014 m at 0.4 m/s and 0.2 rad). NaN for the first row."""
    n = len(rec.lateral_velocity_cmd)
    meas, model, turned = np.full(n, np.nan), np.full(n, np.nan), np.full(n, np.nan)
    k = alip.step_gain(step_duration, com_height)
    for i in range(1, n):
        yaw = rec.foot[i - 1][2]
        d = np.asarray(rec.com[i][:2], float) - np.asarray(rec.com[i - 1][:2], float)
        meas[i] = -math.sin(yaw) * d[0] + math.cos(yaw) * d[1]
        vl_q, vl_next = rec.lateral_velocity_cmd[i - 1], rec.lateral_velocity_cmd[i]
        model[i] = k * (vl_q + vl_next)
        start = alip.turned_start(vl_q, rec.velocity_cmd[i - 1], rec.heading_change_cmd[i - 1])
        turned[i] = k * (start + vl_next)
    return meas, model, turned


def tilt(state: RobotState) -> tuple[float, float]:
    """Torso roll and pitch [rad]."""
    R = quat_to_mat(state.base_quat)
    return math.atan2(R[2, 1], R[2, 2]), -math.asin(max(-1.0, min(1.0, R[2, 0])))


def simulate(name: str, schedule: Callable[[int], StepCommand], steps: int,
             push: tuple | None = None, params: ControllerParams | None = None,
             on_step: Callable[[int], None] | None = None,
             on_tick: Callable[[RobotState, WalkingController], None] | None = None) -> Record:
    """Walk ``steps`` steps with the command ``schedule(k)`` for step k; record touchdowns.

    ``push``: (step index, (sagittal, lateral) impulse [N s] in the heading frame), applied
    over 0.1 s starting mid-step. ``on_tick(state, controller)`` sees every state right
    after the controller's tick (its model holds that state)."""
    sim = DigitSim()
    ctl = WalkingController(params)
    rec = Record(name)
    ctl.set_command(schedule(0))          # latched when the first step starts
    n_sub = int(round(CONTROL_PERIOD / sim.dt))
    T = ctl.p.step_duration
    last_cmd = None
    since_change = 0
    turn_since = -1
    contact_at = float('nan')
    pushed = False
    t_wall = time.perf_counter()
    while True:
        state = sim.state()
        step_cmd = ctl.command
        t0 = time.perf_counter()
        targets, event = ctl.tick(state)
        rec.tick_s.append(time.perf_counter() - t0)
        if on_tick is not None:
            on_tick(state, ctl)
        sim.command(targets.effort, targets.position, targets.velocity, targets.kp,
                    targets.kd)
        if ctl.walking:
            phase = state.t - ctl.t_step
            if (math.isnan(contact_at) and phase > 0.5 * T
                    and state.foot_contact[1 - ctl.stance]):
                contact_at = phase
            if (push is not None and not pushed and ctl.step_index == push[0]
                    and phase >= 0.5 * T):
                R = np.array([[math.cos(ctl.theta), -math.sin(ctl.theta)],
                              [math.sin(ctl.theta), math.cos(ctl.theta)]])
                sim.push(np.append(R @ np.asarray(push[1], float), 0.0), 0.1)
                rec.push_step = ctl.step_index
                pushed = True
        if event is not None and event.step_index == 0:
            ctl.set_command(schedule(1))      # latched at the next touchdown
        elif event is not None:
            k = event.step_index
            if last_cmd is None or (step_cmd.sagittal_velocity != last_cmd.sagittal_velocity
                                    or step_cmd.lateral_velocity != last_cmd.lateral_velocity):
                since_change = 0
            last_cmd = step_cmd
            if step_cmd.heading_change != 0.0 and turn_since < 0:
                turn_since = 0
            rec.touchdown_t.append(event.t)
            rec.velocity.append(event.velocity)
            rec.velocity_cmd.append(step_cmd.sagittal_velocity)
            rec.lateral_velocity.append(event.lateral_velocity)
            rec.lateral_velocity_cmd.append(step_cmd.lateral_velocity)
            rec.heading_change_cmd.append(step_cmd.heading_change)
            rec.heading.append(event.heading)
            rec.heading_ref.append(ctl.theta)
            rec.com.append(event.com.tolist())
            rec.foot.append([event.foot[0], event.foot[1], event.foot_yaw, event.stance])
            rec.contact_delay.append(contact_at)
            rec.changed.append(since_change)
            rec.turning_since.append(turn_since)
            since_change += 1
            if turn_since >= 0:
                turn_since += 1
            contact_at = float('nan')
            if on_step is not None:
                on_step(k)
            if k >= steps:
                break
            ctl.set_command(schedule(k + 1))
        sim.step(n_sub)
        com, _ = sim.com()
        roll, pitch = tilt(state)
        if com[2] < FALL_COM_HEIGHT or abs(roll) > FALL_TILT or abs(pitch) > FALL_TILT:
            rec.fell, rec.fall_time = True, float(sim.data.time)
            break
    rec.wall_time = time.perf_counter() - t_wall
    rec.sim_time = float(sim.data.time)
    rec.saturation_fraction = sim.saturated_ticks / max(sim.ticks, 1)
    return rec


def run_condition(cond: Condition, params: ControllerParams | None = None,
                  on_step: Callable[[int], None] | None = None,
                  on_tick: Callable[[RobotState, WalkingController], None] | None = None
                  ) -> Record:
    """Run one benchmark condition in-process."""
    return simulate(cond.name, cond.command, cond.steps, cond.push, params, on_step, on_tick)


def _max(values) -> float:
    values = np.asarray(values, float)
    return float(np.max(values)) if values.size else float('nan')


def metrics(rec: Record, step_duration: float = 0.4, step_width_target: float = 0.4) -> dict:
    """The issue's metrics for one run (NaN where a run has nothing to measure)."""
    a = rec.arrays()
    n = len(rec.velocity)
    out = {'name': rec.name, 'steps': n, 'falls': int(rec.fell),
           'fall_time': rec.fall_time}
    settled = a['changed'] >= SETTLE_STEPS if n else np.zeros(0, bool)
    if rec.push_step >= 0:          # the steps right after a push are a recovery, not tracking
        k = np.arange(1, n + 1)
        settled &= ~((k > rec.push_step) & (k <= rec.push_step + SETTLE_STEPS))
    err = a['velocity'] - a['velocity_cmd'] if n else np.zeros(0)
    out['velocity_rms'] = (float(np.sqrt(np.mean(err[settled] ** 2))) if np.any(settled)
                           else float('nan'))
    out['velocity_mean_error'] = (float(np.mean(err[settled])) if np.any(settled)
                                  else float('nan'))
    herr = np.array([wrap(h - r) for h, r in zip(a['heading'], a['heading_ref'])])
    lagged = a['turning_since'] >= HEADING_LAG_STEPS if n else np.zeros(0, bool)
    straight = a['turning_since'] < 0 if n else np.zeros(0, bool)
    out['heading_error_max'] = _max(np.abs(herr[lagged | (straight & settled)]))
    out['heading_error_rms'] = (float(np.sqrt(np.mean(herr[lagged] ** 2)))
                                if np.any(lagged) else float('nan'))
    durations = np.diff(a['touchdown_t']) if n > 1 else np.zeros(0)
    out['step_duration_mean'] = float(np.mean(durations)) if durations.size else float('nan')
    out['step_duration_error_max'] = _max(np.abs(durations - step_duration))
    delay = a['contact_delay'][~np.isnan(a['contact_delay'])] if n else np.zeros(0)
    out['contact_time_mean'] = float(np.mean(delay)) if delay.size else float('nan')
    out['contact_time_min'] = float(np.min(delay)) if delay.size else float('nan')
    lat = a['lateral_step'] - a['lateral_step_model']
    lat_ok = settled & ~np.isnan(lat) if n else np.zeros(0, bool)
    out['lateral_error_rms'] = (float(np.sqrt(np.mean(lat[lat_ok] ** 2))) if np.any(lat_ok)
                                else float('nan'))
    out['lateral_error_max'] = _max(np.abs(lat[lat_ok]))
    lat_lip = (a['lateral_step'] - a['lateral_step_model_lip'])[lat_ok]
    out['lateral_error_rms_lip'] = (float(np.sqrt(np.mean(lat_lip ** 2))) if lat_lip.size
                                    else float('nan'))
    out['lateral_step_mean'] = (float(np.mean(a['lateral_step'][lat_ok])) if np.any(lat_ok)
                                else float('nan'))
    vl_err = a['lateral_velocity'] - a['lateral_velocity_cmd'] if n else np.zeros(0)
    out['lateral_velocity_rms'] = (float(np.sqrt(np.mean(vl_err[settled] ** 2)))
                                   if np.any(settled) else float('nan'))
    if n > 1:
        feet = a['foot']
        spacing = np.array([step_width(feet[i - 1, :2], feet[i - 1, 2], feet[i, :2], feet[i, 2])
                            for i in range(1, n)])
        # a side step alternates wide and narrow steps: the target is the spacing the
        # LIP implies for the commanded drift (the last foot was placed for a command not
        # recorded: held)
        vl = np.append(a['lateral_velocity_cmd'], a['lateral_velocity_cmd'][-1])

        def spacing_target(start: np.ndarray) -> np.ndarray:
            # W +- the drift spacing, each step starting at start[i - 1]
            drift = np.array([alip.drift_spacing(start[i - 1], vl[i], vl[i + 1],
                                                 step_duration, 0.95, vl_landing=start[i])
                              for i in range(1, n)])
            return step_width_target + np.where(feet[1:, 3] == LEFT, drift, -drift)
        target = spacing_target(vl)
        # the same with the start velocities turned into each step's frame: what the LIP
        # implies in a turn, where the forward velocity across each new heading alternates
        # the spacing by itself (as lateral_error_rms_lip does for the displacement)
        v_cmd = np.append(a['velocity_cmd'], a['velocity_cmd'][-1])
        dth = np.append(a['heading_change_cmd'], a['heading_change_cmd'][-1])
        target_lip = spacing_target(np.array([alip.turned_start(vl[i], v_cmd[i], dth[i])
                                              for i in range(n + 1)]))
        out['spacing_error_max_all'] = _max(np.abs(spacing - target)[SETTLE_STEPS:])
        # steady walking: as for v, not within SETTLE_STEPS of a speed change or a push
        out['spacing_min'] = (float(np.min(spacing[SETTLE_STEPS:]))
                              if spacing.size > SETTLE_STEPS else float('nan'))
        spacing, target = spacing[settled[1:]], target[settled[1:]]
        out['spacing_mean'] = float(np.mean(spacing)) if spacing.size else float('nan')
        out['spacing_error_max'] = _max(np.abs(spacing - target))
        out['spacing_error_max_lip'] = _max(np.abs(spacing - target_lip[settled[1:]]))
    else:
        out['spacing_min'] = float('nan')
        out['spacing_mean'] = out['spacing_error_max'] = float('nan')
        out['spacing_error_max_lip'] = float('nan')
        out['spacing_error_max_all'] = float('nan')
    out['saturation_fraction'] = rec.saturation_fraction
    ticks = np.asarray(rec.tick_s) * 1e3
    out['tick_median_ms'] = float(np.median(ticks)) if ticks.size else float('nan')
    out['tick_p99_ms'] = float(np.percentile(ticks, 99)) if ticks.size else float('nan')
    out['real_time_factor'] = rec.sim_time / rec.wall_time if rec.wall_time else float('nan')
    # the tick and real-time targets are the in-process loop's; graph mode reports them
    keys = [k for k in TARGETS if rec.mode == 'inprocess' or k not in GRAPH_REPORTED]
    out['pass'] = {k: check(out[k], *TARGETS[k]) for k in keys}
    return out


def check(value: float, op: str, bound: float) -> bool:
    """True when ``value op bound`` holds (NaN fails)."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return False
    return {'==': value == bound, '<=': value <= bound, '<': value < bound,
            '>=': value >= bound}[op]
