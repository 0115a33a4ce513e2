"""Vertices of a 2-D zonotope, for drawing (markers, plots)."""
from __future__ import annotations

import numpy as np


def vertices(c: np.ndarray, G: np.ndarray) -> np.ndarray:
    """The 2 n_G vertices of Z(c, G) in counter-clockwise order, (2 n_G, 2).

    Degenerate (zero) generators are dropped; a zonotope with none is its center.
    """
    G = np.asarray(G, dtype=np.float64)
    G = G[:, np.linalg.norm(G, axis=0) > 1e-12]
    if G.shape[1] == 0:
        return np.asarray(c, dtype=np.float64)[None]
    # orient every generator into the upper half plane, then sort by angle
    flip = (G[1] < 0) | ((G[1] == 0) & (G[0] < 0))
    G = np.where(flip, -G, G)
    G = G[:, np.argsort(np.arctan2(G[1], G[0]))]
    pts = [np.asarray(c) - G.sum(axis=1)]
    for g in G.T:
        pts.append(pts[-1] + 2 * g)
    for g in G.T[:-1]:
        pts.append(pts[-1] - 2 * g)
    return np.array(pts)
