"""One SZN forward pass: torch, numpy and CasADi agree to 1e-9, gradients included."""
import casadi as ca
import numpy as np
import pytest
import torch

from szn_planner.networks import szn
from szn_planner.networks.backends import CASADI, NUMPY, TORCH
from szn_planner.networks.weights import init_params


def _inputs(rng, model):
    if model == 'ppn':
        return [rng.normal(size=16), rng.normal(size=2), rng.normal(size=szn.N_Z)]
    return [rng.normal(size=16), rng.normal(size=2), rng.normal(size=2),
            rng.normal(size=szn.N_Z)]


def _decode(model, params, ops, args):
    if model == 'ppn':
        end, out = szn.ppn_decode(params, ops, *args)
        return ops.cat([end, out])
    return szn.esn_decode(params, ops, *args)


@pytest.mark.parametrize('model', ['ppn', 'esn'])
@pytest.mark.parametrize('seed', [0, 1, 2])
def test_three_backends_agree(model: str, seed: int) -> None:
    rng = np.random.default_rng(seed)
    params = init_params(model, seed)
    args = _inputs(rng, model)
    y_np = _decode(model, params, NUMPY, args)
    tparams = {k: torch.tensor(v) for k, v in params.items()}
    targs = [torch.tensor(a, requires_grad=True) for a in args]
    y_t = _decode(model, tparams, TORCH, targs)
    syms = [ca.SX.sym(f'x{i}', len(a)) for i, a in enumerate(args)]
    y_sym = _decode(model, params, CASADI, syms)
    f = ca.Function('f', syms, [y_sym])
    y_ca = np.asarray(f(*args)).ravel()
    assert y_np.shape == (szn.N_OUT + (2 if model == 'ppn' else 0),)
    np.testing.assert_allclose(y_t.detach().numpy(), y_np, rtol=0, atol=1e-9)
    np.testing.assert_allclose(y_ca, y_np, rtol=0, atol=1e-9)
    # gradient of a scalar of the outputs w.r.t. the ego next step (the planner's variable)
    w = rng.normal(size=len(y_np))
    (torch.tensor(w) @ y_t).backward()
    nxt = 1
    grad_sym = ca.gradient(ca.dot(ca.DM(w), y_sym), syms[nxt])
    g = ca.Function('g', syms, [grad_sym])
    np.testing.assert_allclose(np.asarray(g(*args)).ravel(), targs[nxt].grad.numpy(),
                               rtol=0, atol=1e-9)


def test_numpy_backend_batches() -> None:
    params = init_params('esn', 0)
    rng = np.random.default_rng(5)
    batch = [rng.normal(size=(4, n)) for n in (16, 2, 2, szn.N_Z)]
    y = szn.esn_decode(params, NUMPY, *batch)
    for i in range(4):
        np.testing.assert_allclose(y[i], szn.esn_decode(params, NUMPY, *[b[i] for b in batch]),
                                   atol=1e-12)


def test_ppn_centers_are_offsets_from_the_pedestrian() -> None:
    params = init_params('ppn', 3)
    rng = np.random.default_rng(0)
    past, nxt, z = rng.normal(size=16), rng.normal(size=2), np.zeros(szn.N_Z)
    end, out = szn.ppn_decode(params, NUMPY, past, nxt, z)
    shifted = past.copy()
    shifted[14:16] += 1.0  # moving only the current point shifts centers by E_ped's change
    assert not np.allclose(szn.ppn_decode(params, NUMPY, shifted, nxt, z)[1], out)


def test_layer_sizes_follow_the_paper_table() -> None:
    shapes = szn.param_shapes('ppn')
    assert shapes['P_future.0.W'] == (32, 50) and shapes['P_future.3.W'] == (70, 32)
    assert shapes['E_latent.0.W'] == (8, 48) and shapes['D_latent.3.W'] == (2, 32)
    esn = szn.param_shapes('esn')
    assert esn['D_latent.0.W'] == (128, 36) and esn['D_latent.3.W'] == (70, 128)
    assert esn['E_latent.2.W'] == (32, 50)  # 16-d z: mean and log-variance
