"""Decoupled and coupled SZN-MPC and the DCBF-MPC baseline (paper Sec. VIII, IX-C).

One solver for the three: sequential quadratic programming on the multiple-shooting
problem (states and controls are decision variables, LIP dynamics are equality
constraints). Each iteration linearises the dynamics analytically and the network
constraints by forward differences through the numpy forward pass (the same weights
and arithmetic as training), solves the QP with a CasADi conic solver (DAQP by
default), and accepts the step on an exact L1 merit function. The cost is quadratic,
so its Hessian is exact.

Constraints are hard: inside an iteration they are elastic (a slack priced at
``elastic_weight``) so that a linearisation that is locally infeasible still gives a
step, and a plan whose slacks do not vanish is reported infeasible. Every plan is then
re-checked with the exact numpy geometry (:func:`verify`), independently of the QPs;
any plan that fails is replaced by the fallback (shifted previous plan if it is still
collision-free, else by ``on_infeasible``: the evasive step that keeps the most clearance,
a stop-in-place step, or the least-violation plan's first step).

Collision avoidance (paper constraint avoid): the robot CoM at the end of step q must
lie outside Z(c_k, [G_k, S, G_mu]), with pedestrian k's zonotope q and S the robot's
personal-space box, covered by the octagon around the disc of radius ``safety_distance``
(the paper's d; with ``avoid_with_social_generators`` also the ESN generators). The max
over facets is non-smooth; each iteration keeps the facet that is largest at the iterate
(a half-plane that separates the robot from the pedestrian set), re-chosen every
iteration.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Callable

import casadi as ca
import numpy as np

from ..geometry.zonotope import facet_values, halfspace
from ..lip import delta_x, foot_for_velocity, LipParams, next_velocity
from ..networks import szn
from ..networks.backends import NUMPY
from . import constraints as cs
from .config import MpcConfig
from .scene import EgoState, FALLBACK_EVADE, FALLBACK_LEAST_VIOLATION, FALLBACK_NONE, \
    FALLBACK_SHIFTED_PLAN, FALLBACK_STOP, Pedestrians, Plan, STATUS_GOAL_REACHED, \
    STATUS_INFEASIBLE, STATUS_INVALID_INPUT, STATUS_OK, STATUS_SOLVER_ERROR, STATUS_TIMEOUT, \
    STATUS_UNSAFE_SOLUTION

FD_STEP = 1e-6                      # forward-difference step [m, rad]
NX, NU = 4, 2
# trust region of one SQP step: x, y, v, theta, then u_f, u_dtheta
TRUST = np.array([0.5, 0.5, 0.5, 0.5, 0.15, 0.15])
# the evasive fallback's candidate first steps: fractions of the feasible u_f range and
# of the heading-change bound (the stop step is always added)
EVADE_FOOT = np.linspace(0.0, 1.0, 7)
EVADE_TURN = np.linspace(-1.0, 1.0, 7)
EVADE_CLEARANCE_CAP = 0.3           # clearance beyond this earns nothing [m]
EVADE_GOAL_WEIGHT = 0.3             # score per metre closer to the goal (0.05: 45 steps, 0.3: 38)
ModelError = Callable[[float, float, float], tuple[float, float]]


def wrap(angle):
    """Angle to (-pi, pi]."""
    return (angle + np.pi) % (2 * np.pi) - np.pi


def clip_step(lip: LipParams, control: np.ndarray, v: float) -> np.ndarray:
    """One control (u_f, u_dtheta) inside the bounds of the parameter table, given the
    velocity v it meets: u_f's box, the step length, the next velocity (and its change)."""
    wT = lip.omega * lip.step_duration
    b = 1.0 - math.cosh(wT)                                     # d(dx)/d(u_f) < 0
    a = delta_x(lip, v, 0.0)
    v_hi = min(lip.v_bounds[1], v + lip.velocity_change_bound)
    v_lo = max(lip.v_bounds[0], v - lip.velocity_change_bound)
    lo = max(lip.foot_bounds[0], (lip.dx_bounds[1] - a) / b, foot_for_velocity(lip, v, v_hi))
    hi = min(lip.foot_bounds[1], (lip.dx_bounds[0] - a) / b, foot_for_velocity(lip, v, v_lo))
    # plain floats: np.clip on scalars costs ~5 us a call, and this runs per candidate step
    u_f = min(max(float(control[0]), lo), max(lo, hi))
    bound = lip.heading_change_bound
    return np.array([u_f, min(max(float(control[1]), -bound), bound)])


def feasible_controls(lip: LipParams, U: np.ndarray, v0: float) -> np.ndarray:
    """Controls clipped step by step into the bounds, given the velocity they meet."""
    U = np.array(U, dtype=np.float64)
    v = v0
    for q in range(len(U)):
        U[q] = clip_step(lip, U[q], v)
        v = next_velocity(lip, v, U[q, 0])
    return U


def toward_goal_controls(lip: LipParams, x0: np.ndarray, goal, horizon: int,
                         v_desired: float = 0.5, accel: float = 0.2) -> np.ndarray:
    """Turn toward the goal as fast as allowed and speed up toward ``v_desired``: the
    first guess of the SQP and the blind straight-line walker of the benchmark."""
    U = np.zeros((horizon, NU))
    x, y, v, theta = (float(c) for c in x0)
    for q in range(horizon):
        bearing = math.atan2(goal[1] - y, goal[0] - x)
        U[q] = clip_step(lip, np.array([foot_for_velocity(lip, v, min(v + accel, v_desired)),
                                        wrap(bearing - theta)]), v)
        x, y, v, theta = cs.rollout(lip, np.array([x, y, v, theta]), U[q:q + 1])[1]
    return U


