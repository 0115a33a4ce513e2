"""The independent safety check of a returned plan, with the exact numpy geometry.

It re-evaluates the LIP map, the kinematic bounds and every constraint set on the plan
(the braking branch's too, :mod:`.braking`), with a context of its own in which no
pedestrian is pruned (the solver prunes pairs it cannot reach and leaves far-inactive
rows out of its QPs), and it writes nothing into the solver's state. It asks each set's
slack group which of its slacks are hard and counts them over the checked steps: hard
slacks that fail are problems (the plan is not sent), in the words of the set that owns
them; soft slacks' violations are reported.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..lip import FirstStepWindow, kinematic_violation, rollout
from .config import MpcConfig
from .constraint_sets import StepProblem
from .context import ModelError, build_context
from .scene import Pedestrians, Plan


@dataclass
class Verification:
    problems: list[str] = field(default_factory=list)   # hard rows that fail; empty: safe
    soft_violation: float = 0.0                         # largest soft-row violation [m]


def verify(cfg: MpcConfig, problem: StepProblem, esn, model_error: ModelError | None,
           plan: Plan, peds: Pedestrians, goal, steps: int | None = None,
           check_reach: bool = True, G_mu: np.ndarray | None = None,
           window: FirstStepWindow | None = None) -> Verification:
    """Check ``plan`` against every pedestrian; the per-step slack groups (collision and
    reach rows) only over the first ``steps`` steps (default all); ``check_reach`` False
    skips the reach rows (a fallback plan is not asked to follow the social path);
    ``G_mu``: the model-error generators the solve used (fixed within a solve), else
    derived from the plan; ``window``: where the first step must end after the latched
    command (the low level's guard). Problems come step by step (in the order of the sets within a
    step), then those of the groups for the whole plan."""
    tol, N = cfg.constraint_tolerance, cfg.horizon
    X, U = plan.states, plan.controls
    if not (np.all(np.isfinite(X)) and np.all(np.isfinite(U))) \
            or X.shape != (N + 1, 5) or U.shape != (N, 3):
        return Verification(['plan is not finite or has the wrong shape'])
    problems = []
    if np.max(np.abs(rollout(cfg.lip, X[0], U) - X)) > 1e-9:
        problems.append('states do not follow the LIP model')
    kin = kinematic_violation(cfg.lip, X, U, window)
    if kin > tol:
        problems.append(f'kinematic bounds violated by {kin:.3g}')
    ctx = build_context(cfg, esn, model_error, X[0], np.asarray(goal, dtype=np.float64),
                        peds, X, U, prune=False, G_mu=G_mu, window=window)
    L = problem.layout
    violation = np.zeros(L.n_s)
    for s in problem.sets:
        s.evaluate(ctx, L, X, False, [], violation)
    n = N if steps is None else min(steps, N)
    counted = np.zeros(L.n_s, bool)        # the slacks this check is about
    by_step: list[list[str]] = [[] for _ in range(n)]
    whole_plan: list[str] = []
    for s in L.owners:
        if s is problem.reach and not check_reach:
            continue
        group = s.slack_group
        own = L.slacks(group)
        checked = range(min(n, group.size) if group.per_step else group.size)
        counted[own.start:own.start + len(checked)] = True
        for i in checked:
            amount = violation[own][i]
            if group.hard[i] and amount > tol:
                words = s.problem(ctx, X, i, amount)
                (by_step[i] if group.per_step else whole_plan).append(words)
    problems += [words for step in by_step for words in step] + whole_plan
    return Verification(problems, L.soft_violation(np.where(counted, violation, 0.0)))
