"""The onboard planning pipeline built from parameters, ROS-free: one table of the
``szn_mpc`` and ``szn_prediction`` parameters (name, default, description) and the
functions that turn their values into the predictor, the planner and the step loop.

The nodes declare their parameters from these tables and build their cores with these
functions; ``szn bench`` builds the same cores from the same defaults (the values the
nodes' YAML files hold, a test keeps them equal), so the benchmark runs what the robot
runs.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

from .lip import LipParams
from .mpc.config import MODES, MpcConfig
from .mpc.planner import gp_model_error, StepPlanner
from .prediction import PedestrianPredictor
from .perception_health import PerceptionLimits
from .set_calibration import OnlineSetCalibration
from .step_loop import StepLoop


@dataclass(frozen=True)
class Param:
    name: str
    default: Any
    description: str
    range: tuple | None = None      # (low, high) the node declares, inclusive


MPC_PARAMETERS = (
    Param('mode', 'decoupled', f'planner: one of {", ".join(MODES)}'),
    Param('robot', 'envelope', "the step bounds: 'envelope' (what the robot was walk-tested "
          "within, config/robot_envelope.yaml), 'paper' (the paper's table: 0.2 m "
          "steps, no side steps) or an envelope YAML file"),
    Param('min_velocity', -0.1, 'the planner walks backward no faster than this even where '
          "the robot's envelope allows more (the paper's v_loc bound; backing away from "
          'people kept the robot from its goal in 7 % of crowd trials) [m/s]'),
    Param('horizon', 4, 'planning horizon N [steps]'),
    Param('w_goal', 3.0, 'W1: terminal position/velocity weight'),
    Param('w_goal_heading', 1.0, 'W2: terminal heading weight'),
    Param('w_social', 1.0, 'W3: social path tracking weight [1/m^2]'),
    Param('w_social_heading', 0.5, 'W4: social heading weight'),
    Param('social_cost', True, 'track the ESN social path (SZN modes)'),
    Param('v_terminal', 0.0, 'terminal sagittal velocity [m/s]'),
    Param('personal_space_a', 0.3, 'personal space along the heading, a [m]'),
    Param('personal_space_b', 0.2, 'personal space across the heading, b [m]'),
    Param('dcbf_gamma', 0.3, 'DCBF decay rate gamma in (0, 1]'),
    Param('dcbf_radius', 0.5, 'DCBF safety radius r [m]'),
    Param('time_budget', 0.2, 'solve time before the fallback is sent [s]'),
    Param('on_infeasible', 'evade', "after a failed solve, when the shifted plan is not "
          "collision-free: 'evade' (the step that keeps the most clearance from the "
          "predicted sets), 'stop' or 'least_violation'"),
    Param('safety_distance', 0.5, "navigation-safety distance d: the robot's collision set "
          'covers a disc of this radius [m]; 0: the personal-space box alone'),
    Param('hard_steps', 1, 'collision rows of the first this many steps are hard; later '
          'ones are exact-penalty soft rows (horizon: all hard, as in the paper)'),
    Param('soft_reach', True, 'the ESN reach rows are soft rows (false: hard, the paper)'),
    Param('present_margin', 0.3, 'a pedestrian within safety_distance + this of the robot '
          'now may not be approached during the first step [m]'),
    Param('present_approach_speed', 0.05, '... faster than this, on average over the step '
          '[m/s]'),
    Param('check_midpoints', True, 'collision rows also half way through each step'),
    Param('restart_violation', math.inf, 'a second SQP start from the evasive step when '
          'the first ends infeasible or (finite values) inside a later predicted set by '
          'more than this [m]'),
    Param('max_iterations', 8, 'SQP iterations per solve'),
    Param('qp_solver', 'daqp', 'CasADi conic plugin for the QPs'),
    Param('model_error_gp', '', "model-error GP (.npz) for the G_mu generators: empty: none; "
          "'shipped': share/szn_planner/weights/model_error_gp.npz"),
    Param('esn_weights', '', 'ESN weights (.npz); empty: the shipped esn_univ'),
    Param('ppn_weights', '', 'PPN weights for the coupled mode; empty: shipped'),
    Param('goal_tolerance', 0.3, 'stop within this of the goal [m]'),
    Param('step_width', 0.4, 'lateral foot spacing sent to the low level [m]'),
    Param('prediction_timeout', 0.15, 'wait this long after a touchdown for its prediction '
          '[s]'),
    Param('require_prediction', True, 'without a fresh prediction send a stop step (true) '
          'or plan with no pedestrians (false)'),
    Param('frame_id', 'world', 'frame of goals, plans and zonotopes'),
    Param('max_goal_coordinate', 1e4, 'goals with a coordinate beyond this are refused (not '
          'a physical place; status INVALID_INPUT) [m]', (1.0, 1e6)),
    Param('workspace_radius', 50.0, 'goals farther than this from the origin are accepted '
          'with a warning [m]', (0.0, 1e6)),
    Param('perception_max_age', 0.5, 'newest pedestrian detection older than this (the '
          "solved touchdown's stamp against the prediction's latest_detection_stamp), or "
          'the tracks vanished all at once: status PERCEPTION_STALE and the speed capped '
          '[s]', (0.05, 10.0)),
    Param('perception_stop_age', 2.0, 'older than this (a vanish: this less '
          'perception_max_age after it): stop steps [s]', (0.1, 60.0)),
    Param('stale_max_velocity', 0.2, 'speed cap while perception is stale, reached within '
          "the robot's speed change per step [m/s]", (0.0, 2.0)),
    Param('vanish_min_tracks', 3, 'this many pedestrians predicted within vanish_radius, '
          'and then none at all in the next step, are vanished tracks (PERCEPTION_STALE): '
          'the room is unknown, not empty', (1, 1000)),
    Param('vanish_radius', 3.0, "... within this of the robot: nearer than the prediction's "
          'sensory radius by more than a step of walking, so that people leaving it are no '
          'vanish [m]', (0.1, 100.0)),
    Param('delay_compensation', True, 'the low level latches the newest command at a '
          'touchdown, so the command solved after touchdown q runs in step q + 1: plan from '
          'the LIP prediction of x_{q+1} under the command already sent for step q (false: '
          'plan step q itself, for a low level that waits for the command)'),
)

PREDICTION_PARAMETERS = (
    Param('weights', '', 'PPN weight file (.npz); empty: the shipped ppn_univ.npz'),
    Param('calibration_coverage', 0.9, 'online calibration: inflate the first '
          'calibration_steps sets so that this fraction of the recently observed positions '
          "fell inside the sets predicted for them (0: publish PPN's sets as they are)"),
    Param('calibration_steps', 2, 'how many of the 7 sets the online calibration inflates '
          '(1..7)'),
    Param('calibration_window', 300, 'observations per step the quantile is taken over'),
    Param('sensory_radius', 4.0, 'pedestrians farther than this from the robot are not '
          'predicted [m]'),
    Param('max_pedestrians', 30, 'predict at most this many, nearest first'),
    Param('z_mode', 'zero', "'zero': the mean prediction; 'sampled': z ~ N(0, I)"),
    Param('seed', 0, 'seed of the latent samples in sampled mode'),
    Param('min_valid_history', 4, 'skip tracks with fewer observed (not filled) samples in '
          'their last 8'),
    Param('frame_id', 'world', 'frame of the published zonotopes'),
    Param('publish_markers', True, 'also publish visualization/pedestrian_zonotopes'),
    Param('input_wait', 0.0, "lockstep simulations: a touchdown's snapshot waits at most "
          'this long (steady clock) for its LipState and the plan made at the touchdown '
          'before, which may be late while DDS discovery is still matching the nodes; 0: '
          'predict at once with what is there [s]'),
)


def defaults(table) -> dict:
    """{name: default} of a parameter table."""
    return {p.name: p.default for p in table}


def robot_lip(robot: str) -> LipParams:
    """The LIP bounds of a robot profile: 'envelope', 'paper' or an envelope file
    (:mod:`.robot_envelope`); ValueError with one line if it cannot be read."""
    from .robot_envelope import resolve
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
    from .model_error import load_model_error_gp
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


def step_loop(planner: StepPlanner, values: dict) -> StepLoop:
    """The step loop around ``planner`` with ``szn_mpc`` parameter values."""
    v = {**defaults(MPC_PARAMETERS), **values}
    limits = PerceptionLimits(v['perception_max_age'], v['perception_stop_age'],
                              v['stale_max_velocity'], v['vanish_min_tracks'],
                              v['vanish_radius'])
    return StepLoop(planner, v['delay_compensation'], v['goal_tolerance'],
                    v['max_goal_coordinate'], v['workspace_radius'], limits)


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
