"""Decoupled and coupled SZN-MPC and the DCBF-MPC baseline (paper Sec. VIII, IX-C).

One solver for the three (:mod:`.sqp`): sequential quadratic programming on the
multiple-shooting problem over the step-to-step LIP (:mod:`szn_planner.lip`, with side
steps when the robot's bounds allow them). The modes differ only in their constraint
sets, which :class:`.constraint_sets.StepProblem` picks: SZN-MPC keeps each step inside
ESN's social reach set and the CoM outside every pedestrian's PPN zonotope grown by the
robot's safety octagon, at each step's end and middle (coupled: PPN inside the NLP,
conditioned on the planned first step); DCBF-MPC keeps the discrete-time barrier
condition instead. All three keep the present rows: the first step does not walk into a
person who is already near the robot.

Hard rows (the first step's collision rows, the present) decide feasibility; the later
steps' collision rows and the reach rows are exact-penalty soft rows, kept whenever the
hard rows allow and reported otherwise (``MpcConfig.hard_steps``, ``soft_reach``). Every
plan is re-checked with the exact geometry by :func:`.check.verify`, independently of the
QPs; a plan that fails, or a failed solve, is replaced by a fallback (:mod:`.fallback`).
"""
from __future__ import annotations

import dataclasses
import time

import numpy as np

from ..lip import feasible_controls, FirstStepWindow, rollout, toward_goal_controls
from .budget import SolveBudget
from .braking import attach_branch
from .check import Verification, verify
from .config import MpcConfig
from .constraint_sets import StepProblem
from .context import ModelError, build_context
from .fallback import evasive_plan, shifted_controls, stop_plan
from .objective import build_objective, cost_terms
from .route import local_goal, RouteMemory
from .scene import EgoState, FALLBACK_LEAST_VIOLATION, FALLBACK_NONE, FALLBACK_SHIFTED_PLAN, \
    Pedestrians, Plan, STATUS_GOAL_REACHED, STATUS_INFEASIBLE, STATUS_INVALID_INPUT, \
    STATUS_OK, STATUS_SOLVER_ERROR, STATUS_UNSAFE_SOLUTION
from .sqp import SqpResult, SqpSolver


def gp_model_error(gp) -> ModelError:
    """The planner's ``model_error`` from a :class:`szn_planner.model_error.ModelErrorGP`."""
    def mean(v: float, v_next: float, dtheta: float) -> tuple[float, float]:
        sag, lat = gp.predict_mean([v, v_next, dtheta])[0]
        return float(sag), float(lat)
    return mean


