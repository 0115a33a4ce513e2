"""A tiny synthetic ETH/UCY-format dataset, so the tests need no real data."""

import json
import os
from pathlib import Path

import numpy as np
import pytest

# Test isolation: this package's tests talk DDS on a ROS domain of their own (colcon tests
# the packages in parallel, and one package's LipStates reached another's planner node;
# nor should a test ever reach a graph the user runs). Tests that need a domain per test
# still set their own.
os.environ['ROS_DOMAIN_ID'] = '24'


@pytest.fixture
def context():
    """An rclpy context of its own for a test's nodes."""
    import rclpy
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    yield ctx
    rclpy.shutdown(context=ctx)


def write_scene(path: Path, seed: int, n_peds: int = 12, n_frames: int = 40) -> None:
    """Pedestrians walking straight lines with small noise, in the dataset's format."""
    rng = np.random.default_rng(seed)
    rows = []
    for ped in range(n_peds):
        start = rng.integers(0, 10)
        length = rng.integers(18, n_frames - start)
        p0 = rng.uniform(0, 6, size=2)
        v = rng.normal(0, 0.4, size=2)
        for k in range(length):
            x, y = p0 + v * k + rng.normal(0, 0.01, size=2)
            rows.append((10 * (start + k), ped + 1, x, y))
    rows.sort()
    path.write_text(''.join(f'{f:.1f}\t{p:.1f}\t{x:.6f}\t{y:.6f}\n' for f, p, x, y in rows))


@pytest.fixture(scope='session')
def tiny_data(tmp_path_factory) -> Path:
    """A data folder with splits.json and a 'univ' split of synthetic scenes."""
    root = tmp_path_factory.mktemp('eth_ucy')
    splits = {'univ': {}}
    for split, seeds in (('train', (1, 2)), ('val', (3,)), ('test', (4,))):
        (root / 'univ' / split).mkdir(parents=True)
        files = []
        for seed in seeds:
            rel = f'univ/{split}/scene{seed}.txt'
            write_scene(root / rel, seed)
            files.append(rel)
        splits['univ'][split] = files
    (root / 'splits.json').write_text(json.dumps({'splits': splits}))
    return root
