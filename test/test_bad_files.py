"""Broken weight and model-error GP files give one clear line and a non-zero exit, never
a traceback: zero bytes, cut short, a flipped byte (bad CRC), a ``.npy`` renamed ``.npz``,
the wrong kind of file, missing (EOFError, BadZipFile, TypeError, KeyError and
FileNotFoundError tracebacks before). Checked at the loaders (szn_util.safe_npz,
load_weights, load_model_error_gp), at `szn eval --model` and at the nodes' parameters
(`weights:=`, `esn_weights:=`, `model_error_gp:=`)."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from domains import domain

ROOT = Path(__file__).resolve().parents[1]
WEIGHTS = ROOT / 'szn_planner' / 'weights'
PPN = WEIGHTS / 'ppn_univ.npz'
GP = ROOT / 'szn_description' / 'config' / 'model_error_gp.npz'
ENV = {**os.environ, 'OMP_NUM_THREADS': '1', 'ROS_DOMAIN_ID': str(domain())}


def broken(tmp_path: Path, source: Path, kind: str) -> Path:
    """A damaged copy of ``source`` (kind: empty | cut | crc | npy | missing | dir)."""
    path = tmp_path / f'{kind}_{source.name}'
    data = source.read_bytes()
    if kind == 'empty':
        path.write_bytes(b'')
    elif kind == 'cut':
        path.write_bytes(data[:len(data) // 2])
    elif kind == 'crc':                      # one byte inside the first member's data
        flipped = bytearray(data)
        flipped[200] ^= 0xFF
        path.write_bytes(bytes(flipped))
    elif kind == 'npy':
        np.save(tmp_path / 'array.npy', np.zeros((3, 4)))
        (tmp_path / 'array.npy').rename(path)
    elif kind == 'dir':
        path.mkdir()
    return path


KINDS = ['empty', 'cut', 'crc', 'npy', 'missing', 'dir']


@pytest.mark.parametrize('kind', KINDS)
def test_load_npz_says_what_is_wrong_in_one_line(tmp_path: Path, kind: str) -> None:
    from szn_util.safe_npz import NpzFileError, load_npz
    with pytest.raises(NpzFileError) as info:
        load_npz(broken(tmp_path, PPN, kind), 'weight file')
    text = str(info.value)
    assert '\n' not in text and len(text) < 400 and 'weight file' in text
    assert {'empty': 'empty (0 bytes)', 'cut': 'not a readable .npz', 'crc': 'damaged',
            'npy': 'single .npy array', 'missing': 'does not exist',
            'dir': 'directory'}[kind] in text, text


@pytest.mark.parametrize('kind', KINDS)
def test_load_weights_and_the_gp_refuse_broken_files(tmp_path: Path, kind: str) -> None:
    from szn_planner.model_error import load_model_error_gp
    from szn_planner.networks.weights import WeightFileError, load_weights
    with pytest.raises(WeightFileError):
        load_weights(broken(tmp_path, PPN, kind))
    with pytest.raises(ValueError) as info:
        load_model_error_gp(broken(tmp_path, GP, kind))
    assert 'model-error GP file' in str(info.value)


def test_the_wrong_kind_of_file_is_named(tmp_path: Path) -> None:
    from szn_planner.model_error import load_model_error_gp
    from szn_planner.networks.weights import WeightFileError, load_weights
    with pytest.raises(ValueError, match='is not a model-error GP file'):
        load_model_error_gp(PPN)                   # a weight file given as the GP
    with pytest.raises(WeightFileError, match='is not an SZN weight file'):
        load_weights(GP)
    pickled = tmp_path / 'objects.npz'
    np.savez(pickled, a=np.array([{'x': 1}], dtype=object))
    with pytest.raises(WeightFileError, match='damaged'):
        load_weights(pickled)                      # object arrays would need pickle
    assert load_model_error_gp(GP).predict_mean([0.3, 0.4, 0.0]).shape == (1, 2)


def one_line_and_code(argv: list[str], code: int, pattern: str) -> str:
    proc = subprocess.run(argv, capture_output=True, text=True, timeout=180, env=ENV)
    text = (proc.stdout + proc.stderr).strip()
    assert proc.returncode == code and 'Traceback' not in text, text[-3000:]
    assert len(text.splitlines()) == 1 and pattern in text, text[-3000:]
    return text


def test_szn_eval_with_a_broken_model_is_one_line(tmp_path: Path) -> None:
    for kind in ('empty', 'crc', 'npy'):
        one_line_and_code(['szn', 'eval', '--heldout', 'univ', '--model',
                           str(broken(tmp_path, PPN, kind))], 2, 'szn eval: weight file')


@pytest.mark.parametrize('node, parameter, source, kind', [
    ('szn_prediction', 'weights', PPN, 'cut'),
    ('szn_mpc', 'esn_weights', WEIGHTS / 'esn_univ.npz', 'empty'),
    ('szn_mpc', 'model_error_gp', GP, 'crc'),
    ('szn_mpc', 'model_error_gp', GP, 'missing'),
    ('szn_mpc', 'model_error_gp', PPN, 'wrong kind'),
])
def test_a_node_given_a_broken_file_is_one_fatal_line(tmp_path: Path, node: str,
                                                      parameter: str, source: Path,
                                                      kind: str) -> None:
    path = source if kind == 'wrong kind' else broken(tmp_path, source, kind)
    text = one_line_and_code(['szn', 'run', 'szn_planner', node, '--ros-args', '-p',
                              f'{parameter}:={path}'], 2, '[FATAL]')
    assert str(path) in text
