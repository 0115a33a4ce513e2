"""GP model error of the planner's step-to-step LIP on the simulated robot.

Data: from walking runs with varied commands, per step q the input (v_q measured at the
touchdown, commanded v_{q+1}, commanded heading change) and the output (actual CoM at the
next touchdown - the LIP prediction of ``szn_planner.lip.step``), in the heading frame of
step q (sagittal, lateral) [m]. The LIP prediction uses the planner's notion of the
command: u_f = foot_for_velocity(v_q, v_cmd).

Fit: scikit-learn's GaussianProcessRegressor (constant * anisotropic RBF + white noise,
normalised targets), one per output. Stored as npz arrays only (no pickle): the training
inputs, the normalisation, the kernel hyperparameters and alpha;
``szn_planner.model_error.load_model_error_gp`` rebuilds the predictor with numpy alone.
"""
from __future__ import annotations

import json
import math
import warnings
from pathlib import Path

import numpy as np

# the file format and its numpy reader live with the planner, which loads the GP
from szn_planner.model_error import FORMAT, OUTPUTS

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
    from szn_bench.walking.walk_test import simulate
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


def save_gp(path: Path, arrays: dict, card: dict) -> None:
    """Write the npz (arrays only) and its JSON card beside it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(path, **arrays)
    path.with_suffix('.json').write_text(json.dumps(card, indent=1))
