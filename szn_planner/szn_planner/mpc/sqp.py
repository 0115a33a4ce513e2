"""Sequential quadratic programming on the multiple-shooting step problem.

Each iteration linearises the dynamics analytically and the network constraints by
forward differences through the numpy forward pass (the same weights and arithmetic as
training), solves the QP with DAQP (:mod:`.qp`; or a CasADi conic plugin), and accepts the
step on the exact L1 merit function J + sum(price * violation). Every row is elastic
inside a QP (a slack of its constraint set's group, priced by ``ProblemLayout.price``); a
plan is feasible when the hard slacks' violations vanish, and the soft slacks' violations
are reported.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..lip import NU, NX, feasible_controls, rollout
from .budget import SolveBudget
from .config import MpcConfig
from .constraint_sets import Block, DynamicsRows, StepProblem
from .context import SolveContext
from .objective import Objective
from .qp import qp_backend
from .scene import STATUS_INFEASIBLE, STATUS_OK, STATUS_SOLVER_ERROR, STATUS_TIMEOUT

# trust region of one SQP step: x, y, v, theta, vl, then u_f, u_dtheta, u_l
TRUST = np.array([0.5, 0.5, 0.5, 0.5, 0.5, 0.15, 0.15, 0.15])


@dataclass
class Linearization:
    """Everything one QP needs at one iterate, and the exact merit there."""

    blocks: list[Block]
    merit: float
    violation: np.ndarray      # (n_s,) per slack [m]


@dataclass
class SqpResult:
    X: np.ndarray
    U: np.ndarray
    status: int
    message: str
    iterations: int
    violation: np.ndarray      # (n_s,) at the returned plan
    merit: float = np.inf      # exact L1 merit there


class SqpSolver:
    """The SQP loop over one QP backend (:mod:`.qp`)."""

    def __init__(self, cfg: MpcConfig, problem: StepProblem) -> None:
        self.cfg, self.lo, self.sets = cfg, problem.layout, problem.sets
        self.dynamics = DynamicsRows(cfg, problem.layout)
        self.qp = qp_backend(cfg.qp_solver)

    def evaluate(self, ctx: SolveContext, X, U, objective: Objective | None,
                 jacobian: bool = True) -> Linearization:
        """Rows at (X, U) (when ``jacobian``), the violation per slack and the exact L1
        merit (J + priced violations; J is 0 without an objective)."""
        blocks: list[Block] = []
        if jacobian:
            blocks.append(self.dynamics.rows(X, U, ctx.window))
        violation = np.zeros(self.lo.n_s)
        for s in self.sets:
            s.evaluate(ctx, self.lo, X, jacobian, blocks, violation)
        cost = 0.0 if objective is None else objective.value(self.lo.pack(X, U))
        return Linearization(blocks, cost + float(self.lo.price @ violation), violation)

    def solve(self, ctx: SolveContext, objective: Objective, U0: np.ndarray,
              t0: float, budget: SolveBudget | None = None) -> SqpResult:
        """Iterate from the controls ``U0`` until converged, stuck, or out of ``budget``
        (counted from ``t0``, perf_counter; default: ``time_budget`` of wall time)."""
        budget = budget or SolveBudget(self.cfg.time_budget)
        cfg, lip, N, L = self.cfg, self.cfg.lip, self.cfg.horizon, self.lo
        x0 = ctx.x0
        U = U0
        X = rollout(lip, x0, U)
        status, message, it = STATUS_SOLVER_ERROR, 'iteration limit', 0
        lin = self.evaluate(ctx, X, U, objective)
        tol = cfg.constraint_tolerance
        hard = [L.hard_violation(lin.violation)]      # per iterate [m]
        for it in range(1, cfg.max_iterations + 1):
            over = budget.exceeded(t0)
            if over:
                status, message = STATUS_TIMEOUT, over
                break
            dz = self._solve_qp(objective, lin, X, U)
            dU = dz[L.n_w - N * NU:L.n_w].reshape(N, NU)
            feasible = L.hard_violation(lin.violation) <= tol
            if float(np.max(np.abs(dU))) < cfg.step_tolerance and feasible:
                status, message = STATUS_OK, ''        # the QP step vanished: converged
                break
            accepted = False
            for alpha in (1.0, 0.5, 0.25):    # backtracking on the exact L1 merit
                U_new = feasible_controls(lip, U + alpha * dU, x0[2], x0[4], ctx.window)
                X_new = rollout(lip, x0, U_new)
                # the full step is usually taken: linearise there at once
                trial = self.evaluate(ctx, X_new, U_new, objective, alpha == 1.0)
                if trial.merit <= lin.merit + 1e-9:
                    accepted = True
                    break
            if accepted:
                decrease = lin.merit - trial.merit
                X, U = X_new, U_new
                lin = trial if trial.blocks else self.evaluate(ctx, X, U, objective)
            hard.append(L.hard_violation(lin.violation))
            feasible = hard[-1] <= tol
            k = cfg.stall_iterations
            stalled = not feasible and len(hard) > k and \
                hard[-1 - k] - hard[-1] < cfg.stall_tolerance
            if not accepted or stalled or \
                    (feasible and decrease <= cfg.merit_tolerance * lin.merit):
                if feasible:
                    status, message = STATUS_OK, ''
                else:
                    status = STATUS_INFEASIBLE
                    how = f'not decreasing over {k} iterations' if stalled and accepted \
                        else 'at convergence'
                    message = (f'constraints violated by {hard[-1]:.3g} m {how} '
                               f'({self.describe(lin.violation)})')
                break
        else:
            if L.hard_violation(lin.violation) <= tol:
                status, message = STATUS_OK, ''
        return SqpResult(X, U, status, message, it, lin.violation, lin.merit)

    def describe(self, violation: np.ndarray) -> str:
        """Which hard slacks are violated, in the words of the sets that own them, e.g.
        'collision at step 1, approaching a pedestrian near the robot now'."""
        L, tol = self.lo, self.cfg.constraint_tolerance
        parts = []
        for s in L.owners:
            group, own = s.slack_group, violation[L.slacks(s.slack_group)]
            parts += [s.label(i) for i in range(group.size) if group.hard[i] and own[i] > tol]
        return ', '.join(parts) or 'none'

    # -- the QP ------------------------------------------------------------------------
    def _solve_qp(self, objective: Objective, lin: Linearization, X, U) -> np.ndarray:
        """One QP in the step dz (slacks are absolute, >= 0)."""
        cfg, lip, N, L = self.cfg, self.cfg.lip, self.cfg.horizon, self.lo
        A = np.concatenate([blk[0] for blk in lin.blocks])
        lba = np.concatenate([blk[1] for blk in lin.blocks])
        uba = np.concatenate([blk[2] for blk in lin.blocks])
        w = L.pack(X, U)
        g = np.concatenate([objective.gradient(w), L.price])
        lbx = np.concatenate([-np.tile(TRUST[:NX], N), -np.tile(TRUST[NX:], N),
                              np.zeros(L.n_s)])
        ubx = np.concatenate([np.tile(TRUST[:NX], N), np.tile(TRUST[NX:], N),
                              np.full(L.n_s, np.inf)])
        vl = lip.lateral_peak_bounds[0]     # slower: DynamicsRows' speed-dependent rows
        lo_abs = np.concatenate([np.tile([-np.inf, -np.inf, lip.v_bounds[0], -np.inf, -vl], N),
                                 np.tile([lip.foot_bounds[0], -lip.heading_change_bound,
                                          -np.inf], N)])
        hi_abs = np.concatenate([np.tile([np.inf, np.inf, lip.v_bounds[1], np.inf, vl], N),
                                 np.tile([lip.foot_bounds[1], lip.heading_change_bound,
                                          np.inf], N)])
        lbx[:L.n_w] = np.maximum(lbx[:L.n_w], lo_abs - w)
        ubx[:L.n_w] = np.minimum(ubx[:L.n_w], hi_abs - w)
        lbx[:L.n_w] = np.minimum(lbx[:L.n_w], ubx[:L.n_w])   # numerical safety
        # every row is elastic, so the QP is feasible: a failure is numerical (e.g.
        # dependent equalities), and the solver's x is not a step
        dz = self.qp(objective.H, g, A, lba, uba, lbx, ubx)
        if not np.all(np.isfinite(dz)):
            raise RuntimeError(f'{cfg.qp_solver} returned a non-finite step')
        return dz
