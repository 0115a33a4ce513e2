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


# the ETH/UCY splits shipped in the repository (data/eth_ucy/README.md: origin, citations)
DATA_DIR = Path('data') / 'eth_ucy'


def default_data_dir(root: Path | None) -> Path | None:
    """``SZN_DATA_DIR``, else the ETH/UCY splits the workspace ships (``data/eth_ucy``)."""
    if os.environ.get('SZN_DATA_DIR'):
        return Path(os.environ['SZN_DATA_DIR'])
    return root / DATA_DIR if root else None
