"""The onboard planning pipeline built from parameters, ROS-free: one table of the
``szn_mpc`` and ``szn_prediction`` parameters (:class:`szn_util.parameters.Param`: name,
default, description, range, choices, live) and the functions that turn their values
into the predictor, the planner and the step loop, and apply live changes to them.

The nodes declare their parameters from these tables and build their cores with these
functions; ``szn bench`` builds the same cores from the same defaults (the values the
nodes' YAML files hold, a test keeps them equal), so the benchmark runs what the robot
runs.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

from szn_util.parameters import defaults, Param

from .lip import LipParams
from .mpc.config import MODES, MpcConfig, ON_INFEASIBLE
from .mpc.planner import gp_model_error, StepPlanner
from .prediction import PedestrianPredictor
from .perception_health import PerceptionLimits
from .set_calibration import OnlineSetCalibration
from .step_loop import StepLoop


INF = math.inf

MPC_PARAMETERS = (
    Param('mode', 'decoupled', 'planner', choices=MODES),
    Param('robot', 'envelope', "the step bounds: 'envelope' (what the robot was walk-tested "
          "within, config/robot_envelope.yaml), 'paper' (the paper's table: 0.2 m "
          "steps, no side steps) or an envelope YAML file"),
    Param('min_velocity', -0.1, 'the planner walks backward no faster than this even where '
          "the robot's envelope allows more (the paper's v_loc bound; backing away from "
          'people kept the robot from its goal in 7 % of crowd trials) [m/s]', (-2.0, 2.0),
          live=True),
    Param('horizon', 4, 'planning horizon N [steps]', (1, 7)),
    Param('w_goal', 3.0, 'W1: terminal position/velocity weight', (0.0, 1e4), live=True),
    Param('w_goal_heading', 1.0, 'W2: terminal heading weight', (0.0, 1e4), live=True),
    Param('w_social', 1.0, 'W3: social path tracking weight [1/m^2]', (0.0, 1e4), live=True),
    Param('w_social_heading', 0.5, 'W4: social heading weight', (0.0, 1e4), live=True),
    Param('social_cost', True, 'track the ESN social path (SZN modes)', live=True),
    Param('v_terminal', 0.0, 'terminal sagittal velocity [m/s]', (-1.0, 2.0), live=True),
    Param('personal_space_a', 0.3, 'personal space along the heading, a [m]', (0.0, 2.0),
          live=True),
    Param('personal_space_b', 0.2, 'personal space across the heading, b [m]', (0.0, 2.0),
          live=True),
    Param('dcbf_gamma', 0.3, 'DCBF decay rate gamma in (0, 1]', (1e-3, 1.0), live=True),
    Param('dcbf_radius', 0.5, 'DCBF safety radius r [m]', (0.0, 5.0), live=True),
    Param('time_budget', 0.2, 'solve time before the fallback is sent [s]', (1e-3, 10.0),
          live=True),
    Param('on_infeasible', 'evade', "after a failed solve, when the shifted plan is not "
          "collision-free: 'evade' (the step that keeps the most clearance from the "
          "predicted sets), 'stop' or 'least_violation'", choices=ON_INFEASIBLE, live=True),
    Param('safety_distance', 0.5, "navigation-safety distance d: the robot's collision set "
          'covers a disc of this radius [m]; 0: the personal-space box alone', (0.0, 3.0),
          live=True),
    Param('hard_steps', 1, 'collision rows of the first this many steps are hard; later '
          'ones are exact-penalty soft rows (horizon: all hard, as in the paper)', (1, 7),
          live=True),
    Param('soft_reach', True, 'the ESN reach rows are soft rows (false: hard, the paper)',
          live=True),
    Param('present_margin', 0.3, 'a pedestrian within safety_distance + this of the robot '
          'now may not be approached during the first step [m]', (0.0, 3.0), live=True),
    Param('present_approach_speed', 0.05, '... faster than this, on average over the step '
          '[m/s]', (0.0, 2.0), live=True),
    Param('check_midpoints', True, 'collision rows also half way through each step',
          live=True),
    Param('restart_violation', INF, 'a second SQP start from the evasive step when '
          'the first ends infeasible or (finite values) inside a later predicted set by '
          'more than this [m]', (0.0, INF), live=True),
    Param('max_iterations', 8, 'SQP iterations per solve', (1, 100), live=True),
    Param('qp_solver', 'daqp', "QP solver: 'daqp' (DAQP's own package) or a CasADi "
          'conic plugin (qpoases, osqp, casadi_daqp, ...)'),
    Param('model_error_gp', '', "model-error GP (.npz) for the G_mu generators: empty: none; "
          "'shipped': share/szn_description/config/model_error_gp.npz"),
    Param('esn_weights', '', 'ESN weights (.npz); empty: the shipped esn_univ'),
    Param('ppn_weights', '', 'PPN weights for the coupled mode; empty: shipped'),
    Param('goal_tolerance', 0.3, 'stop within this of the goal [m]', (0.01, 10.0), live=True),
    Param('step_width', 0.4, 'lateral foot spacing sent to the low level [m]', (0.0, 1.0),
          live=True),
    Param('prediction_timeout', 0.15, 'wait this long after a touchdown for its prediction '
          '[s]', (0.0, 10.0), live=True),
    Param('require_prediction', True, 'without a fresh prediction send a stop step (true) '
          'or plan with no pedestrians (false)', live=True),
    Param('frame_id', 'world', 'frame of goals, plans and zonotopes'),
    Param('max_goal_coordinate', 1e4, 'goals with a coordinate beyond this are refused (not '
          'a physical place; status INVALID_INPUT) [m]', (1.0, 1e6), live=True),
    Param('workspace_radius', 50.0, 'goals farther than this from the origin are accepted '
          'with a warning [m]', (0.0, 1e6), live=True),
    Param('perception_max_age', 0.5, 'newest pedestrian detection older than this (the '
          "solved touchdown's stamp against the prediction's latest_detection_stamp), or "
          'the tracks vanished all at once: status PERCEPTION_STALE and the speed capped '
          '[s]', (0.05, 10.0), live=True),
    Param('perception_stop_age', 2.0, 'older than this (a vanish: this less '
          'perception_max_age after it): stop steps [s]', (0.1, 60.0), live=True),
    Param('stale_max_velocity', 0.2, 'speed cap while perception is stale, reached within '
          "the robot's speed change per step [m/s]", (0.0, 2.0), live=True),
    Param('vanish_min_tracks', 3, 'this many pedestrians predicted within vanish_radius, '
          'and then none at all in the next step, are vanished tracks (PERCEPTION_STALE): '
          'the room is unknown, not empty', (1, 1000), live=True),
    Param('vanish_radius', 3.0, "... within this of the robot: nearer than the prediction's "
          'sensory radius by more than a step of walking, so that people leaving it are no '
          'vanish [m]', (0.1, 100.0), live=True),
    Param('delay_compensation', True, 'the low level latches the newest command at a '
          'touchdown, so the command solved after touchdown q runs in step q + 1: plan from '
          'the LIP prediction of x_{q+1} under the command already sent for step q (false: '
          'plan step q itself, for a low level that waits for the command)'),
)

PREDICTION_PARAMETERS = (
    Param('weights', '', 'PPN weight file (.npz); empty: the shipped ppn_univ.npz'),
    Param('calibration_coverage', 0.9, 'online calibration: inflate the first '
          'calibration_steps sets so that this fraction of the recently observed positions '
          "fell inside the sets predicted for them (0: publish PPN's sets as they are)",
          (0.0, 0.999)),
    Param('calibration_steps', 2, 'how many of the 7 sets the online calibration inflates',
          (1, 7)),
    Param('calibration_window', 300, 'observations per step the quantile is taken over',
          (10, 100000)),
    Param('sensory_radius', 4.0, 'pedestrians farther than this from the robot are not '
          'predicted [m]', (0.1, 100.0), live=True),
    Param('max_pedestrians', 30, 'predict at most this many, nearest first', (0, 1000),
          live=True),
    Param('z_mode', 'zero', "'zero': the mean prediction (PPN's point head where it has one); "
          "'sampled': z ~ N(0, I)",
          choices=('zero', 'sampled'), live=True),
    Param('seed', 0, 'seed of the latent samples in sampled mode', (0, 2 ** 31 - 1)),
    Param('min_valid_history', 4, 'skip tracks with fewer observed (not filled) samples in '
          'their last 8', (1, 8), live=True),
    Param('frame_id', 'world', 'frame of the published zonotopes'),
    Param('publish_markers', True, 'also publish visualization/pedestrian_zonotopes',
          live=True),
    Param('input_wait', 0.0, "lockstep simulations: a touchdown's snapshot waits at most "
          'this long (steady clock) for its LipState and the plan made at the touchdown '
          'before, which may be late while DDS discovery is still matching the nodes; 0: '
          'predict at once with what is there [s]', (0.0, 60.0)),
)


def robot_lip(robot: str) -> LipParams:
    """The LIP bounds of a robot profile: 'envelope', 'paper' or an envelope file
    (:mod:`szn_description.robot_envelope`); ValueError with one line if it cannot be read."""
    from szn_description.robot_envelope import resolve
    return LipParams.from_envelope(resolve(robot))


def mpc_config(values: dict, lip: LipParams | None = None) -> MpcConfig:
    """The planner's config from ``szn_mpc`` parameter values (``lip``: the robot's
    bounds if already resolved; ``min_velocity`` tightens its backward speed)."""
    v = {**defaults(MPC_PARAMETERS), **values}
    lip = lip or robot_lip(v['robot'])
    lo, hi = lip.v_bounds
    if not math.isfinite(v['min_velocity']) or v['min_velocity'] > hi:
        raise ValueError(f"min_velocity must be finite and <= the robot's top speed {hi}")
    lip = replace(lip, v_bounds=(max(lo, v['min_velocity']), hi))
    return MpcConfig(
        mode=v['mode'], lip=lip, horizon=v['horizon'],
        w_goal=v['w_goal'], w_goal_heading=v['w_goal_heading'], w_social=v['w_social'],
        w_social_heading=v['w_social_heading'], social_cost=v['social_cost'],
        v_terminal=v['v_terminal'],
        personal_space=(v['personal_space_a'], v['personal_space_b']),
        dcbf_gamma=v['dcbf_gamma'], dcbf_radius=v['dcbf_radius'],
        time_budget=v['time_budget'], on_infeasible=v['on_infeasible'],
        safety_distance=v['safety_distance'], hard_steps=min(v['hard_steps'], v['horizon']),
        soft_reach=v['soft_reach'], present_margin=v['present_margin'],
        present_approach_speed=v['present_approach_speed'],
        check_midpoints=v['check_midpoints'], restart_violation=v['restart_violation'],
        max_iterations=v['max_iterations'], qp_solver=v['qp_solver'])


def load_planner(values: dict, lip: LipParams | None = None, esn=None, ppn=None,
                 model_error=None) -> StepPlanner:
    """The step planner of ``szn_mpc`` parameter values; ``esn``/``ppn`` weights and the
    ``model_error`` function may be passed in already loaded."""
    from szn_description.model_error import load_model_error_gp
    from .networks.shipped import resolve
    from .networks.weights import load_weights
    v = {**defaults(MPC_PARAMETERS), **values}
    cfg = mpc_config(v, lip)
    if esn is None and cfg.mode != 'dcbf':
        esn = load_weights(resolve(v['esn_weights'] or 'esn'))[1]
    if ppn is None and cfg.mode == 'coupled':
        ppn = load_weights(resolve(v['ppn_weights'] or 'ppn'))[1]
    if model_error is None and v['model_error_gp']:
        gp = v['model_error_gp']
        model_error = gp_model_error(load_model_error_gp(None if gp == 'shipped' else gp))
    return StepPlanner(cfg, esn, ppn, model_error)


def perception_limits(values: dict) -> PerceptionLimits:
    """How stale perception is judged, from ``szn_mpc`` parameter values."""
    v = {**defaults(MPC_PARAMETERS), **values}
    return PerceptionLimits(v['perception_max_age'], v['perception_stop_age'],
                            v['stale_max_velocity'], v['vanish_min_tracks'],
                            v['vanish_radius'])


def step_loop(planner: StepPlanner, values: dict) -> StepLoop:
    """The step loop around ``planner`` with ``szn_mpc`` parameter values."""
    v = {**defaults(MPC_PARAMETERS), **values}
    return StepLoop(planner, v['delay_compensation'], v['goal_tolerance'],
                    v['max_goal_coordinate'], v['workspace_radius'], perception_limits(v))


@dataclass(frozen=True)
class LoopSettings:
    """What a running step loop takes from the ``szn_mpc`` parameters: the node builds one
    for every accepted live change (that is the change's validation) and applies it with
    :func:`reconfigure` at the next touchdown."""

    config: MpcConfig
    goal_tolerance: float
    max_goal_coordinate: float
    workspace_radius: float
    perception: PerceptionLimits


def loop_settings(values: dict, lip: LipParams | None = None) -> LoopSettings:
    """The settings of ``szn_mpc`` parameter values; ValueError (one line) when they do
    not make a planner (``lip``: the robot's bounds, as for :func:`mpc_config`)."""
    v = {**defaults(MPC_PARAMETERS), **values}
    return LoopSettings(mpc_config(v, lip), v['goal_tolerance'], v['max_goal_coordinate'],
                        v['workspace_radius'], perception_limits(v))


def reconfigure(loop: StepLoop, settings: LoopSettings) -> None:
    """Apply ``settings`` to a running loop between two solves: the planner's problem is
    rebuilt only when its config changed; the goal, the last command and the previous
    plan (the shifted-plan fallback) are kept."""
    if settings.config != loop.planner.cfg:
        loop.planner.cfg = settings.config
    loop.goal_tolerance = settings.goal_tolerance
    loop.max_goal_coordinate = settings.max_goal_coordinate
    loop.workspace_radius = settings.workspace_radius
    loop.monitor.limits = settings.perception


def load_predictor(values: dict, step_duration: float = 0.4) -> PedestrianPredictor:
    """PPN's predictor of ``szn_prediction`` parameter values."""
    from .networks.shipped import resolve
    v = {**defaults(PREDICTION_PARAMETERS), **values}
    coverage = v['calibration_coverage']
    if not (math.isfinite(coverage) and 0.0 <= coverage < 1.0):
        raise ValueError(f'calibration_coverage must be in [0, 1), not {coverage}')
    calibration = OnlineSetCalibration(coverage, v['calibration_steps'],
                                       window=v['calibration_window'],
                                       step_duration=step_duration) if coverage > 0 else None
    return PedestrianPredictor(resolve(v['weights'] or 'ppn'),
                               sensory_radius=v['sensory_radius'],
                               max_pedestrians=v['max_pedestrians'], z_mode=v['z_mode'],
                               seed=v['seed'], min_valid_history=v['min_valid_history'],
                               calibration=calibration)


@dataclass(frozen=True)
class PredictorSettings:
    """What a running predictor takes from the live ``szn_prediction`` parameters."""

    sensory_radius: float
    max_pedestrians: int
    z_mode: str
    min_valid_history: int


def predictor_settings(values: dict) -> PredictorSettings:
    """The live settings of ``szn_prediction`` parameter values (checked by the table)."""
    v = {**defaults(PREDICTION_PARAMETERS), **values}
    return PredictorSettings(v['sensory_radius'], v['max_pedestrians'], v['z_mode'],
                             v['min_valid_history'])


def reconfigure_predictor(predictor: PedestrianPredictor, settings: PredictorSettings) -> None:
    """Apply ``settings`` to a running predictor between two predictions (the online
    calibration's records are kept)."""
    predictor.sensory_radius = settings.sensory_radius
    predictor.max_pedestrians = settings.max_pedestrians
    predictor.z_mode = settings.z_mode
    predictor.min_valid_history = settings.min_valid_history
