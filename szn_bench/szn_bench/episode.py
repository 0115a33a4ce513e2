"""One `szn bench` trial (paper Experiment 2), ROS-free: the trial loop every robot
model walks.

The loop (:func:`run_trial`) builds the scene and the crowd from the seed, then at each
touchdown of the robot model (``szn_bench.robot_model``) "perceives" the pedestrians within
the predictor's sensory radius from their true positions (8-step histories, oldest first),
runs the onboard pipeline (``szn_planner.onboard``: PPN conditioned on the robot's step as
the last plan sent has it, then the same step loop as ``szn_mpc``, delay compensation
included; the coupled planner runs PPN itself inside its NLP) and hands the command to the
robot, which walks one step. The crowd advances through that step as the robot model
reports it moved, reacting to the robot (visible) or not. The MPC planners are built from
the nodes' parameter defaults (``szn_planner.pipeline``); the floors (blind walker, ORCA
robot) are ROM robots that walk by themselves, acting on the present without the planner's
one-step delay.

The predictor is the trial's (``TrialSpec.predictor``): PPN from the ``szn_prediction``
parameters, as the node runs it, or the oracle (``szn_bench.oracle``: the non-reactive
crowd's true future as the sets, in PPN's place in the same pipeline). With
``TrialSpec.fault_windows`` the result keeps a :class:`~szn_bench.trial.FaultWindow` of
every at-fault step (the robot's states and the crowd near it from 3 touchdowns before),
what ``szn bench --fault-report`` decomposes.

Robot models: the ROM robots (``szn_bench.rom_robots``: the planner's LIP with the robot
profile's bounds, and the floors) and the MuJoCo robot with the ALIP low level
(``szn_bench.mujoco_trial``). Each judges safety at its own resolution (``judge``).
"""
from __future__ import annotations

import os
import time
from dataclasses import replace
from functools import lru_cache

import numpy as np

from szn_bench import safety
from szn_bench.robot_model import CrowdFrame, RobotModel, crowd_between
from szn_bench.rom_robots import LipRobot, OrcaRobot, StraightWalker
from szn_bench.oracle import check_oracle, OraclePredictor
from szn_bench.trial import CrowdSnapshot, FAULT_HISTORY, FaultWindow, GOAL_RADIUS, HISTORY, \
    MPC_DEFAULTS, TrialResult, TrialSpec
from szn_planner import pipeline
from szn_planner.lip import LipParams, foot_positions
from szn_planner.model_error import load_model_error_gp
from szn_planner.mpc.planner import gp_model_error
from szn_planner.networks.shipped import resolve
from szn_planner.networks.weights import load_weights
from szn_planner.onboard import OnboardPipeline
from szn_planner.prediction import TrackInput
from szn_util.stance import LEFT


# a FaultWindow keeps the pedestrians this close to the robot at the at-fault step's start
# (the robot moves at most 4 steps of ~0.3 m in the window, a person ~1 m per step) [m]
WINDOW_RADIUS = 6.0


@lru_cache(maxsize=None)
def _shipped_params(model: str) -> dict:
    """The shipped weights, read once per process (the planners only read them)."""
    return load_weights(resolve(model))[1]


def robot_lip(spec: TrialSpec) -> LipParams:
    """The robot's LIP bounds for a trial: its profile, the step length overridden."""
    lip = pipeline.robot_lip(spec.robot)
    if spec.step_length is not None:
        lip = replace(lip, dx_bounds=(-spec.step_length, spec.step_length))
    return lip


def step_loop_for(spec: TrialSpec, lip: LipParams):
    """The szn_mpc pipeline of an MPC planner name (None for the floors)."""
    if spec.planner in ('straight', 'orca'):
        return None
    model_error = None
    if spec.model_error_gp:
        gp = spec.model_error_gp
        model_error = gp_model_error(load_model_error_gp(None if gp == 'shipped' else gp))
    values = spec.mpc_values()
    # the shipped networks, read once per process, unless szn_mpc's esn_weights or
    # ppn_weights name others (decoupled_nostl is the shipped ESN trained without STL)
    esn = None if values.get('esn_weights') and spec.planner != 'decoupled_nostl' else \
        _shipped_params('esn_nostl' if spec.planner == 'decoupled_nostl' else 'esn')
    ppn = None if values.get('ppn_weights') else _shipped_params('ppn')
    planner = pipeline.load_planner(values, lip, esn, ppn, model_error)
    return pipeline.step_loop(planner, values)


def histories(log: list[dict[int, np.ndarray]], ids) -> dict[int, TrackInput]:
    """8-step histories of the given ids, oldest first; missing early samples repeat
    the first one seen and are flagged unobserved."""
    tracks = {}
    window = log[-HISTORY:]
    for i in ids:
        pts, valid = [], []
        for frame in window:
            if i in frame:
                pts.append(frame[i])
                valid.append(True)
            else:
                pts.append(None)
                valid.append(False)
        first = next(p for p in pts if p is not None)
        pts = [first if p is None else p for p in pts]
        pad = HISTORY - len(pts)
        hist = np.array([pts[0]] * pad + pts)
        tracks[int(i)] = TrackInput(int(i), hist, np.array([False] * pad + valid))
    return tracks


