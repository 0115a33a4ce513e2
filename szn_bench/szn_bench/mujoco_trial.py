"""The full-order robot model of `szn bench --robot-model mujoco`.

The paper's Experiment 2 in the trial loop of ``szn_bench.episode.run_trial``, with the
planner's LIP replaced by :class:`MujocoRobot`: the MuJoCo Digit-like robot
(``szn_sim.digit_sim.DigitSim``, 2 kHz) walked by the ALIP controller
(``WalkingController``, 500 Hz), as ``szn_bench.walking.walk_test.simulate`` walks it. The
loop is the ROM trial's: the seed gives the same start and crowd, the same onboard
pipeline plans each step, and the pedestrians are perceived from their true positions at
the touchdowns (8-step histories). What the robot adds:

- the planner sees the achieved LIP state of each touchdown (CoM, touchdown velocity along
  the heading, heading, side-step velocity beyond the sway), not the LIP's prediction;
- its command goes through the ``lowlevel_controller``'s clamp into the robot envelope
  (``lowlevel_node.hold_to_envelope``) and is latched at the next touchdown, so the
  delay compensation of the step loop is what the robot needs (as on the live graph);
- the crowd advances every 0.1 s of simulated time (its own sub-step) around the robot's
  current CoM and velocity, and the safety metrics use the CoM sampled at 50 Hz (lateral
  sway included) with the pedestrians interpolated between the crowd's frames; fault is
  judged on the CoM velocity averaged over a gait cycle, as on the live graph;
- the robot can fall (CoM below ``FALL_COM_HEIGHT`` or a torso tilt beyond ``FALL_TILT``):
  that ends the trial, neither safe nor reached.

The MuJoCo robot spawns at its world origin heading +x; the scene's start maps to that
origin, its initial heading (that of the ROM trial's first state, 0 in every scene) to +x.
The planner, the predictor, the crowd and every metric work in the scene's frame.
"""
from __future__ import annotations

import math
import time
from bisect import bisect_right
from dataclasses import dataclass, field

import numpy as np

from szn_bench import episode, safety
from szn_bench.robot_model import CrowdFrame, CrowdInput, RobotTouchdown, StepMotion
from szn_bench.trial import TrialResult, TrialSpec
from szn_bench.walking.walk_test import CONTROL_PERIOD, FALL_COM_HEIGHT, FALL_TILT, tilt
from szn_description.robot_envelope import resolve as resolve_envelope, RobotEnvelope
from szn_lowlevel.controller import (ControllerParams, StepCommand, Touchdown,
                                     WalkingController)
# the lowlevel_controller node's own clamp (the module imports rclpy: the bench runs in
# the workspace's ROS environment)
from szn_lowlevel.lowlevel_node import hold_to_envelope
from szn_planner.lip import LipParams
from szn_planner.mpc.scene import EgoState
from szn_planner.step_loop import Command, Touchdown as PlannerTouchdown
from szn_sim.digit_sim import DigitSim

SAMPLE_TICKS = 10          # the CoM is sampled every 10 ticks (50 Hz) for the safety metrics
CROWD_TICKS = 50           # the crowd advances every 50 ticks (0.1 s, its max sub-step)
GAIT_WINDOW = safety.GAIT_WINDOW   # fault: CoM velocity averaged over a gait cycle [s]
ROM_PLANNERS = ('straight', 'orca')    # floors that exist only at the ROM level


@dataclass
class RobotTrialResult(TrialResult):
    """A ROM trial's result plus what only the full-order robot has."""

    fell: bool = False
    fall_time: float = math.nan    # simulated time of the fall since step 0 started [s]
    # what the controller latched at each touchdown q >= 1 for step q: (v, dtheta, vl),
    # after the envelope's clamp [m/s, rad, m/s]
    commands: list = field(default_factory=list)
    clamped: int = 0               # commands the envelope changed
    sim_time: float = 0.0          # simulated time from step 0 to the end [s]
    wall_time: float = 0.0         # [s]

    @property
    def safe(self) -> bool:
        """Navigation safety, and the robot did not fall (a fall ends the trial early)."""
        return not self.fell and super().safe


