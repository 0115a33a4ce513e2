"""The onboard planning pipeline built from parameters, ROS-free: the tables of the
``szn_mpc`` and ``szn_prediction`` parameters (:class:`szn_util.parameters.Param`: name,
default, description, range, choices, live) and the functions that turn their values
into the predictor, the planner and the step loop, and apply live changes to them.

Each parameter is declared once, on the dataclass that takes it
(:func:`szn_util.parameters.param`): ``MPC_PARAMETERS`` is the table of
:class:`~szn_planner.mpc.config.MpcConfig`, :class:`PlannerInputs`, :class:`LoopSettings`,
:class:`~szn_planner.perception_health.PerceptionLimits` and :class:`MpcNodeSettings`;
``PREDICTION_PARAMETERS`` that of :class:`PredictorInputs`, :class:`PredictorSettings`
and :class:`PredictionNodeSettings`. The functions below build those dataclasses from
parameter values by name (:func:`szn_util.parameters.from_values`), which also checks the
values against the same entries; what a config derives from several parameters is
explicit in :func:`mpc_config` (the LIP bounds from ``robot`` and ``min_velocity``, the
personal space from ``personal_space_a`` and ``_b``, ``hard_steps`` capped at the
horizon).

The nodes declare their parameters from these tables and build their cores with these
functions; ``szn bench`` builds the same cores from the same defaults (the values the
nodes' YAML files hold, a test keeps them equal), so the benchmark runs what the robot
runs.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

from szn_util.parameters import defaults, from_values, param, table, validate

from .lip import LipParams
from .mpc.config import MpcConfig
from .mpc.planner import gp_model_error, StepPlanner
from .prediction import PedestrianPredictor, YoungTracks
from .perception_health import PerceptionLimits
from .set_calibration import OnlineSetCalibration
from .step_loop import StepLoop


@dataclass(frozen=True)
class PlannerInputs:
    """The ``szn_mpc`` parameters the planner is built from besides MpcConfig's own
    fields: the robot's step bounds (``robot`` and ``min_velocity`` make
    ``MpcConfig.lip``), the personal space (``personal_space_a`` and ``_b`` make
    ``MpcConfig.personal_space``, whose default they take) and the files of the networks
    and the model-error GP (:func:`load_planner`)."""

    robot: str = param('envelope', "the step bounds: 'envelope' (what the robot was "
                       "walk-tested within, szn_description's config/robot_envelope.yaml), "
                       "'paper' (the paper's table: 0.2 m steps, no side steps) or an "
                       'envelope YAML file')
    min_velocity: float = param(
        -0.1, 'the planner walks backward no faster than this even where the robot'
        "'s envelope allows more (the paper's v_loc bound; backing away from people kept the "
        'robot from its goal in 7 % of crowd trials) [m/s]', (-2.0, 2.0), live=True)
    personal_space_a: float = param(MpcConfig.personal_space[0], 'personal space along the '
                                    'heading, a [m]', (0.0, 2.0), live=True)
    personal_space_b: float = param(MpcConfig.personal_space[1], 'personal space across the '
                                    'heading, b [m]', (0.0, 2.0), live=True)
    model_error_gp: str = param('', 'model-error GP (.npz) for the G_mu generators: empty: '
                                "none; 'shipped': share/szn_description/config/"
                                'model_error_gp.npz')
    esn_weights: str = param('', 'ESN weights (.npz); empty: the shipped esn_univ')
    ppn_weights: str = param('', 'PPN weights for the coupled mode; empty: shipped')

    def __post_init__(self) -> None:
        validate(self)


@dataclass(frozen=True)
class LoopSettings:
    """What a running step loop takes from the ``szn_mpc`` parameters: the node builds one
    for every accepted live change (that is the change's validation) and applies it with
    :func:`reconfigure` at the next touchdown."""

    config: MpcConfig
    perception: PerceptionLimits
    goal_tolerance: float = param(0.3, 'stop within this of the goal [m]', (0.01, 10.0),
                                  live=True)
    max_goal_coordinate: float = param(1e4, 'goals with a coordinate beyond this are refused '
                                       '(not a physical place; status INVALID_INPUT) [m]',
                                       (1.0, 1e6), live=True)
    workspace_radius: float = param(50.0, 'goals farther than this from the origin are '
                                    'accepted with a warning [m]', (0.0, 1e6), live=True)

    def __post_init__(self) -> None:
        validate(self)


@dataclass(frozen=True)
class MpcNodeSettings:
    """The ``szn_mpc`` parameters the node reads itself, and ``delay_compensation``, which
    the step loop is built with (:func:`step_loop`)."""

    step_width: float = param(0.4, 'lateral foot spacing sent to the low level [m]',
                              (0.0, 1.0), live=True)
    prediction_timeout: float = param(0.15, 'wait this long after a touchdown for its '
                                      'prediction [s]', (0.0, 10.0), live=True)
    require_prediction: bool = param(True, 'without a fresh prediction send a stop step '
                                     '(true) or plan with no pedestrians (false)', live=True)
    frame_id: str = param('world', 'frame of goals, plans and zonotopes')
    prediction_node: str = param('szn_prediction', 'the node whose predictions are used (its '
                                 'publisher, paired by GID); others are ignored and reported; '
                                 "relative names are in this node's namespace")
    lowlevel_node: str = param('lowlevel_controller', 'the node whose touchdowns (LipState) '
                               'and status (falls) are used; others are ignored and reported')
    tracker_node: str = param('pedestrian_tracker', 'the node whose tracks (histories: the '
                              'positions now, the non-reactive sets, coupled PPN) are used; '
                              'others are ignored and reported')
    # a planner busy for seconds may take a touchdown before the /clock messages queued
    # beside it: the node clock lags, so the bound is loose; it catches absurd stamps
    max_stamp_lead: float = param(10.0, 'a touchdown (LipState) stamped further ahead of '
                                  "this node's clock is refused with STATUS_INVALID_INPUT, "
                                  'no command sent [s]', (0.0, 1000.0), live=True)
    # a lockstep world waits for the command: without a limit a stopped world (or a
    # /clock that stands) would let one solve run on; below the low level's 10 s
    # step_command_wait_limit
    time_budget_wall_limit: float = param(
        5.0, 'with use_sim_time: the most wall time one solve may take, however slowly the '
        'simulation runs [s]', (1e-3, 60.0), live=True)
    # szn_prediction sends at most its own max_pedestrians (30)
    max_predicted_pedestrians: int = param(
        30, 'a prediction with more pedestrians: plan among the nearest this many, the '
        'rest reported in the status [-]', (1, 1000), live=True)
    delay_compensation: bool = param(
        True, 'the low level latches the newest command at a touchdown, so the command '
        'solved after touchdown q runs in step q + 1: plan from the LIP prediction of '
        'x_{q+1} under the command already sent for step q (false: plan step q itself, for '
        'a low level that waits for the command)')

    def __post_init__(self) -> None:
        validate(self)


MPC_PARAMETERS = table(MpcConfig, PlannerInputs, LoopSettings, PerceptionLimits,
                       MpcNodeSettings)


@dataclass(frozen=True)
class PredictorInputs:
    """The ``szn_prediction`` parameters the predictor is built from once
    (:func:`load_predictor`)."""

    weights: str = param('', 'PPN weight file (.npz); empty: the shipped ppn_univ.npz')
    calibration_coverage: float = param(
        0.9, 'online calibration: inflate the first calibration_steps sets so that this '
        'fraction of the recently observed positions fell inside the sets predicted for '
        "them (0: publish PPN's sets as they are)", (0.0, 0.999))
    calibration_steps: int = param(2, 'how many of the 7 sets the online calibration '
                                   'inflates', (1, 7))
    calibration_window: int = param(300, 'observations per step the quantile is taken over',
                                    (10, 100000))
    seed: int = param(0, 'seed of the latent samples in sampled mode', (0, 2 ** 31 - 1))

    def __post_init__(self) -> None:
        validate(self)


@dataclass(frozen=True)
class PredictorSettings:
    """What a running predictor takes from the live ``szn_prediction`` parameters."""

    sensory_radius: float = param(4.0, 'pedestrians farther than this from the robot are '
                                  'not predicted [m]', (0.1, 100.0), live=True)
    max_pedestrians: int = param(30, 'predict at most this many, nearest first', (0, 1000),
                                 live=True)
    z_mode: str = param('zero', "'zero': the mean prediction (PPN's point head where it has "
                        "one); 'sampled': z ~ N(0, I)", choices=('zero', 'sampled'),
                        live=True)
    min_valid_history: int = param(4, 'tracks with fewer observed (not filled) samples in '
                                   'their last 8 are too young for PPN', (1, 8), live=True)
    # 1.5 m: someone who can reach the robot's personal space within a step or two. With
    # the whole sensory radius (4 m) every person entering it blocked the robot with sets
    # up to 4.6 m wide for 1.6 s: the demo took 43.3 s instead of 24.7 s, 19 % fallbacks
    young_track_radius: float = param(
        1.5, 'a track too young for PPN within this of the robot gets a conservative '
        'prediction (standing, may walk off at young_track_speed), farther ones are '
        'skipped; 0: skip them all [m]', (0.0, 100.0), live=True)
    young_track_speed: float = param(1.4, "the conservative prediction's walking speed: set "
                                     'i is the disc reached by the end of step i + 2 [m/s]',
                                     (0.0, 5.0), live=True)
    young_track_margin: float = param(0.1, "added to the conservative sets' radius: the new "
                                      "track's position error [m]", (0.0, 2.0), live=True)

    def __post_init__(self) -> None:
        validate(self)


@dataclass(frozen=True)
class PredictionNodeSettings:
    """The ``szn_prediction`` parameters the node reads itself."""

    frame_id: str = param('world', 'frame of the published zonotopes')
    publish_markers: bool = param(True, 'also publish visualization/pedestrian_zonotopes',
                                  live=True)
    input_wait: float = param(
        0.0, "lockstep simulations: a touchdown's snapshot waits at most this long (steady "
        'clock) for its LipState and the plan made at the touchdown before, which may be '
        'late while DDS discovery is still matching the nodes; 0: predict at once with '
        'what is there [s]', (0.0, 60.0))

    def __post_init__(self) -> None:
        validate(self)


PREDICTION_PARAMETERS = table(PredictorInputs, PredictorSettings, PredictionNodeSettings)


def robot_lip(robot: str) -> LipParams:
    """The LIP bounds of a robot profile: 'envelope', 'paper' or an envelope file
    (:mod:`szn_description.robot_envelope`); ValueError with one line if it cannot be read."""
    from szn_description.robot_envelope import resolve
    return LipParams.from_envelope(resolve(robot))


def mpc_config(values: dict, lip: LipParams | None = None) -> MpcConfig:
    """The planner's config from ``szn_mpc`` parameter values (``lip``: the robot's
    bounds if already resolved). MpcConfig's parameters are taken by name; derived:
    ``lip`` (the robot's bounds, the backward speed tightened to ``min_velocity``),
    ``personal_space`` = (``personal_space_a``, ``personal_space_b``) and ``hard_steps``
    capped at the horizon."""
    v = {**defaults(MPC_PARAMETERS), **values}
    inputs = from_values(PlannerInputs, v)
    lip = lip or robot_lip(inputs.robot)
    lo, hi = lip.v_bounds
    if not math.isfinite(inputs.min_velocity) or inputs.min_velocity > hi:
        raise ValueError(f"min_velocity must be finite and <= the robot's top speed {hi}")
    lip = replace(lip, v_bounds=(max(lo, inputs.min_velocity), hi))
    return from_values(MpcConfig, v, lip=lip,
                       personal_space=(inputs.personal_space_a, inputs.personal_space_b),
                       hard_steps=min(v['hard_steps'], v['horizon']))


def load_planner(values: dict, lip: LipParams | None = None, esn=None, ppn=None,
                 model_error=None) -> StepPlanner:
    """The step planner of ``szn_mpc`` parameter values; ``esn``/``ppn`` weights and the
    ``model_error`` function may be passed in already loaded."""
    from .model_error import load_model_error_gp
    from .networks.shipped import resolve
    from .networks.weights import load_weights
    v = {**defaults(MPC_PARAMETERS), **values}
    cfg = mpc_config(v, lip)
    inputs = from_values(PlannerInputs, v)
    if esn is None and cfg.mode != 'dcbf':
        esn = load_weights(resolve(inputs.esn_weights or 'esn'))[1]
    if ppn is None and cfg.mode == 'coupled':
        ppn = load_weights(resolve(inputs.ppn_weights or 'ppn'))[1]
    if model_error is None and inputs.model_error_gp:
        gp = inputs.model_error_gp
        model_error = gp_model_error(load_model_error_gp(None if gp == 'shipped' else gp))
    return StepPlanner(cfg, esn, ppn, model_error)


def perception_limits(values: dict) -> PerceptionLimits:
    """How stale perception is judged, from ``szn_mpc`` parameter values."""
    return from_values(PerceptionLimits, {**defaults(MPC_PARAMETERS), **values})


def step_loop(planner: StepPlanner, values: dict) -> StepLoop:
    """The step loop around ``planner`` with ``szn_mpc`` parameter values."""
    v = {**defaults(MPC_PARAMETERS), **values}
    loop = from_values(LoopSettings, v, config=planner.cfg, perception=perception_limits(v))
    return StepLoop(planner, from_values(MpcNodeSettings, v).delay_compensation,
                    loop.goal_tolerance, loop.max_goal_coordinate, loop.workspace_radius,
                    loop.perception)


def loop_settings(values: dict, lip: LipParams | None = None) -> LoopSettings:
    """The settings of ``szn_mpc`` parameter values; ValueError (one line) when they do
    not make a planner (``lip``: the robot's bounds, as for :func:`mpc_config`)."""
    v = {**defaults(MPC_PARAMETERS), **values}
    return from_values(LoopSettings, v, config=mpc_config(v, lip),
                       perception=perception_limits(v))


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
    inputs, live = predictor_inputs(values), predictor_settings(values)
    calibration = OnlineSetCalibration(inputs.calibration_coverage, inputs.calibration_steps,
                                       window=inputs.calibration_window,
                                       step_duration=step_duration) \
        if inputs.calibration_coverage > 0 else None
    return PedestrianPredictor(resolve(inputs.weights or 'ppn'),
                               sensory_radius=live.sensory_radius,
                               max_pedestrians=live.max_pedestrians, z_mode=live.z_mode,
                               seed=inputs.seed, min_valid_history=live.min_valid_history,
                               calibration=calibration, young=young_tracks(live),
                               step_duration=step_duration)


def predictor_inputs(values: dict) -> PredictorInputs:
    """What the predictor is built from, of ``szn_prediction`` parameter values;
    ValueError (one line) for a value outside its declared range."""
    return from_values(PredictorInputs, {**defaults(PREDICTION_PARAMETERS), **values})


def predictor_settings(values: dict) -> PredictorSettings:
    """The live settings of ``szn_prediction`` parameter values; ValueError (one line)
    for a value outside its declared range or choices."""
    return from_values(PredictorSettings, {**defaults(PREDICTION_PARAMETERS), **values})


def reconfigure_predictor(predictor: PedestrianPredictor, settings: PredictorSettings) -> None:
    """Apply ``settings`` to a running predictor between two predictions (the online
    calibration's records are kept)."""
    predictor.sensory_radius = settings.sensory_radius
    predictor.max_pedestrians = settings.max_pedestrians
    predictor.z_mode = settings.z_mode
    predictor.min_valid_history = settings.min_valid_history
    predictor.young = young_tracks(settings)


def young_tracks(settings: PredictorSettings) -> YoungTracks:
    """How the predictor treats tracks too young for PPN, of its settings."""
    return YoungTracks(settings.young_track_radius, settings.young_track_speed,
                       settings.young_track_margin)
