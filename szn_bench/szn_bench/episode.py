"""One benchmark trial at the ROM level (paper Experiment 2), ROS-free.

The MPC planners run the robot's own pipeline (``szn_planner.pipeline``: the predictor
and the planner built from the nodes' parameter defaults, and the same step loop as
``szn_mpc``, delay compensation included). The robot is the planner's LIP with the
robot profile's bounds: each walking step it executes the command sent at the previous
touchdown (as the low level latches it), exactly (x_{q+1} = Phi(x_q, u(command))); with
no command yet it steps in place. The crowd advances 0.4 s per step, reacting to the
robot (visible) or not; the robot "perceives" the pedestrians within the predictor's
sensory radius from their true positions at each touchdown (8-step histories, oldest
first), and PPN predicts them, conditioned on the robot's step as the last plan sent has
it (the coupled planner runs PPN itself inside its NLP). The floors (blind walker, ORCA
robot) act on the present without that one-step delay.
"""
from __future__ import annotations

import math
import os
from functools import lru_cache
from dataclasses import asdict, dataclass, field, replace

import numpy as np

from szn_bench import safety
from szn_planner.model_error import load_model_error_gp
from szn_planner import pipeline
from szn_planner.lip import LipParams, foot_positions, rollout, toward_goal_controls
from szn_planner.mpc.planner import gp_model_error
from szn_planner.mpc.scene import EgoState, FALLBACK_NONE, STATUS_OK
from szn_planner.networks.shipped import resolve
from szn_planner.networks.weights import load_weights
from szn_planner.onboard import OnboardPipeline
from szn_planner.prediction import TrackInput
from szn_planner.step_loop import Command, Touchdown
from szn_util.stance import LEFT

PLANNERS = ('decoupled', 'coupled', 'dcbf', 'decoupled_nosocial', 'decoupled_nostl', 'straight',
            'orca')
# decoupled_nosocial: without the social cost; decoupled_nostl: with the ESN trained
# without the STL losses (the shipped esn_univ_nostl); the paper's Experiment 1 (c)
SAFE_DISTANCE = safety.SAFE_DISTANCE   # d of navigation safety (= DCBF r) [m]
GOAL_RADIUS = 1.0          # success: CoM within this of the goal [m]
HISTORY = 8
# the nodes' parameter defaults (szn_planner.pipeline's tables): what a trial runs unless
# its spec says otherwise
MPC_DEFAULTS = pipeline.defaults(pipeline.MPC_PARAMETERS)
PREDICTION_DEFAULTS = pipeline.defaults(pipeline.PREDICTION_PARAMETERS)


@dataclass
class TrialSpec:
    """One trial. ``on_infeasible``, ``model_error_gp``, ``time_budget`` and ``robot`` are
    the ``szn_mpc`` parameters of those names and ``set_coverage`` is ``szn_prediction``'s
    ``calibration_coverage`` (defaults: the tables'); ``mpc`` and ``prediction`` hold any
    other parameter values of the two nodes (``mode`` and ``social_cost`` follow the
    planner's name)."""

    planner: str
    crowd: str = 'social_force'
    pedestrians: int = 30
    visible: bool = True
    seed: int = 0
    max_steps: int = 100
    keep_frames: bool = False      # store per-step states for the storyboard
    crowd_params: dict = field(default_factory=dict)   # passed to make_crowd
    on_infeasible: str = MPC_DEFAULTS['on_infeasible']
    model_error_gp: str = MPC_DEFAULTS['model_error_gp']   # '' none, 'shipped' or a path
    time_budget: float = MPC_DEFAULTS['time_budget']       # [s]
    mpc: dict = field(default_factory=dict)            # other szn_mpc parameters
    # online calibration of the first predicted sets; 0 off
    set_coverage: float = PREDICTION_DEFAULTS['calibration_coverage']
    robot: str = MPC_DEFAULTS['robot']   # step bounds: 'envelope', 'paper' or an envelope file
    step_length: float | None = None   # overrides the profile's |Delta x_loc| bound [m]
    # the ORCA robot floor's speed cap [m/s] (None: the robot profile's top speed)
    orca_max_speed: float | None = None
    orca_radius: float = 0.5       # ... and its radius (pedestrians: 0.3) [m]
    scenario: str = ''             # a scene name or path (szn_sim.crowd); '' the paper's
    prediction: dict = field(default_factory=dict)     # other szn_prediction parameters

    def record(self) -> dict:
        """The spec as a trial's result records it: its fields, ``prediction`` only when
        it holds values (the records of trials without keep their earlier form)."""
        d = asdict(self)
        if not d['prediction']:
            del d['prediction']
        return d

    def mpc_values(self) -> dict:
        """The ``szn_mpc`` parameter values of the trial (the rest: the defaults)."""
        mode = 'decoupled' if self.planner.startswith('decoupled') else self.planner
        return {'mode': mode, 'social_cost': self.planner != 'decoupled_nosocial',
                'on_infeasible': self.on_infeasible, 'time_budget': self.time_budget,
                'robot': self.robot, **self.mpc}

    def prediction_values(self) -> dict:
        """The ``szn_prediction`` parameter values of the trial (the rest: the defaults)."""
        return {**self.prediction, 'calibration_coverage': self.set_coverage}


