"""Hostile launch files give one short line and exit code 2, quickly: invalid UTF-8,
20,000 nested levels, an alias bomb, huge values and keys (szn_util.safe_yaml, used by
the launch-file loader)."""
from __future__ import annotations

import subprocess
import time
from pathlib import Path

import pytest

from szn_cli.launch.spec import LaunchError, load
from szn_util.safe_yaml import YamlFileError, load_yaml, loads_yaml, short

NODE = 'nodes: [{package: a, executable: b}]\n'
# nine levels of ten references: 1e9 entries once expanded
BOMB = 'a: &a [x, x, x, x, x, x, x, x, x, x]\n' + ''.join(
    f'{chr(98 + i)}: &{chr(98 + i)} [' + ', '.join([f'*{chr(97 + i)}'] * 10) + ']\n'
    for i in range(8)) + 'nodes: [*i]\n'


def write(tmp_path: Path, data: bytes | str) -> Path:
    path = tmp_path / 'bad.yaml'
    path.write_bytes(data.encode() if isinstance(data, str) else data)
    return path


@pytest.mark.parametrize('data, message', [
    (b'description: caf\xe9\n' + NODE.encode(), r'not UTF-8 text \(byte 16'),
    ('nodes: ' + '[' * 20_000 + ']' * 20_000 + '\n', 'nested deeper than 64 levels'),
    ('x: ' + '{a: ' * 5_000 + '1' + '}' * 5_000 + '\n' + NODE, 'nested deeper than 64'),
    (BOMB, r'aliases \(\*a\) are not allowed \(line 2'),
    ('base: &n {package: a, executable: b}\nnodes: [*n]\n', r'aliases \(\*n\)'),
    ('nodes: [\n', 'not valid YAML: .*line 2'),
])
def test_hostile_yaml_is_one_line_and_quick(tmp_path: Path, data, message: str) -> None:
    t0 = time.monotonic()
    with pytest.raises(LaunchError, match=message) as info:
        load(write(tmp_path, data))
    assert time.monotonic() - t0 < 5.0
    assert '\n' not in str(info.value) and len(str(info.value)) < 300


def test_values_and_keys_in_errors_are_cut_short(tmp_path: Path) -> None:
    for text in (f'use_sim_time: "{"x" * 100_000}"\n' + NODE,
                 f'{"k" * 100_000}: 1\n' + NODE,
                 'goal: {position: [' + ', '.join(['1.0'] * 50_000) + ']}\n' + NODE):
        with pytest.raises(LaunchError) as info:
            load(write(tmp_path, text))
        assert len(str(info.value)) < 400, str(info.value)[:500]


def test_size_limit_and_missing_file(tmp_path: Path) -> None:
    big = write(tmp_path, 'description: ' + 'x' * (1 << 20) + '\n')
    with pytest.raises(YamlFileError, match='larger than'):
        load_yaml(big)
    with pytest.raises(YamlFileError, match='cannot read'):
        load_yaml(tmp_path / 'missing.yaml')
    assert load_yaml(write(tmp_path, 'a: [1, {b: 2.5}]\n')) == {'a': [1, {'b': 2.5}]}
    assert loads_yaml('3') == 3 and loads_yaml('') is None
    assert short('x' * 200) == "'" + 'x' * 76 + '...' and short(1.5) == '1.5'


def test_the_launcher_prints_one_line_for_a_hostile_file(tmp_path: Path) -> None:
    for data in (b'\xff\xfe' + NODE.encode(), BOMB, 'nodes: ' + '[' * 20_000):
        t0 = time.monotonic()
        proc = subprocess.run(['szn', 'launch', str(write(tmp_path, data)), '--print'],
                              capture_output=True, text=True, timeout=120)
        lines = proc.stderr.strip().splitlines()
        assert proc.returncode == 2 and len(lines) == 1, proc.stderr[-2000:]
        assert lines[0].startswith('szn launch: error: ') and time.monotonic() - t0 < 30
