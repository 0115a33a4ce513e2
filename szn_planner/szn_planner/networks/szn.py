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
  The prediction the planner uses is :func:`ppn_mean`: the z = 0 sets, centred on the
  optional point head P_point where the weights have one.

ESN, the ego:
  ``nbr`` (16 or 20, the kind the weights take, :func:`nbr_input_of`): 'mean' (16, the
  shipped ESN's) the mean over neighbours of their future [7 zonotope centers,
  endpoint]; 'pooled' (20) their relative positions, velocities and future paths,
  pooled with weights that decay with distance (:mod:`szn_planner.networks.neighbours`;
  both: ground truth futures in training, PPN outputs online; zeros with no neighbour);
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
- ESN's E_future takes the mean, not the sum, of the neighbours' futures (validation
  ADE); the distance-weighted pool ('pooled') did worse on UNIV (docs/experiments, issue 15).
- Shipped PPN and ESN weights are coverage-calibrated: generators 3 and 4 of every step
  are a constant axis-aligned box (see :mod:`szn_planner.learning.calibrate`).
- PPN may carry a deterministic point head (P_point, :func:`ppn_point`) beside the
  CVAE, for the z = 0 centers (the CVAE's are worse than constant velocity on UNIV);
  the shipped PPN has none (docs/experiments, issue 15: the planner reached the goal less often).
- Weights without the optional P_point, P_cv or S_cv blocks decode as the paper.
"""
from __future__ import annotations

from typing import Any

N_Z = 16          # latent dimension
N_ZONO = 7        # zonotopes per agent (midpoints of the 8-step horizon)
N_GEN = 4         # generators per zonotope
ZONO_WIDTH = 2 + 2 * N_GEN
N_OUT = N_ZONO * ZONO_WIDTH
N_NBR = 20        # ESN's pooled neighbour input (networks/neighbours.py)
# PPN's optional point head: [past relative to its last point (16), that point (2), the
# ego's next step (2)] -> offsets of the 7 centers and the endpoint from constant velocity
POINT_HEAD = [20, 128, 128, 16]
# the steps after t at which the centers (midpoints of t+i+1, t+i+2) and the endpoint lie
CV_STEPS = [i + 1.5 for i in range(7)] + [8.0]
# ESN neighbour inputs (E_future's width): 'mean' the paper's kind (the mean of the
# neighbours' future paths, 16), 'pooled' the distance-weighted pool of networks/neighbours
NBR_INPUTS = {'mean': 16, 'pooled': N_NBR}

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
        'E_future': [16, 64, 32, 16],     # 16: 'mean'; 20 with nbr_input 'pooled'
        'E_nxt': [2, 64, 32, 2],
        'E_traj': [16, 64, 32, 16],
        'E_latent': [36, 8, 50, 2 * N_Z],
        'D_latent': [36, 128, 64, 128, N_OUT],
    },
}


def param_shapes(model: str, nbr_input: str = 'mean', linear_skip: bool = False,
                 point_head: bool = False) -> dict[str, tuple[int, ...]]:
    """Name -> shape of every weight and bias of ``model`` ('ppn' or 'esn'; ESN with the
    neighbour input ``nbr_input``, a key of NBR_INPUTS; PPN with ``linear_skip`` the
    P_cv block, see :func:`ppn_decode`, with ``point_head`` the P_point block,
    :func:`ppn_point`)."""
    shapes = {}
    if model == 'ppn' and point_head:
        for i, (n_in, n_out) in enumerate(zip(POINT_HEAD[:-1], POINT_HEAD[1:])):
            shapes[f'P_point.{i}.W'], shapes[f'P_point.{i}.b'] = (n_out, n_in), (n_out,)
    if model == 'ppn' and linear_skip:
        shapes['P_cv.0.W'], shapes['P_cv.0.b'] = (16, 16), (16,)
    if model == 'esn' and linear_skip:
        shapes['S_cv.0.W'], shapes['S_cv.0.b'] = (14, 2), (14,)
    for block, dims in ARCHITECTURES[model].items():
        if model == 'esn' and block == 'E_future':
            dims = [NBR_INPUTS[nbr_input]] + dims[1:]
        for i, (n_in, n_out) in enumerate(zip(dims[:-1], dims[1:])):
            shapes[f'{block}.{i}.W'] = (n_out, n_in)
            shapes[f'{block}.{i}.b'] = (n_out,)
    return shapes


def nbr_input_of(params: dict[str, Any]) -> str:
    """The neighbour input kind (a key of NBR_INPUTS) an ESN's weights take."""
    width = params['E_future.0.W'].shape[1]
    for kind, n in NBR_INPUTS.items():
        if n == width:
            return kind
    raise ValueError(f'ESN E_future takes {width} inputs, not one of {NBR_INPUTS}')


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


def relative_past(ops, past):
    """PPN's past (16) relative to its last point, the pedestrian's position at t."""
    return past - ops.cat([ops.take(past, 14, 16)] * 8)


def linear_extrapolation(params, ops, past):
    """PPN's optional linear skip (block P_cv, one linear layer): offsets (16) from the
    pedestrian's position at t of its 7 set centers and its endpoint, a linear function
    of its past relative to that position. Initialised to constant velocity (the last
    displacement, :func:`constant_velocity_skip`) and trained with the rest."""
    return mlp(params, ops, 'P_cv', relative_past(ops, past))


def ppn_decode(params, ops, past, ego_next, z):
    """Endpoint (2) and the 70 zonotope outputs, both ego-relative.

    With the P_cv block (weights trained with ``linear_skip``) the decoder's endpoint and
    centers are residuals on :func:`linear_extrapolation`; without it, as the paper."""
    cond = ppn_condition(params, ops, past, ego_next)
    end_offset = mlp(params, ops, 'D_latent', ops.cat([cond, z]))
    skip = linear_extrapolation(params, ops, past) if 'P_cv.0.W' in params else None
    if skip is not None:
        end_offset = end_offset + ops.take(skip, 14, 16)
    out = mlp(params, ops, 'P_future',
              ops.cat([cond, mlp(params, ops, 'E_end', end_offset), end_offset]))
    current = ops.take(past, 14, 16)
    if skip is not None:
        return end_offset + current, shift_each_center(ops, out, ops.take(skip, 0, 14) +
                                                       ops.cat([current] * N_ZONO))
    return end_offset + current, shift_centers(ops, out, current)


def ppn_point(params, ops, past, ego_next):
    """The point head P_point: offsets (16) from pedestrian k's position at t of its 7
    set centers and its endpoint, residuals on constant velocity (:data:`CV_STEPS` times
    the last displacement). Trained on the displacement error alone, after and apart
    from the CVAE (:mod:`szn_planner.learning.point_head`)."""
    current = ops.take(past, 14, 16)
    velocity = current - ops.take(past, 12, 14)
    residual = mlp(params, ops, 'P_point', ops.cat([relative_past(ops, past), current, ego_next]))
    return residual + ops.cat([k * velocity for k in CV_STEPS])


def ppn_mean(params, ops, past, ego_next):
    """The prediction the planner uses: endpoint (2) and 70 outputs, ego-relative.

    The CVAE's z = 0 sets (:func:`ppn_decode`); with a point head their centers and the
    endpoint are the head's (:func:`ppn_point`), the generators stay the CVAE's."""
    current = ops.take(past, 14, 16)
    zero = 0.0 * ops.cat([current] * (N_Z // 2))     # a zero latent of the inputs' kind
    endpoint, out = ppn_decode(params, ops, past, ego_next, zero)
    if 'P_point.0.W' not in params:
        return endpoint, out
    point = ppn_point(params, ops, past, ego_next)
    centers = ops.take(point, 0, 14) + ops.cat([current] * N_ZONO)
    return ops.take(point, 14, 16) + current, with_centers(ops, out, centers)


def constant_velocity_skip():
    """P_cv weights (16, 16), bias (16,) of constant velocity: center i (the midpoint of
    t+i+1 and t+i+2) at (i + 1.5) v, the endpoint at 8 v, v the last displacement."""
    import numpy as np
    W = np.zeros((16, 16))
    for i, k in enumerate(CV_STEPS):
        # relative past: rows 12:14 hold p_{t-1} - p_t = -v
        W[2 * i:2 * i + 2, 12:14] = -k * np.eye(2)
    return W, np.zeros(16)


def esn_condition(params, ops, nbr, goal, ego_next):
    """F_cond = [E_future(pooled neighbours), E_goal(goal), E_next(ego_next)] (20)."""
    return ops.cat([mlp(params, ops, 'E_future', nbr), mlp(params, ops, 'E_goal', goal),
                    mlp(params, ops, 'E_nxt', ego_next)])


def esn_encode(params, ops, nbr, goal, ego_next, future):
    """Training-time posterior q(z | ego future, condition): (mean, log-variance)."""
    cond = esn_condition(params, ops, nbr, goal, ego_next)
    h = mlp(params, ops, 'E_latent', ops.cat([mlp(params, ops, 'E_traj', future), cond]))
    return ops.take(h, 0, N_Z), ops.take(h, N_Z, 2 * N_Z)


def esn_decode(params, ops, nbr, goal, ego_next, z):
    """The ego's 7 social zonotopes (70 outputs), ego-relative.

    With the S_cv block (one linear layer of ``ego_next``, initialised to walking on at
    the next step's velocity, :func:`next_step_skip`) the centers are residuals on it."""
    cond = esn_condition(params, ops, nbr, goal, ego_next)
    out = mlp(params, ops, 'D_latent', ops.cat([cond, z]))
    if 'S_cv.0.W' in params:
        out = shift_each_center(ops, out, mlp(params, ops, 'S_cv', ego_next))
    return out


def next_step_skip():
    """S_cv weights (14, 2), bias (14,): center i (the midpoint of t+i+1 and t+i+2) at
    (i + 1.5) times the next step's displacement."""
    import numpy as np
    W = np.zeros((14, 2))
    for i in range(N_ZONO):
        W[2 * i:2 * i + 2] = (i + 1.5) * np.eye(2)
    return W, np.zeros(14)


def centers_of(ops, out):
    """The 7 zonotope centers of a 70-output block, flattened (14)."""
    return ops.cat([ops.take(out, i * ZONO_WIDTH, i * ZONO_WIDTH + 2) for i in range(N_ZONO)])


def with_centers(ops, out, centers):
    """A 70-output block with zonotope i's center replaced by centers[2i:2i+2] (14)."""
    parts = []
    for i in range(N_ZONO):
        base = i * ZONO_WIDTH
        parts += [ops.take(centers, 2 * i, 2 * i + 2),
                  ops.take(out, base + 2, base + ZONO_WIDTH)]
    return ops.cat(parts)


def shift_each_center(ops, out, offsets):
    """Add offsets[2i:2i+2] to zonotope i's center of a 70-output block (14 offsets)."""
    return with_centers(ops, out, centers_of(ops, out) + offsets)


def shift_centers(ops, out, offset):
    """Add a 2-vector to every zonotope center of a 70-output block."""
    return shift_each_center(ops, out, ops.cat([offset] * N_ZONO))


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
