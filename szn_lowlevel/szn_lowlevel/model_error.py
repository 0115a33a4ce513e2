"""GP model error of the planner's step-to-step LIP on the simulated robot.

Data: from walking runs with varied commands, per step q the input (v_q measured at the
touchdown, commanded v_{q+1}, commanded heading change) and the output (actual CoM at the
next touchdown - the LIP prediction of ``szn_planner.lip.step``), in the heading frame of
step q (sagittal, lateral) [m]. The LIP prediction uses the planner's notion of the
command: u_f = foot_for_velocity(v_q, v_cmd).

Fit: scikit-learn's GaussianProcessRegressor (constant * anisotropic RBF + white noise,
normalised targets), one per output. Stored as npz arrays only (no pickle): the training
inputs, the normalisation, the kernel hyperparameters and alpha; ``load_model_error_gp``
rebuilds the predictor with numpy alone.
"""
from __future__ import annotations

import json
import math
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

SHIPPED_GP = Path(__file__).parent / 'data' / 'model_error_gp.npz'
INPUTS = ('v_current', 'v_command', 'heading_change')        # [m/s], [m/s], [rad]
OUTPUTS = ('sagittal_error', 'lateral_error')                # [m]
FORMAT = 'szn_model_error_gp/1'
SKIP_STEPS = 3            # start transient excluded from the data [steps]


def random_schedule(steps: int, seed: int, v_max: float = 1.0, dv: float = 0.2,
                    turn_max: float = 0.2):
    """Commands of a random walk in speed (|change| <= dv per step) with random turns."""
    rng = np.random.default_rng(seed)
    v = np.zeros(steps + 2)
    for k in range(1, steps + 2):
        v[k] = np.clip(v[k - 1] + rng.uniform(-dv, dv), 0.0, v_max)
    turn = rng.uniform(-turn_max, turn_max, steps + 2) * (rng.random(steps + 2) < 0.6)
    from szn_lowlevel.controller import StepCommand
    return lambda k: StepCommand(float(v[min(k, steps + 1)]), float(turn[min(k, steps + 1)]))


def samples_from_record(rec, com_height: float = 0.95, step_duration: float = 0.4):
    """(inputs n x 3, outputs n x 2) from one run's touchdowns."""
    from szn_planner.lip import LipParams, foot_for_velocity, step
    p = LipParams(com_height=com_height, step_duration=step_duration)
    a = rec.arrays()
    X, Y = [], []
    for i in range(SKIP_STEPS, len(rec.velocity) - 1):
        x, y = a['com'][i, :2]
        v, theta = a['velocity'][i], a['heading'][i]
        v_cmd, dtheta = a['velocity_cmd'][i + 1], a['heading_change_cmd'][i + 1]
        u_f = foot_for_velocity(p, v, v_cmd)
        px, py, _, _ = step(p, (x, y, v, theta), (u_f, dtheta))
        d = a['com'][i + 1, :2] - (px, py)
        c, s = math.cos(theta), math.sin(theta)
        X.append((v, v_cmd, dtheta))
        Y.append((c * d[0] + s * d[1], -s * d[0] + c * d[1]))
    return np.array(X).reshape(-1, 3), np.array(Y).reshape(-1, 2)


def collect(runs: int, steps: int, seed: int, on_step=None):
    """Walk ``runs`` random-command runs of ``steps`` steps; return (X, Y, falls)."""
    from szn_lowlevel.benchmark import simulate
    Xs, Ys, falls = [], [], 0
    for r in range(runs):
        rec = simulate(f'gp{seed}_{r}', random_schedule(steps, seed * 1000 + r), steps,
                       on_step=on_step)
        falls += int(rec.fell)
        X, Y = samples_from_record(rec)
        Xs.append(X)
        Ys.append(Y)
    return np.concatenate(Xs), np.concatenate(Ys), falls


