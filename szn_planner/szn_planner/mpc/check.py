"""The independent safety check of a returned plan, with the exact numpy geometry.

It re-evaluates the LIP map, the kinematic bounds and every constraint set on the plan,
with a context of its own in which no pedestrian is pruned (the solver prunes pairs it
cannot reach and leaves far-inactive rows out of its QPs), and it writes nothing into
the solver's state. Hard rows that fail are problems (the plan is not sent); soft rows'
violations are reported.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..lip import kinematic_violation, rollout
from .config import MpcConfig
from .constraint_sets import ZonotopeAvoidRows
from .context import ModelError, build_context
from .layout import ProblemLayout
from .scene import Pedestrians, Plan


@dataclass
class Verification:
    problems: list[str] = field(default_factory=list)   # hard rows that fail; empty: safe
    soft_violation: float = 0.0                         # largest soft-row violation [m]


def verify(cfg: MpcConfig, layout: ProblemLayout, constraint_sets: list, esn,
           model_error: ModelError | None, plan: Plan, peds: Pedestrians, goal,
           steps: int | None = None, check_reach: bool = True,
           G_mu: np.ndarray | None = None) -> Verification:
    """Check ``plan`` against every pedestrian; collision and reach rows only over the
    first ``steps`` steps (default all); ``check_reach`` False skips the reach rows (a
    fallback plan is not asked to follow the social path); ``G_mu``: the model-error
    generators the solve used (fixed within a solve), else derived from the plan."""
    tol, N = cfg.constraint_tolerance, cfg.horizon
    X, U = plan.states, plan.controls
    if not (np.all(np.isfinite(X)) and np.all(np.isfinite(U))) \
            or X.shape != (N + 1, 5) or U.shape != (N, 3):
        return Verification(['plan is not finite or has the wrong shape'])
    problems = []
    if np.max(np.abs(rollout(cfg.lip, X[0], U) - X)) > 1e-9:
        problems.append('states do not follow the LIP model')
    kin = kinematic_violation(cfg.lip, X, U)
    if kin > tol:
        problems.append(f'kinematic bounds violated by {kin:.3g}')
    ctx = build_context(cfg, esn, model_error, X[0], np.asarray(goal, dtype=np.float64),
                        peds, X, U, prune=False, G_mu=G_mu)
    violation = np.zeros(layout.n_s)
    for s in constraint_sets:
        s.evaluate(ctx, X, False, [], violation)
    n = N if steps is None else min(steps, N)
    if not check_reach:
        violation[:N] = 0.0
    violation[n:N] = 0.0
    violation[N + n:2 * N] = 0.0
    hard = layout.hard
    for q in range(n):
        if hard[q] and violation[q] > tol:
            problems.append(f'step {q + 1} outside the social zonotope by {violation[q]:.3g} m')
        if hard[N + q] and violation[N + q] > tol:
            problems.append(_collision_problem(cfg, constraint_sets, ctx, X, q,
                                               violation[N + q]))
    if hard[-1] and violation[-1] > tol:
        problems.append(f'the first step approaches a pedestrian within '
                        f'{cfg.safety_distance + cfg.present_margin:.2f} m by '
                        f'{violation[-1]:.3g} m too much')
    return Verification(problems, layout.soft_violation(violation))


def _collision_problem(cfg, constraint_sets, ctx, X, q: int, amount: float) -> str:
    if cfg.mode == 'dcbf':
        return f'DCBF condition violated by {amount:.3g} at step {q + 1}'
    avoid = next(s for s in constraint_sets if isinstance(s, ZonotopeAvoidRows))
    k = int(np.argmin(avoid.clearance(ctx, X)[:, q]))
    return f'step {q + 1} inside pedestrian {int(ctx.peds.ids[k])}\'s set by {amount:.3g} m'
