"""Parameters of the step planners (paper Table "SZN-MPC Parameters" and Sec. VIII).

The fields declared with :func:`szn_util.parameters.param` are the ``szn_mpc`` node's
parameters of the same name (``szn_planner.pipeline.MPC_PARAMETERS`` is built from them):
their default, range or choices, description and live flag are declared here once, and
:class:`MpcConfig` checks its values against them. The other fields are the planner's own
constants, or derived from other parameters (``lip`` from ``robot`` and ``min_velocity``,
``personal_space`` from ``personal_space_a`` and ``_b``: ``pipeline.mpc_config``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from szn_util.parameters import param, validate

from ..lip import LipParams
from ..nonreactive import NonReactiveSets, SHIPPED as SHIPPED_NONREACTIVE
from .qp import check_qp_solver

MODES = ('decoupled', 'coupled', 'dcbf')
ON_INFEASIBLE = ('stop', 'least_violation', 'evade')
BRAKING_INTRUSION = ('nearest', 'any')


@dataclass(frozen=True)
class MpcConfig:
    """Everything a solve needs besides the scene. Units: m, s, rad."""

    mode: str = param('decoupled', 'planner', choices=MODES)
    horizon: int = param(4, 'planning horizon N [steps]', (1, 7))   # ESN predicts 7 sets
    lip: LipParams = field(default_factory=LipParams)
    # W1: terminal (x, y, v) toward (goal, v_terminal)
    w_goal: float = param(3.0, 'W1: terminal position/velocity weight', (0.0, 1e4), live=True)
    # W2: terminal heading toward theta_G(x_0)
    w_goal_heading: float = param(1.0, 'W2: terminal heading weight', (0.0, 1e4), live=True)
    # W3: planned step midpoints to ESN centers [1/m^2]
    w_social: float = param(1.0, 'W3: social path tracking weight [1/m^2]', (0.0, 1e4),
                            live=True)
    # W4: heading to the social heading [1/rad^2]
    w_social_heading: float = param(0.5, 'W4: social heading weight', (0.0, 1e4), live=True)
    # Experiment 1 compares with and without
    social_cost: bool = param(True, 'track the ESN social path (SZN modes)', live=True)
    v_terminal: float = param(0.0, 'terminal sagittal velocity [m/s]', (-1.0, 2.0), live=True)
    # a (along heading), b (across) [m]: the parameters personal_space_a and _b
    # (szn_planner.pipeline.PlannerInputs takes its defaults from here)
    personal_space: tuple[float, float] = (0.3, 0.2)
    # The robot's set in the collision check is Z(CoM, [G_PS, G_mu]); the paper also adds
    # the ESN generators (its Z_mink is centered on the ESN center, ours on the planned
    # CoM, where the robot will be); True adds them as the paper does.
    avoid_with_social_generators: bool = False
    # d of the paper's navigation-safety definition (|p_ego - p_k| > d; its Fig. d and the
    # DCBF's r use 0.5 m): the robot's collision set also covers the disc of radius d, so
    # a plan clear of a pedestrian's predicted set keeps d from every point of it (with
    # a = 0.3, b = 0.2 the box is inside that disc); 0 checks the personal space alone
    safety_distance: float = param(
        0.5, "navigation-safety distance d: the robot's collision set covers a disc of "
        'this radius [m]; 0: the personal-space box alone', (0.0, 3.0), live=True)
    # 0 < gamma <= 1 in h_{q+1} >= (1 - gamma) h_q
    dcbf_gamma: float = param(0.3, 'DCBF decay rate gamma in (0, 1]', (1e-3, 1.0), live=True)
    # r of h = |p_ego - p_k| / r - 1 [m]
    dcbf_radius: float = param(0.5, 'DCBF safety radius r [m]', (0.0, 5.0), live=True)
    # after a failed solve the shifted previous plan is sent if it is still collision-free;
    # else 'evade' sends the step (inside the bounds) that keeps the most clearance from
    # the predicted sets, 'stop' a stop step, 'least_violation' the first step of the
    # solver's least-violation plan when that step alone is collision-free. 'evade' is
    # the default: in the benchmark a robot stopped in a crowd's path is walked into
    on_infeasible: str = param(
        'evade', "after a failed solve, when the shifted plan is not collision-free: 'evade' "
        "(the step that keeps the most clearance from the predicted sets), 'stop' or "
        "'least_violation'", choices=ON_INFEASIBLE, live=True)
    # of the node's clock: wall time, or with use_sim_time simulated time at the pace of
    # the last simulated step (szn_planner.mpc.budget); the core counts wall time
    time_budget: float = param(0.2, "solve time before the fallback is sent, of the node's "
                               'clock: wall time, or with use_sim_time simulated time, '
                               'converted to wall time at the pace of the last simulated '
                               'step (at least this, at most time_budget_wall_limit) [s]',
                               (1e-3, 10.0), live=True)
    max_iterations: int = param(8, 'SQP iterations per solve', (1, 100), live=True)
    step_tolerance: float = 1e-3           # stop when no control moves more [m, rad]
    merit_tolerance: float = 1e-4          # ... or when a step improves the merit less (rel.)
    constraint_tolerance: float = 1e-6     # residual accepted as satisfied [m]
    # an iterate that violates hard rows and whose violation has not come down by
    # stall_tolerance over the last stall_iterations iterations is a local minimum of the
    # violation: the run stops there as infeasible (and the second start or the fallback
    # takes over) instead of spending the remaining iterations on it. In the benchmark the
    # runs that ended feasible were feasible from their third iterate on, and the failing
    # ones plateaued after one or two (szn_bringup/scenes/README.md, "Latency and CPU")
    stall_iterations: int = 2
    stall_tolerance: float = 5e-3          # [m]
    elastic_weight: float = 1e4            # L1 price of a violated constraint in a QP
    # 'daqp' (DAQP's own package) or a CasADi conic plugin (qpoases, osqp, casadi_daqp...)
    qp_solver: str = param('daqp', "QP solver: 'daqp' (DAQP's own package) or a CasADi "
                           'conic plugin (qpoases, osqp, casadi_daqp, ...)')
    # QP rows this far inside their bound are left out (the merit and the check keep all)
    row_activity_margin: float = 0.3       # [m]
    prune_distance: float = 0.5            # keep pedestrians that a plan can come this close to
    # Which rows are hard (they decide feasibility, and the fallback runs when they cannot
    # hold) and which are exact-penalty soft rows (priced at soft_weight per metre, kept
    # whenever the hard rows allow, violations reported in PlannerStatus): the collision
    # rows of the first hard_steps steps and the present rows are hard; the collision rows
    # of later steps (their sets are wide and a later solve revisits them) and, with
    # soft_reach, the ESN reach rows are soft. hard_steps = horizon and soft_reach false is
    # the paper's all-hard problem (hard_steps <= horizon)
    hard_steps: int = param(1, 'collision rows of the first this many steps are hard; '
                            'later ones are exact-penalty soft rows (horizon: all hard, as '
                            'in the paper)', (1, 7), live=True)
    # the zonotope collision rows (SZN modes) cover the first collision_steps steps; the
    # later steps have none (their approach rows stay). PPN's sets grow with the horizon
    # and are reactive (the people yield to the planned step), so the far steps' rows
    # push the plan around sets a later solve sees smaller or gone; DCBF-MPC's rows are
    # its own (hard_steps <= collision_steps; the horizon or more: every step, the
    # default for any horizon). Every step is the default: rows on 2 of the 4 steps
    # reached 95-100 % of the benchmark's goals, but were at fault among 31 % of the
    # crowds that ignore the robot (23 % with 4), and came within 0.16-0.44 m of the
    # scripted scenes' walkers
    # (docs/results.md, "The collision rows' steps")
    collision_steps: int = param(7, 'SZN modes: zonotope collision rows on the first this '
                                 'many steps, none on later ones (the horizon or more: '
                                 'every step)', (1, 7), live=True)
    soft_reach: bool = param(True, 'the ESN reach rows are soft rows (false: hard, the '
                             'paper)', live=True)
    soft_weight: float = 1e3
    # collision rows also at the middle of each step (the CoM half way between touchdowns
    # against the set that holds the pedestrian over the whole step), not only at its end
    check_midpoints: bool = param(True, 'collision rows also half way through each step',
                                  live=True)
    # the present: a pedestrian whose current position is within safety_distance +
    # present_margin of the robot's CoM may not be approached faster than
    # present_approach_speed during the first step, whatever its predicted sets say
    present_margin: float = param(0.3, 'a pedestrian within safety_distance + this of the '
                                  'robot now may not be approached during the first step '
                                  '[m]', (0.0, 3.0), live=True)
    # the SQP is local: when its plan is infeasible, or clear at step 1 but inside a later
    # predicted set by more than this [m], a second start from the evasive fallback's best
    # candidate is solved too and the better plan kept. A pair walking at the robot is
    # passed on one side or the other, and which one the first start finds is the previous
    # plan's. 0.6 m (past the 0.5 m safety distance: a plan into the person's own set)
    # took hw_oncoming_pair's robot with the two-step stop around the pair instead of
    # between them; 0.3 m did too but also restarted plans that only grazed the sets and
    # doubled the paper scene's walk (40 s against 21.5 s), and .inf restarts infeasible
    # solves alone (docs/results.md, "The agile low level")
    restart_violation: float = param(
        0.6, 'a second SQP start from the evasive step when the first ends infeasible '
        'or inside a later predicted set by more than this [m] (.inf: infeasible only)',
        (0.0, math.inf), live=True)
    # the route around standing pedestrians (mpc.route): the horizon aims at a local goal
    # on the shortest path that keeps route_clearance from everyone predicted slower than
    # route_standing_speed, when the straight line to the goal does not [m, m/s, m]; 0:
    # aim at the goal
    route_clearance: float = 0.8
    route_standing_speed: float = 0.3
    route_cell: float = 0.2
    # the route's grid edges near the previous solve's path cost this much less, so the
    # other way around a group must be that much shorter to take over (mpc.route)
    route_hysteresis: float = 0.25
    present_approach_speed: float = param(0.05, '... faster than this, on average over the '
                                          'step [m/s]', (0.0, 2.0), live=True)
    # the braking branch (mpc.braking) as a hard condition: every first step must leave a
    # stop, as hard as the envelope allows, that keeps safety_distance from every
    # pedestrian's non-reactive set until the robot is at rest; a hard row in every mode.
    # On where the robot stops in two steps (the shipped envelope, 0.4 m/s per step): among
    # 200 invisible crowds it cut the at-fault trials from 40.5 to 32.5 % (decoupled) and
    # from 38 to 36 % (DCBF-MPC); with a four-step stop it raised both (docs/results.md,
    # "The braking branch"). The branch itself is computed and sent with every command
    # either way: the low level walks it when the next command is late
    braking: bool = param(True, 'hard braking branch: the first step must leave a stop '
                          "(the envelope's hardest braking) clear of every pedestrian's "
                          'non-reactive set until at rest', live=True)
    # which approach makes a branch point count (mpc.braking.branch_clearance): 'nearest',
    # toward the set's nearest point (the bearing of its center); 'any', toward any point
    # of the set within safety_distance (a person anywhere in their disc). 'any' cut the
    # at-fault trials among 100 invisible / replay crowds to a third, but a robot passing
    # beside big discs moves toward their near edge, so it stood in the way of scripted
    # people walking at it instead of passing them (docs/results.md, "The braking branch:
    # which approach counts")
    braking_intrusion: str = param('nearest', "approach that counts in the braking branch: "
                                   "toward the non-reactive set's nearest point, or toward "
                                   'any point of it within safety_distance',
                                   choices=BRAKING_INTRUSION, live=True)
    # a branch point counts only where the robot moves toward the set faster than this:
    # the robot's own approach that makes an intrusion its fault (issue 22's at-fault
    # definition, szn_bench.safety.FAULT_SPEED); a person who walks into a robot at rest
    # or walking away is not an intrusion the robot moved into. 0 (any approach) kept the
    # robot from walking past a standing group within 2 m [m/s]
    braking_fault_speed: float = 0.1
    # where pedestrians who ignore the robot go (szn_planner.nonreactive, ETH/UCY-calibrated)
    nonreactive: NonReactiveSets = SHIPPED_NONREACTIVE

    def __post_init__(self) -> None:
        validate(self)              # the parameters' ranges and choices, declared above
        if not 1 <= self.hard_steps <= self.horizon:
            raise ValueError(f'hard_steps must be 1..horizon ({self.horizon})')
        if self.collision_steps < self.hard_steps:
            raise ValueError(f'collision_steps ({self.collision_steps}) must be at least '
                             f'hard_steps ({self.hard_steps})')
        if not 0.05 <= self.route_cell <= 1.0:
            raise ValueError(f'route_cell must be in [0.05, 1] m, not {self.route_cell}')
        if not 0.0 <= self.route_hysteresis <= 0.9:
            raise ValueError(f'route_hysteresis must be in [0, 0.9], not {self.route_hysteresis}')
        for name in ('elastic_weight', 'soft_weight', 'route_clearance',
                     'route_standing_speed'):
            value = getattr(self, name)
            if not math.isfinite(value) or value < 0:
                raise ValueError(f'{name} must be finite and >= 0, not {value}')
        check_qp_solver(self.qp_solver)
        if self.stall_iterations < 1 or not self.stall_tolerance >= 0:
            raise ValueError('stall_iterations must be >= 1 and stall_tolerance >= 0')

    @property
    def max_step_length(self) -> float:
        """The farthest the CoM can move in one step under the bounds [m]."""
        return self.lip.max_step_length