def rom_robot(spec: TrialSpec, lip: LipParams, start, goal) -> RobotModel:
    """The ROM robot of a planner: the LIP for the MPC planners, else the floor."""
    if spec.planner == 'straight':
        return StraightWalker(lip, start, goal)
    if spec.planner == 'orca':
        return OrcaRobot(lip, start, goal, spec.orca_max_speed or lip.v_bounds[1],
                         spec.orca_radius)
    return LipRobot(lip, start)


class _CrowdTrack:
    """The crowd and its frames: the crowd's state before each of its sub-steps, kept in
    the robot model's ticks."""

    def __init__(self, crowd) -> None:
        self.crowd = crowd
        self.tick = 0
        self.frames: list[CrowdFrame] = []

    def at(self, tick: int) -> tuple[np.ndarray, np.ndarray]:
        """Ids and positions at ``tick`` (a touchdown): the crowd's state there, or, for
        a touchdown between two of its sub-steps, interpolated toward its state."""
        crowd = self.crowd
        if self.tick == tick or not self.frames:
            return crowd.ids, crowd.positions
        return crowd_between(self.frames[-1], CrowdFrame(self.tick, crowd.ids,
                                                         crowd.positions), tick)

    def advance(self, motion) -> None:
        """The crowd through one walking step's sub-steps."""
        for inp in motion.crowd_inputs:
            self.frames.append(CrowdFrame(inp.tick, self.crowd.ids, self.crowd.positions))
            self.crowd.step(inp.dt, inp.position, inp.velocity)
            self.tick = inp.tick + inp.ticks

    def close(self) -> list[CrowdFrame]:
        """The frames, the crowd's present state appended when it is past the last one."""
        if not self.frames or self.frames[-1].tick < self.tick:
            self.frames.append(CrowdFrame(self.tick, self.crowd.ids, self.crowd.positions))
        return self.frames


def run_trial(spec: TrialSpec, lip: LipParams | None = None,
              robot: RobotModel | None = None) -> TrialResult:
    """Run one trial; deterministic given the spec. ``lip``: the planner's bounds
    (default: the spec's robot profile and step length); ``robot``: the robot model
    (default: the ROM robot of the planner, with ``lip``'s bounds). A robot model given
    must start where the spec's seed puts the robot (:func:`trial_scene`)."""
    os.environ.setdefault('OMP_NUM_THREADS', '1')
    lip = lip or robot_lip(spec)
    T = lip.step_duration
    scene, crowd = trial_scene(spec)
    goal = np.asarray(scene.robot_goal, dtype=float)
    start = [float(c) for c in scene.robot_start]
    robot = robot or rom_robot(spec, lip, start, goal)
    world = _CrowdTrack(crowd)
    loop = step_loop_for(spec, lip)
    onboard = None
    if loop is not None:
        loop.set_goal(goal)
        onboard = OnboardPipeline(predictor_for(spec, T, world), loop)
    res = robot.result_type(spec=spec.record(), reached=False, steps=0, start=start,
                            goal=goal.tolist())
    params = {**MPC_DEFAULTS, **spec.mpc}
    personal_space = params['personal_space_a'], params['personal_space_b']
    log: list[dict[int, np.ndarray]] = []      # the crowd at each touchdown
    touchdowns: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []   # state, ids, positions
    td = robot.start()
    while td is not None:
        q, xy = td.step_index, td.position
        ids, positions = world.at(td.tick)
        touchdowns.append((td.touchdown.state.as_array(), ids, positions))
        if q >= 1:                # the step that ended here
            res.steps = q
            res.speeds.append(td.step_speed)
            res.path_length += td.step_distance
            res.touchdown_min_distance = min(res.touchdown_min_distance,
                                             safety.nearest_distance(xy, positions))
            res.intrusions += safety.personal_space_intrusions(
                xy, td.touchdown.state.theta, positions, *personal_space)
            if np.linalg.norm(xy - goal) <= GOAL_RADIUS:
                res.reached = True
        if res.reached or q >= spec.max_steps:
            if spec.keep_frames:
                res.frames.append(frame(td.touchdown.state.as_array(), None, positions, None))
            break
        log.append(dict(zip(ids.tolist(), positions)))
        plan = peds = command = None
        if onboard is not None:
            near = ids[np.linalg.norm(positions - xy, axis=1)
                       <= onboard.predictor.sensory_radius]
            tracks = histories(log, near.tolist())
            t0 = time.perf_counter()
            result = onboard.on_touchdown(td.touchdown, list(tracks.values()), time=td.time)
            res.touchdown_times.append(time.perf_counter() - t0)
            plan, peds, command = result.plan, result.pedestrians, result.command
            res.pedestrians_planned.append(len(peds))
            res.record_plan(plan)
        if spec.keep_frames:      # robot, crowd and plan at this instant
            res.frames.append(frame(td.touchdown.state.as_array(), plan, positions, peds))
        motion = robot.step(command, crowd)
        world.advance(motion)
        td = motion.touchdown
    safety_log = robot.judge(world.close())
    res.min_distance = safety_log.min_distance
    res.at_fault_intrusions = safety_log.at_fault_intrusions
    res.passive_intrusions = safety_log.passive_intrusions
    res.unseen_intrusions = safety_log.unseen_intrusions
    res.freezing_steps = safety.freezing_steps(res.speeds)  # the loop ends at the goal
    if spec.fault_windows:
        res.fault_windows = [fault_window(touchdowns, s, T)
                             for s in sorted(safety_log.at_fault_steps)
                             if s + 1 < len(touchdowns)]
    robot.finish(res)
    return res


