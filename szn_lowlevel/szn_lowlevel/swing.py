"""Swing-foot trajectory: cosine in the ground plane, quadratic height profile."""
from __future__ import annotations

import math

import numpy as np


def swing_point(s: float, start, target, clearance: float, land_depth: float = 0.005):
    """Swing foot position and velocity factor at phase s in [0, 1].

    Returns (position [m], d position / ds [m]): the plane moves by (1 - cos(pi s)) / 2
    from ``start`` to ``target`` (zero velocity at both ends); the height is ``clearance``
    times the square of the quadratic bump 4 s (1 - s) above the straight line between the
    two heights (squared so that the foot lifts and lands without vertical speed) and ends
    ``land_depth`` below the target so that the foot really lands.
    """
    s = min(max(s, 0.0), 1.0)
    start, target = np.asarray(start, float), np.asarray(target, float)
    w = 0.5 * (1.0 - math.cos(math.pi * s))
    dw = 0.5 * math.pi * math.sin(math.pi * s)
    p = start + w * (target - start)
    dp = dw * (target - start)
    bump = 4.0 * s * (1.0 - s)
    p[2] = start[2] + s * (target[2] - start[2]) + clearance * bump * bump - land_depth * s * s
    dp[2] = (target[2] - start[2] + clearance * 2.0 * bump * 4.0 * (1.0 - 2.0 * s)
             - 2.0 * land_depth * s)
    return p, dp


def smooth(s: float) -> tuple[float, float]:
    """Cosine blend 0 -> 1 over s in [0, 1] and its derivative."""
    s = min(max(s, 0.0), 1.0)
    return 0.5 * (1.0 - math.cos(math.pi * s)), 0.5 * math.pi * math.sin(math.pi * s)
