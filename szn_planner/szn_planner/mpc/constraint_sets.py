"""The planners' constraint sets, one class each: LIP dynamics and bounds, ESN reach,
zonotope collision avoidance, DCBF, and the present.

Each set evaluates its rows exactly at a plan (X, U) and returns their violation per
slack group (``ProblemLayout``); with ``jacobian`` it also returns its linearised QP rows
``(A, lower, upper)`` over the step dz. The SQP (:mod:`.sqp`) linearises them, and the
independent check (:mod:`.check`) evaluates the same functions on the returned plan
with every pedestrian kept, so the solver and the check share one definition.
"""
from __future__ import annotations

import math

import numpy as np

from ..geometry.zonotope import facet_values
from ..lip import NX
from ..networks import szn
from ..networks.backends import NUMPY
from . import shapes
from .config import MpcConfig
from .context import SolveContext
from .layout import ProblemLayout

FD_STEP = 1e-6                      # forward-difference step [m, rad]
Block = tuple[np.ndarray, np.ndarray, np.ndarray]    # (rows over z, lower, upper)


class DynamicsRows:
    """x_{q+1} = Phi(x_q, u_q) linearised at the rollout (equalities, no slack), and the
    bounds that are linear in (v, u): sagittal and lateral step length, and the speed
    changes per step. Box bounds on single variables are the QP's variable bounds."""

    def __init__(self, cfg: MpcConfig, layout: ProblemLayout) -> None:
        self.cfg, self.lo = cfg, layout

    def rows(self, X: np.ndarray, U: np.ndarray) -> Block:
        lip, N, L = self.cfg.lip, self.cfg.horizon, self.lo
        wT = lip.omega * lip.step_duration
        ch, sh = math.cosh(wT), math.sinh(wT)
        a_v, b_u = sh / lip.omega, 1.0 - ch
        per = NX + 4
        A = np.zeros((per * N, L.n_z))
        lo, hi = np.zeros(per * N), np.zeros(per * N)
        db = lip.lateral_step_bound if lip.lateral else 0.0
        for q in range(N):
            _, _, v, th, vl = X[q]
            dx = a_v * v + b_u * U[q, 0]
            dy = a_v * vl + b_u * U[q, 2]
            c, s = math.cos(th), math.sin(th)
            # d Phi / d (x, y, v, theta, vl) and d Phi / d (u_f, u_dtheta, u_l)
            jx = np.array([[1, 0, a_v * c, -dx * s - dy * c, -a_v * s],
                           [0, 1, a_v * s, dx * c - dy * s, a_v * c],
                           [0, 0, ch, 0, 0], [0, 0, 0, 1, 0], [0, 0, 0, 0, ch]])
            ju = np.array([[b_u * c, 0, -b_u * s], [b_u * s, 0, b_u * c],
                           [-lip.omega * sh, 0, 0], [0, 1, 0], [0, 0, -lip.omega * sh]])
            r = per * q
            A[r:r + NX, L.ix(q + 1, 0):L.ix(q + 1, 0) + NX] = np.eye(NX)
            if q > 0:
                A[r:r + NX, L.ix(q, 0):L.ix(q, 0) + NX] = -jx
            A[r:r + NX, L.iu(q, 0):L.iu(q, 0) + 3] = -ju
            # step lengths, linear in (v_q, u): sagittal, then lateral
            for row, (j_v, j_u, d, bounds) in enumerate(
                    ((2, 0, dx, lip.dx_bounds), (4, 2, dy, (-db, db)))):
                if q > 0:
                    A[r + NX + row, L.ix(q, j_v)] = a_v
                A[r + NX + row, L.iu(q, j_u)] = b_u
                lo[r + NX + row], hi[r + NX + row] = bounds[0] - d, bounds[1] - d
            # speed changes |v_{q+1} - v_q|, |vl_{q+1} - vl_q| (inf: rows that never bind)
            for row, (j, bound) in enumerate(((2, lip.velocity_change_bound),
                                              (4, lip.lateral_velocity_change_bound))):
                k = r + NX + 2 + row
                A[k, L.ix(q + 1, j)] = 1.0
                if q > 0:
                    A[k, L.ix(q, j)] = -1.0
                dv = X[q + 1, j] - X[q, j]
                lo[k], hi[k] = -bound - dv, bound - dv
        keep = np.isfinite(lo) | np.isfinite(hi)
        if not lip.lateral:
            # vl is held at 0 by its box and the dynamics: lateral step and speed-change
            # rows would repeat them, and DAQP fails on the dependent equalities
            row = np.arange(per * N) % per
            keep &= (row != NX + 1) & (row != NX + 3)
        return A[keep], lo[keep], hi[keep]


