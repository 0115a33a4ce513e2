"""The handful of array operations the SZN forward pass needs, for three backends.

The network code in :mod:`szn_planner.networks.szn` is written once against this
interface, so training (torch), fast evaluation (numpy) and the planner's NLP (CasADi
symbols) all run the same arithmetic from the same weight file.

Layouts: torch and numpy take row vectors, batched along leading axes (``x[..., n]``);
CasADi takes column vectors (``x`` of shape ``(n, 1)``), one sample at a time.
"""
from __future__ import annotations

from typing import Any, Sequence

import numpy as np


class NumpyOps:
    """numpy arrays, shape (..., n)."""

    name = 'numpy'

    @staticmethod
    def linear(x, W, b):
        return x @ W.T + b

    @staticmethod
    def relu(x):
        return np.maximum(x, 0.0)

    @staticmethod
    def cat(xs: Sequence[Any]):
        return np.concatenate(xs, axis=-1)

    @staticmethod
    def take(x, start: int, stop: int):
        return x[..., start:stop]

    @staticmethod
    def exp(x):
        return np.exp(x)


class TorchOps(NumpyOps):
    """torch tensors, shape (..., n); linear and take are numpy's (same operators)."""

    name = 'torch'

    @staticmethod
    def relu(x):
        import torch
        return torch.relu(x)

    @staticmethod
    def cat(xs: Sequence[Any]):
        import torch
        return torch.cat(list(xs), dim=-1)

    @staticmethod
    def exp(x):
        import torch
        return torch.exp(x)


class CasadiOps:
    """CasADi SX/MX/DM column vectors, shape (n, 1); weights stay numeric (DM)."""

    name = 'casadi'

    @staticmethod
    def linear(x, W, b):
        import casadi as ca
        return ca.mtimes(ca.DM(W), x) + ca.DM(b)

    @staticmethod
    def relu(x):
        import casadi as ca
        return ca.fmax(x, 0)

    @staticmethod
    def cat(xs: Sequence[Any]):
        import casadi as ca
        return ca.vertcat(*xs)

    @staticmethod
    def take(x, start: int, stop: int):
        return x[start:stop]

    @staticmethod
    def exp(x):
        import casadi as ca
        return ca.exp(x)


NUMPY, TORCH, CASADI = NumpyOps(), TorchOps(), CasadiOps()