@dataclass
class TrialResult:
    spec: dict
    reached: bool
    steps: int
    start: list
    goal: list
    speeds: list = field(default_factory=list)          # CoM speed of each step [m/s]
    solve_times: list = field(default_factory=list)     # [s]
    statuses: list = field(default_factory=list)
    fallbacks: list = field(default_factory=list)
    # safety (szn_bench.safety): robot and pedestrians move linearly between touchdowns
    min_distance: float = math.inf             # continuous closest approach, any pedestrian [m]
    touchdown_min_distance: float = math.inf   # ... at the touchdowns only [m]
    at_fault_intrusions: int = 0   # steps within 0.5 m walking toward someone at > 0.1 m/s
    passive_intrusions: int = 0    # steps within 0.5 m, none at fault
    freezing_steps: int = 0        # steps slower than 0.05 m/s before the goal
    intrusions: int = 0            # pedestrians in twice the personal-space box, summed
    social_metric: list = field(default_factory=list)   # ESN-path deviation per step
    path_length: float = 0.0
    frames: list = field(default_factory=list)

    def record_plan(self, plan) -> None:
        """One solve's outcome: its time, status, fallback and, for an optimal SZN plan,
        the social metric (the ROM and the MuJoCo trials record the same way)."""
        self.solve_times.append(plan.solve_time)
        self.statuses.append(plan.status)
        self.fallbacks.append(plan.fallback)
        if 'social' in plan.cost_terms and plan.status == STATUS_OK \
                and plan.fallback == FALLBACK_NONE:
            self.social_metric.append(plan.cost_terms['social'])

    @property
    def safe(self) -> bool:
        """Navigation safety: never closer than 0.5 m, between touchdowns included."""
        return self.min_distance >= SAFE_DISTANCE

    @property
    def fallback_rate(self) -> float | None:
        """Fraction of the solves that sent a fallback step (None: no planner)."""
        return safety.fallback_rate(self.fallbacks)

    def to_json(self) -> dict:
        d = asdict(self)
        d.update(safe=self.safe, fallback_rate=self.fallback_rate,
                 at_fault=self.at_fault_intrusions > 0,
                 passive=self.passive_intrusions > 0)
        return d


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


def _orca_robot_step(pos, vel, goal, peds_pos, peds_vel, dt: float, v_max: float,
                     radius: float = 0.5):
    """The ORCA robot floor: one RVO2 step of a holonomic agent of ``radius`` capped at
    ``v_max`` among the pedestrians (radius 0.3, their velocities preferred)."""
    import pyrvo
    sim = pyrvo.RVOSimulator()
    sim.set_time_step(dt)
    for p, v in zip(peds_pos, peds_vel):
        k = sim.add_agent(tuple(p), 5.0, 10, 2.0, 2.0, 0.3, 1.8, tuple(v))
        sim.set_agent_pref_velocity(k, tuple(v))
    r = sim.add_agent(tuple(pos), 5.0, 10, 2.0, 2.0, radius, v_max, tuple(vel))
    d = np.asarray(goal) - pos
    dist = float(np.linalg.norm(d))
    sim.set_agent_pref_velocity(r, tuple(d / max(dist, 1e-9) * min(v_max, dist / dt)))
    sim.do_step()
    return np.array(sim.get_agent_velocity(r).to_tuple(), dtype=float)