class ReachRows:
    """p_{q+1} - p_q inside Z(ESN center, [G_ESN, G_PS(theta_{q+1}), G_mu]) (paper
    constraint reach)."""

    def __init__(self, cfg: MpcConfig, layout: ProblemLayout, esn) -> None:
        self.cfg, self.lo, self.esn = cfg, layout, esn

    def social_step(self, ctx: SolveContext, origins, steps):
        """ESN's first zonotope for a batch of (origin, step): (B, 2), (B, 2, 4)."""
        c0, g0, _ = shapes.esn_first_zonotope(self.esn, origins, steps, ctx.goal, ctx.nbr)
        return c0, g0

    def evaluate(self, ctx: SolveContext, X, jacobian: bool, blocks: list[Block],
                 violation: np.ndarray) -> None:
        cfg, N, h, L = self.cfg, self.cfg.horizon, FD_STEP, self.lo
        a, b = cfg.personal_space
        n_esn = 5 if jacobian else 1
        # ESN variants: base, then p_q.x, p_q.y, p_{q+1}.x, p_{q+1}.y moved by h; theta_{q+1}
        # only turns G_PS, so its variant reuses the base network output
        pert = np.zeros((n_esn, 4))
        pert[1:, :] = h * np.eye(4)[:n_esn - 1]
        origin = X[:N, None, :2] + pert[None, :, 0:2]                 # (N, V, 2)
        target = X[1:, None, :2] + pert[None, :, 2:4]
        step = (target - origin).reshape(-1, 2)
        c0, g0 = self.social_step(ctx, origin.reshape(-1, 2), step)
        c0, g0, step = c0.reshape(N, n_esn, 2), g0.reshape(N, n_esn, 2, -1), \
            step.reshape(N, n_esn, 2)
        theta = np.repeat(X[1:, None, 3], n_esn, axis=1)
        if jacobian:
            c0 = np.concatenate([c0, c0[:, :1]], 1)
            g0 = np.concatenate([g0, g0[:, :1]], 1)
            step = np.concatenate([step, step[:, :1]], 1)
            theta = np.concatenate([theta, theta[:, :1] + h], 1)
        n_var = c0.shape[1]
        mu = ctx.model_error
        mu = None if mu is None else np.repeat(mu, n_var, axis=0)
        gens = shapes.ego_shape(theta.reshape(-1), g0.reshape(N * n_var, 2, -1), mu, a, b)
        res = shapes.reach_residual(c0.reshape(-1, 2), gens, step.reshape(-1, 2))
        res = res.reshape(N, n_var, -1)
        violation[:N] = np.maximum(violation[:N], np.maximum(res[:, 0].max(-1), 0.0))
        if not jacobian:
            return
        n_r = res.shape[-1]
        A = np.zeros((N, n_r, L.n_z))
        jac = (res[:, 1:] - res[:, :1]) / h                        # (N, 5, n_r)
        for q in range(N):
            if q > 0:
                A[q, :, L.ix(q, 0)] = jac[q, 0]
                A[q, :, L.ix(q, 1)] = jac[q, 1]
            A[q, :, L.ix(q + 1, 0)] = jac[q, 2]
            A[q, :, L.ix(q + 1, 1)] = jac[q, 3]
            A[q, :, L.ix(q + 1, 3)] = jac[q, 4]
            A[q, :, L.reach_slack(q)] = -1.0
        A, base = A.reshape(N * n_r, L.n_z), res[:, 0].reshape(-1)
        near = base > -cfg.row_activity_margin   # far-inactive rows left out
        blocks.append((A[near], np.full(int(near.sum()), -np.inf), -base[near]))