def predictor_for(spec: TrialSpec, step_duration: float, world: '_CrowdTrack'):
    """The pedestrian predictor of a trial: szn_prediction's PPN (``spec.predictor``
    'ppn') or the crowd's true future ('oracle', :mod:`szn_bench.oracle`)."""
    values = spec.prediction_values()
    if spec.predictor == 'ppn':
        return pipeline.load_predictor(values, step_duration)
    check_oracle(spec.planner, spec.visible, spec.crowd)
    live = pipeline.predictor_settings(values)
    return OraclePredictor(lambda: world.crowd, step_duration, live.sensory_radius,
                           live.max_pedestrians)


def fault_window(touchdowns, step: int, step_duration: float,
                 radius: float = WINDOW_RADIUS) -> FaultWindow:
    """The :class:`FaultWindow` of at-fault step ``step`` from the (state, ids,
    positions) of every touchdown: the pedestrians within ``radius`` of the robot at the
    step's start at any of the window's touchdowns; at fault, those the step intrudes
    on at fault who were in the scene at the touchdown before it (``szn_bench.safety``:
    the unseen are not)."""
    first = max(0, step - FAULT_HISTORY)
    rows = touchdowns[first:step + 2]
    centre = rows[step - first][0][:2]
    near = set()
    for _, ids, positions in rows:
        close = np.linalg.norm(positions - centre, axis=1) <= radius
        near.update(ids[close].tolist())
    crowd = [CrowdSnapshot([int(i) for i in ids if i in near],
                           [p.tolist() for i, p in zip(ids, positions) if i in near])
             for _, ids, positions in rows]
    (x0, ids0, p0), (x1, ids1, p1) = touchdowns[step], touchdowns[step + 1]
    parts = safety.interval_parts(p0, p1, safety.pairs_by_id(ids0, ids1))
    unseen = safety.unseen_rows(ids0, ids1, touchdowns[max(step - 1, 0)][1])
    at_fault = set()
    for part in parts:
        end = part.where == 'end'
        fault = part.safety(x0[:2], x1[:2], step_duration,
                            (x1[:2] - x0[:2]) / step_duration).at_fault
        hit = part.rows[fault & ~unseen[int(end)][part.rows]]
        at_fault.update((ids1 if end else ids0)[hit].tolist())
    return FaultWindow(step, first, [r[0].tolist() for r in rows], crowd, sorted(at_fault))


def trial_scene(spec: TrialSpec):
    """The scene (its start sampled) and the crowd of a trial, from its seed: every robot
    model of one seed meets the same start and crowd."""
    from szn_sim.crowd import make_crowd
    from szn_sim.crowd.scene import load_scenario, Scene

    rng = np.random.default_rng(spec.seed)
    scene = (load_scenario(spec.scenario) if spec.scenario else Scene.paper()) \
        .with_robot_start(rng)
    # recorded people cannot react: a replay is always the invisible-robot condition
    visible = spec.visible and spec.crowd != 'replay'
    crowd = make_crowd(spec.crowd, spec.pedestrians, rng, scene, robot_visible=visible,
                       **spec.crowd_params)
    return scene, crowd


def frame(x, plan, positions: np.ndarray, peds) -> dict:
    """What the storyboard draws of one step (before the crowd moves): the robot's state
    ``x``, the pedestrians' ``positions``, the plan and the prediction."""
    f = {'robot': x.tolist(), 'pedestrians': positions.tolist()}
    if peds is not None and len(peds):   # PPN's set for the end of the first step
        f['ped_centers'] = peds.centers[:, 0].tolist()
        f['ped_generators'] = peds.generators[:, 0].tolist()
    if plan is not None:
        f['plan'] = plan.states.tolist()
        f['feet'] = foot_positions(plan.states, plan.controls, 0.4, LEFT).tolist()
        f['social_centers'] = np.asarray(plan.social_centers).tolist()
        f['social_generators'] = np.asarray(plan.social_generators).tolist()
        f['ego_generators'] = np.asarray(plan.ego_generators).tolist()
    return f
