"""Where the workspace and its data are: the paths every command resolves the same way."""
from __future__ import annotations

import os
from pathlib import Path


def workspace_root() -> Path | None:
    """The workspace root from ``SZN_WORKSPACE`` (set by env.sh), if it looks like one."""
    root = os.environ.get('SZN_WORKSPACE')
    if root and (Path(root) / 'env.sh').is_file():
        return Path(root)
    return None


def default_data_dir(root: Path | None) -> Path | None:
    """``SZN_DATA_DIR``, else ``../shared/datasets/eth_ucy`` next to the workspace."""
    if os.environ.get('SZN_DATA_DIR'):
        return Path(os.environ['SZN_DATA_DIR'])
    return root.parent / 'shared' / 'datasets' / 'eth_ucy' if root else None
