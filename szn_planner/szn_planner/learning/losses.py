"""SZN losses (paper Sec. VI-B, VI-C), torch, batched.

Conventions: ``out`` is a network's (B, 70) output, decoded into centers (B, 7, 2) and
generators (B, 7, 2, 4); ``future`` (B, 8, 2) the ground-truth positions t+1 .. t+8;
its midpoints ``mid_i = (future_i + future_{i+1}) / 2`` (B, 7, 2) are the targets.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import torch

from ..data.eth_ucy import STEP_DURATION
from ..geometry.zonotope import containment_residual, halfspace
from ..networks.szn import N_GEN, N_ZONO, ZONO_WIDTH
from .tensors import midpoints

V_SAG_MIN, V_SAG_MAX = -0.1, 1.0         # [m/s], the MPC's bounds on v
V_LAT_MAX = V_SAG_MAX * math.sin(math.radians(15.0))  # [m/s], see stl_losses
HEADING_CHANGE_MAX = math.radians(15.0)  # [rad] per step
MIN_STEP = 0.05                          # [m] shorter steps have no defined heading


def decode(out: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(B, 70) -> centers (B, 7, 2), generators (B, 7, 2, 4) (columns are generators)."""
    z = out.reshape(*out.shape[:-1], N_ZONO, ZONO_WIDTH)
    centers = z[..., :2]
    gens = z[..., 2:].reshape(*z.shape[:-1], N_GEN, 2).transpose(-1, -2)
    return centers, gens


def containment_penalty(centers, gens, points) -> torch.Tensor:
    """sum over facets and zonotopes of ReLU(A_i p_i - b_i), per sample (B,)."""
    A, b = halfspace(centers, gens)
    return torch.relu(containment_residual(A, b, points)).sum((-1, -2))


@dataclass
class ZonotopeLossConfig:
    """Weights and targets of the zonotope shaping loss L_Z."""

    generator_length: tuple[float, ...] = (0.1, 0.1, 0.005, 0.005)  # d_i [m], one per generator


def zonotope_losses(out, future, cfg: ZonotopeLossConfig) -> dict[str, torch.Tensor]:
    """The shaping terms of L_Z (each a batch mean)."""
    centers, gens = decode(out)
    mid = midpoints(future)
    err = (mid - centers).norm(dim=-1)                          # (B, 7)
    # L_prev / L_next: the midpoints between consecutive centers lie in both zonotopes;
    # the chain is closed by the first ground-truth future point and the endpoint.
    center_mid = 0.5 * (centers[..., 1:, :] + centers[..., :-1, :])
    prev_pts = torch.cat([future[..., :1, :], center_mid], dim=-2)
    next_pts = torch.cat([center_mid, future[..., -1:, :]], dim=-2)
    d = torch.as_tensor(cfg.generator_length, dtype=gens.dtype)
    lengths = gens.norm(dim=-2)                                 # (B, 7, 4)
    terms = {
        'ade': err.mean(-1).mean(),
        'fde': err[..., -1].mean(),
        'prev': containment_penalty(centers, gens, prev_pts).mean(),
        'next': containment_penalty(centers, gens, next_pts).mean(),
        'gen_length': (lengths - d).abs().sum(-1).mean(-1).mean(),
    }
    return terms


def kl_divergence(mu, logvar) -> torch.Tensor:
    """KL(N(mu, sigma) || N(0, I)), summed over z, batch mean."""
    return (-0.5 * (1 + logvar - mu.pow(2) - logvar.exp()).sum(-1)).mean()


def locomotion_signals(centers: torch.Tensor, eps: float = 1e-6):
    """Sagittal and lateral velocity and heading change between consecutive centers.

    Heading of step i is the direction of d_i = c_{i+1} - c_i; the velocities of step i
    are d_i / T split along the heading of step i-1 (the frame the robot is in when it
    takes that step), and the heading change is the angle from d_{i-1} to d_i.
    Returns (v_sag, v_lat, dtheta), each (B, 5).
    """
    d = centers[..., 1:, :] - centers[..., :-1, :]              # (B, 6, 2)
    prev, cur = d[..., :-1, :], d[..., 1:, :]
    unit = prev / (prev.norm(dim=-1, keepdim=True) + eps)
    v_sag = (cur * unit).sum(-1) / STEP_DURATION
    v_lat = (unit[..., 0] * cur[..., 1] - unit[..., 1] * cur[..., 0]) / STEP_DURATION
    cross = prev[..., 0] * cur[..., 1] - prev[..., 1] * cur[..., 0]
    dot = (prev * cur).sum(-1)
    dtheta = torch.atan2(cross, dot + eps)
    return v_sag, v_lat, dtheta


def stl_robustness(centers: torch.Tensor) -> dict[str, torch.Tensor]:
    """Robustness rho of the locomotion specifications, per sample (B,).

    phi_vel = always(v_min <= v_sag <= v_max and |v_lat| <= v_lat_max),
    phi_dtheta = always(|dtheta| < dtheta_max); rho of "always" is the min over time,
    of a conjunction the min over its parts (quantitative STL semantics). The lateral
    bound v_max sin(15 deg) is what the MPC's LIP can reach sideways relative to the
    previous heading in one step.

    A step shorter than MIN_STEP (0.125 m/s) has no defined heading: the heading change
    into or out of it, and the lateral velocity relative to it, count as satisfied with
    full margin (measured on UNIV: without this, 95 % of heading violations were such
    near-standing samples).
    """
    v_sag, v_lat, dtheta = locomotion_signals(centers)
    d = (centers[..., 1:, :] - centers[..., :-1, :]).norm(dim=-1)
    prev_ok, cur_ok = d[..., :-1] >= MIN_STEP, d[..., 1:] >= MIN_STEP
    lat = torch.where(prev_ok, V_LAT_MAX - v_lat.abs(), torch.full_like(v_lat, V_LAT_MAX))
    head = torch.where(prev_ok & cur_ok, HEADING_CHANGE_MAX - dtheta.abs(),
                       torch.full_like(dtheta, HEADING_CHANGE_MAX))
    rho_sag = torch.minimum(V_SAG_MAX - v_sag, v_sag - V_SAG_MIN).amin(-1)
    return {'vel': torch.minimum(rho_sag, lat.amin(-1)), 'heading': head.amin(-1)}


def stl_losses(out: torch.Tensor) -> dict[str, torch.Tensor]:
    """L_phi_vel and L_phi_dtheta: ReLU(-rho), batch mean."""
    centers, _ = decode(out)
    rho = stl_robustness(centers)
    return {f'stl_{k}': torch.relu(-v).mean() for k, v in rho.items()}
