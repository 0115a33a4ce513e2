"""Figures of `szn eval`: per-horizon error (paper Fig. a), STL violins, zonotope examples."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ..zonotope_vertices import vertices


def plot_eval(folder: Path, model: str, metrics: dict, dump: dict, samples,
              compare: dict | None = None) -> list[Path]:
    """Write the PNGs for one evaluation; returns their paths.

    ``compare`` is the dump of the ESN trained without the STL losses, for the violins.
    """
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    horizon = np.arange(1, 8)
    fig, ax = plt.subplots(figsize=(5, 3.5))
    main = metrics['z0'] if model == 'ppn' else metrics['z0_gt_neighbours']
    ax.plot(horizon, main['per_horizon'], 'o-', label=f'{model.upper()} z=0')
    ax.plot(horizon, metrics['constant_velocity']['per_horizon'], 's--',
            label='constant velocity')
    ax.set_xlabel('prediction step (midpoint index)')
    ax.set_ylabel('displacement error [m]')
    ax.set_title(f'{model.upper()}: ADE {main["ade"]:.3f} m, FDE {main["fde"]:.3f} m')
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    paths.append(folder / f'{model}_per_horizon_error.png')
    fig.savefig(paths[-1], dpi=120)
    plt.close(fig)

    if model == 'esn':
        fig, axes = plt.subplots(1, 2, figsize=(7, 3.5))
        for ax, key, unit in zip(axes, ('vel', 'heading'), ('m/s', 'rad')):
            data = [dump[f'stl_rho_{key}']]
            labels = ['with STL']
            if compare is not None:
                labels.append('without STL')
                data.append(compare[f'stl_rho_{key}'])
            ax.violinplot([np.clip(d, -2, 2) for d in data], showmedians=True)
            ax.axhline(0, color='r', lw=0.8)
            ax.set_xticks(range(1, len(labels) + 1), labels)
            ax.set_title(f'rho(phi_{key}) [{unit}], < 0 violated', fontsize=9)
        fig.tight_layout()
        paths.append(folder / 'esn_stl_violins.png')
        fig.savefig(paths[-1], dpi=120)
        plt.close(fig)

    fig, ax = plt.subplots(figsize=(5, 5))
    idx = int(np.argmax(samples.n_neighbours)) if model == 'esn' else 0
    centers, gens = dump['centers'][idx], dump['generators'][idx]
    for c, G in zip(centers, gens):
        ax.add_patch(Polygon(vertices(c, G), closed=True, alpha=0.25, color='C0'))
    ax.plot(*dump['gt_future'][idx].T, 'k.-', label='ground truth')
    ax.plot(*centers.T, 'C0o', label='zonotope centers')
    ax.set_aspect('equal')
    ax.legend()
    sample = idx if model == 'esn' else int(dump['owner'][idx])
    ax.set_title(f'{model.upper()} zonotopes, {samples.scene[sample]} '
                 f'frame {samples.frame[sample]}')
    paths.append(folder / f'{model}_zonotopes_example.png')
    fig.savefig(paths[-1], dpi=120)
    plt.close(fig)
    return paths