@dataclass(frozen=True)
class SceneFrame:
    """The scene's frame seen from the robot's world: the robot's origin maps to
    ``origin`` (the scene's start), its +x to ``heading`` [rad]."""

    origin: tuple[float, float]
    heading: float = 0.0

    def point(self, xy) -> np.ndarray:
        """A robot-world point (x, y) in the scene [m]."""
        c, s = math.cos(self.heading), math.sin(self.heading)
        x, y = float(xy[0]), float(xy[1])
        return np.array([self.origin[0] + c * x - s * y, self.origin[1] + s * x + c * y])

    def vector(self, v) -> np.ndarray:
        """A robot-world vector (velocity) in the scene."""
        c, s = math.cos(self.heading), math.sin(self.heading)
        return np.array([c * float(v[0]) - s * float(v[1]), s * float(v[0]) + c * float(v[1])])

    def angle(self, theta: float) -> float:
        """A robot-world heading in the scene [rad], wrapped to (-pi, pi]."""
        return (theta + self.heading + math.pi) % (2.0 * math.pi) - math.pi


def gait_velocity(t: np.ndarray, xy: np.ndarray, at: float,
                  window: float = GAIT_WINDOW) -> np.ndarray:
    """Mean CoM velocity over ``window`` centred on ``at`` (clipped to the samples) [m/s]:
    the robot's progress without the gait's lateral sway (as ``szn_bench.safety.SafetyStream``
    judges fault on the live graph; the sway alone would make a robot stepping in place
    "walk into" a neighbour)."""
    lo, hi = max(t[0], at - 0.5 * window), min(t[-1], at + 0.5 * window)
    if hi - lo < 1e-9:
        return np.zeros(2)
    a = np.array([np.interp(lo, t, xy[:, 0]), np.interp(lo, t, xy[:, 1])])
    b = np.array([np.interp(hi, t, xy[:, 0]), np.interp(hi, t, xy[:, 1])])
    return (b - a) / (hi - lo)


def safety_log(sample_ticks: list[int], samples: np.ndarray, frames: list[CrowdFrame],
               touchdown_ticks: list[int]) -> safety.SafetyLog:
    """``szn_bench.safety.SafetyLog`` of the CoM samples (tick, (x, y)) among the crowd
    frames: one linear interval per pair of consecutive samples, the pedestrians
    interpolated between the frames around it, fault judged on :func:`gait_velocity`;
    intervals are numbered by the step they lie in. A pedestrian missing from the next
    frame (a replay's rows come and go) is evaluated at its own frame's instant; one not
    in the crowd frame of the touchdown before the step is unseen (``szn_bench.safety``)."""
    log = safety.SafetyLog()
    ticks = np.asarray(sample_ticks, dtype=float)
    t = ticks * CONTROL_PERIOD
    frame_ticks = [f.tick for f in frames]

    def seen_before(step: int) -> np.ndarray:
        """The ids in the crowd frame of touchdown step - 1 (of the first for step 0)."""
        tick = touchdown_ticks[max(step - 1, 0)] if touchdown_ticks else frame_ticks[0]
        return frames[max(bisect_right(frame_ticks, tick) - 1, 0)].ids

    for k in range(len(sample_ticks) - 1):
        ka, kb = sample_ticks[k], sample_ticks[k + 1]
        j = bisect_right(frame_ticks, ka) - 1
        if j < 0 or j + 1 >= len(frames) or kb > frames[j + 1].tick:
            continue              # no crowd frame after it (cannot happen: the crowd leads)
        a, b = frames[j], frames[j + 1]
        step = max(bisect_right(touchdown_ticks, ka) - 1, 0)
        seen = seen_before(step)
        vel = gait_velocity(t, samples, 0.5 * (t[k] + t[k + 1]))
        i0, i1 = safety.pairs_by_id(a.ids, b.ids)
        s0, s1 = (ka - a.tick) / (b.tick - a.tick), (kb - a.tick) / (b.tick - a.tick)
        p0 = a.positions[i0] + s0 * (b.positions[i1] - a.positions[i0])
        p1 = a.positions[i0] + s1 * (b.positions[i1] - a.positions[i0])
        paired = np.asarray(a.ids)[i0]
        log.add(step, samples[k], samples[k + 1], p0, p1, (kb - ka) * CONTROL_PERIOD,
                robot_velocity=vel, unseen=safety.unseen_rows(paired, paired, seen))
        if ka == a.tick:          # the unpaired rows, at the instant they were seen
            alone = np.setdiff1d(np.arange(len(a.ids)), i0)
            if len(alone):
                ids = np.asarray(a.ids)[alone]
                log.add(step, samples[k], samples[k], a.positions[alone],
                        a.positions[alone], 0.0, robot_velocity=vel,
                        unseen=safety.unseen_rows(ids, ids, seen))
    return log


