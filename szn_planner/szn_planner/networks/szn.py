"""PPN and ESN (paper Sec. VI, appendix "Network architecture parameters").

Written once against :mod:`szn_planner.networks.backends`; ``params`` maps
``'<block>.<layer>.W'`` / ``'<block>.<layer>.b'`` to arrays (numpy or torch tensors).

Inputs are ego-relative (origin at the ego's position at t, world axes, metres):

PPN, one pedestrian k:
  ``past`` (16): k's positions t-7..t, oldest first, flattened [x0, y0, x1, y1, ...];
  ``ego_next`` (2): the ego's next-step displacement (E_next; a planner decision variable);
  ``z`` (16): latent sample (0 for the mean prediction).
  Returns the endpoint (2) at t+8 and 70 outputs = 7 zonotopes x [c_x, c_y, g0_x, g0_y,
  ..., g3_x, g3_y], zonotope i covering the step between future points i+1 and i+2.

ESN, the ego:
  ``nbr_future`` (16): the mean over neighbours of their future [7 zonotope centers,
  endpoint] (ground truth midpoints and endpoint in training, PPN outputs online; zeros
  with no neighbour);
  ``goal`` (2): the ego's final destination; ``ego_next`` (2); ``z`` (16).
  Returns 70 outputs, the ego's 7 social zonotopes, same layout.

Decisions where the paper's table is ambiguous (checked by ablation in the eval docs):
- E_latent's last layer has 32 outputs (mean and log-variance of a 16-d z) in both nets;
  the ESN table lists 16, which cannot parameterise the 16-d z its D_latent (36 = 20 + 16)
  consumes.
- PPN's P_future input is 50 = F_cond (32) + E_end(endpoint) (16) + the endpoint (2).
- PPN predicts the endpoint and the centers as offsets from pedestrian k's position at t
  (the last past point); the inputs stay ego-relative so that E_next's effect depends on
  where k is relative to the ego.
- Hidden layers use ReLU; each MLP's last layer is linear.
- ESN aggregates the neighbours by their mean, not the paper's sum (validation ADE, see
  :func:`szn_planner.learning.tensors.esn_arrays`).
- Shipped PPN weights are coverage-calibrated: generators 3 and 4 of every step are a
  constant axis-aligned box (see :mod:`szn_planner.learning.calibrate`).
"""
from __future__ import annotations

from typing import Any

N_Z = 16          # latent dimension
N_ZONO = 7        # zonotopes per agent (midpoints of the 8-step horizon)
N_GEN = 4         # generators per zonotope
ZONO_WIDTH = 2 + 2 * N_GEN
N_OUT = N_ZONO * ZONO_WIDTH

ARCHITECTURES: dict[str, dict[str, list[int]]] = {
    'ppn': {
        'E_ped': [16, 32, 16],
        'E_end': [2, 8, 16],
        'E_nxt': [2, 32, 16],
        'P_future': [50, 32, 16, 32, N_OUT],
        'E_latent': [48, 8, 16, 2 * N_Z],
        'D_latent': [48, 32, 16, 32, 2],
    },
    'esn': {
        'E_goal': [2, 8, 16, 2],
        'E_future': [16, 64, 32, 16],
        'E_nxt': [2, 64, 32, 2],
        'E_traj': [16, 64, 32, 16],
        'E_latent': [36, 8, 50, 2 * N_Z],
        'D_latent': [36, 128, 64, 128, N_OUT],
    },
}


def param_shapes(model: str) -> dict[str, tuple[int, ...]]:
    """Name -> shape of every weight and bias of ``model`` ('ppn' or 'esn')."""
    shapes = {}
    for block, dims in ARCHITECTURES[model].items():
        for i, (n_in, n_out) in enumerate(zip(dims[:-1], dims[1:])):
            shapes[f'{block}.{i}.W'] = (n_out, n_in)
            shapes[f'{block}.{i}.b'] = (n_out,)
    return shapes


def mlp(params: dict[str, Any], ops, block: str, x):
    """A block of the table: linear layers with ReLU between them, the last one linear."""
    n_layers = 0
    while f'{block}.{n_layers}.W' in params:
        n_layers += 1
    if n_layers == 0:
        raise KeyError(f'no weights for block {block!r}')
    for i in range(n_layers):
        x = ops.linear(x, params[f'{block}.{i}.W'], params[f'{block}.{i}.b'])
        if i < n_layers - 1:
            x = ops.relu(x)
    return x


