"""The planners' constraint sets, one class each: LIP dynamics and bounds, ESN reach,
zonotope collision avoidance, DCBF, the present and the approach rows; and
:class:`StepProblem`, the sets of one planner mode and the layout of z they give.

Each set (but the dynamics, equalities without slack) owns its rows and the
:class:`~.layout.SlackGroup` they are elastic by (``slack_group``: how many slacks,
which are hard, their price, from the config), or prices its rows by another set's
group (``slack_group`` None). It evaluates its rows exactly at a plan X and writes
their violation into its group's range of the violation vector (n_s,); with
``jacobian`` it also appends its linearised QP rows ``(A, lower, upper)`` over the step
dz. A group-owning set also words a violated slack: ``label`` for the SQP's message,
``problem`` for the independent check. The SQP (:mod:`.sqp`) linearises the sets, and
the check (:mod:`.check`) evaluates the same functions on the returned plan with every
pedestrian kept and asks each set's group which hard slacks fail, so the solver and the
check share one definition.
"""
from __future__ import annotations

import math

import numpy as np

from ..geometry.zonotope import facet_values
from ..lip import FirstStepWindow, next_velocity_range, NX
from ..networks import szn
from ..networks.backends import NUMPY
from . import shapes
from .config import MpcConfig
from .braking import BrakingRows
from .context import SolveContext
from .layout import ProblemLayout, SlackGroup

FD_STEP = 1e-6                      # forward-difference step [m, rad]
Block = tuple[np.ndarray, np.ndarray, np.ndarray]    # (rows over z, lower, upper)


