"""A `szn bench` trial's data: what to run (:class:`TrialSpec`) and what came of it
(:class:`TrialResult`), shared by the trial loop (``szn_bench.episode``), every robot model
and the summaries."""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

from szn_bench import safety
from szn_planner import pipeline
from szn_planner.mpc.scene import FALLBACK_NONE, STATUS_OK

PLANNERS = ('decoupled', 'coupled', 'dcbf', 'decoupled_nosocial', 'decoupled_nostl', 'straight',
            'orca')
# decoupled_nosocial: without the social cost; decoupled_nostl: with the ESN trained
# without the STL losses (the shipped esn_univ_nostl); the paper's Experiment 1 (c)
SAFE_DISTANCE = safety.SAFE_DISTANCE   # d of navigation safety (= DCBF r) [m]
GOAL_RADIUS = 1.0          # success: CoM within this of the goal [m]
HISTORY = 8
PREDICTORS = ('ppn', 'oracle')
FAULT_HISTORY = 3          # touchdowns before an at-fault step a FaultWindow starts at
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
    # the pedestrian sets the planner avoids: 'ppn' (szn_prediction's) or 'oracle' (the
    # crowd's true future, szn_bench.oracle)
    predictor: str = 'ppn'
    fault_windows: bool = False    # record a FaultWindow of every at-fault step

    def __post_init__(self) -> None:
        if self.predictor not in PREDICTORS:
            raise ValueError(f'predictor {self.predictor!r}: choose from '
                             f'{", ".join(PREDICTORS)}')

    def record(self) -> dict:
        """The spec as a trial's result records it: its fields, ``prediction`` only when
        it holds values, ``predictor`` when it is not PPN and ``fault_windows`` when set
        (the records of trials without keep their earlier form)."""
        d = asdict(self)
        for name, plain in (('prediction', {}), ('predictor', 'ppn'), ('fault_windows', False)):
            if d[name] == plain:
                del d[name]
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
class CrowdSnapshot:
    """The pedestrians at one touchdown: stable ids and positions (scene frame) [m]."""

    ids: list[int]
    positions: list[list[float]]


@dataclass
class FaultWindow:
    """What the fault decomposition (``szn_bench.fault_report``) needs of one at-fault
    step ``step``: the robot's true LIP state (x, y, v, theta, vl) and the crowd near it
    at touchdowns ``first`` .. ``step`` + 1 (``first`` = ``step`` - FAULT_HISTORY, or 0),
    and the ids of the pedestrians the step intruded on at fault."""

    step: int
    first: int
    states: list[list[float]]
    crowd: list[CrowdSnapshot]
    pedestrians: list[int]


@dataclass
class TrialResult:
    spec: dict
    reached: bool
    steps: int
    start: list
    goal: list
    speeds: list = field(default_factory=list)          # CoM speed of each step [m/s]
    solve_times: list = field(default_factory=list)     # [s]
    # per touchdown: prediction + solve wall time [s] and the pedestrians predicted for
    # the solve (the ROM trial loop records them)
    touchdown_times: list = field(default_factory=list)
    pedestrians_planned: list = field(default_factory=list)
    statuses: list = field(default_factory=list)
    fallbacks: list = field(default_factory=list)
    # safety (szn_bench.safety): robot and pedestrians move linearly between touchdowns
    min_distance: float = math.inf             # continuous closest approach, any pedestrian [m]
    touchdown_min_distance: float = math.inf   # ... at the touchdowns only [m]
    at_fault_intrusions: int = 0   # steps within 0.5 m walking toward someone at > 0.1 m/s
    passive_intrusions: int = 0    # steps within 0.5 m, none at fault
    # steps, none at fault, walking toward someone within 0.5 m who was not in the scene
    # at the touchdown before the step (szn_bench.safety: unseen)
    unseen_intrusions: int = 0
    freezing_steps: int = 0        # steps slower than 0.05 m/s before the goal
    intrusions: int = 0            # pedestrians in twice the personal-space box, summed
    social_metric: list = field(default_factory=list)   # ESN-path deviation per step
    path_length: float = 0.0
    frames: list = field(default_factory=list)
    fault_windows: list[FaultWindow] = field(default_factory=list)   # spec.fault_windows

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