def ppn_condition(params, ops, past, ego_next):
    """F_cond = [E_ped(past), E_next(ego_next)] (32)."""
    return ops.cat([mlp(params, ops, 'E_ped', past), mlp(params, ops, 'E_nxt', ego_next)])


def ppn_encode(params, ops, past, ego_next, endpoint_offset):
    """Training-time posterior q(z | endpoint, condition): (mean, log-variance)."""
    cond = ppn_condition(params, ops, past, ego_next)
    h = mlp(params, ops, 'E_latent', ops.cat([mlp(params, ops, 'E_end', endpoint_offset), cond]))
    return ops.take(h, 0, N_Z), ops.take(h, N_Z, 2 * N_Z)


def ppn_decode(params, ops, past, ego_next, z):
    """Endpoint (2) and the 70 zonotope outputs, both ego-relative."""
    cond = ppn_condition(params, ops, past, ego_next)
    end_offset = mlp(params, ops, 'D_latent', ops.cat([cond, z]))
    out = mlp(params, ops, 'P_future',
              ops.cat([cond, mlp(params, ops, 'E_end', end_offset), end_offset]))
    current = ops.take(past, 14, 16)
    return end_offset + current, shift_centers(ops, out, current)


def esn_condition(params, ops, nbr_future, goal, ego_next):
    """F_cond = [E_future(sum of neighbour futures), E_goal(goal), E_next(ego_next)] (20)."""
    return ops.cat([mlp(params, ops, 'E_future', nbr_future), mlp(params, ops, 'E_goal', goal),
                    mlp(params, ops, 'E_nxt', ego_next)])


def esn_encode(params, ops, nbr_future, goal, ego_next, future):
    """Training-time posterior q(z | ego future, condition): (mean, log-variance)."""
    cond = esn_condition(params, ops, nbr_future, goal, ego_next)
    h = mlp(params, ops, 'E_latent', ops.cat([mlp(params, ops, 'E_traj', future), cond]))
    return ops.take(h, 0, N_Z), ops.take(h, N_Z, 2 * N_Z)


def esn_decode(params, ops, nbr_future, goal, ego_next, z):
    """The ego's 7 social zonotopes (70 outputs), ego-relative."""
    cond = esn_condition(params, ops, nbr_future, goal, ego_next)
    return mlp(params, ops, 'D_latent', ops.cat([cond, z]))


def shift_centers(ops, out, offset):
    """Add a 2-vector to every zonotope center of a 70-output block."""
    parts = []
    for i in range(N_ZONO):
        base = i * ZONO_WIDTH
        parts += [ops.take(out, base, base + 2) + offset,
                  ops.take(out, base + 2, base + ZONO_WIDTH)]
    return ops.cat(parts)


def touchdown_centers(centers):
    """The positions at t+1 .. t+7 that PPN's chain of set centers implies, (..., 7, 2)
    numpy, from its centers (..., 7, 2).

    Set i is trained around the midpoint of the positions at t+i+1 and t+i+2 and to
    contain both ends (:func:`szn_planner.learning.losses.zonotope_losses`: the
    midpoints of consecutive centers are its "prev" and "next" points), so its center is
    half a step later than the contact switch at t+i+1 where the planner checks the
    robot. The position there is the midpoint of centers i-1 and i, and for i = 0 the
    linear extrapolation 1.5 c_0 - 0.5 c_1. For a pedestrian at 1.2 m/s the difference is
    0.24 m, the length of the robot's longest step."""
    import numpy as np
    c = np.asarray(centers)
    return np.concatenate([1.5 * c[..., :1, :] - 0.5 * c[..., 1:2, :],
                           0.5 * (c[..., :-1, :] + c[..., 1:, :])], axis=-2)


def decode_numpy(out):
    """(..., 70) numpy outputs -> centers (..., 7, 2), generators (..., 7, 2, 4)."""
    import numpy as np
    z = out.reshape(*out.shape[:-1], N_ZONO, ZONO_WIDTH)
    return z[..., :2], np.swapaxes(z[..., 2:].reshape(*z.shape[:-1], N_GEN, 2), -1, -2)
