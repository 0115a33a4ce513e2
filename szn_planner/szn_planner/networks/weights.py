"""SZN weight files: ``.npz`` of float64 arrays plus a JSON card, never pickle.

Layout: one array per parameter (``'<block>.<layer>.W'``, ``'<block>.<layer>.b'``),
``'__model__'`` (``'ppn'`` or ``'esn'``) and ``'__card__'`` (UTF-8 bytes of a JSON
document: training config, data hashes, validation metrics). Compressed; loaded with
``allow_pickle=False``.
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from .szn import ARCHITECTURES, constant_velocity_skip, nbr_input_of, \
    next_step_skip, param_shapes


class WeightFileError(ValueError):
    """A weight file is missing, malformed or for another architecture."""


def init_params(model: str, seed: int, nbr_input: str = 'mean', linear_skip: bool = False,
                point_head: bool = False) -> dict[str, np.ndarray]:
    """PyTorch-default uniform initialisation (+-1/sqrt(fan_in)), reproducible from a seed
    (ESN: ``nbr_input`` picks E_future's input, szn.NBR_INPUTS; ``linear_skip`` adds PPN's
    P_cv / ESN's S_cv block, initialised to constant velocity; ``point_head`` PPN's
    P_point, drawn after the rest so that the other blocks do not depend on it)."""
    rng = np.random.default_rng(seed)
    params = {}
    shapes = param_shapes(model, nbr_input)
    if point_head:
        shapes.update({k: v for k, v in param_shapes(model, point_head=True).items()
                       if k.startswith('P_point.')})
    for name, shape in shapes.items():
        fan_in = shape[1] if len(shape) == 2 else shapes[name[:-1] + 'W'][1]
        bound = 1.0 / np.sqrt(fan_in)
        params[name] = rng.uniform(-bound, bound, size=shape)
    if model == 'ppn' and linear_skip:
        params['P_cv.0.W'], params['P_cv.0.b'] = constant_velocity_skip()
    if model == 'esn' and linear_skip:
        params['S_cv.0.W'], params['S_cv.0.b'] = next_step_skip()
    return params


def save_weights(path: Path, model: str, params: dict[str, Any], card: dict) -> None:
    """Write ``params`` (numpy arrays or torch tensors) and the card to ``path``."""
    arrays = {name: np.asarray(_to_numpy(value), dtype=np.float64)
              for name, value in params.items()}
    _check(model, arrays, str(path))
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    card_bytes = np.frombuffer(json.dumps(card).encode('utf-8'), dtype=np.uint8)
    np.savez_compressed(path, __model__=np.array(model), __card__=card_bytes, **arrays)


def load_weights(path: Path) -> tuple[str, dict[str, np.ndarray], dict]:
    """Read a weight file: (model name, float64 parameters, card)."""
    from szn_util.safe_npz import load_npz       # empty, cut, bad CRC, .npy: one line
    path = Path(path)
    try:
        data = load_npz(path, 'weight file')
    except ValueError as exc:
        raise WeightFileError(str(exc)) from None
    try:
        model = str(data['__model__'])
        raw = data['__card__']
        card = json.loads(raw.tobytes().decode('utf-8') if raw.dtype == np.uint8
                          else str(raw))
        params = {k: data[k].astype(np.float64) for k in data if not k.startswith('__')}
    except (KeyError, ValueError, TypeError) as exc:
        raise WeightFileError(f'{path} is not an SZN weight file: '
                              f'{type(exc).__name__} {str(exc)[:100]}') from None
    _check(model, params, str(path))
    return model, params, card


def _check(model: str, params: dict[str, np.ndarray], where: str) -> None:
    if model not in ARCHITECTURES:
        raise WeightFileError(f'{where}: unknown model {model!r}')
    kind = 'mean'
    if model == 'esn' and getattr(params.get('E_future.0.W'), 'ndim', 0) == 2:
        try:
            kind = nbr_input_of(params)
        except ValueError as exc:
            raise WeightFileError(f'{where}: {exc}') from None
    want = param_shapes(model, kind, linear_skip='P_cv.0.W' in params or 'S_cv.0.W' in params,
                        point_head='P_point.0.W' in params)
    if set(params) != set(want):
        raise WeightFileError(f'{where}: parameters do not match {model}: missing '
                              f'{sorted(set(want) - set(params))}, extra '
                              f'{sorted(set(params) - set(want))}')
    for name, shape in want.items():
        if params[name].shape != shape:
            raise WeightFileError(f'{where}: {name} has shape {params[name].shape}, '
                                  f'expected {shape}')
        if not np.all(np.isfinite(params[name])):
            raise WeightFileError(f'{where}: {name} holds NaN or inf')


def _to_numpy(value: Any) -> np.ndarray:
    if hasattr(value, 'detach'):
        return value.detach().cpu().numpy()
    return np.asarray(value)
