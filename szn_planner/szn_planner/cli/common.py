"""Options shared by the learning subcommands."""
from __future__ import annotations

import argparse
from pathlib import Path


def default_data_dir() -> Path:
    """$SZN_DATA_DIR, else the workspace's data/eth_ucy (as szn doctor); the current
    folder stands for the workspace where env.sh was not sourced."""
    from szn_util.workspace import default_data_dir as doctor_default, workspace_root
    return doctor_default(workspace_root() or Path.cwd()) or Path('eth_ucy')


def add_data_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument('--data-dir', type=Path, default=None,
                        help='ETH/UCY folder with splits.json (default: $SZN_DATA_DIR, else '
                             'the splits shipped in data/eth_ucy)')
    parser.add_argument('--heldout', default='univ',
                        choices=['eth', 'hotel', 'univ', 'zara1', 'zara2'],
                        help='leave-one-out split: the scene held out for testing')


def limit_threads() -> None:
    """One torch thread: the SZN's MLPs are too small to gain from more, and two training
    runs side by side with two threads each were measured here 25x slower (OpenMP
    threads spinning against each other). One thread also keeps runs deterministic."""
    import torch
    torch.set_num_threads(1)
