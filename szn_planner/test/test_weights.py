"""Weight files: npz without pickle, validated on load."""
import numpy as np
import pytest

from szn_planner.networks.weights import WeightFileError, init_params, load_weights, \
    save_weights


def test_round_trip_without_pickle(tmp_path) -> None:
    params = init_params('ppn', 7)
    save_weights(tmp_path / 'w.npz', 'ppn', params, {'note': 'x'})
    model, loaded, card = load_weights(tmp_path / 'w.npz')
    assert model == 'ppn' and card == {'note': 'x'}
    for k, v in params.items():
        np.testing.assert_array_equal(loaded[k], v)
    with np.load(tmp_path / 'w.npz', allow_pickle=False) as data:
        assert all(data[k].dtype != object for k in data.files)


def test_init_is_reproducible() -> None:
    a, b = init_params('esn', 1), init_params('esn', 1)
    assert all(np.array_equal(a[k], b[k]) for k in a)
    assert not np.array_equal(a['D_latent.0.W'], init_params('esn', 2)['D_latent.0.W'])


def test_bad_files_raise_clear_errors(tmp_path) -> None:
    with pytest.raises(WeightFileError, match='does not exist'):
        load_weights(tmp_path / 'missing.npz')
    params = init_params('esn', 0)
    params['E_goal.0.W'] = np.zeros((3, 3))
    with pytest.raises(WeightFileError, match='shape'):
        save_weights(tmp_path / 'bad.npz', 'esn', params, {})
    np.savez(tmp_path / 'other.npz', x=np.zeros(3))
    with pytest.raises(WeightFileError, match='not an SZN weight file'):
        load_weights(tmp_path / 'other.npz')
    params = init_params('ppn', 0)
    params['E_ped.0.b'][0] = np.nan
    with pytest.raises(WeightFileError, match='NaN'):
        save_weights(tmp_path / 'nan.npz', 'ppn', params, {})