class ZonotopeAvoidRows:
    """The robot CoM outside every pedestrian's Minkowski-summed zonotope (paper
    constraint avoid, Prop. 1). Set j holds the pedestrian's positions at both ends of
    the step the robot starts at x_{j+1} (:class:`~.scene.Pedestrians`), so it holds its
    whole straight walk over that step: x_{q+1} is checked against set q and, with
    ``check_midpoints``, the CoM half way through step q against set q - 1, the
    pedestrian over the same step (set 0 for the first step, whose start is the
    present). The max over facets is non-smooth: each evaluation keeps the facet that is
    largest at the iterate (a half-plane that separates the robot from the set)."""

    def __init__(self, cfg: MpcConfig, layout: ProblemLayout, ppn=None,
                 reach: ReachRows | None = None) -> None:
        self.cfg, self.lo, self.ppn, self.reach = cfg, layout, ppn, reach
        a, b = cfg.personal_space
        # the summed sets stay the same over a solve when neither the pedestrians' sets
        # (PPN inside the NLP) nor the robot's (a heading-dependent box, ESN generators)
        # depend on the iterate: their half-space forms are then computed once per solve
        self.fixed_sets = cfg.mode != 'coupled' and not cfg.avoid_with_social_generators \
            and cfg.safety_distance > 0 and math.hypot(a, b) <= cfg.safety_distance
        self._cache: tuple | None = None      # (context, (A, b, G) of every set)

    def points(self) -> list[tuple[float, float, int]]:
        """The checked points of step q: weights on (x_q, x_{q+1}) and the shift from q
        to the index of the set they are checked against."""
        return [(0.0, 1.0, 0)] + ([(0.5, 0.5, -1)] if self.cfg.check_midpoints else [])

    def predictions(self, ctx: SolveContext, X, derivative: bool):
        """Pedestrian zonotopes (K, N, ...) at this iterate, and their variants for the
        derivative with respect to p_1 when PPN is inside the NLP (coupled)."""
        peds, N = ctx.peds, self.cfg.horizon
        if self.cfg.mode != 'coupled' or not len(peds):
            return peds.centers[:, :N], peds.generators[:, :N], None
        x0 = ctx.x0
        step = X[1, :2] - x0[:2]
        variants = [step, step + [FD_STEP, 0.0], step + [0.0, FD_STEP]][:3 if derivative else 1]
        K, V = len(peds), len(variants)
        past = np.tile(ctx.ppn_past, (V, 1))
        nxt = np.repeat(np.array(variants), K, axis=0)
        _, out = szn.ppn_mean(self.ppn, NUMPY, past, nxt)
        centers, gens = szn.decode_numpy(out)
        centers = centers.reshape(V, K, szn.N_ZONO, 2)[..., :N, :] + x0[:2]
        gens = gens.reshape(V, K, szn.N_ZONO, 2, szn.N_GEN)[..., :N, :, :]
        extra = peds.generators[:, :N, :, szn.N_GEN:]      # online-calibration terms
        if extra.shape[-1]:
            gens = np.concatenate([gens, np.broadcast_to(extra, (V,) + extra.shape)], -1)
        return centers[0], gens[0], ((centers, gens) if derivative else None)

    def ego_generators(self, ctx: SolveContext, X) -> np.ndarray:
        """The robot's collision set [G_ESN, S, G_mu] of each step (N, 2, n)
        (:func:`.shapes.ego_shape` with the safety distance)."""
        cfg, N = self.cfg, self.cfg.horizon
        a, b = cfg.personal_space
        if cfg.avoid_with_social_generators and self.reach is not None:
            _, social = self.reach.social_step(ctx, X[:N, :2], X[1:, :2] - X[:N, :2])
        else:
            social = np.zeros((N, 2, 0))
        return shapes.ego_shape(X[1:, 3], social, ctx.model_error, a, b, cfg.safety_distance)

    def _summed_sets(self, ctx: SolveContext, X, centers, gens):
        """(A, b, G) of every (pedestrian, set) Minkowski sum, (K, N, ...)."""
        if self.fixed_sets and self._cache is not None and self._cache[0] is ctx:
            return self._cache[1]
        ego = self.ego_generators(ctx, X)
        ego = np.broadcast_to(ego[None], (len(centers),) + ego.shape)
        sets = shapes.avoid_halfspace(centers, gens, ego)
        self._cache = (ctx, sets) if self.fixed_sets else None
        return sets

    def clearance(self, ctx: SolveContext, X) -> np.ndarray:
        """Clearance (K, N) of each step's checked points from each pedestrian's set: the
        largest facet value, > 0 outside [m]."""
        N = self.cfg.horizon
        centers, gens, _ = self.predictions(ctx, X, False)
        A, b, G = self._summed_sets(ctx, X, centers, gens)
        out = np.full((len(centers), N), np.inf)
        q = np.arange(N)
        for w0, w1, shift in self.points():
            j = np.maximum(q + shift, 0)
            p = np.broadcast_to(w0 * X[:N, :2] + w1 * X[1:, :2], out.shape + (2,))
            out = np.minimum(out, facet_values(A[:, j], b[:, j], G[:, j], p).max(-1))
        return out

    def evaluate(self, ctx: SolveContext, X, jacobian: bool, blocks: list[Block],
                 violation: np.ndarray) -> None:
        N, L = self.cfg.horizon, self.lo
        if not ctx.active.any():
            return
        centers, gens, variants = self.predictions(ctx, X, jacobian)
        A_all, b_all, G_all = self._summed_sets(ctx, X, centers, gens)
        ego = self.ego_generators(ctx, X) if variants is not None else None
        worst = np.zeros(N)
        for w0, w1, shift in self.points():
            # (pedestrian, step) pairs that matter, and the set each is checked against
            k_idx, q_idx = np.nonzero(ctx.active[:, np.maximum(np.arange(N) + shift, 0)])
            j_idx = np.maximum(q_idx + shift, 0)
            if not len(k_idx):
                continue
            rng = np.arange(len(k_idx))
            p = w0 * X[q_idx, :2] + w1 * X[q_idx + 1, :2]
            A_face = A_all[k_idx, j_idx]
            vals = facet_values(A_face, b_all[k_idx, j_idx], G_all[k_idx, j_idx], p)
            face = np.argmax(vals, axis=1)
            g = vals[rng, face]
            np.maximum.at(worst, q_idx, -g)
            if not jacobian:
                continue
            A = np.zeros((len(k_idx), L.n_z))
            for j in range(2):
                A[rng, L.ix(1, j) + NX * q_idx] = -w1 * A_face[rng, face, j]   # x_{q+1}
                later = q_idx > 0                                             # x_q
                A[rng[later], L.ix(1, j) + NX * (q_idx[later] - 1)] = \
                    -w0 * A_face[rng[later], face[later], j]
            if variants is not None:   # PPN's dependence on the first step (coupled)
                vc, vg = variants
                for j in range(2):
                    vj, _ = shapes.avoid_faces(vc[j + 1][k_idx, j_idx],
                                               vg[j + 1][k_idx, j_idx], ego[j_idx], p)
                    A[:, L.ix(1, j)] -= (vj[rng, face] - g) / FD_STEP
            A[rng, L.avoid_slack(0) + q_idx] = -1.0
            near = g < self.cfg.row_activity_margin + 2 * self.cfg.max_step_length
            blocks.append((A[near], np.full(int(near.sum()), -np.inf), g[near]))
        sl = slice(N, 2 * N)
        violation[sl] = np.maximum(violation[sl], np.maximum(worst, 0.0))


