"""Parameters of the step planners (paper Table "SZN-MPC Parameters" and Sec. VIII)."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..lip import LipParams
from .qp import check_qp_solver

MODES = ('decoupled', 'coupled', 'dcbf')
ON_INFEASIBLE = ('stop', 'least_violation', 'evade')


@dataclass(frozen=True)
class MpcConfig:
    """Everything a solve needs besides the scene. Units: m, s, rad."""

    mode: str = 'decoupled'
    horizon: int = 4                       # N walking steps
    lip: LipParams = field(default_factory=LipParams)
    w_goal: float = 3.0                    # W1: terminal (x, y, v) toward (goal, v_terminal)
    w_goal_heading: float = 1.0            # W2: terminal heading toward theta_G(x_0)
    w_social: float = 1.0                  # W3: planned step midpoints to ESN centers [1/m^2]
    w_social_heading: float = 0.5          # W4: heading to the social heading [1/rad^2]
    social_cost: bool = True               # Experiment 1 compares with and without
    v_terminal: float = 0.0                # [m/s]
    personal_space: tuple[float, float] = (0.3, 0.2)   # a (along heading), b (across) [m]
    # The robot's set in the collision check is Z(CoM, [G_PS, G_mu]); the paper also adds
    # the ESN generators (its Z_mink is centered on the ESN center, ours on the planned
    # CoM, where the robot will be); True adds them as the paper does.
    avoid_with_social_generators: bool = False
    # d of the paper's navigation-safety definition (|p_ego - p_k| > d; its Fig. d and the
    # DCBF's r use 0.5 m): the robot's collision set also covers the disc of radius d, so
    # a plan clear of a pedestrian's predicted set keeps d from every point of it (with
    # a = 0.3, b = 0.2 the box is inside that disc); 0 checks the personal space alone
    safety_distance: float = 0.5
    dcbf_gamma: float = 0.3                # 0 < gamma <= 1 in h_{q+1} >= (1 - gamma) h_q
    dcbf_radius: float = 0.5               # r of h = |p_ego - p_k| / r - 1 [m]
    # after a failed solve the shifted previous plan is sent if it is still collision-free;
    # else 'evade' sends the step (inside the bounds) that keeps the most clearance from
    # the predicted sets, 'stop' a stop step, 'least_violation' the first step of the
    # solver's least-violation plan when that step alone is collision-free. 'evade' is
    # the default: in the benchmark a robot stopped in a crowd's path is walked into
    on_infeasible: str = 'evade'
    time_budget: float = 0.2               # wall time of one solve before the fallback [s]
    max_iterations: int = 8                # SQP iterations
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
    qp_solver: str = 'daqp'
    # QP rows this far inside their bound are left out (the merit and the check keep all)
    row_activity_margin: float = 0.3       # [m]
    prune_distance: float = 0.5            # keep pedestrians that a plan can come this close to
    # Which rows are hard (they decide feasibility, and the fallback runs when they cannot
    # hold) and which are exact-penalty soft rows (priced at soft_weight per metre, kept
    # whenever the hard rows allow, violations reported in PlannerStatus): the collision
    # rows of the first hard_steps steps and the present rows are hard; the collision rows
    # of later steps (their sets are wide and a later solve revisits them) and, with
    # soft_reach, the ESN reach rows are soft. hard_steps = horizon and soft_reach false is
    # the paper's all-hard problem
    hard_steps: int = 1
    soft_reach: bool = True
    soft_weight: float = 1e3
    # collision rows also at the middle of each step (the CoM half way between touchdowns
    # against the set that holds the pedestrian over the whole step), not only at its end
    check_midpoints: bool = True
    # the present: a pedestrian whose current position is within safety_distance +
    # present_margin of the robot's CoM may not be approached faster than
    # present_approach_speed during the first step, whatever its predicted sets say
    present_margin: float = 0.3            # [m]
    # the SQP is local: when its plan is infeasible (and, with a finite value here, when
    # it is clear at step 1 but inside a later predicted set by more than this [m]), a
    # second start from the evasive fallback's best candidate is solved too and the
    # better plan kept. inf (the default): restart only infeasible solves; 0.05 m took
    # 17 % of solves into a second start without a safer outcome (20 trials)
    restart_violation: float = math.inf
    # the route around standing pedestrians (mpc.route): the horizon aims at a local goal
    # on the shortest path that keeps route_clearance from everyone predicted slower than
    # route_standing_speed, when the straight line to the goal does not [m, m/s, m]; 0:
    # aim at the goal
    route_clearance: float = 0.8
    route_standing_speed: float = 0.3
    route_cell: float = 0.2
    present_approach_speed: float = 0.05   # [m/s]

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise ValueError(f'mode must be one of {MODES}, not {self.mode!r}')
        if self.on_infeasible not in ON_INFEASIBLE:
            raise ValueError(f'on_infeasible must be one of {ON_INFEASIBLE}, '
                             f'not {self.on_infeasible!r}')
        if not 1 <= self.horizon <= 7:
            raise ValueError('horizon must be 1..7 steps (ESN predicts 7 zonotopes)')
        if not 0.0 < self.dcbf_gamma <= 1.0:
            raise ValueError('dcbf_gamma must be in (0, 1]')
        for name in ('w_goal', 'w_goal_heading', 'w_social', 'w_social_heading',
                     'dcbf_radius', 'safety_distance', 'time_budget', 'elastic_weight'):
            value = getattr(self, name)
            if not math.isfinite(value) or value < 0:
                raise ValueError(f'{name} must be finite and >= 0, not {value}')
        if not 1 <= self.hard_steps <= self.horizon:
            raise ValueError(f'hard_steps must be 1..horizon ({self.horizon})')
        if not 0.05 <= self.route_cell <= 1.0:
            raise ValueError(f'route_cell must be in [0.05, 1] m, not {self.route_cell}')
        for name in ('soft_weight', 'present_margin', 'present_approach_speed',
                     'route_clearance', 'route_standing_speed'):
            value = getattr(self, name)
            if not math.isfinite(value) or value < 0:
                raise ValueError(f'{name} must be finite and >= 0, not {value}')
        if math.isnan(self.restart_violation) or self.restart_violation < 0:
            raise ValueError('restart_violation must be >= 0 (inf: one start)')
        if self.max_iterations < 1:
            raise ValueError('max_iterations must be >= 1')
        check_qp_solver(self.qp_solver)
        if self.stall_iterations < 1 or not self.stall_tolerance >= 0:
            raise ValueError('stall_iterations must be >= 1 and stall_tolerance >= 0')

    @property
    def max_step_length(self) -> float:
        """The farthest the CoM can move in one step under the bounds [m]."""
        return self.lip.max_step_length
