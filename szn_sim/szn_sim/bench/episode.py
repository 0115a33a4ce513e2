"""One benchmark trial at the ROM level (paper Experiment 2), ROS-free.

The robot is the planner's LIP: each walking step it executes the first planned step
exactly (x_{q+1} = Phi(x_q, u_q)). The crowd advances 0.4 s per step, reacting to the
robot (visible) or not; the robot "perceives" the pedestrians within the sensory
radius from their true positions at each touchdown (8-step histories, oldest first),
and PPN predicts them, conditioned on the previous plan's next step (decoupled and DCBF;
the coupled planner runs PPN itself inside its NLP).
"""
from __future__ import annotations

import math
import os
from functools import lru_cache
from dataclasses import asdict, dataclass, field

import numpy as np

from szn_cli import safety
from szn_planner.lip import LipParams
from szn_planner.mpc.config import MpcConfig
from szn_planner.model_error import load_model_error_gp
from szn_planner.lip import rollout, toward_goal_controls
from szn_planner.mpc.planner import gp_model_error, StepPlanner
from szn_planner.mpc.scene import EgoState, FALLBACK_NONE, Pedestrians, STATUS_OK
from szn_planner.networks.shipped import resolve
from szn_planner.networks.weights import load_weights
from szn_planner.prediction import PedestrianPredictor, TrackInput
from szn_planner.set_calibration import OnlineSetCalibration

PLANNERS = ('decoupled', 'coupled', 'dcbf', 'decoupled_nosocial', 'straight', 'orca')
SAFE_DISTANCE = safety.SAFE_DISTANCE   # d of navigation safety (= DCBF r) [m]
GOAL_RADIUS = 1.0          # success: CoM within this of the goal [m]
HISTORY = 8


@dataclass
class TrialSpec:
    planner: str
    crowd: str = 'social_force'
    pedestrians: int = 30
    visible: bool = True
    seed: int = 0
    max_steps: int = 100
    keep_frames: bool = False      # store per-step states for the storyboard
    crowd_params: dict = field(default_factory=dict)   # passed to make_crowd
    on_infeasible: str = 'evade'                       # MpcConfig.on_infeasible
    model_error_gp: str = ''                           # '' none, 'shipped' or a path
    time_budget: float = 0.2                           # MpcConfig.time_budget [s]
    mpc: dict = field(default_factory=dict)            # other MpcConfig fields
    set_coverage: float = 0.9      # online calibration of the first 2 predicted sets; 0 off
    step_length: float = 0.2       # the LIP's |Delta x_loc| bound (paper table) [m]
    orca_max_speed: float = 0.5    # the ORCA robot floor's speed cap [m/s]
    orca_radius: float = 0.5       # ... and its radius (pedestrians: 0.3) [m]
    scenario: str = ''             # a scene name or path (szn_sim.crowd); '' the paper's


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
    # safety (szn_cli.safety): robot and pedestrians move linearly between touchdowns
    min_distance: float = math.inf             # continuous closest approach, any pedestrian [m]
    touchdown_min_distance: float = math.inf   # ... at the touchdowns only [m]
    at_fault_intrusions: int = 0   # steps within 0.5 m walking toward someone at > 0.1 m/s
    passive_intrusions: int = 0    # steps within 0.5 m, none at fault
    freezing_steps: int = 0        # steps slower than 0.05 m/s before the goal
    intrusions: int = 0            # pedestrians in twice the personal-space box, summed
    social_metric: list = field(default_factory=list)   # ESN-path deviation per step
    path_length: float = 0.0
    frames: list = field(default_factory=list)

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


def _planner_for(name: str, lip: LipParams, on_infeasible: str, gp_path: str = '',
                 time_budget: float = 0.2, overrides: dict | None = None):
    if name in ('straight', 'orca'):
        return None
    model_error = None
    if gp_path:
        model_error = gp_model_error(load_model_error_gp(
            None if gp_path == 'shipped' else gp_path))
    mode = 'decoupled' if name == 'decoupled_nosocial' else name
    cfg = MpcConfig(mode=mode, lip=lip, social_cost=name != 'decoupled_nosocial',
                    on_infeasible=on_infeasible, time_budget=time_budget, **(overrides or {}))
    esn, ppn = _shipped_params('esn'), _shipped_params('ppn')
    return StepPlanner(cfg, esn, ppn, model_error)