class DynamicsRows:
    """x_{q+1} = Phi(x_q, u_q) linearised at the rollout (equalities, no slack), and the
    bounds that are linear in (v, u): sagittal and lateral step length, the speed
    changes per step, the side step's bound falling with the speed (|vl| + slope |v|
    <= its value at the top speed, four rows; none for a box) and the heading change's
    change per step (the first step's against the latched command's, when known). Box
    bounds on single variables are the QP's variable bounds."""

    def __init__(self, cfg: MpcConfig, layout: ProblemLayout) -> None:
        self.cfg, self.lo = cfg, layout

    def rows(self, X: np.ndarray, U: np.ndarray,
             window: FirstStepWindow | None = None) -> Block:
        """The rows at the plan (X, U); ``window``: where the first step's velocities may
        end after the latched command (the low level's guard)."""
        lip, N, L = self.cfg.lip, self.cfg.horizon, self.lo
        wT = lip.omega * lip.step_duration
        ch, sh = math.cosh(wT), math.sinh(wT)
        a_v, b_u = sh / lip.omega, 1.0 - ch
        per = NX + 9
        A = np.zeros((per * N, L.n_z))
        lo, hi = np.full(per * N, -np.inf), np.full(per * N, np.inf)
        db = lip.lateral_peak_bounds[1]
        slope = lip.lateral_slope
        reach = (lip.lateral_velocity_bound + slope * lip.robot_envelope.top_speed
                 if slope > 0.0 else np.inf)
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
            lo[r:r + NX] = hi[r:r + NX] = 0.0       # the rollout satisfies the dynamics
            # step lengths, linear in (v_q, u): sagittal, then lateral
            for row, (j_v, j_u, d, bounds) in enumerate(
                    ((2, 0, dx, lip.dx_bounds), (4, 2, dy, (-db, db)))):
                if q > 0:
                    A[r + NX + row, L.ix(q, j_v)] = a_v
                A[r + NX + row, L.iu(q, j_u)] = b_u
                lo[r + NX + row], hi[r + NX + row] = bounds[0] - d, bounds[1] - d
            # speed changes |v_{q+1} - v_q|, |vl_{q+1} - vl_q| (inf: rows that never bind);
            # the first step's also inside the window of the latched command
            for row, (j, bound) in enumerate(((2, lip.velocity_change_bound),
                                              (4, lip.lateral_velocity_change_bound))):
                k = r + NX + 2 + row
                A[k, L.ix(q + 1, j)] = 1.0
                if q > 0:
                    A[k, L.ix(q, j)] = -1.0
                    dv = X[q + 1, j] - X[q, j]
                    lo[k], hi[k] = -bound - dv, bound - dv
                else:
                    axis = None if window is None else \
                        (window.sagittal if j == 2 else window.lateral)
                    # the first step starts at a known velocity: its lateral change
                    # toward rest may be the faster stop (later steps keep the
                    # symmetric bound, a subset: the stop's window is not linear in vl_q)
                    v_lo, v_hi = next_velocity_range(
                        X[0, j], (-np.inf, np.inf), bound, axis,
                        stop=lip.lateral_stop_bound if j == 4 else None)
                    lo[k], hi[k] = v_lo - X[1, j], v_hi - X[1, j]
            # the side step's speed-dependent bound at touchdown q + 1 (inf: a box)
            for row, (s_l, s_v) in enumerate(((1, 1), (1, -1), (-1, 1), (-1, -1))):
                k = r + NX + 4 + row
                A[k, L.ix(q + 1, 4)] = s_l
                A[k, L.ix(q + 1, 2)] = s_v * slope
                hi[k] = reach - (s_l * X[q + 1, 4] + s_v * slope * X[q + 1, 2])
            # |u_dtheta_q - u_dtheta_{q-1}| (inf: a row that never binds)
            if lip.turns_bounded:
                k, d = r + NX + 8, lip.turn_change_bound
                A[k, L.iu(q, 1)] = 1.0
                if q > 0:
                    A[k, L.iu(q - 1, 1)] = -1.0
                    last = U[q - 1, 1]
                else:
                    last = None if window is None else window.heading
                if last is not None:
                    lo[k], hi[k] = last - d - U[q, 1], last + d - U[q, 1]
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

    def __init__(self, cfg: MpcConfig, esn) -> None:
        self.cfg, self.esn = cfg, esn
        # one slack per step; hard unless soft_reach
        self.slack_group = SlackGroup.priced(cfg, [not cfg.soft_reach] * cfg.horizon)

    def label(self, q: int) -> str:
        return f'reach at step {q + 1}'

    def problem(self, ctx: SolveContext, X, q: int, amount: float) -> str:
        return f'step {q + 1} outside the social zonotope by {amount:.3g} m'

    def social_step(self, ctx: SolveContext, origins, steps):
        """ESN's first zonotope for a batch of (origin, step): (B, 2), (B, 2, 4)."""
        c0, g0, _ = shapes.esn_first_zonotope(self.esn, origins, steps, ctx.goal, ctx.nbr)
        return c0, g0

    def evaluate(self, ctx: SolveContext, L: ProblemLayout, X, jacobian: bool,
                 blocks: list[Block], violation: np.ndarray) -> None:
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
        own = violation[L.slacks(self.slack_group)]
        own[:] = np.maximum(own, np.maximum(res[:, 0].max(-1), 0.0))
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
            A[q, :, L.slack(self.slack_group, q)] = -1.0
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
    present), for the first ``collision_steps`` steps. The max over facets is
    non-smooth: each evaluation keeps the facet that is largest at the iterate (a
    half-plane that separates the robot from the set)."""

    def __init__(self, cfg: MpcConfig, ppn=None, reach: ReachRows | None = None) -> None:
        self.cfg, self.ppn, self.reach = cfg, ppn, reach
        self.slack_group = collision_slacks(cfg)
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

    def label(self, q: int) -> str:
        return f'collision at step {q + 1}'

    def problem(self, ctx: SolveContext, X, q: int, amount: float) -> str:
        """Names the pedestrian whose set step q + 1 comes deepest into."""
        k = int(np.argmin(self.clearance(ctx, X)[:, q]))
        return f'step {q + 1} inside pedestrian {int(ctx.peds.ids[k])}\'s set by {amount:.3g} m'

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

    def evaluate(self, ctx: SolveContext, L: ProblemLayout, X, jacobian: bool,
                 blocks: list[Block], violation: np.ndarray) -> None:
        N = self.cfg.horizon
        with_rows = np.arange(N) < self.cfg.collision_steps       # steps that have rows
        if not ctx.active[:, with_rows].any():
            return
        centers, gens, variants = self.predictions(ctx, X, jacobian)
        A_all, b_all, G_all = self._summed_sets(ctx, X, centers, gens)
        ego = self.ego_generators(ctx, X) if variants is not None else None
        worst = np.zeros(N)
        for w0, w1, shift in self.points():
            # (pedestrian, step) pairs that matter, and the set each is checked against
            k_idx, q_idx = np.nonzero(ctx.active[:, np.maximum(np.arange(N) + shift, 0)]
                                      & with_rows)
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
            A[rng, L.slack(self.slack_group, 0) + q_idx] = -1.0
            near = g < self.cfg.row_activity_margin + 2 * self.cfg.max_step_length
            blocks.append((A[near], np.full(int(near.sum()), -np.inf), g[near]))
        own = violation[L.slacks(self.slack_group)]
        own[:] = np.maximum(own, np.maximum(worst, 0.0))


class DcbfRows:
    """h(p_{q+1}, p_{k,q+1}) >= (1 - gamma) h(p_q, p_{k,q}) for every pedestrian (the
    DCBF-MPC baseline, paper Sec. IX-C), with p_{k,0} its position now and then PPN's
    centers."""

    def __init__(self, cfg: MpcConfig) -> None:
        self.cfg = cfg
        self.slack_group = collision_slacks(cfg)

    def ego_generators(self, ctx: SolveContext, X) -> None:
        """None: the barrier keeps a distance between points, the robot has no set."""
        return None

    def label(self, q: int) -> str:
        return f'collision at step {q + 1}'

    def problem(self, ctx: SolveContext, X, q: int, amount: float) -> str:
        return f'DCBF condition violated by {amount:.3g} at step {q + 1}'

    def points(self, ctx: SolveContext) -> np.ndarray:
        """Pedestrian points p_{k,q}, q = 0..N (K, N+1, 2)."""
        peds, N = ctx.peds, self.cfg.horizon
        return np.concatenate([peds.positions[:, None], peds.centers[:, :N]], 1)

    def evaluate(self, ctx: SolveContext, L: ProblemLayout, X, jacobian: bool,
                 blocks: list[Block], violation: np.ndarray) -> None:
        cfg, N = self.cfg, self.cfg.horizon
        own = violation[L.slacks(self.slack_group)]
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
            own[q] = max(own[q], -float(val.min()))
            if not jacobian:
                continue
            A = np.zeros((K, L.n_z))
            A[:, L.ix(q + 1, 0)] = -d_next[:, 0] / (r * n_next)
            A[:, L.ix(q + 1, 1)] = -d_next[:, 1] / (r * n_next)
            if q > 0:
                A[:, L.ix(q, 0)] = keep * d_now[:, 0] / (r * n_now)
                A[:, L.ix(q, 1)] = keep * d_now[:, 1] / (r * n_now)
            A[:, L.slack(self.slack_group, q)] = -1.0
            blocks.append((A, np.full(K, -np.inf), val))


class PresentRows:
    """The first step may not walk toward a pedestrian who is near the robot now: its
    CoM may approach each pedestrian within safety_distance + present_margin of x_0 at
    most present_approach_speed (on average over the step), whatever the predicted sets
    say (a set that moves on can clear a plan that walks into a person standing there).
    When the bounds do not let the robot brake or step aside that much in one step the
    rows ask for the least approach the bounds allow (``SolveContext.present_allowance``).
    One hard slack for the whole plan."""

    def __init__(self, cfg: MpcConfig) -> None:
        self.cfg = cfg
        self.slack_group = SlackGroup.priced(cfg, [True], per_step=False)

    def label(self, i: int) -> str:
        return 'approaching a pedestrian near the robot now'

    def problem(self, ctx: SolveContext, X, i: int, amount: float) -> str:
        cfg = self.cfg
        return (f'the first step approaches a pedestrian within '
                f'{cfg.safety_distance + cfg.present_margin:.2f} m by {amount:.3g} m too much')

    def approach(self, ctx: SolveContext, X) -> np.ndarray:
        """How far the first step moves toward each near pedestrian, minus the allowance
        (P,) [m]; <= 0 holds."""
        return ctx.present @ (X[1, :2] - ctx.x0[:2]) - ctx.present_allowance

    def evaluate(self, ctx: SolveContext, L: ProblemLayout, X, jacobian: bool,
                 blocks: list[Block], violation: np.ndarray) -> None:
        if not len(ctx.present):
            return
        own = violation[L.slacks(self.slack_group)]
        val = self.approach(ctx, X)
        own[0] = max(own[0], float(np.max(val)), 0.0)
        if jacobian:
            A = np.zeros((len(val), L.n_z))
            A[:, L.ix(1, 0)], A[:, L.ix(1, 1)] = ctx.present[:, 0], ctx.present[:, 1]
            A[:, L.slack(self.slack_group, 0)] = -1.0
            blocks.append((A, np.full(len(val), -np.inf), -val))


class ApproachRows:
    """The later steps' counterpart of :class:`PresentRows`: during the step from x_q to
    x_{q+1} (q >= 1) the CoM may approach at most at present_approach_speed each
    pedestrian predicted within safety_distance + present_margin of x_q when that step
    starts (:func:`szn_planner.networks.szn.touchdown_centers`). Rows of that step's
    collision group (the ``collision`` set's slacks: soft unless ``hard_steps`` reaches
    the step), which make the robot slow down in time for a person walking at it."""

    slack_group = None

    def __init__(self, cfg: MpcConfig, collision) -> None:
        self.cfg = cfg
        self.group = collision.slack_group

    def evaluate(self, ctx: SolveContext, L: ProblemLayout, X, jacobian: bool,
                 blocks: list[Block], violation: np.ndarray) -> None:
        N, cfg = self.cfg.horizon, self.cfg
        if N < 2 or not len(ctx.peds):
            return
        shared = violation[L.slacks(self.group)]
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
            shared[q] = max(shared[q], float(np.max(val)), 0.0)
            if jacobian:
                A = np.zeros((len(val), L.n_z))
                for j in range(2):
                    A[:, L.ix(q + 1, j)] = u[:, j]
                    A[:, L.ix(q, j)] = -u[:, j]
                A[:, L.slack(self.group, q)] = -1.0
                blocks.append((A, np.full(len(val), -np.inf), -val))


class ReservedSlacks:
    """DCBF-MPC's stand-in for the reach group: N slacks priced like the reach slacks and
    in no row (each QP holds them at 0), so that the DCBF planner has the SZN planners'
    slack layout although it has no reach rows. They are not free to drop: without them
    DAQP's iterates move in the last digits (38 of 2,375 QPs of a 12-trial DCBF
    benchmark, the QP step by up to 1e-9), and with them the baseline's plans."""

    def __init__(self, cfg: MpcConfig) -> None:
        self.slack_group = SlackGroup.priced(cfg, [not cfg.soft_reach] * cfg.horizon)

    def label(self, q: int) -> str:
        return f'unused slack {q + 1}'

    def problem(self, ctx: SolveContext, X, q: int, amount: float) -> str:
        return f'unused slack {q + 1} is {amount:.3g}'

    def evaluate(self, ctx: SolveContext, L: ProblemLayout, X, jacobian: bool,
                 blocks: list[Block], violation: np.ndarray) -> None:
        return None


