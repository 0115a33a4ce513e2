"""SZN losses: each term is zero exactly when its specification holds."""
import math

import numpy as np
import pytest
import torch

from szn_planner.learning.losses import ZonotopeLossConfig, decode, kl_divergence, \
    stl_robustness, zonotope_losses
from szn_planner.networks.szn import N_GEN, N_ZONO, touchdown_centers


def _encode(centers, gens):
    """Inverse of decode: centers (B,7,2), gens (B,7,2,4) -> (B,70)."""
    return torch.cat([centers, gens.transpose(-1, -2).reshape(*gens.shape[:-2], 2 * N_GEN)],
                     dim=-1).reshape(centers.shape[0], -1)


def _walk(speed, n=8):
    return torch.stack([torch.arange(1, n + 1) * speed * 0.4, torch.zeros(n)], -1)[None].double()


def test_decode_round_trip() -> None:
    c, g = torch.randn(3, N_ZONO, 2), torch.randn(3, N_ZONO, 2, N_GEN)
    c2, g2 = decode(_encode(c, g))
    assert torch.equal(c, c2) and torch.equal(g, g2)


def test_perfect_chain_has_zero_shaping_error() -> None:
    future = _walk(1.0)
    mid = 0.5 * (future[:, 1:] + future[:, :-1])
    gens = torch.zeros(1, N_ZONO, 2, N_GEN, dtype=torch.float64)
    gens[..., 0, 0] = 0.3   # along the path: reaches both neighbouring center midpoints
    gens[..., 1, 1] = 0.1
    terms = zonotope_losses(_encode(mid, gens), future,
                            ZonotopeLossConfig(generator_length=(0.3, 0.1, 0.0, 0.0)))
    for name in ('ade', 'fde', 'prev', 'next', 'gen_length'):
        assert float(terms[name]) < 1e-9, name
    small = gens * 0.1
    terms = zonotope_losses(_encode(mid, small), future, ZonotopeLossConfig())
    assert float(terms['prev']) > 0 and float(terms['next']) > 0


def test_stl_robustness_signs() -> None:
    ok = stl_robustness(_walk(0.8)[:, :7])
    assert float(ok['vel']) > 0 and float(ok['heading']) > 0
    fast = stl_robustness(_walk(1.5)[:, :7])
    assert float(fast['vel']) < 0
    # a 30 degree turn at one step violates the 15 degree heading bound
    pts = [[0.0, 0.0], [0.3, 0.0], [0.6, 0.0]]
    for _ in range(4):
        ang = math.radians(30)
        pts.append([pts[-1][0] + 0.3 * math.cos(ang), pts[-1][1] + 0.3 * math.sin(ang)])
    turn = stl_robustness(torch.tensor([pts], dtype=torch.float64))
    assert float(turn['heading']) < 0 and float(turn['vel']) < 0  # also a lateral jump


def test_kl_is_zero_at_the_prior() -> None:
    assert float(kl_divergence(torch.zeros(4, 16), torch.zeros(4, 16))) == 0.0
    assert float(kl_divergence(torch.ones(4, 16), torch.zeros(4, 16))) == 8.0


def test_rotation_augmentation_is_rigid() -> None:
    from szn_planner.learning.train import rotate_batch
    gen = torch.Generator().manual_seed(0)
    batch = {'past': torch.randn(5, 16, dtype=torch.float64),
             'future': torch.randn(5, 8, 2, dtype=torch.float64),
             'goal': torch.randn(5, 2, dtype=torch.float64)}
    rot = rotate_batch(batch, gen)
    for k in batch:
        before = batch[k].reshape(5, -1, 2)
        after = rot[k].reshape(5, -1, 2)
        torch.testing.assert_close(before.norm(dim=-1), after.norm(dim=-1))
    # one angle per sample, shared by all its quantities: relative geometry is kept
    d0 = (batch['goal'][:, None] - batch['future']).norm(dim=-1)
    d1 = (rot['goal'][:, None] - rot['future']).norm(dim=-1)
    torch.testing.assert_close(d0, d1)


def test_standing_still_has_no_heading_violation() -> None:
    gen = torch.Generator().manual_seed(0)
    jitter = 0.01 * torch.randn(1, 7, 2, generator=gen, dtype=torch.float64)
    rho = stl_robustness(jitter)
    assert float(rho['heading']) == pytest.approx(math.radians(15.0))
    assert float(rho['vel']) > 0


def test_touchdown_centers_recover_the_waypoints_of_the_training_targets() -> None:
    # the targets are midpoints of consecutive future points; for a walk with a turn
    # (piecewise linear) the chain's touchdown estimates are the future points t+1..t+7
    # wherever the motion is linear over the two neighbouring steps
    future = _walk(1.2).numpy()[0]
    future[4:, 1] = (np.arange(4) + 1) * 0.3          # turns at t+4 (future[3])
    future[4:, 0] = future[3, 0] + (np.arange(4) + 1) * 0.3
    mid = 0.5 * (future[1:] + future[:-1])
    touchdown = touchdown_centers(mid)
    assert touchdown.shape == (N_ZONO, 2)
    linear = [0, 1, 2, 4, 5, 6]                          # all but the corner, t+4
    np.testing.assert_allclose(touchdown[linear], future[:7][linear], atol=1e-12)
    # batched, and half a step before the set centers
    batch = touchdown_centers(np.stack([mid, mid + 1.0]))
    np.testing.assert_allclose(batch[1] - batch[0], 1.0)
    assert np.all(touchdown[:4, 0] < mid[:4, 0])
