"""The SQP's QP backends: one dense convex QP per iteration,

    min 0.5 z' H z + g' z   s.t.   lba <= A z <= uba,   lbx <= z <= ubx.

``daqp`` (the default) calls the DAQP dual active-set solver through its own Python
package; any other name is a CasADi conic plugin (``qpoases``, ``osqp``, ``casadi_daqp``
for CasADi's DAQP plugin, ...). Both run the same DAQP algorithm for ``daqp``, but the
CasADi route copies every dense matrix into CasADi's sparse format at each call: on the
planner's QPs (41 variables, 48-80 rows) it took 0.71 ms median per QP against 0.11 ms
for the direct call, with solutions equal to 1.3e-5 (measured on the QPs of one
benchmark trial; szn_bringup/scenes/README.md, "Latency and CPU").
"""
from __future__ import annotations

import numpy as np

DAQP_INF = 1e30          # DAQP's infinity: bounds beyond it are absent
DAQP_EQUALITY = 5        # DAQP's ``sense`` of an equality row


class QpError(RuntimeError):
    """The QP solver failed (numerically: every row of the SQP's QPs is elastic)."""


class DaqpQp:
    """DAQP through the ``daqp`` package; rows with equal bounds are equalities."""

    name = 'daqp'

    def __init__(self) -> None:
        import daqp                  # imported here: the CasADi backends do not need it
        self._solve = daqp.solve

    def __call__(self, H, g, A, lba, uba, lbx, ubx) -> np.ndarray:
        upper = np.minimum(np.concatenate([ubx, uba]), DAQP_INF)
        lower = np.maximum(np.concatenate([lbx, lba]), -DAQP_INF)
        sense = np.where(upper == lower, DAQP_EQUALITY, 0).astype(np.intc)
        x, _, flag, _ = self._solve(np.ascontiguousarray(H, dtype=np.float64),
                                    np.ascontiguousarray(g, dtype=np.float64),
                                    np.ascontiguousarray(A, dtype=np.float64),
                                    upper, lower, sense)
        if flag <= 0:
            raise QpError(f'daqp failed on the QP (exit flag {flag})')
        return np.asarray(x, dtype=np.float64)


class CasadiQp:
    """A CasADi conic plugin; one solver per padded row count, built on first use."""

    def __init__(self, plugin: str) -> None:
        self.name = plugin
        self._plugin = 'daqp' if plugin == 'casadi_daqp' else plugin
        self._solvers: dict[tuple[int, int], object] = {}

    def _solver(self, m: int, n: int):
        import casadi as ca
        if (m, n) not in self._solvers:
            opts: dict = {'error_on_fail': False}
            if self._plugin == 'qpoases':
                opts['printLevel'] = 'none'
            elif self._plugin == 'osqp':
                opts['osqp'] = {'verbose': False}
            self._solvers[m, n] = ca.conic('step_qp', self._plugin,
                                           {'h': ca.Sparsity.dense(n, n),
                                            'a': ca.Sparsity.dense(m, n)}, opts)
        return self._solvers[m, n]

    def __call__(self, H, g, A, lba, uba, lbx, ubx) -> np.ndarray:
        m, n = A.shape
        m_cap = 16 * ((m + 15) // 16)            # fewer distinct solver sizes to build
        pad = m_cap - m                          # padding rows 0 * z in [-1, 1]
        A = np.vstack([A, np.zeros((pad, n))])
        lba, uba = np.concatenate([lba, -np.ones(pad)]), np.concatenate([uba, np.ones(pad)])
        solver = self._solver(m_cap, n)
        sol = solver(h=H, g=g, a=A, lba=lba, uba=uba, lbx=lbx, ubx=ubx)
        if not solver.stats().get('success', True):
            raise QpError(f"{self.name} failed on the QP "
                          f"({solver.stats().get('return_status')})")
        return np.asarray(sol['x']).reshape(-1)


def check_qp_solver(name: str) -> None:
    """ValueError unless ``name`` is 'daqp' or a CasADi conic plugin this CasADi has."""
    if name == 'daqp':
        return
    import casadi as ca
    plugin = 'daqp' if name == 'casadi_daqp' else name
    if not ca.has_conic(plugin):
        raise ValueError(f"qp_solver must be 'daqp' or a CasADi conic plugin (qpoases, "
                         f"osqp, casadi_daqp, ...), not {name!r}")


def qp_backend(name: str):
    """The backend called ``name`` (see the module docstring)."""
    check_qp_solver(name)
    return DaqpQp() if name == 'daqp' else CasadiQp(name)