class DcbfRows:
    """h(p_{q+1}, p_{k,q+1}) >= (1 - gamma) h(p_q, p_{k,q}) for every pedestrian (the
    DCBF-MPC baseline, paper Sec. IX-C), with p_{k,0} its position now and then PPN's
    centers."""

    def __init__(self, cfg: MpcConfig, layout: ProblemLayout) -> None:
        self.cfg, self.lo = cfg, layout

    def points(self, ctx: SolveContext) -> np.ndarray:
        """Pedestrian points p_{k,q}, q = 0..N (K, N+1, 2)."""
        peds, N = ctx.peds, self.cfg.horizon
        return np.concatenate([peds.positions[:, None], peds.centers[:, :N]], 1)

    def evaluate(self, ctx: SolveContext, X, jacobian: bool, blocks: list[Block],
                 violation: np.ndarray) -> None:
        cfg, N, L = self.cfg, self.cfg.horizon, self.lo
        K = len(ctx.peds)
        if not K:
            return
        pts = self.points(ctx)
        r, keep = cfg.dcbf_radius, 1.0 - cfg.dcbf_gamma
        for q in range(N):
            d_now, d_next = X[q, :2] - pts[:, q], X[q + 1, :2] - pts[:, q + 1]
            n_now = np.maximum(np.linalg.norm(d_now, axis=1), 1e-9)
            n_next = np.maximum(np.linalg.norm(d_next, axis=1), 1e-9)
            val = (n_next / r - 1.0) - keep * (n_now / r - 1.0)
            violation[N + q] = max(violation[N + q], -float(val.min()))
            if not jacobian:
                continue
            A = np.zeros((K, L.n_z))
            A[:, L.ix(q + 1, 0)] = -d_next[:, 0] / (r * n_next)
            A[:, L.ix(q + 1, 1)] = -d_next[:, 1] / (r * n_next)
            if q > 0:
                A[:, L.ix(q, 0)] = keep * d_now[:, 0] / (r * n_now)
                A[:, L.ix(q, 1)] = keep * d_now[:, 1] / (r * n_now)
            A[:, L.avoid_slack(q)] = -1.0
            blocks.append((A, np.full(K, -np.inf), val))


