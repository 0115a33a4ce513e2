"""`szn train` and `szn eval` end to end on a tiny synthetic dataset."""
import json
import subprocess

import numpy as np

from szn_planner.networks.weights import load_weights


def _szn(*args, check=True):
    return subprocess.run(['szn', *args], capture_output=True, text=True, check=check)


def test_train_then_eval(tiny_data, tmp_path) -> None:
    out = tmp_path / 'w'
    for model in ('ppn', 'esn'):
        _szn('train', '--model', model, '--data-dir', str(tiny_data), '--out', str(out),
             '--epochs', '2', '--quiet', '--seed', '3')
    model, params, card = load_weights(out / 'esn_univ.npz')
    assert model == 'esn' and card['config']['stl'] is True
    assert set(card['data']['train']['files']) == {
        str(tiny_data / 'univ/train/scene1.txt'), str(tiny_data / 'univ/train/scene2.txt')}
    assert card['validation']['best_epoch'] in (0, 1)
    assert json.loads((out / 'esn_univ.json').read_text())['model'] == 'esn'

    # deterministic with --seed
    _szn('train', '--model', 'esn', '--data-dir', str(tiny_data), '--out', str(tmp_path / 'w2'),
         '--epochs', '2', '--quiet', '--seed', '3')
    again = load_weights(tmp_path / 'w2' / 'esn_univ.npz')[1]
    assert all(np.array_equal(params[k], again[k]) for k in params)

    report = tmp_path / 'ppn.json'
    dump = tmp_path / 'ppn.npz'
    _szn('eval', '--model', str(out / 'ppn_univ.npz'), '--data-dir', str(tiny_data),
         '--json', str(report), '--dump', str(dump), '--plots', str(tmp_path / 'plots'))
    metrics = json.loads(report.read_text())['metrics']
    assert 0 <= metrics['z0']['coverage'] <= 1
    assert metrics['best_of_20']['ade'] <= metrics['z0']['ade'] + 1e-6
    assert 0 < metrics['sample_mean_of_20']['ade'] < 100     # the mean of the 20 samples
    with np.load(dump, allow_pickle=False) as d:
        assert d['centers'].shape[1:] == (7, 2) and d['generators'].shape[1:] == (7, 2, 4)
        assert len(d['scene']) == len(d['frame']) == len(d['ped_id'])
        assert d['owner'].max() < len(d['scene'])
    assert (tmp_path / 'plots' / 'ppn_per_horizon_error.png').stat().st_size > 1000


def test_esn_ablation_ppn_futures_and_neighbour_use(tiny_data, tmp_path) -> None:
    out = tmp_path / 'w'
    common = ['--data-dir', str(tiny_data), '--out', str(out), '--epochs', '1', '--quiet']
    _szn('train', '--model', 'ppn', *common)
    _szn('train', '--model', 'esn', '--no-neighbours', *common)
    _szn('train', '--model', 'esn', '--neighbour-futures', 'ppn', '--coverage', '0.9', *common)
    _, _, ablation = load_weights(out / 'esn_univ_nonbr.npz')
    assert ablation['config']['neighbours'] is False
    _, params, card = load_weights(out / 'esn_univ.npz')
    assert card['config']['neighbour_futures'] == 'ppn'
    assert card['neighbour_ppn']['file'] == str(out / 'ppn_univ.npz')
    assert min(card['calibration']['val_coverage_after']) >= 0.85
    report = tmp_path / 'esn.json'
    _szn('eval', '--model', str(out / 'esn_univ.npz'), '--data-dir', str(tiny_data),
         '--json', str(report))
    metrics = json.loads(report.read_text())['metrics']
    for key in ('neighbour_use_gt', 'neighbour_use_ppn'):
        use = metrics[key]
        assert set(use) == {'crowded_fraction', 'all', 'crowded'}
        assert use['all']['ade_masked'] > 0 and use['crowded']['n'] >= 0
    assert len(metrics['z0_gt_neighbours']['coverage_per_horizon']) == 7


def test_clear_errors_for_bad_input(tiny_data, tmp_path) -> None:
    proc = _szn('train', '--model', 'esn', '--data-dir', str(tmp_path), '--out',
                str(tmp_path), check=False)
    assert proc.returncode == 2 and 'splits.json' in proc.stderr
    proc = _szn('eval', '--model', str(tmp_path / 'nothing.npz'), check=False)
    assert proc.returncode == 2 and 'does not exist' in proc.stderr
    proc = _szn('train', '--model', 'ppn', '--no-stl', '--out', str(tmp_path), check=False)
    assert proc.returncode == 2 and 'ESN only' in proc.stderr
    proc = _szn('train', '--model', 'esn', '--neighbour-futures', 'ppn', '--ppn',
                str(tmp_path / 'none.npz'), '--data-dir', str(tiny_data), '--out',
                str(tmp_path), check=False)
    assert proc.returncode == 2 and 'does not exist' in proc.stderr
    proc = _szn('train', '--model', 'esn', '--z0-weight', '-1', '--out', str(tmp_path),
                check=False)
    assert proc.returncode == 2 and '--z0-weight' in proc.stderr


def test_point_head_on_a_trained_cvae(tiny_data, tmp_path) -> None:
    """--point-head --cvae FILE trains only P_point: every CVAE weight but the calibrated
    box rows is the file's, the card keeps the CVAE's config and names its source, and
    szn eval reports the head's z = 0 next to the CVAE's."""
    common = ['--data-dir', str(tiny_data), '--epochs', '1', '--quiet']
    _szn('train', '--model', 'ppn', '--out', str(tmp_path / 'a'), *common)
    source = tmp_path / 'a' / 'ppn_univ.npz'
    _szn('train', '--model', 'ppn', '--point-head', '--cvae', str(source),
         '--out', str(tmp_path / 'b'), *common)
    _, cvae, _ = load_weights(source)
    _, params, card = load_weights(tmp_path / 'b' / 'ppn_univ.npz')
    assert {k for k in params if k.startswith('P_point.')}
    assert card['cvae_from']['file'] == str(source) and card['point_head']['val_ade'] > 0
    assert card['config']['epochs'] == 1
    for name, value in cvae.items():
        if not name.startswith('P_future.3.'):          # the calibration's output layer
            np.testing.assert_array_equal(params[name], value, err_msg=name)
    report = tmp_path / 'ppn.json'
    _szn('eval', '--model', str(tmp_path / 'b' / 'ppn_univ.npz'), '--data-dir', str(tiny_data),
         '--json', str(report))
    metrics = json.loads(report.read_text())['metrics']
    assert metrics['cvae_z0']['ade'] > 0 and metrics['z0']['ade'] != metrics['cvae_z0']['ade']
    proc = _szn('train', '--model', 'ppn', '--cvae', str(source), '--out', str(tmp_path),
                check=False)
    assert proc.returncode == 2 and '--point-head' in proc.stderr
    proc = _szn('train', '--model', 'esn', '--point-head', '--out', str(tmp_path), check=False)
    assert proc.returncode == 2 and 'PPN only' in proc.stderr
