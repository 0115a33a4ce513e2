"""One `szn bench` trial with the full-order robot: `szn bench --robot-model mujoco`.

The paper's Experiment 2 as ``szn_bench.episode.run_trial`` runs it at the ROM level,
with the planner's LIP replaced by the MuJoCo Digit-like robot (``szn_sim.digit_sim.DigitSim``,
2 kHz) walked by the ALIP controller (``WalkingController``, 500 Hz) in one loop, as
``szn_bench.walking.walk_test.simulate`` does. What stays the same as the ROM trial: the seed
gives the same start and crowd, the planner, predictor and step loop are built by the same
functions from the nodes' parameter defaults, and the pedestrians are perceived from their
true positions at the touchdowns (8-step histories). What the robot adds:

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
import os
import time
from bisect import bisect_right
from dataclasses import dataclass, field
from types import SimpleNamespace

import numpy as np

from szn_bench import episode, safety
from szn_bench.episode import TrialResult, TrialSpec
from szn_bench.walking.walk_test import CONTROL_PERIOD, FALL_COM_HEIGHT, FALL_TILT, tilt
from szn_description.robot_envelope import resolve as resolve_envelope, RobotEnvelope
from szn_lowlevel.controller import (ControllerParams, StepCommand, Touchdown,
                                     WalkingController)
# the lowlevel_controller node's own clamp (the module imports rclpy: the bench runs in
# the workspace's ROS environment)
from szn_lowlevel.lowlevel_node import hold_to_envelope
from szn_planner import pipeline
from szn_planner.lip import LipParams
from szn_planner.mpc.scene import EgoState
from szn_planner.onboard import OnboardPipeline
from szn_planner.step_loop import Touchdown as PlannerTouchdown
from szn_sim.crowd import make_crowd
from szn_sim.crowd.scene import load_scenario, Scene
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


@dataclass
class CrowdFrame:
    """The crowd at controller tick ``tick`` (counted from step 0's start)."""

    tick: int
    ids: np.ndarray
    positions: np.ndarray


def crowd_between(a: CrowdFrame, b: CrowdFrame, tick: float) -> tuple[np.ndarray, np.ndarray]:
    """Ids and positions at ``tick`` between frames ``a`` and ``b``: the pedestrians in both
    interpolated linearly (the crowd's own resolution), the others as ``a`` has them."""
    i0, i1 = safety.pairs_by_id(a.ids, b.ids)
    s = 0.0 if b.tick == a.tick else (tick - a.tick) / (b.tick - a.tick)
    pos = a.positions.copy()
    pos[i0] = a.positions[i0] + s * (b.positions[i1] - a.positions[i0])
    return a.ids.copy(), pos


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
    frame (a replay's rows come and go) is evaluated at its own frame's instant."""
    log = safety.SafetyLog()
    ticks = np.asarray(sample_ticks, dtype=float)
    t = ticks * CONTROL_PERIOD
    frame_ticks = [f.tick for f in frames]
    for k in range(len(sample_ticks) - 1):
        ka, kb = sample_ticks[k], sample_ticks[k + 1]
        j = bisect_right(frame_ticks, ka) - 1
        if j < 0 or j + 1 >= len(frames) or kb > frames[j + 1].tick:
            continue              # no crowd frame after it (cannot happen: the crowd leads)
        a, b = frames[j], frames[j + 1]
        step = max(bisect_right(touchdown_ticks, ka) - 1, 0)
        vel = gait_velocity(t, samples, 0.5 * (t[k] + t[k + 1]))
        i0, i1 = safety.pairs_by_id(a.ids, b.ids)
        s0, s1 = (ka - a.tick) / (b.tick - a.tick), (kb - a.tick) / (b.tick - a.tick)
        p0 = a.positions[i0] + s0 * (b.positions[i1] - a.positions[i0])
        p1 = a.positions[i0] + s1 * (b.positions[i1] - a.positions[i0])
        log.add(step, samples[k], samples[k + 1], p0, p1, (kb - ka) * CONTROL_PERIOD,
                robot_velocity=vel)
        if ka == a.tick:          # the unpaired rows, at the instant they were seen
            alone = np.setdiff1d(np.arange(len(a.ids)), i0)
            if len(alone):
                log.add(step, samples[k], samples[k], a.positions[alone],
                        a.positions[alone], 0.0, robot_velocity=vel)
    return log


class _Trial:
    """The state of one trial between controller ticks (see :func:`run_trial`)."""

    def __init__(self, spec: TrialSpec, lip: LipParams | None,
                 envelope: RobotEnvelope | None, params: ControllerParams | None) -> None:
        if spec.planner in ROM_PLANNERS:
            raise ValueError(f'planner {spec.planner!r} is a ROM-level floor; the mujoco '
                             'robot model runs the MPC planners')
        self.spec = spec
        self.lip = lip or episode.robot_lip(spec)
        self.envelope = envelope or resolve_envelope(spec.robot)
        self.params = params or ControllerParams()
        T = self.params.step_duration
        for what, value in (('the planner', self.lip.step_duration),
                            (f'robot envelope {self.envelope.name!r}',
                             self.envelope.step_duration)):
            if abs(value - T) > 1e-9:
                raise ValueError(f'{what} steps {value} s, the controller walks {T} s')
        # the same start and crowd as the ROM trial of this seed
        rng = np.random.default_rng(spec.seed)
        scene = (load_scenario(spec.scenario) if spec.scenario else Scene.paper()) \
            .with_robot_start(rng)
        visible = spec.visible and spec.crowd != 'replay'
        self.crowd = make_crowd(spec.crowd, spec.pedestrians, rng, scene,
                                robot_visible=visible, **spec.crowd_params)
        self.goal = np.asarray(scene.robot_goal, dtype=float)
        # the ROM trial starts at heading 0 (episode.run_trial's x_0)
        self.frame = SceneFrame(tuple(float(c) for c in scene.robot_start), 0.0)
        loop = episode.step_loop_for(spec, self.lip)
        loop.set_goal(self.goal)
        self.onboard = OnboardPipeline(
            pipeline.load_predictor(spec.prediction_values(), T), loop)
        mpc = {**episode.MPC_DEFAULTS, **spec.mpc}
        self.personal_space = (mpc['personal_space_a'], mpc['personal_space_b'])
        self.res = RobotTrialResult(spec=spec.record(), reached=False, steps=0,
                                    start=list(self.frame.origin), goal=self.goal.tolist())
        self.ctl: WalkingController | None = None
        self.frames: list[CrowdFrame] = []
        self.touchdown_ticks: list[int] = []
        self.log: list[dict[int, np.ndarray]] = []   # the crowd at each touchdown
        self.last_com = np.zeros(2)
        self.last_tick = 0

    def crowd_now(self, k: int) -> tuple[np.ndarray, np.ndarray]:
        """The crowd's ids and positions at tick ``k``: its frame there, or (a touchdown
        off the 0.1 s grid, which 0.4 s steps do not give) interpolated toward the crowd's
        state, which is one frame ahead."""
        last = self.frames[-1]
        if last.tick == k:
            return last.ids, last.positions
        ahead = CrowdFrame(last.tick + CROWD_TICKS, self.crowd.ids, self.crowd.positions)
        return crowd_between(last, ahead, k)

    def touchdown(self, event: Touchdown, k: int, com: np.ndarray) -> bool:
        """One touchdown at tick ``k``, the CoM at ``com`` (scene frame): the metrics of the
        step that ended, then the plan and the command for the next step, clamped into the
        envelope and handed to the controller. True when the trial ends here."""
        res, spec = self.res, self.spec
        q = event.step_index
        t = k * CONTROL_PERIOD
        self.touchdown_ticks.append(k)
        heading = self.frame.angle(event.heading)
        ids, positions = self.crowd_now(k)
        if q >= 1:                # the step that ended here
            c = event.command     # what the controller latched for it
            res.commands.append([c.sagittal_velocity, c.heading_change, c.lateral_velocity])
            d = float(np.linalg.norm(com - self.last_com))
            res.speeds.append(d / ((k - self.last_tick) * CONTROL_PERIOD))  # mean, as ROM's
            res.path_length += d
            res.steps = q
            res.touchdown_min_distance = min(res.touchdown_min_distance,
                                             safety.nearest_distance(com, positions))
            res.intrusions += safety.personal_space_intrusions(com, heading, positions,
                                                               *self.personal_space)
        self.last_com, self.last_tick = com, k
        if q >= 1 and np.linalg.norm(com - self.goal) <= episode.GOAL_RADIUS:
            res.reached = True
            return True
        if q >= spec.max_steps:
            return True
        self.log.append(dict(zip(ids.tolist(), positions)))
        near = ids[np.linalg.norm(positions - com, axis=1)
                   <= self.onboard.predictor.sensory_radius]
        tracks = episode.histories(self.log, near.tolist())
        x = EgoState(float(com[0]), float(com[1]), float(event.velocity), heading,
                     float(event.lateral_velocity))
        result = self.onboard.on_touchdown(PlannerTouchdown(x, q, event.stance),
                                           list(tracks.values()), time=t)
        plan, peds = result.plan, result.pedestrians
        res.record_plan(plan)
        if spec.keep_frames:      # the storyboard's frame: robot, crowd and plan, this instant
            res.frames.append(episode.frame(x.as_array(), plan,
                                            SimpleNamespace(positions=positions), peds))
        cmd = result.command
        # held to the envelope against the command latched for the current step, as the
        # lowlevel_controller holds it; the controller latches it at the next touchdown
        held, notes = hold_to_envelope(
            self.envelope, StepCommand(cmd.sagittal_velocity, cmd.heading_change,
                                       cmd.lateral_velocity), self.ctl.command)
        res.clamped += bool(notes)
        self.ctl.set_command(held)
        return False

    def run(self) -> RobotTrialResult:
        """Walk until the goal, ``max_steps`` steps or a fall."""
        res = self.res
        sim = DigitSim()
        self.ctl = ctl = WalkingController(self.params)
        n_sub = int(round(CONTROL_PERIOD / sim.dt))
        tick, tick0 = 0, None     # tick0: step 0 starts (after the weight shift): t = 0
        sample_ticks: list[int] = []
        samples: list[np.ndarray] = []
        t_wall = time.perf_counter()
        while True:
            state = sim.state()
            targets, event = ctl.tick(state)
            sim.command(targets.effort, targets.position, targets.velocity, targets.kp,
                        targets.kd)
            if event is not None and tick0 is None:
                tick0 = tick      # the trial starts with step 0, as the ROM's
            if tick0 is not None:
                k = tick - tick0
                on_grid = k % CROWD_TICKS == 0
                com_w, vel_w = sim.com()
                com, vel = self.frame.point(com_w), self.frame.vector(vel_w)
                if k % SAMPLE_TICKS == 0:
                    sample_ticks.append(k)
                    samples.append(com)
                if on_grid:
                    self.frames.append(CrowdFrame(k, self.crowd.ids, self.crowd.positions))
                if event is not None and self.touchdown(event, k, com):
                    break
                if on_grid:
                    # the robot at the start of the 0.1 s moving at its CoM velocity (the
                    # ROM passes the step's mean velocity over 0.4 s)
                    self.crowd.step(CROWD_TICKS * CONTROL_PERIOD, com, vel)
            sim.step(n_sub)
            tick += 1
            com_w, _ = sim.com()
            roll, pitch = tilt(state)         # as benchmark.simulate judges a fall
            if com_w[2] < FALL_COM_HEIGHT or abs(roll) > FALL_TILT or abs(pitch) > FALL_TILT:
                res.fell = True
                res.fall_time = (tick - tick0) * CONTROL_PERIOD if tick0 is not None else 0.0
                break
        res.wall_time = time.perf_counter() - t_wall
        end = tick - tick0 if tick0 is not None else 0
        res.sim_time = end * CONTROL_PERIOD
        # the crowd was stepped at its last frame: the samples up to the end lie between
        # that frame and the crowd's present state
        if self.frames and self.frames[-1].tick < end:
            self.frames.append(CrowdFrame(self.frames[-1].tick + CROWD_TICKS,
                                          self.crowd.ids, self.crowd.positions))
        log = safety_log(sample_ticks, np.asarray(samples, dtype=float).reshape(-1, 2),
                         self.frames, self.touchdown_ticks)
        res.min_distance = log.min_distance
        res.at_fault_intrusions = log.at_fault_intrusions
        res.passive_intrusions = log.passive_intrusions
        res.freezing_steps = safety.freezing_steps(res.speeds)   # the trial ends at the goal
        return res


def run_trial(spec: TrialSpec, lip: LipParams | None = None,
              envelope: RobotEnvelope | None = None,
              params: ControllerParams | None = None) -> RobotTrialResult:
    """Run one trial with the MuJoCo robot; deterministic given the spec.

    ``lip``: the planner's bounds (default: the spec's robot profile, as the ROM trial);
    ``envelope``: what the low level holds every command to (default: the spec's robot
    profile, as the ``lowlevel_controller``'s ``robot`` parameter); ``params``: the
    controller's constants (default: the node's). ValueError for a planner the robot does
    not run (the ROM-level floors) or step durations that disagree."""
    os.environ.setdefault('OMP_NUM_THREADS', '1')
    return _Trial(spec, lip, envelope, params).run()
