"""The sets the planners' constraints are about, as exact batched numpy functions of
positions: the robot's set (personal space, safety disc, model error), ESN's first social
zonotope (and the neighbour input it is built from), and the residuals of a step inside a
reach set and of the CoM outside a pedestrian's Minkowski-summed set.

They know nothing of the decision vector: the constraint sets (:mod:`.constraint_sets`)
turn them into QP rows and slack-group violations (linearised by forward differences:
the ReLU networks are piecewise linear, so a 1e-6 step is exact away from kinks), the
per-solve context (:mod:`.context`) and the evasive fallback (:mod:`.fallback`) call
them directly, so the solver, the independent check and the fallback share one
definition.
"""
from __future__ import annotations

import numpy as np

from ..geometry.zonotope import containment_residual, disc_generators, facet_values, halfspace
from ..lip import personal_space_generators
from ..networks import szn
from ..networks.backends import NUMPY
from ..networks.neighbours import neighbour_input


def ego_shape(theta, social_generators, model_error, a: float, b: float,
              safety_distance: float = 0.0) -> np.ndarray:
    """[G_ego, S, G_mu] for arrays of headings: (..., 2, n). S is G_PS(theta), the
    personal-space box; with a ``safety_distance`` d > 0 (the d of the paper's
    navigation-safety definition, used in the collision check) S also covers the disc of
    radius d: the octagon around that disc when the box lies inside it (the paper's a, b
    and d), else box + octagon."""
    ps = np.asarray(personal_space_generators(np.asarray(theta), a, b, math=np), float)
    ps = np.moveaxis(ps, (0, 1), (-2, -1))                      # (..., 2, 2)
    if safety_distance > 0:
        disc = np.broadcast_to(disc_generators(safety_distance), ps.shape[:-1] + (4,))
        ps = disc if np.hypot(a, b) <= safety_distance else np.concatenate([ps, disc], -1)
    parts = [social_generators, ps]
    if model_error is not None:
        parts.append(np.broadcast_to(model_error, ps.shape[:-2] + model_error.shape[-2:]))
    return np.concatenate(parts, -1)


def shape_extent(a: float, b: float, safety_distance: float = 0.0) -> float:
    """How far S of :func:`ego_shape` reaches at most from its center: the sum of its
    generators' lengths [m]."""
    S = ego_shape(0.0, np.zeros((2, 0)), None, a, b, safety_distance)
    return float(np.linalg.norm(S, axis=0).sum())


def neighbour_summary(centers: np.ndarray, endpoints: np.ndarray,
                      history: np.ndarray) -> np.ndarray | None:
    """What ESN's neighbour input is built from, world frame, one row per pedestrian
    (K, 20): [position at t, last displacement, 7 PPN centers, PPN endpoint]; None with
    no pedestrian (ESN then gets zeros)."""
    if len(centers) == 0:
        return None
    now = history[:, -1]
    return np.concatenate([now, now - history[:, -2], centers.reshape(len(centers), 14),
                           endpoints], 1)


def esn_first_zonotope(esn_params, origin, step, goal, nbr_world):
    """ESN's first social zonotope for an ego at ``origin`` (B, 2) taking ``step``
    (B, 2): center relative to the origin (B, 2) and generators (B, 2, 4), plus the
    whole output (B, 70) for the social path. ``nbr_world``: :func:`neighbour_summary`,
    pooled relative to each origin by the function training uses (the kind the weights
    take, szn.nbr_input_of)."""
    B = len(origin)
    kind = szn.nbr_input_of(esn_params)
    if nbr_world is None:
        nbr = np.zeros((B, szn.NBR_INPUTS[kind]))
    elif kind == 'mean':
        # the mean of the ego-relative summaries is the world mean minus the origin: one
        # row per origin instead of one per (origin, pedestrian) pair (the reach rows
        # call this at every evaluation of every SQP iteration)
        nbr = nbr_world[:, 4:].mean(0)[None] - np.tile(origin, 8)
    else:
        K = len(nbr_world)
        position = nbr_world[None, :, 0:2] - origin[:, None]              # (B, K, 2)
        velocity = np.broadcast_to(nbr_world[None, :, 2:4], position.shape)
        summary = nbr_world[None, :, 4:] - np.tile(origin, 8)[:, None]    # (B, K, 16)
        nbr = neighbour_input(kind, position.reshape(-1, 2), velocity.reshape(-1, 2),
                              summary.reshape(-1, 16), np.repeat(np.arange(B), K), B)
    out = szn.esn_decode(esn_params, NUMPY, nbr, goal[None] - origin, step,
                         np.zeros((B, szn.N_Z)))
    centers, gens = szn.decode_numpy(out)
    return centers[:, 0], gens[:, 0], out


def reach_residual(center_rel, generators, step) -> np.ndarray:
    """A step - b of Z(center_rel, generators): all <= 0 iff the step is inside (B, 2n)."""
    A, b = halfspace(center_rel, generators)
    return containment_residual(A, b, step)


def avoid_halfspace(ped_centers, ped_generators, ego_generators):
    """Half-space form (A, b) and generators G of Z(c_k, [G_k, G_ego...]), the set the
    ego CoM must stay out of (paper Prop. 1, constraint avoid)."""
    G = np.concatenate([ped_generators, np.broadcast_to(
        ego_generators, ped_generators.shape[:-1] + ego_generators.shape[-1:])], -1)
    A, b = halfspace(ped_centers, G)
    return A, b, G


def avoid_faces(ped_centers, ped_generators, ego_generators, point):
    """Facet values A p - b of Z(c_k, [G_k, G_ego...]) at the ego CoM, and A; the ego is
    clear of pedestrian k iff the largest value is > 0 (paper Prop. 1, constraint avoid)."""
    A, b, G = avoid_halfspace(ped_centers, ped_generators, ego_generators)
    return facet_values(A, b, G, point), A
