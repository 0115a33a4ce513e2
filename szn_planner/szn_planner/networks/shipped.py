"""Where the trained weights shipped with szn_planner live."""
from __future__ import annotations

from pathlib import Path

SHIPPED = {
    'ppn': 'ppn_univ.npz',          # pedestrian prediction, UNIV held out
    'esn': 'esn_univ.npz',          # ego social network with the STL losses
    'esn_nostl': 'esn_univ_nostl.npz',  # the same without the STL losses (ablation)
    'esn_nonbr': 'esn_univ_nonbr.npz',  # the same trained without neighbours (ablation)
}


def weights_dir() -> Path:
    """The installed share/szn_planner/weights, else the source tree's weights/."""
    try:
        from ament_index_python.packages import get_package_share_directory
        share = Path(get_package_share_directory('szn_planner')) / 'weights'
        if share.is_dir():
            return share
    except Exception:  # not built or no ament index: fall back to the source tree
        pass
    return Path(__file__).resolve().parents[2] / 'weights'


def resolve(model_or_path: str) -> Path:
    """A shipped model name (a key of SHIPPED) or a path to a weight file."""
    if model_or_path in SHIPPED:
        return weights_dir() / SHIPPED[model_or_path]
    return Path(model_or_path)