def gp_model_error(gp) -> ModelError:
    """The planner's ``model_error`` from a :class:`szn_planner.model_error.ModelErrorGP`."""
    def mean(v: float, v_next: float, dtheta: float) -> tuple[float, float]:
        sag, lat = gp.predict_mean([v, v_next, dtheta])[0]
        return float(sag), float(lat)
    return mean


@dataclass
class _Linearization:
    """Everything one QP needs, at one iterate."""

    blocks: list[tuple[np.ndarray, np.ndarray, np.ndarray]]   # (rows over z, lower, upper)
    merit: float
    reach_violation: float
    avoid_violation: float


class StepPlanner:
    """A stateful step planner: call :meth:`solve` once per walking step.

    ``esn_params`` are needed for the SZN modes, ``ppn_params`` for the coupled mode;
    ``model_error`` maps (v_q, v_{q+1}, dtheta) to the model-error GP's mean (sagittal,
    lateral) [m] in the heading frame of step q (:func:`gp_model_error`); None adds no
    G_mu generators.
    """

    def __init__(self, config: MpcConfig, esn_params=None, ppn_params=None,
                 model_error: ModelError | None = None) -> None:
        if config.mode != 'dcbf' and esn_params is None:
            raise ValueError(f'{config.mode} SZN-MPC needs ESN weights')
        if config.mode == 'coupled' and ppn_params is None:
            raise ValueError('coupled SZN-MPC needs PPN weights')
        self.cfg = config
        self.esn = esn_params
        self.ppn = ppn_params
        self.model_error = model_error
        self.previous: Plan | None = None
        self._solvers: dict[int, ca.Function] = {}
        N = config.horizon
        self.n_w = N * (NX + NU)
        self.n_z = self.n_w + 2 * N           # + one reach and one avoid slack per step

    # -- indices into the decision vector ----------------------------------------------
    def ix(self, q: int, j: int) -> int:
        """State q (1..N), component j."""
        return (q - 1) * NX + j

    def iu(self, q: int, j: int) -> int:
        """Control q (0..N-1), component j."""
        return self.cfg.horizon * NX + q * NU + j

    def reset(self) -> None:
        """Forget the previous plan (warm start and fallback)."""
        self.previous = None

    # -- public ------------------------------------------------------------------------
    def solve(self, ego: EgoState, goal, pedestrians: Pedestrians,
              goal_tolerance: float = 0.0) -> Plan:
        """Plan N steps from ``ego`` toward ``goal`` (x, y) among ``pedestrians``."""
        t0 = time.perf_counter()
        goal = np.asarray(goal, dtype=np.float64)
        try:
            if not ego.is_finite() or goal.shape != (2,) or not np.all(np.isfinite(goal)):
                raise ValueError('ego state and goal must be finite (goal: x, y)')
            pedestrians.validate()
        except ValueError as err:
            plan = self._fallback_plan(ego, pedestrians, goal, STATUS_INVALID_INPUT, str(err))
            return self._finish(plan, t0)
        if np.hypot(goal[0] - ego.x, goal[1] - ego.y) <= goal_tolerance:
            plan = self.stop_plan(ego, STATUS_GOAL_REACHED, 'within the goal tolerance')
            return self._finish(plan, t0, keep=False)
        try:
            plan = self._sqp(ego, goal, pedestrians, t0)
        except (RuntimeError, np.linalg.LinAlgError, FloatingPointError) as err:
            plan = Plan(np.zeros((0, 4)), np.zeros((0, 2)), STATUS_SOLVER_ERROR,
                        FALLBACK_NONE, f'solver error: {err}')
        if plan.status != STATUS_OK:
            plan = self._fallback_plan(ego, pedestrians, goal, plan.status, plan.message, plan)
        return self._finish(plan, t0)

    # -- the SQP -------------------------------------------------------------------------
    def _sqp(self, ego: EgoState, goal: np.ndarray, peds: Pedestrians, t0: float) -> Plan:
        cfg, lip, N = self.cfg, self.cfg.lip, self.cfg.horizon
        x0 = ego.as_array()
        U = self._warm_controls(x0, goal)
        X = cs.rollout(lip, x0, U)
        ctx = self._context(x0, goal, peds, X, U)
        H, M, target, weights = self._cost_matrices(ctx)
        status, message, it = STATUS_SOLVER_ERROR, 'iteration limit', 0
        lin = self._linearize(ctx, X, U, M, target, weights)
        for it in range(1, cfg.max_iterations + 1):
            if time.perf_counter() - t0 > cfg.time_budget:
                status, message = STATUS_TIMEOUT, f'time budget {cfg.time_budget} s exceeded'
                break
            w = self._pack(X, U)
            grad = 2.0 * M.T @ (weights * (M @ w - target))
            dz = self._solve_qp(H, grad, lin, X, U)
            dU = dz[self.n_w - N * NU:self.n_w].reshape(N, NU)
            feasible = max(lin.reach_violation, lin.avoid_violation) <= cfg.constraint_tolerance
            if float(np.max(np.abs(dU))) < cfg.step_tolerance and feasible:
                status, message = STATUS_OK, ''        # the QP step vanished: converged
                break
            accepted = False
            for alpha in (1.0, 0.5, 0.25):    # backtracking on the exact L1 merit
                U_new = feasible_controls(lip, U + alpha * dU, x0[2])
                X_new = cs.rollout(lip, x0, U_new)
                # the full step is usually taken: linearise there at once
                trial = self._linearize(ctx, X_new, U_new, M, target, weights, alpha == 1.0)
                if trial.merit <= lin.merit + 1e-9:
                    accepted = True
                    break
            if accepted:
                decrease = lin.merit - trial.merit
                X, U = X_new, U_new
                lin = trial if trial.blocks else self._linearize(ctx, X, U, M, target, weights)
            feasible = max(lin.reach_violation, lin.avoid_violation) <= cfg.constraint_tolerance
            if not accepted or (feasible and decrease <= cfg.merit_tolerance * lin.merit):
                if feasible:
                    status, message = STATUS_OK, ''
                else:
                    status = STATUS_INFEASIBLE
                    worst = max(lin.reach_violation, lin.avoid_violation)
                    message = f'constraints violated by {worst:.3g} m at convergence'
                break
        else:
            if max(lin.reach_violation, lin.avoid_violation) <= cfg.constraint_tolerance:
                status, message = STATUS_OK, ''
        plan = self._make_plan(ctx, X, U, status, message, it)
        if status == STATUS_OK:
            problems = self.verify(plan, peds, goal, ctx)
            if problems:
                plan.status, plan.message = STATUS_UNSAFE_SOLUTION, '; '.join(problems)
        return plan

    def _warm_controls(self, x0: np.ndarray, goal: np.ndarray) -> np.ndarray:
        """The previous plan shifted by one step, else a walk toward the goal."""
        lip, N = self.cfg.lip, self.cfg.horizon
        prev = self.previous
        if prev is not None and len(prev.controls) == N \
                and prev.fallback in (FALLBACK_NONE, FALLBACK_LEAST_VIOLATION):
            return feasible_controls(lip, np.vstack([prev.controls[1:], prev.controls[-1:]]),
                                     x0[2])
        return toward_goal_controls(lip, x0, goal, N)

    def _context(self, x0, goal, peds: Pedestrians, X, U) -> dict:
        """Per-solve constants: goal heading, social path, pedestrian subsets, G_mu."""
        cfg, N = self.cfg, self.cfg.horizon
        ctx: dict = {'x0': x0, 'goal': goal, 'peds': peds}
        ctx['theta_goal'] = x0[3] + wrap(math.atan2(goal[1] - x0[1], goal[0] - x0[0]) - x0[3])
        ctx['nbr'] = cs.neighbour_summary(peds.centers, peds.endpoints)
        ctx['model_error'] = self._model_error_generators(X, U)
        if cfg.mode != 'dcbf':
            c0, g0, out = cs.esn_first_zonotope(self.esn, x0[None, :2], X[1:2, :2] - x0[:2],
                                                goal, ctx['nbr'])
            centers, gens = szn.decode_numpy(out[0])
            ctx['social_centers'] = centers + x0[:2]
            ctx['social_generators'] = gens
            d = ctx['social_centers'][N - 1] - x0[:2]
            ctx['theta_social'] = x0[3] + wrap(math.atan2(d[1], d[0]) - x0[3])
        # (pedestrian, step) pairs a plan can reach (others cannot be active): the CoM
        # moves at most max_step_length a step; a zonotope reaches at most the sum of its
        # generators' lengths from its center (the robot's personal-space box or safety
        # octagon: cs.shape_extent; its social generators, when used, are bounded by 1 m)
        reach = cfg.max_step_length * np.arange(1, N + 1) + cfg.prune_distance
        ego_extent = cs.shape_extent(*cfg.personal_space, cfg.safety_distance) \
            + (1.0 if cfg.avoid_with_social_generators else 0)
        if ctx['model_error'] is not None:
            ego_extent += float(np.linalg.norm(ctx['model_error'], axis=1).sum(-1).max())
        if len(peds):
            dist = np.linalg.norm(peds.centers[:, :N] - x0[:2], axis=-1)      # (K, N)
            extent = np.linalg.norm(peds.generators[:, :N], axis=-2).sum(-1)  # (K, N)
            ctx['active'] = dist - extent - ego_extent < reach
        else:
            ctx['active'] = np.zeros((0, N), bool)
        if cfg.mode == 'coupled' and len(peds):
            ctx['ppn_past'] = (peds.history - x0[:2]).reshape(len(peds), 16)
        return ctx

    def _model_error_generators(self, X, U) -> np.ndarray | None:
        """G_mu = diag(|mu_x|, |mu_y|) (N, 2, 2), world axes (paper Sec. VII-B), from the
        GP's mean error at the warm start (fixed within a solve)."""
        if self.model_error is None:
            return None
        G = np.zeros((self.cfg.horizon, 2, 2))
        for q in range(self.cfg.horizon):
            sag, lat = self.model_error(float(X[q, 2]), float(X[q + 1, 2]), float(U[q, 1]))
            c, s = math.cos(X[q, 3]), math.sin(X[q, 3])
            G[q] = np.diag(np.abs([c * sag - s * lat, s * sag + c * lat]))
        return G

    def _cost_matrices(self, ctx):
        """Weighted linear residuals r = M w - t: J = sum(weights * r^2), and its Hessian."""
        cfg, N = self.cfg, self.cfg.horizon
        rows, target, weights = [], [], []

        def add(entries: dict[int, float], t: float, wgt: float) -> None:
            row = np.zeros(self.n_w)
            for i, val in entries.items():
                row[i] += val
            rows.append(row)
            target.append(t)
            weights.append(wgt)

        goal = ctx['goal']
        add({self.ix(N, 0): 1.0}, goal[0], cfg.w_goal)
        add({self.ix(N, 1): 1.0}, goal[1], cfg.w_goal)
        add({self.ix(N, 2): 1.0}, cfg.v_terminal, cfg.w_goal)
        add({self.ix(N, 3): 1.0}, ctx['theta_goal'], cfg.w_goal_heading)
        if cfg.mode != 'dcbf' and cfg.social_cost:
            for q in range(1, N):       # planned step midpoints against the ESN centers
                for j in range(2):
                    add({self.ix(q, j): 0.5, self.ix(q + 1, j): 0.5},
                        ctx['social_centers'][q - 1, j], cfg.w_social)
                add({self.ix(q, 3): 1.0}, ctx['theta_social'], cfg.w_social_heading)
        for q in range(N):              # a little smoothing of turns
            add({self.iu(q, 1): 1.0}, 0.0, 1e-2)
        M, target, weights = np.array(rows), np.array(target), np.array(weights)
        H = np.zeros((self.n_z, self.n_z))
        H[:self.n_w, :self.n_w] = 2.0 * M.T @ (weights[:, None] * M)
        # strictly convex for the dual active-set QP: a little proximal weight on every
        # step entry, more on the slacks (their price is the linear elastic weight)
        H += np.diag(np.r_[np.full(self.n_w, 1e-4), np.full(self.n_z - self.n_w, 1e-2)])
        return H, M, target, weights

    def cost_terms(self, ctx, X) -> dict[str, float]:
        """The named objective terms of a plan (for PlannerStatus and the benchmark)."""
        cfg, N = self.cfg, self.cfg.horizon
        goal = ctx['goal']
        terms = {'terminal': float(cfg.w_goal * (np.sum((X[N, :2] - goal) ** 2)
                                                 + (X[N, 2] - cfg.v_terminal) ** 2)
                                   + cfg.w_goal_heading * (X[N, 3] - ctx['theta_goal']) ** 2)}
        if cfg.mode != 'dcbf':
            mid = 0.5 * (X[1:N, :2] + X[2:N + 1, :2])
            terms['social'] = float(cfg.w_social * np.sum((mid - ctx['social_centers'][:N - 1])
                                                          ** 2)
                                    + cfg.w_social_heading * np.sum(
                                        (X[1:N, 3] - ctx['theta_social']) ** 2))
        return terms

    def _pack(self, X, U) -> np.ndarray:
        return np.concatenate([X[1:].reshape(-1), U.reshape(-1)])

    # -- constraints -------------------------------------------------------------------
    def _linearize(self, ctx, X, U, M, target, weights, jacobian: bool = True) -> _Linearization:
        """QP rows at (X, U) (when ``jacobian``) and the exact L1 merit there."""
        cfg = self.cfg
        blocks: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
        if jacobian:
            blocks.append(self._dynamics_rows(X, U))
        reach_viol = self._reach_rows(ctx, X, blocks, jacobian) if cfg.mode != 'dcbf' else 0.0
        if cfg.mode == 'dcbf':
            avoid_viol = self._dcbf_rows(ctx, X, blocks, jacobian)
        else:
            avoid_viol = self._avoid_rows(ctx, X, blocks, jacobian)
        r = M @ self._pack(X, U) - target
        merit = float(np.sum(weights * r * r)) + cfg.elastic_weight * (reach_viol + avoid_viol)
        return _Linearization(blocks, merit, reach_viol, avoid_viol)

    def _dynamics_rows(self, X, U):
        """x_{q+1} = Phi(x_q, u_q) linearised at the rollout, the step-length bound and the
        velocity-change bound."""
        lip, N = self.cfg.lip, self.cfg.horizon
        wT = lip.omega * lip.step_duration
        ch, sh = math.cosh(wT), math.sinh(wT)
        a_v, b_u = sh / lip.omega, 1.0 - ch
        A = np.zeros((6 * N, self.n_z))
        lo, hi = np.zeros(6 * N), np.zeros(6 * N)
        for q in range(N):
            _, _, v, th = X[q]
            dx = a_v * v + b_u * U[q, 0]
            c, s = math.cos(th), math.sin(th)
            # d Phi / d (x, y, v, theta) and d Phi / d (u_f, u_dtheta)
            jx = np.array([[1, 0, a_v * c, -dx * s], [0, 1, a_v * s, dx * c],
                           [0, 0, ch, 0], [0, 0, 0, 1]])
            ju = np.array([[b_u * c, 0], [b_u * s, 0], [-lip.omega * sh, 0], [0, 1]])
            r = 6 * q
            A[r:r + 4, self.ix(q + 1, 0):self.ix(q + 1, 0) + NX] = np.eye(NX)
            if q > 0:
                A[r:r + 4, self.ix(q, 0):self.ix(q, 0) + NX] = -jx
            A[r:r + 4, self.iu(q, 0):self.iu(q, 0) + NU] = -ju
            if q > 0:   # step length, linear in (v_q, u_f)
                A[r + 4, self.ix(q, 2)] = a_v
            A[r + 4, self.iu(q, 0)] = b_u
            lo[r + 4], hi[r + 4] = lip.dx_bounds[0] - dx, lip.dx_bounds[1] - dx
            # velocity change |v_{q+1} - v_q| (inf: a row that never binds)
            A[r + 5, self.ix(q + 1, 2)] = 1.0
            if q > 0:
                A[r + 5, self.ix(q, 2)] = -1.0
            dv = X[q + 1, 2] - v
            lo[r + 5] = -lip.velocity_change_bound - dv
            hi[r + 5] = lip.velocity_change_bound - dv
        if not math.isfinite(lip.velocity_change_bound):
            keep = np.arange(6 * N) % 6 != 5
            A, lo, hi = A[keep], lo[keep], hi[keep]
        return A, lo, hi

    def _social_step(self, ctx, origins, steps):
        """ESN first zonotope for a batch of (origin, step); (B, 2), (B, 2, 4)."""
        c0, g0, _ = cs.esn_first_zonotope(self.esn, origins, steps, ctx['goal'], ctx['nbr'])
        return c0, g0

    def _reach_rows(self, ctx, X, blocks, jacobian: bool) -> float:
        """p_{q+1} - p_q inside Z(ESN center, [G_ESN, G_PS(theta_{q+1}), G_mu]) (hard)."""
        cfg, N, h = self.cfg, self.cfg.horizon, FD_STEP
        a, b = cfg.personal_space
        n_esn = 5 if jacobian else 1
        # ESN variants: base, then p_q.x, p_q.y, p_{q+1}.x, p_{q+1}.y moved by h; theta_{q+1}
        # only turns G_PS, so its variant reuses the base network output
        pert = np.zeros((n_esn, 4))
        pert[1:, :] = h * np.eye(4)[:n_esn - 1]
        origin = X[:N, None, :2] + pert[None, :, 0:2]                 # (N, V, 2)
        target = X[1:, None, :2] + pert[None, :, 2:4]
        step = (target - origin).reshape(-1, 2)
        c0, g0 = self._social_step(ctx, origin.reshape(-1, 2), step)
        c0, g0, step = c0.reshape(N, n_esn, 2), g0.reshape(N, n_esn, 2, -1), \
            step.reshape(N, n_esn, 2)
        theta = np.repeat(X[1:, None, 3], n_esn, axis=1)
        if jacobian:
            c0 = np.concatenate([c0, c0[:, :1]], 1)
            g0 = np.concatenate([g0, g0[:, :1]], 1)
            step = np.concatenate([step, step[:, :1]], 1)
            theta = np.concatenate([theta, theta[:, :1] + h], 1)
        n_var = c0.shape[1]
        mu = ctx['model_error']
        mu = None if mu is None else np.repeat(mu, n_var, axis=0)
        gens = cs.ego_shape(theta.reshape(-1), g0.reshape(N * n_var, 2, -1), mu, a, b)
        res = cs.reach_residual(c0.reshape(-1, 2), gens, step.reshape(-1, 2))
        res = res.reshape(N, n_var, -1)
        ctx['ego_social_generators'] = g0[:, 0]
        if jacobian:
            n_r = res.shape[-1]
            A = np.zeros((N, n_r, self.n_z))
            jac = (res[:, 1:] - res[:, :1]) / h                        # (N, 5, n_r)
            for q in range(N):
                if q > 0:
                    A[q, :, self.ix(q, 0)] = jac[q, 0]
                    A[q, :, self.ix(q, 1)] = jac[q, 1]
                A[q, :, self.ix(q + 1, 0)] = jac[q, 2]
                A[q, :, self.ix(q + 1, 1)] = jac[q, 3]
                A[q, :, self.ix(q + 1, 3)] = jac[q, 4]
                A[q, :, self.n_w + q] = -1.0                          # reach slack of step q
            A, base = A.reshape(N * n_r, self.n_z), res[:, 0].reshape(-1)
            near = base > -self.cfg.row_activity_margin   # far-inactive rows left out
            blocks.append((A[near], np.full(int(near.sum()), -np.inf), -base[near]))
        return float(np.maximum(res[:, 0].max(-1), 0.0).sum())

    def _ped_predictions(self, ctx, X, derivative: bool = True):
        """Pedestrian zonotopes (K, N, ...) used at this iterate, and their variants for
        the derivative with respect to p_1 when PPN is inside the NLP (coupled)."""
        peds, N = ctx['peds'], self.cfg.horizon
        if self.cfg.mode != 'coupled' or not len(peds):
            return peds.centers[:, :N], peds.generators[:, :N], None
        x0 = ctx['x0']
        step = X[1, :2] - x0[:2]
        variants = [step, step + [FD_STEP, 0.0], step + [0.0, FD_STEP]][:3 if derivative else 1]
        K, V = len(peds), len(variants)
        past = np.tile(ctx['ppn_past'], (V, 1))
        nxt = np.repeat(np.array(variants), K, axis=0)
        _, out = szn.ppn_decode(self.ppn, NUMPY, past, nxt, np.zeros((V * K, szn.N_Z)))
        centers, gens = szn.decode_numpy(out)
        centers = centers.reshape(V, K, szn.N_ZONO, 2)[..., :N, :] + x0[:2]
        gens = gens.reshape(V, K, szn.N_ZONO, 2, szn.N_GEN)[..., :N, :, :]
        extra = peds.generators[:, :N, :, szn.N_GEN:]      # online-calibration terms
        if extra.shape[-1]:
            gens = np.concatenate([gens, np.broadcast_to(extra, (V,) + extra.shape)], -1)
        return centers[0], gens[0], ((centers, gens) if derivative else None)

    def _ego_generators(self, ctx, X) -> np.ndarray:
        """The robot's collision set [G_ESN, S, G_mu] of each step at this iterate,
        (N, 2, n) (:func:`constraints.ego_shape` with the safety distance)."""
        a, b = self.cfg.personal_space
        social = ctx['ego_social_generators']
        if not self.cfg.avoid_with_social_generators:
            social = social[..., :0]
        return cs.ego_shape(X[1:, 3], social, ctx['model_error'], a, b,
                            self.cfg.safety_distance)

    def _avoid_rows(self, ctx, X, blocks, jacobian: bool) -> float:
        """Robot CoM outside every pedestrian's Minkowski-summed zonotope (hard)."""
        N = self.cfg.horizon
        k_idx, q_idx = np.nonzero(ctx['active'])      # (pedestrian, step) pairs that matter
        if not len(k_idx):
            return 0.0
        centers, gens, variants = self._ped_predictions(ctx, X, jacobian)
        ego = self._ego_generators(ctx, X)[q_idx]
        p = X[q_idx + 1, :2]
        vals, A_face = cs.avoid_faces(centers[k_idx, q_idx], gens[k_idx, q_idx], ego, p)
        face = np.argmax(vals, axis=1)
        rng = np.arange(len(k_idx))
        g = vals[rng, face]
        worst = np.zeros(N)
        np.maximum.at(worst, q_idx, -g)
        if jacobian:
            A = np.zeros((len(k_idx), self.n_z))
            A[rng, self.ix(1, 0) + NX * q_idx] = -A_face[rng, face, 0]      # d/d x_{q+1}
            A[rng, self.ix(1, 1) + NX * q_idx] = -A_face[rng, face, 1]      # d/d y_{q+1}
            if variants is not None:   # PPN's dependence on the first step (coupled)
                vc, vg = variants
                for j in range(2):
                    vj, _ = cs.avoid_faces(vc[j + 1][k_idx, q_idx], vg[j + 1][k_idx, q_idx],
                                           ego, p)
                    A[:, self.ix(1, j)] -= (vj[rng, face] - g) / FD_STEP
            A[rng, self.n_w + N + q_idx] = -1.0                      # avoid slack of step q
            near = g < self.cfg.row_activity_margin + 2 * self.cfg.max_step_length
            blocks.append((A[near], np.full(int(near.sum()), -np.inf), g[near]))
        return float(np.maximum(worst, 0.0).sum())

    def _dcbf_points(self, ctx) -> np.ndarray:
        """Pedestrian points p_{k,q}, q = 0..N: now, then PPN's centers (K, N+1, 2)."""
        peds, N = ctx['peds'], self.cfg.horizon
        return np.concatenate([peds.positions[:, None], peds.centers[:, :N]], 1)

    def _dcbf_rows(self, ctx, X, blocks, jacobian: bool) -> float:
        """h(p_{q+1}, p_{k,q+1}) >= (1 - gamma) h(p_q, p_{k,q}) for every pedestrian."""
        cfg, N = self.cfg, self.cfg.horizon
        K = len(ctx['peds'])
        if not K:
            return 0.0
        pts = self._dcbf_points(ctx)
        r, keep = cfg.dcbf_radius, 1.0 - cfg.dcbf_gamma
        worst = 0.0
        for q in range(N):
            d_now, d_next = X[q, :2] - pts[:, q], X[q + 1, :2] - pts[:, q + 1]
            n_now = np.maximum(np.linalg.norm(d_now, axis=1), 1e-9)
            n_next = np.maximum(np.linalg.norm(d_next, axis=1), 1e-9)
            val = (n_next / r - 1.0) - keep * (n_now / r - 1.0)
            worst += max(0.0, -float(val.min()))
            if not jacobian:
                continue
            A = np.zeros((K, self.n_z))
            A[:, self.ix(q + 1, 0)] = -d_next[:, 0] / (r * n_next)
            A[:, self.ix(q + 1, 1)] = -d_next[:, 1] / (r * n_next)
            if q > 0:
                A[:, self.ix(q, 0)] = keep * d_now[:, 0] / (r * n_now)
                A[:, self.ix(q, 1)] = keep * d_now[:, 1] / (r * n_now)
            A[:, self.n_w + N + q] = -1.0
            blocks.append((A, np.full(K, -np.inf), val))
        return worst

    # -- the QP ------------------------------------------------------------------------
    def _solver(self, m: int) -> ca.Function:
        if m not in self._solvers:
            opts: dict = {'error_on_fail': False}
            if self.cfg.qp_solver == 'qpoases':
                opts['printLevel'] = 'none'
            elif self.cfg.qp_solver == 'osqp':
                opts['osqp'] = {'verbose': False}
            self._solvers[m] = ca.conic('step_qp', self.cfg.qp_solver,
                                        {'h': ca.Sparsity.dense(self.n_z, self.n_z),
                                         'a': ca.Sparsity.dense(m, self.n_z)}, opts)
        return self._solvers[m]

    def _solve_qp(self, H, grad, lin: _Linearization, X, U) -> np.ndarray:
        """One QP in the step dz (slacks are absolute, >= 0)."""
        cfg, lip, N = self.cfg, self.cfg.lip, self.cfg.horizon
        A = np.concatenate([blk[0] for blk in lin.blocks])
        lba = np.concatenate([blk[1] for blk in lin.blocks])
        uba = np.concatenate([blk[2] for blk in lin.blocks])
        m = len(A)
        m_cap = 16 * ((m + 15) // 16)            # fewer distinct solver sizes to build
        pad = m_cap - m                          # padding rows 0 * z in [-1, 1]
        A = np.vstack([A, np.zeros((pad, self.n_z))])
        lba, uba = np.concatenate([lba, -np.ones(pad)]), np.concatenate([uba, np.ones(pad)])
        g = np.concatenate([grad, np.full(2 * N, cfg.elastic_weight)])
        w = self._pack(X, U)
        lbx = np.concatenate([-np.tile(TRUST[:NX], N), -np.tile(TRUST[NX:], N),
                              np.zeros(2 * N)])
        ubx = np.concatenate([np.tile(TRUST[:NX], N), np.tile(TRUST[NX:], N),
                              np.full(2 * N, np.inf)])
        lo_abs = np.concatenate([np.tile([-np.inf, -np.inf, lip.v_bounds[0], -np.inf], N),
                                 np.tile([lip.foot_bounds[0], -lip.heading_change_bound], N)])
        hi_abs = np.concatenate([np.tile([np.inf, np.inf, lip.v_bounds[1], np.inf], N),
                                 np.tile([lip.foot_bounds[1], lip.heading_change_bound], N)])
        lbx[:self.n_w] = np.maximum(lbx[:self.n_w], lo_abs - w)
        ubx[:self.n_w] = np.minimum(ubx[:self.n_w], hi_abs - w)
        lbx[:self.n_w] = np.minimum(lbx[:self.n_w], ubx[:self.n_w])   # numerical safety
        sol = self._solver(m_cap)(h=H, g=g, a=A, lba=lba, uba=uba, lbx=lbx, ubx=ubx)
        dz = np.asarray(sol['x']).reshape(-1)
        if not np.all(np.isfinite(dz)):
            raise RuntimeError(f'{cfg.qp_solver} returned a non-finite step')
        return dz

    # -- results, checks, fallback -----------------------------------------------------
    def _make_plan(self, ctx, X, U, status, message, iterations) -> Plan:
        peds = ctx['peds']
        plan = Plan(X.copy(), U.copy(), status, FALLBACK_NONE, message, iterations=iterations,
                    cost_terms=self.cost_terms(ctx, X),
                    pedestrians_considered=int(ctx['active'].any(1).sum()))
        if self.cfg.mode != 'dcbf':
            plan.social_centers = ctx['social_centers']
            plan.social_generators = ctx['social_generators']
            plan.ego_generators = self._ego_generators(ctx, X)
        if len(peds):
            d = np.linalg.norm(X[1:, None, :2] - self._dcbf_points(ctx)[:, 1:].swapaxes(0, 1),
                               axis=-1)
            plan.min_clearance = float(d.min())
        return plan

    def verify(self, plan: Plan, peds: Pedestrians, goal, ctx: dict | None = None,
               check_reach: bool = True, steps: int | None = None) -> list[str]:
        """Independent check of a plan with the exact numpy geometry: LIP consistency,
        the kinematic bounds, and (by mode) reachability and collision avoidance against
        every pedestrian, pruned or not, over the first ``steps`` steps (default all).
        Returns the problems found (empty: safe)."""
        cfg, lip, N = self.cfg, self.cfg.lip, self.cfg.horizon
        tol = cfg.constraint_tolerance
        X, U = plan.states, plan.controls
        problems = []
        if not (np.all(np.isfinite(X)) and np.all(np.isfinite(U))):
            return ['plan is not finite']
        if np.max(np.abs(cs.rollout(lip, X[0], U) - X)) > 1e-9:
            problems.append('states do not follow the LIP model')
        kin = cs.kinematic_violation(lip, X, U)
        if kin > tol:
            problems.append(f'kinematic bounds violated by {kin:.3g}')
        if ctx is None:
            ctx = self._context(X[0], np.asarray(goal, dtype=np.float64), peds, X, U)
        if cfg.mode == 'dcbf':
            pts = self._dcbf_points(ctx)
            if len(peds):
                h = cs.dcbf_h(X[None, :, :2], pts, cfg.dcbf_radius)          # (K, N+1)
                cbf = (h[:, 1:] - (1 - cfg.dcbf_gamma) * h[:, :-1])[:, :steps]
                if cbf.min() < -tol:
                    problems.append(f'DCBF condition violated by {-cbf.min():.3g}')
            return problems
        origin, step = X[:N, :2], X[1:, :2] - X[:N, :2]
        c0, g0 = self._social_step(ctx, origin, step)
        a, b = cfg.personal_space
        gens = cs.ego_shape(X[1:, 3], g0, ctx['model_error'], a, b)
        if check_reach:
            res = cs.reach_residual(c0, gens, step)
            if res.max() > tol:
                problems.append(f'next CoM outside the social zonotope by {res.max():.3g} m')
        if len(peds):
            ctx['ego_social_generators'] = g0
            ego = self._ego_generators(ctx, X)
            centers, pgens, _ = self._ped_predictions(ctx, X, derivative=False)
            for q in range(N if steps is None else min(steps, N)):
                vals, _ = cs.avoid_faces(centers[:, q], pgens[:, q], ego[q], X[q + 1, :2])
                clear = vals.max(1)
                if clear.min() < -tol:
                    k = int(np.argmin(clear))
                    problems.append(f'step {q + 1} inside pedestrian {int(peds.ids[k])}\'s '
                                    f'set by {-clear.min():.3g} m')
        return problems

    def _stop_controls(self, ego: EgoState) -> np.ndarray:
        """Steps that bring v toward 0 as fast as the bounds allow, no turning."""
        lip = self.cfg.lip
        v = ego.v if math.isfinite(ego.v) else 0.0
        U = np.zeros((self.cfg.horizon, NU))
        for q in range(len(U)):
            U[q] = clip_step(lip, np.array([foot_for_velocity(lip, v, 0.0), 0.0]), v)
            v = next_velocity(lip, v, U[q, 0])
        return U

    def stop_plan(self, ego: EgoState, status: int, message: str) -> Plan:
        """A plan of stop steps from ``ego`` (finite even for a non-finite state)."""
        x0 = ego.as_array() if ego.is_finite() else np.array(
            [np.nan_to_num(ego.x), np.nan_to_num(ego.y), 0.0, np.nan_to_num(ego.theta)])
        U = self._stop_controls(ego)
        return Plan(cs.rollout(self.cfg.lip, x0, U), U, status, FALLBACK_STOP, message)

    def _fallback_plan(self, ego: EgoState, peds: Pedestrians, goal, status: int,
                       message: str, failed: Plan | None = None) -> Plan:
        """The shifted previous plan if it is still safe, else by ``on_infeasible``: the
        least-violation plan (when its first step is safe), the evasive step, or a
        stop-in-place step."""
        prev = self.previous
        if prev is not None and ego.is_finite() and status != STATUS_INVALID_INPUT \
                and len(prev.controls) == self.cfg.horizon:
            U = feasible_controls(self.cfg.lip, np.vstack([prev.controls[1:],
                                                           prev.controls[-1:]]), ego.v)
            X = cs.rollout(self.cfg.lip, ego.as_array(), U)
            shifted = Plan(X, U, status, FALLBACK_SHIFTED_PLAN, message)
            try:
                ok = not self.verify(shifted, peds, goal, check_reach=False)
            except ValueError:
                ok = False
            if ok:
                return shifted
        if self.cfg.on_infeasible == 'least_violation' and failed is not None \
                and status == STATUS_INFEASIBLE and len(failed.controls) == self.cfg.horizon \
                and not self.verify(failed, peds, goal, check_reach=False, steps=1):
            failed.fallback = FALLBACK_LEAST_VIOLATION
            return failed
        if self.cfg.on_infeasible == 'evade' and ego.is_finite() \
                and status != STATUS_INVALID_INPUT:
            plan = self.evasive_plan(ego, peds, goal, status, message, failed)
        else:
            plan = self.stop_plan(ego, status, message)
        if failed is not None:
            plan.iterations = failed.iterations
        return plan

    def _clearance(self, X: np.ndarray, peds: Pedestrians) -> np.ndarray:
        """Clearance of plans X (C, N+1, 4) from every pedestrian's predicted set, per
        step: min over pedestrians of the collision facet value (C, N) [m], > 0 clear."""
        C, N = len(X), self.cfg.horizon
        if not len(peds):
            return np.full((C, N), np.inf)
        a, b = self.cfg.personal_space
        d = self.cfg.safety_distance
        K = len(peds)
        centers, gens = peds.centers[:, :N], peds.generators[:, :N]
        if d > 0 and np.hypot(a, b) <= d:
            # the robot's set is the octagon alone, whatever the heading: one half-space
            # form per (pedestrian, step) serves every candidate
            ego = cs.ego_shape(np.zeros(N), np.zeros((N, 2, 0)), None, a, b, d)
            G = np.concatenate([gens, np.broadcast_to(ego, (K,) + ego.shape)], -1)
            A, bb = halfspace(centers, G)                                  # (K, N, m, 2)
            vals = facet_values(A[None], bb[None], G[None], X[:, None, 1:, :2])
            return vals.max(-1).min(1)
        ego = cs.ego_shape(X[:, 1:, 3], np.zeros((C, N, 2, 0)), None, a, b, d)
        ego_k = np.broadcast_to(ego[:, None], (C, K) + ego.shape[1:])
        point = np.broadcast_to(X[:, None, 1:, :2], (C, K, N, 2))
        vals, _ = cs.avoid_faces(np.broadcast_to(centers, (C,) + centers.shape),
                                 np.broadcast_to(gens, (C,) + gens.shape), ego_k, point)
        return vals.max(-1).min(1)

    def evasive_plan(self, ego: EgoState, peds: Pedestrians, goal, status: int,
                     message: str, failed: Plan | None = None) -> Plan:
        """The fallback ``on_infeasible: evade``. Candidates inside the bounds: a grid of
        first steps (the stop step among them), each followed by stop steps or held for
        the horizon, and the solver's least-violation plan. Sent: the one that keeps the
        most clearance from the pedestrians' predicted sets, first at step 1, then over
        the horizon (capped), then progress toward the goal. A robot stopped in a crowd's
        path is walked into; this one steps out of the way when it can."""
        lip, N = self.cfg.lip, self.cfg.horizon
        x0 = ego.as_array()
        v = ego.v
        lo = clip_step(lip, np.array([-np.inf, 0.0]), v)[0]
        hi = clip_step(lip, np.array([np.inf, 0.0]), v)[0]
        firsts = [self._stop_controls(ego)[0]] + [
            clip_step(lip, np.array([lo + f * (hi - lo), t * lip.heading_change_bound]), v)
            for f in EVADE_FOOT for t in EVADE_TURN]
        plans = []
        for u in firsts:
            rest = self._stop_controls(EgoState(*cs.rollout(lip, x0, u[None])[1]))[:N - 1]
            plans.append(np.vstack([u[None], rest]))
            plans.append(np.tile(u, (N, 1)))
        if failed is not None and len(failed.controls) == N \
                and np.all(np.isfinite(failed.controls)):
            plans.append(failed.controls)
        U = np.stack([feasible_controls(lip, c, v) for c in plans])
        X = np.stack([cs.rollout(lip, x0, c) for c in U])
        clear = self._clearance(X, peds)                                       # (C, N)
        to_goal = np.linalg.norm(X[:, -1, :2] - np.asarray(goal, float), axis=1)
        score = 10.0 * np.minimum(clear[:, 0], 0.0) \
            + np.minimum(clear, EVADE_CLEARANCE_CAP).sum(1) - EVADE_GOAL_WEIGHT * to_goal
        best = int(np.argmax(score))
        note = f'{message}; evasive step, clearance {clear[best, 0]:.2f} m at step 1'
        if clear[best, 0] <= 0.0:
            note += ' (no candidate step is clear of every predicted set)'
        return Plan(X[best], U[best], status, FALLBACK_EVADE, note)

    def _finish(self, plan: Plan, t0: float, keep: bool = True) -> Plan:
        plan.solve_time = time.perf_counter() - t0
        self.previous = plan if keep else None
        return plan
