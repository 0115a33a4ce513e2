"""Walking-benchmark figures (like the paper's hardware figure): heading tracking, velocity
tracking and the CoM path with the footprints."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from szn_bench.walking.walk_test import Record

FOOT_LENGTH, FOOT_WIDTH = 0.235, 0.08     # [m]
FOOT_CENTER = 0.03                        # foot centre ahead of the ankle [m]


def plot_record(rec: Record, path: Path) -> Path:
    """Write one condition's three-panel figure to ``path`` (PNG)."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    a = rec.arrays()
    k = np.arange(1, len(rec.velocity) + 1)
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
    ax[0].plot(k, np.unwrap(a['heading_ref']), 'k--', label='commanded')
    ax[0].plot(k, np.unwrap(a['heading']), 'C0', label='achieved (torso)')
    ax[0].set(xlabel='touchdown', ylabel='heading [rad]', title='heading tracking')
    ax[0].legend()
    ax[1].step(k, a['velocity_cmd'], 'k--', where='mid', label='commanded $v_{q+1}$')
    ax[1].plot(k, a['velocity'], 'C1.-', label='achieved at touchdown')
    ax[1].set(xlabel='touchdown', ylabel='sagittal CoM velocity [m/s]',
              title='velocity tracking')
    if rec.push_step >= 0:
        for axis in ax[:2]:
            axis.axvline(rec.push_step + 0.5, color='C3', ls=':', label='push')
    ax[1].legend()
    if len(a['com']):
        ax[2].plot(a['com'][:, 0], a['com'][:, 1], 'k.-', ms=3, lw=0.8,
                   label='CoM at touchdown')
        for x, y, yaw, side in a['foot']:
            c, s = np.cos(yaw), np.sin(yaw)
            corners = np.array([[FOOT_CENTER + sx * FOOT_LENGTH / 2, sy * FOOT_WIDTH / 2]
                                for sx, sy in ((1, 1), (1, -1), (-1, -1), (-1, 1))])
            world = corners @ np.array([[c, s], [-s, c]]) + (x, y)
            ax[2].add_patch(Polygon(world, closed=True, alpha=0.5,
                                    color='C0' if side == 0 else 'C3'))
        ax[2].set_aspect('equal', adjustable='datalim')
    ax[2].set(xlabel='x [m]', ylabel='y [m]',
              title='CoM path and footprints (blue left, red right)')
    title = rec.name + ('  (FELL at %.1f s)' % rec.fall_time if rec.fell else '')
    fig.suptitle(title)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path
