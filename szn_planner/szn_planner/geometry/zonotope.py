"""2-D zonotopes Z = {c + G beta : ||beta||_inf <= 1} (paper Sec. V-C), batched.

Works on numpy arrays and torch tensors alike (only operators and methods both share):
centers ``c`` of shape (..., 2), generators ``G`` of shape (..., 2, n_G) (one generator
per column, the layout of ``szn_msgs/Zonotope``).
"""
from __future__ import annotations

from functools import lru_cache

EPS = 1e-9  # [m] below this a generator counts as degenerate


def _abs(x):
    return abs(x)


def halfspace(c, G, eps: float = EPS):
    """Half-space form {p : A p <= b} of a 2-D zonotope (paper Prop. 2).

    Row i of A is the unit normal [-g_y, g_x]/|g| of generator i, then the same rows
    negated: A has shape (..., 2 n_G, 2) and b (..., 2 n_G). A degenerate generator
    (|g| < eps) gives an all-zero row with b = 0, a constraint that always holds.
    """
    gx, gy = G[..., 0, :], G[..., 1, :]
    length = (gx * gx + gy * gy) ** 0.5
    scale = 1.0 / (length + eps) * (length > eps)
    nx, ny = -gy * scale, gx * scale                              # (..., n_G)
    # |n_i . g_j| summed over j: the support of the generator part along n_i
    proj = nx[..., :, None] * gx[..., None, :] + ny[..., :, None] * gy[..., None, :]
    support = _abs(proj).sum(-1)                                  # (..., n_G)
    offset = nx * c[..., 0, None] + ny * c[..., 1, None]          # (..., n_G)
    A = _stack_rows(nx, ny)
    b = _concat([offset + support, -offset + support], -1)
    return A, b


def _stack_rows(nx, ny):
    """[[nx, ny]; [-nx, -ny]] as (..., 2 n_G, 2)."""
    top = _xp(nx).stack([nx, ny], -1)
    return _concat([top, -top], -2)


def _xp(x):
    """The array module of x: torch for tensors, numpy otherwise."""
    if hasattr(x, 'detach'):
        import torch
        return torch
    import numpy
    return numpy


def _concat(xs, axis: int):
    return _xp(xs[0]).concatenate(xs, axis)


def containment_residual(A, b, p):
    """A p - b for points p (..., 2): every entry <= 0 iff p is in the zonotope."""
    # written out for 2-D: ~7x faster than (A * p[..., None, :]).sum(-1) on large batches
    return A[..., 0] * p[..., 0, None] + A[..., 1] * p[..., 1, None] - b


def facet_values(A, b, G, p, eps: float = EPS):
    """A p - b with the rows of degenerate generators at -inf: their all-zero rows say
    nothing about where p is, so they must never be the max (0 would read "on the
    boundary" for a point deep inside)."""
    gx, gy = G[..., 0, :], G[..., 1, :]
    real = (gx * gx + gy * gy) ** 0.5 > eps
    real = _concat([real, real], -1)
    r = containment_residual(A, b, p)
    return _xp(r).where(real, r, -float('inf'))


def margin(c, G, p):
    """max(A p - b): negative inside the zonotope, zero on its boundary, positive outside
    (for normalised rows, the distance to the nearest facet plane)."""
    A, b = halfspace(c, G)
    r = facet_values(A, b, G, p)
    return r.amax(-1) if hasattr(r, 'detach') else r.max(axis=-1)


def contains(c, G, p, tol: float = 1e-12):
    """Whether each point p lies in its zonotope."""
    return margin(c, G, p) <= tol


def area(G):
    """Area of 2-D zonotopes: 4 * sum over generator pairs i < j of |det[g_i g_j]|."""
    gx, gy = G[..., 0, :], G[..., 1, :]
    det = gx[..., :, None] * gy[..., None, :] - gy[..., :, None] * gx[..., None, :]
    return 2.0 * _abs(det).sum((-1, -2)) if hasattr(det, 'detach') \
        else 2.0 * _abs(det).sum(axis=(-1, -2))


def minkowski_sum(c1, G1, c2, G2):
    """Z(c1, G1) + Z(c2, G2) = Z(c1 + c2, [G1 G2])."""
    return c1 + c2, _concat([G1, G2], -1)


def collision_margin(c1, G1, c2, G2):
    """Negative iff the zonotopes intersect (paper Prop. 1: c1 in Z(c2, [G1 G2])).

    The value is max(A c1 - b) of Z(c2, [G1 G2]); positive values are a clearance along
    the facet normals (the true separation distance is at least this).
    """
    _, G = minkowski_sum(c1, G1, c2, G2)
    return margin(c2, G, c1)


@lru_cache(maxsize=64)
def disc_generators(radius: float, n: int = 4):
    """Generators (2, n) of the regular 2n-gon zonotope centred at 0 whose inradius is
    ``radius``: the smallest such polygon that contains the disc of that radius.

    n equal generators at angles k pi / n give a half-width of L cot(pi / 2n) across
    every edge, so L = radius tan(pi / 2n) (n = 4: an octagon, corners 8 % out). The
    array is cached and read-only (the planner asks for it thousands of times a solve).
    """
    import numpy as np
    if not radius >= 0.0 or n < 2:
        raise ValueError(f'disc_generators: need radius >= 0 and n >= 2, got {radius}, {n}')
    L = radius * np.tan(np.pi / (2 * n))
    ang = np.arange(n) * np.pi / n
    G = np.stack([L * np.cos(ang), L * np.sin(ang)])
    G.flags.writeable = False
    return G