class ApproachRows:
    """The robot may not walk toward a pedestrian who is near it: during step q its CoM
    may approach each pedestrian within safety_distance + present_margin of it at most
    present_approach_speed (on average over the step). Step 1 takes the pedestrians'
    present positions, whatever their predicted sets say (a set that moves on can clear
    a plan that walks into a person standing there): hard rows, and when the bounds do
    not let the robot brake or step aside that much in one step they ask for the least
    approach the bounds allow (``SolveContext.present_allowance``). Later steps take
    where the pedestrians are predicted to be when the step starts
    (:func:`szn_planner.networks.szn.touchdown_centers`): soft rows of that step's
    collision group, which make the robot slow down in time for a person walking at it."""

    def __init__(self, cfg: MpcConfig, layout: ProblemLayout) -> None:
        self.cfg, self.lo = cfg, layout

    def approach(self, ctx: SolveContext, X) -> np.ndarray:
        """How far the first step moves toward each near pedestrian, minus the allowance
        (P,) [m]; <= 0 holds."""
        return ctx.present @ (X[1, :2] - ctx.x0[:2]) - ctx.present_allowance

    def evaluate(self, ctx: SolveContext, X, jacobian: bool, blocks: list[Block],
                 violation: np.ndarray) -> None:
        L, N, cfg = self.lo, self.cfg.horizon, self.cfg
        if len(ctx.present):
            val = self.approach(ctx, X)
            violation[-1] = max(violation[-1], float(np.max(val)), 0.0)
            if jacobian:
                A = np.zeros((len(val), L.n_z))
                A[:, L.ix(1, 0)], A[:, L.ix(1, 1)] = ctx.present[:, 0], ctx.present[:, 1]
                A[:, L.present_slack] = -1.0
                blocks.append((A, np.full(len(val), -np.inf), -val))
        if N < 2 or not len(ctx.peds):
            return
        limit = cfg.present_approach_speed * cfg.lip.step_duration
        reach = cfg.safety_distance + cfg.present_margin
        starts = szn.touchdown_centers(ctx.peds.centers)          # at x_1 .. x_7 [m]
        for q in range(1, N):
            rel = starts[:, q - 1] - X[q, :2]
            dist = np.linalg.norm(rel, axis=1)
            near = dist < reach
            if not near.any():
                continue
            u = rel[near] / np.maximum(dist[near], 1e-9)[:, None]
            val = u @ (X[q + 1, :2] - X[q, :2]) - limit
            violation[N + q] = max(violation[N + q], float(np.max(val)), 0.0)
            if jacobian:
                A = np.zeros((len(val), L.n_z))
                for j in range(2):
                    A[:, L.ix(q + 1, j)] = u[:, j]
                    A[:, L.ix(q, j)] = -u[:, j]
                A[:, L.avoid_slack(q)] = -1.0
                blocks.append((A, np.full(len(val), -np.inf), -val))