def run_trial(spec: TrialSpec, lip: LipParams | None = None) -> TrialResult:
    """Run one trial; deterministic given the spec (and ``lip``, which replaces the
    paper's LIP with the spec's step length)."""
    from szn_sim.crowd import make_crowd
    from szn_sim.crowd.scene import load_scenario, Scene

    os.environ.setdefault('OMP_NUM_THREADS', '1')
    lip = lip or robot_lip(spec)
    T = lip.step_duration
    rng = np.random.default_rng(spec.seed)
    scene = (load_scenario(spec.scenario) if spec.scenario else Scene.paper()) \
        .with_robot_start(rng)
    # recorded people cannot react: a replay is always the invisible-robot condition
    visible = spec.visible and spec.crowd != 'replay'
    crowd = make_crowd(spec.crowd, spec.pedestrians, rng, scene, robot_visible=visible,
                       **spec.crowd_params)
    goal = np.asarray(scene.robot_goal, dtype=float)
    x = np.array([scene.robot_start[0], scene.robot_start[1], 0.0, 0.0, 0.0])
    loop = step_loop_for(spec, lip)
    onboard = None
    if loop is not None:
        loop.set_goal(goal)
        onboard = OnboardPipeline(pipeline.load_predictor(spec.prediction_values(), T), loop)
        sensory_radius = onboard.predictor.sensory_radius
    res = TrialResult(spec=spec.record(), reached=False, steps=0, start=x[:2].tolist(),
                      goal=goal.tolist())
    log: list[dict[int, np.ndarray]] = [dict(zip(crowd.ids.tolist(), crowd.positions))]
    robot_vel = np.zeros(2)
    params = {**MPC_DEFAULTS, **spec.mpc}
    a, b = params['personal_space_a'], params['personal_space_b']
    safety_log = safety.SafetyLog()
    for step in range(spec.max_steps):
        ids = crowd.ids
        plan, peds = None, None
        if onboard is not None:
            near = ids[np.linalg.norm(crowd.positions - x[:2], axis=1) <= sensory_radius]
            tracks = histories(log, near.tolist())
            # the low level executes the command latched at this touchdown: the one sent
            # at the previous one (none yet: it steps in place)
            executing = loop.last_command
            if executing is None or executing.step_index != step:
                executing = Command(step, 0.0, 0.0, 0.0, step % 2)
            result = onboard.on_touchdown(Touchdown(EgoState(*x), step, step % 2),
                                          list(tracks.values()), time=step * T)
            if not loop.delay_compensation:
                executing = result.command      # a low level that waits for the command
            plan, peds = result.plan, result.pedestrians
            x_next = rollout(lip, x, executing.control(lip, x[2], x[4])[None])[1]
            res.record_plan(plan)
        elif spec.planner == 'straight':
            # v_loc 0.5 m/s for the paper's 0.2 m steps, in proportion for longer ones
            u = toward_goal_controls(lip, x, goal, 1, v_desired=2.5 * lip.dx_bounds[1])[0]
            x_next = rollout(lip, x, u[None])[1]
        else:  # orca
            v = _orca_robot_step(x[:2], robot_vel, goal, crowd.positions, crowd.velocities,
                                 T, spec.orca_max_speed or lip.v_bounds[1], spec.orca_radius)
            x_next = np.array([x[0] + v[0] * T, x[1] + v[1] * T, float(np.linalg.norm(v)),
                               math.atan2(v[1], v[0]) if np.linalg.norm(v) > 1e-6 else x[3],
                               0.0])
        robot_vel = (x_next[:2] - x[:2]) / T
        if spec.keep_frames:       # robot and crowd at the same instant, the plan from it
            res.frames.append(frame(x, plan, crowd, peds))
        before = crowd.ids, crowd.positions
        crowd.step(T, x[:2], robot_vel)
        # the robot walks linearly from x to x_next, the pedestrians between their rows
        safety_log.add(step, x[:2], x_next[:2], before[1], crowd.positions, T,
                       safety.pairs_by_id(before[0], crowd.ids))
        x = x_next
        log.append(dict(zip(crowd.ids.tolist(), crowd.positions)))
        res.steps = step + 1
        res.speeds.append(float(np.linalg.norm(robot_vel)))
        res.path_length += float(np.linalg.norm(robot_vel) * T)
        res.touchdown_min_distance = min(res.touchdown_min_distance,
                                         safety.nearest_distance(x[:2], crowd.positions))
        res.intrusions += safety.personal_space_intrusions(x[:2], x[3], crowd.positions, a, b)
        if np.linalg.norm(x[:2] - goal) <= GOAL_RADIUS:
            res.reached = True
            break
    if spec.keep_frames:
        res.frames.append(frame(x, None, crowd, None))
    res.min_distance = safety_log.min_distance
    res.at_fault_intrusions = safety_log.at_fault_intrusions
    res.passive_intrusions = safety_log.passive_intrusions
    res.freezing_steps = safety.freezing_steps(res.speeds)  # the loop ends at the goal
    return res


def frame(x, plan, crowd, peds) -> dict:
    """What the storyboard draws of one step (before the crowd moves)."""
    f = {'robot': x.tolist(), 'pedestrians': crowd.positions.tolist()}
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
