"""Reader of the model-error GP of the planner's LIP (G_mu, paper Sec. VII-B), numpy only.
The GP file is part of the robot's description (``szn_description/config/``).

The GP is fitted by ``szn train-gp`` (szn_bench: walking runs of the MuJoCo robot,
scikit-learn) and stored as npz arrays only (training inputs, normalisation, kernel
hyperparameters, alpha; no pickle). Inputs per step q: (v_q measured at the touchdown,
commanded v_{q+1}, commanded heading change); outputs: actual CoM at the next touchdown
minus the LIP prediction, in the heading frame of step q (sagittal, lateral) [m].
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

INPUTS = ('v_current', 'v_command', 'heading_change')        # [m/s], [m/s], [rad]
OUTPUTS = ('sagittal_error', 'lateral_error')                # [m]
FORMAT = 'szn_model_error_gp/1'


SHIPPED = 'config/model_error_gp.npz'


def shipped_gp() -> Path:
    """The GP shipped with the robot description (share/szn_description/config/
    model_error_gp.npz), else the one next to its sources (a source checkout)."""
    from szn_description.robot_envelope import shipped_path
    return shipped_path(SHIPPED)


@dataclass
class _OutputGP:
    constant: float
    length_scale: np.ndarray
    noise: float
    y_mean: float
    y_std: float
    alpha: np.ndarray
    L: np.ndarray | None = None      # Cholesky factor of K + noise I, made on first use


class ModelErrorGP:
    """The LIP model-error GP: ``predict(x)`` gives the mean and std [m] of (sagittal,
    lateral) error for inputs x = (v_current [m/s], v_command [m/s], heading_change [rad]).

    The mean needs only alpha (microseconds: the planner asks for it every solve); the
    Cholesky factor for the std is computed the first time a std is asked for.
    """

    def __init__(self, arrays: dict):
        if str(arrays['format']) != FORMAT:
            raise ValueError(f'not a model-error GP file (format {arrays["format"]!s})')
        self.X = np.asarray(arrays['X'], float)
        self.outputs = [
            _OutputGP(float(arrays[f'{name}/constant']),
                      np.asarray(arrays[f'{name}/length_scale'], float),
                      float(arrays[f'{name}/noise']), float(arrays[f'{name}/y_mean']),
                      float(arrays[f'{name}/y_std']), np.asarray(arrays[f'{name}/alpha'], float))
            for name in OUTPUTS]

    @staticmethod
    def _k(A: np.ndarray, B: np.ndarray, c: float, ls: np.ndarray) -> np.ndarray:
        d = (A[:, None, :] - B[None, :, :]) / ls
        return c * np.exp(-0.5 * np.sum(d * d, axis=-1))

    @staticmethod
    def _inputs(x) -> np.ndarray:
        x = np.atleast_2d(np.asarray(x, float))
        if x.shape[1] != 3 or not np.all(np.isfinite(x)):
            raise ValueError('GP input must be finite (v_current, v_command, heading_change)')
        return x

    def predict_mean(self, x) -> np.ndarray:
        """Mean [m] of the (sagittal, lateral) model error, (n, 2)."""
        x = self._inputs(x)
        return np.stack([(self._k(x, self.X, g.constant, g.length_scale) @ g.alpha) * g.y_std
                         + g.y_mean for g in self.outputs], axis=1)

    def predict(self, x, include_noise: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """Mean and std, each (n, 2) [m], for x of shape (3,) or (n, 3). With
        ``include_noise`` the std is that of an observed step (as sklearn's predict)."""
        from scipy.linalg import cholesky, solve_triangular
        x = self._inputs(x)
        std = np.zeros((len(x), 2))
        for j, g in enumerate(self.outputs):
            if g.L is None:
                K = self._k(self.X, self.X, g.constant, g.length_scale)
                g.L = cholesky(K + g.noise * np.eye(len(self.X)), lower=True)
            Ks = self._k(x, self.X, g.constant, g.length_scale)
            v = solve_triangular(g.L, Ks.T, lower=True)
            var = g.constant + (g.noise if include_noise else 0.0) - np.sum(v * v, axis=0)
            std[:, j] = np.sqrt(np.maximum(var, 0.0)) * g.y_std
        return self.predict_mean(x), std

    def predict_std(self, x, include_noise: bool = True) -> np.ndarray:
        """Std [m] of the (sagittal, lateral) model error, (n, 2)."""
        return self.predict(x, include_noise)[1]


def load_model_error_gp(path: str | Path | None = None) -> ModelErrorGP:
    """Load a model-error GP file (default: the shipped one); no pickle is ever loaded.
    ValueError (one line, naming the file) for a missing, damaged or wrong file."""
    from szn_util.safe_npz import load_npz       # empty, cut, bad CRC, .npy: one line
    path = Path(path or shipped_gp())
    arrays = load_npz(path, 'model-error GP file')
    try:
        return ModelErrorGP(arrays)
    except (KeyError, ValueError, TypeError, IndexError) as exc:
        raise ValueError(f'{path} is not a model-error GP file ({FORMAT}): '
                         f'{type(exc).__name__} {str(exc)[:100]}') from None
