"""The SQP's QP backends (szn_planner.mpc.qp) agree and fail loudly."""
import numpy as np
import pytest

from szn_planner.mpc.config import MpcConfig
from szn_planner.mpc.qp import CasadiQp, DaqpQp, QpError, qp_backend


def small_qp():
    """min 0.5 |z|^2 - z1 - 2 z2 s.t. z1 + z2 <= 1, z1 - z2 = 0.2, 0 <= z <= 0.8."""
    H, g = np.eye(2), np.array([-1.0, -2.0])
    A = np.array([[1.0, 1.0], [1.0, -1.0]])
    return H, g, A, np.array([-np.inf, 0.2]), np.array([1.0, 0.2]), np.zeros(2), \
        np.full(2, 0.8)


def test_daqp_and_casadi_give_the_constrained_optimum() -> None:
    # on the line z1 - z2 = 0.2 with z1 + z2 <= 1 active: z = (0.6, 0.4)
    for backend in (DaqpQp(), CasadiQp('casadi_daqp'), CasadiQp('qpoases')):
        np.testing.assert_allclose(backend(*small_qp()), [0.6, 0.4], atol=1e-6,
                                   err_msg=backend.name)


def test_an_infeasible_qp_raises() -> None:
    H, g, A, lba, uba, lbx, ubx = small_qp()
    lba[0] = 2.0                                    # z1 + z2 >= 2 with z <= 0.8
    for backend in (qp_backend('daqp'), qp_backend('casadi_daqp')):
        with pytest.raises(QpError):
            backend(H, g, A, lba, [np.inf, 0.2], lbx, ubx)


def test_an_unknown_solver_is_refused_with_the_choices() -> None:
    with pytest.raises(ValueError, match="qp_solver must be 'daqp' or a CasADi conic"):
        MpcConfig(qp_solver='bogus')
    assert MpcConfig(qp_solver='osqp').qp_solver == 'osqp'