def fit(X: np.ndarray, Y: np.ndarray, seed: int = 0, restarts: int = 2) -> dict:
    """Fit one scikit-learn GP per output; return the arrays of the safe file format."""
    from sklearn.gaussian_process import GaussianProcessRegressor
    from sklearn.exceptions import ConvergenceWarning
    from sklearn.gaussian_process.kernels import RBF, ConstantKernel, WhiteKernel
    out = {'format': np.array(FORMAT), 'X': X.astype(float)}
    for j, name in enumerate(OUTPUTS):
        kernel = (ConstantKernel(1.0, (1e-3, 1e3))
                  * RBF(length_scale=[0.3, 0.3, 0.1], length_scale_bounds=(0.05, 1e2))
                  + WhiteKernel(0.1, (1e-6, 1e1)))
        with warnings.catch_warnings():
            # a length scale at its bound just means that input hardly matters
            warnings.simplefilter('ignore', ConvergenceWarning)
            gp = GaussianProcessRegressor(kernel, normalize_y=True,
                                          n_restarts_optimizer=restarts,
                                          random_state=seed).fit(X, Y[:, j])
        k = gp.kernel_
        out[f'{name}/constant'] = np.array(k.k1.k1.constant_value)
        out[f'{name}/length_scale'] = np.asarray(k.k1.k2.length_scale, float).reshape(3)
        out[f'{name}/noise'] = np.array(k.k2.noise_level)
        out[f'{name}/y_mean'] = np.array(gp._y_train_mean).reshape(())
        out[f'{name}/y_std'] = np.array(gp._y_train_std).reshape(())
        out[f'{name}/alpha'] = np.asarray(gp.alpha_, float).reshape(-1)
        out[f'{name}/log_marginal_likelihood'] = np.array(gp.log_marginal_likelihood_value_)
    return out


@dataclass
class _OutputGP:
    constant: float
    length_scale: np.ndarray
    noise: float
    y_mean: float
    y_std: float
    alpha: np.ndarray
    L: np.ndarray


class ModelErrorGP:
    """The LIP model-error GP: ``predict(x)`` gives the mean and std [m] of (sagittal,
    lateral) error for inputs x = (v_current [m/s], v_command [m/s], heading_change [rad])."""

    def __init__(self, arrays: dict):
        if str(arrays['format']) != FORMAT:
            raise ValueError(f'not a model-error GP file (format {arrays["format"]!s})')
        self.X = np.asarray(arrays['X'], float)
        self.outputs = []
        for name in OUTPUTS:
            ls = np.asarray(arrays[f'{name}/length_scale'], float)
            c = float(arrays[f'{name}/constant'])
            noise = float(arrays[f'{name}/noise'])
            K = self._k(self.X, self.X, c, ls) + noise * np.eye(len(self.X))
            L = np.linalg.cholesky(K)
            self.outputs.append(_OutputGP(c, ls, noise, float(arrays[f'{name}/y_mean']),
                                          float(arrays[f'{name}/y_std']),
                                          np.asarray(arrays[f'{name}/alpha'], float), L))

    @staticmethod
    def _k(A: np.ndarray, B: np.ndarray, c: float, ls: np.ndarray) -> np.ndarray:
        d = (A[:, None, :] - B[None, :, :]) / ls
        return c * np.exp(-0.5 * np.sum(d * d, axis=-1))

    def predict(self, x, include_noise: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """Mean and std, each (n, 2) [m], for x of shape (3,) or (n, 3). With
        ``include_noise`` the std is that of an observed step (as sklearn's predict)."""
        x = np.atleast_2d(np.asarray(x, float))
        if x.shape[1] != 3 or not np.all(np.isfinite(x)):
            raise ValueError('GP input must be finite (v_current, v_command, heading_change)')
        mean = np.zeros((len(x), 2))
        std = np.zeros((len(x), 2))
        for j, g in enumerate(self.outputs):
            Ks = self._k(x, self.X, g.constant, g.length_scale)
            mean[:, j] = (Ks @ g.alpha) * g.y_std + g.y_mean
            v = np.linalg.solve(g.L, Ks.T)
            var = g.constant + (g.noise if include_noise else 0.0) - np.sum(v * v, axis=0)
            std[:, j] = np.sqrt(np.maximum(var, 0.0)) * g.y_std
        return mean, std

    def predict_std(self, x, include_noise: bool = True) -> np.ndarray:
        """Std [m] of the (sagittal, lateral) model error, (n, 2)."""
        return self.predict(x, include_noise)[1]

    def predict_mean(self, x) -> np.ndarray:
        """Mean [m] of the (sagittal, lateral) model error, (n, 2)."""
        return self.predict(x)[0]


def save_gp(path: Path, arrays: dict, card: dict) -> None:
    """Write the npz (arrays only) and its JSON card beside it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(path, **arrays)
    path.with_suffix('.json').write_text(json.dumps(card, indent=1))


def load_model_error_gp(path: str | Path | None = None) -> ModelErrorGP:
    """Load a model-error GP file (default: the shipped one); no pickle is ever loaded."""
    with np.load(path or SHIPPED_GP, allow_pickle=False) as f:
        return ModelErrorGP({k: f[k] for k in f.files})