def collision_slacks(cfg: MpcConfig) -> SlackGroup:
    """The collision group: one slack per step, hard for the first ``hard_steps``."""
    return SlackGroup.priced(cfg, np.arange(cfg.horizon) < cfg.hard_steps)


class StepProblem:
    """The constraint sets of one planner mode, in the order the SQP evaluates them and
    stacks their QP rows, and the layout of z their slack groups give. This is where
    the mode picks the collision rows: SZN-MPC (decoupled, coupled) has ESN's reach rows
    and the zonotope avoidance rows, DCBF-MPC the barrier rows; every mode has the
    present and the approach rows and the braking branch (:mod:`.braking`)."""

    def __init__(self, cfg: MpcConfig, esn=None, ppn=None) -> None:
        self.collision: ZonotopeAvoidRows | DcbfRows
        if cfg.mode == 'dcbf':
            self.reach: ReachRows | None = None
            self.collision = DcbfRows(cfg)
            sets: list = [ReservedSlacks(cfg), self.collision]
        else:
            self.reach = ReachRows(cfg, esn)
            self.collision = ZonotopeAvoidRows(cfg, ppn, self.reach)
            sets = [self.reach, self.collision]
        self.braking = BrakingRows(cfg)
        self.sets = sets + [PresentRows(cfg), ApproachRows(cfg, self.collision), self.braking]
        self.layout = ProblemLayout(cfg, self.sets)