class StepPlanner:
    """A stateful step planner: call :meth:`solve` once per walking step.

    ``esn_params`` are needed for the SZN modes, ``ppn_params`` for the coupled mode;
    ``model_error`` maps (v_q, v_{q+1}, dtheta) to the model-error GP's mean (sagittal,
    lateral) [m] in the heading frame of step q (:func:`gp_model_error`); None adds no
    G_mu generators. Assigning :attr:`cfg` rebuilds the problem for the new config.
    """

    def __init__(self, config: MpcConfig, esn_params=None, ppn_params=None,
                 model_error: ModelError | None = None) -> None:
        if config.mode != 'dcbf' and esn_params is None:
            raise ValueError(f'{config.mode} SZN-MPC needs ESN weights')
        if config.mode == 'coupled' and ppn_params is None:
            raise ValueError('coupled SZN-MPC needs PPN weights')
        self.esn = esn_params
        self.ppn = ppn_params
        self.model_error = model_error
        self.previous: Plan | None = None
        self.route = RouteMemory()      # the route around standing people, kept stable
        self.cfg = config

    @property
    def cfg(self) -> MpcConfig:
        return self._cfg

    @cfg.setter
    def cfg(self, config: MpcConfig) -> None:
        self._cfg = config
        self.problem = StepProblem(config, self.esn, self.ppn)
        self.sqp = SqpSolver(config, self.problem)

    def reset(self) -> None:
        """Forget the previous plan (warm start and fallback) and route."""
        self.previous = None
        self.route.clear()

    # -- public ------------------------------------------------------------------------
    def solve(self, ego: EgoState, goal, pedestrians: Pedestrians,
              goal_tolerance: float = 0.0, budget: SolveBudget | None = None,
              window: FirstStepWindow | None = None) -> Plan:
        """Plan N steps from ``ego`` toward ``goal`` (x, y) among ``pedestrians``, the
        SQP within ``budget`` (default: ``cfg.time_budget`` of wall time); ``window``:
        where the first step's velocities must end after the command the low level has
        latched (its guard holds the next command against that one), None: none."""
        t0 = time.perf_counter()
        goal = np.asarray(goal, dtype=np.float64)
        try:
            if not ego.is_finite() or goal.shape != (2,) or not np.all(np.isfinite(goal)):
                raise ValueError('ego state and goal must be finite (goal: x, y)')
            pedestrians.validate()
        except ValueError as err:
            plan = stop_plan(self.cfg.lip, self.cfg.horizon, ego, STATUS_INVALID_INPUT,
                             str(err), window)
            return self._finish(plan, t0)
        if not self.cfg.lip.lateral:
            ego = dataclasses.replace(ego, vl=0.0)   # the paper's model has no side steps
        if np.hypot(goal[0] - ego.x, goal[1] - ego.y) <= goal_tolerance:
            plan = self.stop_plan(ego, STATUS_GOAL_REACHED, 'within the goal tolerance',
                                  window)
            return self._finish(plan, t0, keep=False)
        aim = local_goal(self.cfg, ego.as_array(), goal, pedestrians, self.route)
        try:
            plan = self._optimise(ego, aim, pedestrians, t0, budget, window)
        except (RuntimeError, np.linalg.LinAlgError, FloatingPointError) as err:
            plan = Plan(np.zeros((0, 5)), np.zeros((0, 3)), STATUS_SOLVER_ERROR,
                        FALLBACK_NONE, f'solver error: {err}')
        if plan.status != STATUS_OK:
            plan = self._fallback(ego, pedestrians, aim, plan, window)
        if not np.array_equal(aim, goal):
            plan.message = (plan.message + '; ' if plan.message else '') + \
                f'around standing pedestrians via ({aim[0]:.2f}, {aim[1]:.2f})'
        return self._finish(plan, t0)

    def check(self, plan: Plan, peds: Pedestrians, goal, check_reach: bool = True,
              steps: int | None = None, G_mu: np.ndarray | None = None,
              window: FirstStepWindow | None = None) -> Verification:
        """The independent check of a plan against every pedestrian
        (:func:`.check.verify`): the hard rows it violates and its soft violation."""
        return verify(self.cfg, self.problem, self.esn, self.model_error, plan, peds, goal,
                      steps, check_reach, G_mu, window)

    def verify(self, plan: Plan, peds: Pedestrians, goal, check_reach: bool = True,
               steps: int | None = None, G_mu: np.ndarray | None = None,
               window: FirstStepWindow | None = None) -> list[str]:
        """The hard rows a plan violates (empty: safe to send)."""
        return self.check(plan, peds, goal, check_reach, steps, G_mu, window).problems

    def stop_plan(self, ego: EgoState, status: int, message: str,
                  window: FirstStepWindow | None = None) -> Plan:
        """A plan of stop steps from ``ego`` (finite even for a non-finite state)."""
        return stop_plan(self.cfg.lip, self.cfg.horizon, ego, status, message, window)

    def evasive_plan(self, ego: EgoState, peds: Pedestrians, goal, status: int,
                     message: str, failed: Plan | None = None,
                     window: FirstStepWindow | None = None) -> Plan:
        """The evasive fallback (:func:`.fallback.evasive_plan`)."""
        return evasive_plan(self.cfg, ego, peds, goal, status, message, failed, window)

    # -- the solve -----------------------------------------------------------------------
    def _optimise(self, ego: EgoState, goal: np.ndarray, peds: Pedestrians, t0: float,
                  budget: SolveBudget | None, window: FirstStepWindow | None) -> Plan:
        cfg = self.cfg
        x0 = ego.as_array()
        U = feasible_controls(cfg.lip, self._warm_controls(ego, goal), ego.v, ego.vl,
                              window)
        X = rollout(cfg.lip, x0, U)
        ctx = build_context(cfg, self.esn, self.model_error, x0, goal, peds, X, U,
                            window=window)
        objective = build_objective(cfg, self.problem.layout, ctx)
        res = self.sqp.solve(ctx, objective, U, t0, budget)
        if self._restart(res):
            start = evasive_plan(cfg, ego, peds, goal, res.status, '', window=window)
            second = self.sqp.solve(ctx, objective, start.controls, t0, budget)
            res = min(res, second, key=self._rank)
        X, U = res.X, res.U
        plan = Plan(X.copy(), U.copy(), res.status, FALLBACK_NONE, res.message,
                    iterations=res.iterations, cost_terms=cost_terms(cfg, ctx, X),
                    pedestrians_considered=int(ctx.active.any(1).sum()))
        if ctx.social_centers is not None:           # the social path (SZN-MPC)
            plan.social_centers = ctx.social_centers
            plan.social_generators = ctx.social_generators
        robot_set = self.problem.collision.ego_generators(ctx, X)   # None with DCBF
        if robot_set is not None:
            plan.ego_generators = robot_set
        if len(peds):
            pts = np.concatenate([peds.positions[:, None], peds.centers[:, :cfg.horizon]], 1)
            d = np.linalg.norm(X[1:, None, :2] - pts[:, 1:].swapaxes(0, 1), axis=-1)
            plan.min_clearance = float(d.min())
        if plan.status == STATUS_OK:
            check = self.check(plan, peds, goal, G_mu=ctx.model_error, window=window)
            plan.soft_violation = check.soft_violation
            if check.problems:
                plan.status, plan.message = STATUS_UNSAFE_SOLUTION, '; '.join(check.problems)
            elif check.soft_violation > cfg.constraint_tolerance:
                plan.message = (f'soft rows violated by {check.soft_violation:.3g} m (later '
                                'steps or the social reach set)')
        return plan

    def _restart(self, res: SqpResult) -> bool:
        """Whether a first SQP run is worth a second start (see restart_violation)."""
        L, collision = self.problem.layout, self.problem.collision.slack_group
        if res.status not in (STATUS_OK, STATUS_INFEASIBLE, STATUS_SOLVER_ERROR):
            return False                         # out of time
        soft = res.violation[L.slacks(collision)][~collision.hard]
        return res.status != STATUS_OK or float(soft.max(initial=0.0)) > \
            self.cfg.restart_violation

    def _rank(self, res: SqpResult) -> tuple:
        """Order of SQP results: hard-feasible first, then by merit."""
        return (res.status != STATUS_OK, res.merit)

    def _warm_controls(self, ego: EgoState, goal: np.ndarray) -> np.ndarray:
        """The previous plan shifted by one step, else a walk toward the goal."""
        prev = self.previous
        if prev is not None and prev.controls.shape == (self.cfg.horizon, 3) \
                and prev.fallback in (FALLBACK_NONE, FALLBACK_LEAST_VIOLATION):
            return shifted_controls(self.cfg.lip, prev, ego)
        return toward_goal_controls(self.cfg.lip, ego.as_array(), goal, self.cfg.horizon)

    def _fallback(self, ego: EgoState, peds: Pedestrians, goal, failed: Plan,
                  window: FirstStepWindow | None = None) -> Plan:
        """The shifted previous plan if it is still safe, else by ``on_infeasible``: the
        least-violation plan (when its first step is safe), the evasive step, or a
        stop-in-place step."""
        cfg, status, message = self.cfg, failed.status, failed.message
        prev = self.previous
        if prev is not None and prev.controls.shape == (cfg.horizon, 3):
            U = shifted_controls(cfg.lip, prev, ego, window)
            shifted = Plan(rollout(cfg.lip, ego.as_array(), U), U, status,
                           FALLBACK_SHIFTED_PLAN, message)
            if not self.verify(shifted, peds, goal, check_reach=False, window=window):
                return shifted
        if cfg.on_infeasible == 'least_violation' and status == STATUS_INFEASIBLE \
                and failed.controls.shape == (cfg.horizon, 3) \
                and not self.verify(failed, peds, goal, check_reach=False, steps=1,
                                    window=window):
            failed.fallback = FALLBACK_LEAST_VIOLATION
            return failed
        if cfg.on_infeasible == 'evade':
            plan = self.evasive_plan(ego, peds, goal, status, message,
                                     failed if len(failed.controls) else None, window)
        else:
            plan = self.stop_plan(ego, status, message, window)
        plan.iterations = failed.iterations
        return plan

    def _finish(self, plan: Plan, t0: float, keep: bool = True) -> Plan:
        attach_branch(self.cfg.lip, plan)
        plan.solve_time = time.perf_counter() - t0
        self.previous = plan if keep else None
        return plan
