"""One SZN forward pass: torch, numpy and CasADi agree to 1e-9, gradients included."""
import casadi as ca
import numpy as np
import pytest
import torch

from szn_planner.networks import szn
from szn_planner.networks.backends import CASADI, NUMPY, TORCH
from szn_planner.networks.weights import init_params


def _inputs(rng, model, params):
    if model == 'ppn':
        return [rng.normal(size=16), rng.normal(size=2), rng.normal(size=szn.N_Z)]
    return [rng.normal(size=params['E_future.0.W'].shape[1]), rng.normal(size=2),
            rng.normal(size=2), rng.normal(size=szn.N_Z)]


def _decode(model, params, ops, args):
    if model == 'ppn':
        end, out = szn.ppn_decode(params, ops, *args)
        return ops.cat([end, out])
    return szn.esn_decode(params, ops, *args)


@pytest.mark.parametrize('model,variant', [('ppn', {}), ('esn', {}),
                                           ('ppn', {'linear_skip': True}),
                                           ('esn', {'nbr_input': 'pooled', 'linear_skip': True})])
@pytest.mark.parametrize('seed', [0, 1, 2])
def test_three_backends_agree(model: str, variant: dict, seed: int) -> None:
    rng = np.random.default_rng(seed)
    params = init_params(model, seed, **variant)
    if variant.get('linear_skip'):   # trained skips are not exactly constant velocity
        for k in ('P_cv.0.W', 'S_cv.0.W'):
            if k in params:
                params[k] = params[k] + 0.1 * rng.normal(size=params[k].shape)
    args = _inputs(rng, model, params)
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
    assert esn['E_future.0.W'] == (64, 16)  # the mean of the neighbours' futures
    assert szn.param_shapes('esn', 'pooled')['E_future.0.W'] == (64, szn.N_NBR)


def test_linear_skips_start_at_constant_velocity() -> None:
    """With the decoders' last layers zeroed, the skips alone give constant velocity: PPN
    from the last displacement, ESN from the next step."""
    rng = np.random.default_rng(1)
    past = np.cumsum(rng.normal(scale=0.2, size=(8, 2)), 0)
    v = past[-1] - past[-2]
    ppn = init_params('ppn', 0, linear_skip=True)
    esn = init_params('esn', 0, linear_skip=True)
    for params, block in ((ppn, 'P_future'), (ppn, 'D_latent'), (esn, 'D_latent')):
        last = len(szn.ARCHITECTURES['ppn' if params is ppn else 'esn'][block]) - 2
        params[f'{block}.{last}.W'] *= 0
        params[f'{block}.{last}.b'] *= 0
    end, out = szn.ppn_decode(ppn, NUMPY, past.reshape(16), np.zeros(2), np.zeros(szn.N_Z))
    k = np.arange(szn.N_ZONO)[:, None] + 1.5
    np.testing.assert_allclose(szn.decode_numpy(out)[0], past[-1] + k * v, atol=1e-12)
    np.testing.assert_allclose(end, past[-1] + 8 * v, atol=1e-12)
    step = np.array([0.3, -0.1])
    out = szn.esn_decode(esn, NUMPY, np.zeros(16), np.ones(2), step, np.zeros(szn.N_Z))
    np.testing.assert_allclose(szn.decode_numpy(out)[0], k * step, atol=1e-12)


@pytest.mark.parametrize('seed', [0, 1])
def test_the_planner_s_ppn_prediction_agrees_across_backends(seed: int) -> None:
    """ppn_mean with a point head: torch, numpy and CasADi to 1e-9, and its gradient
    with respect to the ego's next step (coupled mode differentiates it)."""
    rng = np.random.default_rng(seed)
    params = init_params('ppn', seed, point_head=True)
    past, nxt = rng.normal(size=16), rng.normal(size=2)

    def run(ops, p, a, b):
        end, out = szn.ppn_mean(p, ops, a, b)
        return ops.cat([end, out])
    y_np = run(NUMPY, params, past, nxt)
    tparams = {k: torch.tensor(v) for k, v in params.items()}
    t_nxt = torch.tensor(nxt, requires_grad=True)
    y_t = run(TORCH, tparams, torch.tensor(past), t_nxt)
    s_past, s_nxt = ca.SX.sym('past', 16), ca.SX.sym('nxt', 2)
    y_sym = run(CASADI, params, s_past, s_nxt)
    y_ca = np.asarray(ca.Function('f', [s_past, s_nxt], [y_sym])(past, nxt)).ravel()
    np.testing.assert_allclose(y_t.detach().numpy(), y_np, rtol=0, atol=1e-9)
    np.testing.assert_allclose(y_ca, y_np, rtol=0, atol=1e-9)
    w = rng.normal(size=len(y_np))
    (torch.tensor(w) @ y_t).backward()
    grad = ca.Function('g', [s_past, s_nxt], [ca.gradient(ca.dot(ca.DM(w), y_sym), s_nxt)])
    np.testing.assert_allclose(np.asarray(grad(past, nxt)).ravel(), t_nxt.grad.numpy(),
                               rtol=0, atol=1e-9)


def test_the_point_head_sets_the_centers_and_keeps_the_cvae_generators() -> None:
    """With its last layer at zero the point head is constant velocity; ppn_mean's
    centers and endpoint are the head's, its generators the CVAE's z = 0 ones, and a
    PPN without a head gives the CVAE's z = 0 decode."""
    rng = np.random.default_rng(2)
    past = np.cumsum(rng.normal(scale=0.2, size=(8, 2)), 0)
    v = past[-1] - past[-2]
    params = init_params('ppn', 0, point_head=True)
    last = len(szn.POINT_HEAD) - 2
    params[f'P_point.{last}.W'] *= 0
    params[f'P_point.{last}.b'] *= 0
    nxt = np.array([0.3, 0.1])
    end, out = szn.ppn_mean(params, NUMPY, past.reshape(16), nxt)
    centers, gens = szn.decode_numpy(out)
    k = np.arange(szn.N_ZONO)[:, None] + 1.5
    np.testing.assert_allclose(centers, past[-1] + k * v, atol=1e-12)
    np.testing.assert_allclose(end, past[-1] + 8 * v, atol=1e-12)
    cvae_end, cvae_out = szn.ppn_decode(params, NUMPY, past.reshape(16), nxt,
                                        np.zeros(szn.N_Z))
    np.testing.assert_allclose(gens, szn.decode_numpy(cvae_out)[1], atol=0)
    assert not np.allclose(centers, szn.decode_numpy(cvae_out)[0])
    plain = {n: a for n, a in params.items() if not n.startswith('P_point.')}
    np.testing.assert_allclose(szn.ppn_mean(plain, NUMPY, past.reshape(16), nxt)[1],
                               cvae_out, atol=0)