def _histories(log: list[dict[int, np.ndarray]], ids) -> dict[int, TrackInput]:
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
    lip = lip or LipParams(dx_bounds=(-spec.step_length, spec.step_length))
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
    planner = _planner_for(spec.planner, lip, spec.on_infeasible, spec.model_error_gp,
                           spec.time_budget, spec.mpc)
    calibration = OnlineSetCalibration(spec.set_coverage, step_duration=T) \
        if spec.set_coverage > 0 else None
    predictor = PedestrianPredictor(resolve('ppn'), sensory_radius=4.0, max_pedestrians=30,
                                    calibration=calibration)
    res = TrialResult(spec=asdict(spec), reached=False, steps=0, start=x[:2].tolist(),
                      goal=goal.tolist())
    log: list[dict[int, np.ndarray]] = [dict(zip(crowd.ids.tolist(), crowd.positions))]
    ego_next = np.zeros(2)
    robot_vel = np.zeros(2)
    a, b = MpcConfig().personal_space
    safety_log = safety.SafetyLog()
    for step in range(spec.max_steps):
        ids = crowd.ids
        near = ids[np.linalg.norm(crowd.positions - x[:2], axis=1) <= 4.0]
        tracks = _histories(log, near.tolist())
        plan, peds = None, None
        if planner is not None:
            pred = predictor.predict(x[:2], ego_next, list(tracks.values()), time=step * T)
            peds = Pedestrians.from_predictions(
                pred.predictions, {i: t.history for i, t in tracks.items()})
            plan = planner.solve(EgoState(*x), goal, peds)
            u = plan.controls[0]
            res.solve_times.append(plan.solve_time)
            res.statuses.append(plan.status)
            res.fallbacks.append(plan.fallback)
            if 'social' in plan.cost_terms and plan.status == STATUS_OK \
                    and plan.fallback == FALLBACK_NONE:
                res.social_metric.append(plan.cost_terms['social'])
            nxt = plan.states[1:3, :2]
            ego_next = nxt[1] - nxt[0]            # the plan's next step after this one
            x_next = plan.states[1]
        elif spec.planner == 'straight':
            # v_loc 0.5 m/s for the paper's 0.2 m steps, in proportion for longer ones
            u = toward_goal_controls(lip, x, goal, 1, v_desired=2.5 * lip.dx_bounds[1])[0]
            x_next = rollout(lip, x, u[None])[1]
        else:  # orca
            v = _orca_robot_step(x[:2], robot_vel, goal, crowd.positions, crowd.velocities,
                                 T, spec.orca_max_speed, spec.orca_radius)
            x_next = np.array([x[0] + v[0] * T, x[1] + v[1] * T, float(np.linalg.norm(v)),
                               math.atan2(v[1], v[0]) if np.linalg.norm(v) > 1e-6 else x[3],
                               0.0])
        robot_vel = (x_next[:2] - x[:2]) / T
        if spec.keep_frames:       # robot and crowd at the same instant, the plan from it
            res.frames.append(_frame(x, plan, crowd, peds))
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
        res.frames.append(_frame(x, None, crowd, None))
    res.min_distance = safety_log.min_distance
    res.at_fault_intrusions = safety_log.at_fault_intrusions
    res.passive_intrusions = safety_log.passive_intrusions
    res.freezing_steps = safety.freezing_steps(res.speeds)  # the loop ends at the goal
    return res


def _frame(x, plan, crowd, peds) -> dict:
    """What the storyboard draws of one step (before the crowd moves)."""
    f = {'robot': x.tolist(), 'pedestrians': crowd.positions.tolist()}
    if peds is not None and len(peds):   # PPN's set for the end of the first step
        f['ped_centers'] = peds.centers[:, 0].tolist()
        f['ped_generators'] = peds.generators[:, 0].tolist()
    if plan is not None:
        f['plan'] = plan.states.tolist()
        f['feet'] = (plan.states[:-1, :2] + plan.controls[:, :1] * np.stack(
            [np.cos(plan.states[:-1, 3]), np.sin(plan.states[:-1, 3])], 1)).tolist()
        f['social_centers'] = np.asarray(plan.social_centers).tolist()
        f['social_generators'] = np.asarray(plan.social_generators).tolist()
        f['ego_generators'] = np.asarray(plan.ego_generators).tolist()
    return f
