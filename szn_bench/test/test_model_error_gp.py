"""The model-error GP: numpy reload equals scikit-learn; the shipped file loads safely."""
import json

import numpy as np
import pytest
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import RBF, ConstantKernel, WhiteKernel

from szn_bench.walking.model_error_fit import fit, save_gp
from szn_planner.model_error import load_model_error_gp, ModelErrorGP, OUTPUTS, shipped_gp


def _data(n=60, seed=0):
    rng = np.random.default_rng(seed)
    X = np.column_stack([rng.uniform(0, 1, n), rng.uniform(0, 1, n), rng.uniform(-.2, .2, n)])
    Y = np.column_stack([0.05 * (X[:, 1] - X[:, 0]) + 0.003 * rng.normal(size=n),
                         0.1 * X[:, 2] + 0.002 * rng.normal(size=n)])
    return X, Y


def test_numpy_gp_reproduces_sklearn(tmp_path) -> None:
    X, Y = _data()
    arrays = fit(X, Y, restarts=0)
    save_gp(tmp_path / 'gp.npz', arrays, {'note': 'test'})
    gp = load_model_error_gp(tmp_path / 'gp.npz')
    Xq, _ = _data(10, seed=1)
    mean, std = gp.predict(Xq)
    for j, name in enumerate(OUTPUTS):
        kernel = (ConstantKernel(float(arrays[f'{name}/constant']), 'fixed')
                  * RBF(arrays[f'{name}/length_scale'], 'fixed')
                  + WhiteKernel(float(arrays[f'{name}/noise']), 'fixed'))
        ref = GaussianProcessRegressor(kernel, normalize_y=True, optimizer=None).fit(X, Y[:, j])
        m_ref, s_ref = ref.predict(Xq, return_std=True)
        np.testing.assert_allclose(mean[:, j], m_ref, rtol=1e-6, atol=1e-9)
        np.testing.assert_allclose(std[:, j], s_ref, rtol=1e-6, atol=1e-9)
    assert json.loads((tmp_path / 'gp.json').read_text()) == {'note': 'test'}
    # the fit explains the sagittal trend better than a zero model
    assert np.sqrt(np.mean((mean[:, 0] - 0.05 * (Xq[:, 1] - Xq[:, 0])) ** 2)) < 0.01
    with pytest.raises(ValueError, match='finite'):
        gp.predict([np.nan, 0.0, 0.0])


def test_wrong_format_is_refused() -> None:
    X, Y = _data(10)
    arrays = fit(X, Y, restarts=0)
    arrays['format'] = np.array('something else')
    with pytest.raises(ValueError, match='not a model-error GP'):
        ModelErrorGP(arrays)


def test_shipped_gp_loads_and_has_its_heldout_card() -> None:
    gp = load_model_error_gp()
    std = gp.predict_std([[0.4, 0.4, 0.0], [0.8, 1.0, 0.2]])
    assert std.shape == (2, 2) and np.all(np.isfinite(std)) and np.all(std > 0)
    card = json.loads(shipped_gp().with_suffix('.json').read_text())
    for name in OUTPUTS:
        assert card['heldout'][name]['rmse_gp_mean'] < 0.1      # metres per step
    assert card['falls'] == 0