class MujocoRobot:
    """The MuJoCo Digit-like robot walked by the ALIP controller, one walking step per
    :meth:`step` (the trial loop's robot model, ``szn_bench.robot_model``)."""

    result_type = RobotTrialResult

    def __init__(self, spec: TrialSpec, frame: SceneFrame, lip: LipParams | None = None,
                 envelope: RobotEnvelope | None = None,
                 params: ControllerParams | None = None) -> None:
        if spec.planner in ROM_PLANNERS:
            raise ValueError(f'planner {spec.planner!r} is a ROM-level floor; the mujoco '
                             'robot model runs the MPC planners')
        lip = lip or episode.robot_lip(spec)
        self.envelope = envelope or resolve_envelope(spec.robot)
        self.params = params or ControllerParams()
        T = self.params.step_duration
        for what, value in (('the planner', lip.step_duration),
                            (f'robot envelope {self.envelope.name!r}',
                             self.envelope.step_duration)):
            if abs(value - T) > 1e-9:
                raise ValueError(f'{what} steps {value} s, the controller walks {T} s')
        self.frame = frame
        self.ctl: WalkingController | None = None
        self.commands: list[list[float]] = []   # what the controller latched, q >= 1
        self.clamped = 0
        self.fell, self.fall_tick = False, None
        self.end = 0                  # the last tick walked [controller ticks]
        self.sample_ticks: list[int] = []
        self.samples: list[np.ndarray] = []      # the CoM every SAMPLE_TICKS (scene frame)
        self.touchdown_ticks: list[int] = []
        self.crowd_inputs: list[CrowdInput] = []
        self.last_com, self.last_tick = np.zeros(2), 0
        self._walk = None
        self._t_wall = 0.0
        self.wall_time = 0.0

    def start(self) -> RobotTouchdown | None:
        self._t_wall = time.perf_counter()
        self._walk = self._ticks()
        return next(self._walk, None)

    def step(self, command: Command | None, crowd) -> StepMotion:
        """Hold ``command`` to the envelope against the command latched for the current
        step, as the lowlevel_controller holds it, and walk to the next touchdown, where
        the controller latches it."""
        held, notes = hold_to_envelope(
            self.envelope, StepCommand(command.sagittal_velocity, command.heading_change,
                                       command.lateral_velocity), self.ctl.command)
        self.clamped += bool(notes)
        self.ctl.set_command(held)
        self.crowd_inputs = []
        touchdown = next(self._walk, None)
        return StepMotion(self.crowd_inputs, touchdown)

    def _ticks(self):
        """The controller's loop at 500 Hz: yields each touchdown (the caller sets the
        next command before resuming); returns at a fall."""
        sim = DigitSim()
        self.ctl = ctl = WalkingController(self.params)
        n_sub = int(round(CONTROL_PERIOD / sim.dt))
        tick, tick0 = 0, None     # tick0: step 0 starts (after the weight shift): t = 0
        while True:
            state = sim.state()
            targets, event = ctl.tick(state)
            sim.command(targets.effort, targets.position, targets.velocity, targets.kp,
                        targets.kd)
            if event is not None and tick0 is None:
                tick0 = tick      # the trial starts with step 0, as the ROM's
            if tick0 is not None:
                k = self.end = tick - tick0
                com_w, vel_w = sim.com()
                com, vel = self.frame.point(com_w), self.frame.vector(vel_w)
                if k % SAMPLE_TICKS == 0:
                    self.sample_ticks.append(k)
                    self.samples.append(com)
                if event is not None:
                    yield self._touchdown(event, k, com)
                if k % CROWD_TICKS == 0:
                    # the robot at the start of the 0.1 s moving at its CoM velocity
                    self.crowd_inputs.append(CrowdInput(k, CROWD_TICKS,
                                                        CROWD_TICKS * CONTROL_PERIOD, com, vel))
            sim.step(n_sub)
            tick += 1
            com_w, _ = sim.com()
            roll, pitch = tilt(state)         # as walk_test.simulate judges a fall
            if com_w[2] < FALL_COM_HEIGHT or abs(roll) > FALL_TILT or abs(pitch) > FALL_TILT:
                self.fell = True
                self.fall_tick = tick - tick0 if tick0 is not None else 0
                self.end = self.fall_tick
                return

    def _touchdown(self, event: Touchdown, k: int, com: np.ndarray) -> RobotTouchdown:
        """The planner's view of the touchdown at tick ``k``, the CoM at ``com``."""
        q = event.step_index
        self.touchdown_ticks.append(k)
        speed = distance = 0.0
        if q >= 1:                # the step that ended here
            c = event.command     # what the controller latched for it
            self.commands.append([c.sagittal_velocity, c.heading_change, c.lateral_velocity])
            distance = float(np.linalg.norm(com - self.last_com))
            speed = distance / ((k - self.last_tick) * CONTROL_PERIOD)   # mean, as ROM's
        self.last_com, self.last_tick = com, k
        x = EgoState(float(com[0]), float(com[1]), float(event.velocity),
                     self.frame.angle(event.heading), float(event.lateral_velocity))
        return RobotTouchdown(k, k * CONTROL_PERIOD, PlannerTouchdown(x, q, event.stance),
                              step_speed=speed, step_distance=distance)

    def judge(self, frames: list[CrowdFrame]) -> safety.SafetyLog:
        """The CoM at 50 Hz among the crowd's 0.1 s frames (:func:`safety_log`)."""
        return safety_log(self.sample_ticks,
                          np.asarray(self.samples, dtype=float).reshape(-1, 2), frames,
                          self.touchdown_ticks)

    def finish(self, result: RobotTrialResult) -> None:
        """The fall, the latched commands, the clamps and the times."""
        result.fell = self.fell
        if self.fell:
            result.fall_time = self.fall_tick * CONTROL_PERIOD
        result.commands = self.commands
        result.clamped = self.clamped
        result.sim_time = self.end * CONTROL_PERIOD
        result.wall_time = time.perf_counter() - self._t_wall


def run_trial(spec: TrialSpec, lip: LipParams | None = None,
              envelope: RobotEnvelope | None = None,
              params: ControllerParams | None = None) -> RobotTrialResult:
    """Run one trial with the MuJoCo robot; deterministic given the spec.

    ``lip``: the planner's bounds (default: the spec's robot profile, as the ROM trial);
    ``envelope``: what the low level holds every command to (default: the spec's robot
    profile, as the ``lowlevel_controller``'s ``robot`` parameter); ``params``: the
    controller's constants (default: the node's). ValueError for a planner the robot does
    not run (the ROM-level floors) or step durations that disagree."""
    scene, _ = episode.trial_scene(spec)
    # the robot's origin is the scene's start, its +x the heading 0 every scene starts with
    frame = SceneFrame(tuple(float(c) for c in scene.robot_start), 0.0)
    return episode.run_trial(spec, lip, MujocoRobot(spec, frame, lip, envelope, params))
