"""ESN's neighbour input: one definition for training and the planner, near people weigh
more, and the neighbour-use measurement of szn eval."""
import numpy as np
import pytest
import torch

from szn_planner.data.eth_ucy import load_split
from szn_planner.learning.evaluate import evaluate_esn, neighbour_use
from szn_planner.learning.tensors import crowded, esn_arrays, future_summary
from szn_planner.learning.train import TrainConfig, loss_terms, prepare
from szn_planner.mpc.shapes import esn_first_zonotope, neighbour_summary
from szn_planner.networks import szn
from szn_planner.networks.backends import NUMPY
from szn_planner.networks.neighbours import pooled_neighbours
from szn_planner.networks.weights import init_params


def _one(position, velocity=(0.0, 0.0)):
    position = np.asarray(position, float)[None]
    return position, np.asarray(velocity, float)[None], np.tile(position, 8)


def test_near_neighbours_weigh_more_and_nobody_is_zero() -> None:
    near = pooled_neighbours(*_one((0.5, 0.0), (0.4, 0.0)), [0], 1)[0]
    far = pooled_neighbours(*_one((3.5, 0.0), (0.4, 0.0)), [0], 1)[0]
    assert abs(near[2]) > 10 * abs(far[2])            # the same velocity, 3 m nearer
    assert near.shape == (szn.N_NBR,)
    empty = pooled_neighbours(np.zeros((0, 2)), np.zeros((0, 2)), np.zeros((0, 16)),
                              np.zeros(0, int), 3)
    np.testing.assert_array_equal(empty, np.zeros((3, szn.N_NBR)))
    with pytest.raises(ValueError, match='one row per pair'):
        pooled_neighbours(np.zeros((2, 2)), np.zeros((1, 2)), np.zeros((2, 16)), [0, 0], 1)


def test_a_dense_crowd_stays_in_the_range_of_one_neighbour() -> None:
    """UNIV is much denser than the training scenes: the pool must not grow with the
    number of people (an unnormalised sum tripled the test ADE's excess over validation)."""
    pos, vel, summ = _one((0.5, 0.0), (0.4, 0.0))
    crowd = pooled_neighbours(np.repeat(pos, 30, 0), np.repeat(vel, 30, 0),
                              np.repeat(summ, 30, 0), np.zeros(30, int), 1)[0]
    assert np.all(np.abs(crowd) <= np.abs(np.concatenate([pos[0], vel[0], 0 * summ[0]])) + 1e-12)
    np.testing.assert_allclose(crowd[:4], [0.5, 0.0, 0.4, 0.0], rtol=0.06)


def test_a_rotated_scene_rotates_the_input() -> None:
    rng = np.random.default_rng(0)
    pos, vel, summ = rng.normal(size=(3, 2)), rng.normal(size=(3, 2)), rng.normal(size=(3, 16))
    c, s = np.cos(0.7), np.sin(0.7)
    R = np.array([[c, -s], [s, c]])

    def rot(x):
        return (x.reshape(len(x), -1, 2) @ R.T).reshape(x.shape)
    a = pooled_neighbours(pos, vel, summ, [0, 0, 0], 1)
    b = pooled_neighbours(rot(pos), rot(vel), rot(summ), [0, 0, 0], 1)
    np.testing.assert_allclose(rot(a), b, atol=1e-12)


@pytest.mark.parametrize('kind', sorted(szn.NBR_INPUTS))
def test_planner_and_training_build_the_same_input(tiny_data, kind) -> None:
    """The planner's world-frame pedestrians give the ESN exactly the training input."""
    val, _ = load_split(tiny_data, 'univ', 'val')
    params = init_params('esn', 4, kind)
    a = esn_arrays(val, kind=kind)
    out_train = szn.esn_decode(params, NUMPY, a.nbr, a.goal, a.ego_next,
                               np.zeros((len(val), szn.N_Z)))
    rows = [i for i in range(len(val)) if val.n_neighbours[i] >= 2][:5]
    assert rows, 'the tiny data has crowded samples'
    offset = np.array([3.0, -2.0])                   # the ego's world position at t
    for i in rows:
        j = val.nbr_owner == i
        summary = future_summary(val.nbr_future[j]).reshape(-1, 8, 2) + offset
        nbr = neighbour_summary(summary[:, :7], summary[:, 7], val.nbr_past[j] + offset)
        _, _, out = esn_first_zonotope(params, offset[None], val.future[i, :1],
                                       val.goal[i] + offset, nbr)
        np.testing.assert_allclose(out[0], out_train[i], atol=1e-12)
    assert neighbour_summary(np.zeros((0, 7, 2)), np.zeros((0, 2)), np.zeros((0, 8, 2))) \
        is None


def test_crowded_samples_and_masking(tiny_data) -> None:
    val, _ = load_split(tiny_data, 'univ', 'val')
    near = crowded(val)
    gap = np.linalg.norm(val.nbr_future - val.future[val.nbr_owner], axis=-1).min(-1)
    now = np.linalg.norm(val.nbr_past[:, -1], axis=-1)
    expected = np.zeros(len(val), bool)
    expected[val.nbr_owner[(gap <= 1.5) | (now <= 1.5)]] = True
    np.testing.assert_array_equal(near, expected)
    assert not np.any(esn_arrays(val, neighbours=False).nbr)
    cfg = TrainConfig(model='esn', neighbours=False)
    assert not torch.any(prepare(cfg, val)['nbr'])
    mean = esn_arrays(val).nbr                       # the shipped ESN's kind
    i = int(np.argmax(val.n_neighbours))
    np.testing.assert_allclose(mean[i], future_summary(val.nbr_future[val.nbr_owner == i])
                               .mean(0), atol=1e-12)


def test_neighbour_use_reports_masked_ade(tiny_data) -> None:
    val, _ = load_split(tiny_data, 'univ', 'val')
    params = init_params('esn', 1)
    metrics, _ = evaluate_esn(params, val, init_params('ppn', 2))
    use = metrics['neighbour_use_gt']
    assert use['all']['n'] == len(val) and use['crowded']['n'] == int(crowded(val).sum())
    assert use['all']['ade_used'] == pytest.approx(metrics['z0_gt_neighbours']['ade'])
    assert use['all']['ade_masked'] != use['all']['ade_used']
    assert 'neighbour_use_ppn' in metrics
    assert len(metrics['z0_gt_neighbours']['area_per_horizon_m2']) == szn.N_ZONO
    # a net whose E_future ignores its input: masking changes nothing
    deaf = dict(params, **{'E_future.0.W': np.zeros_like(params['E_future.0.W'])})
    centers, _ = szn.decode_numpy(szn.esn_decode(deaf, NUMPY, *(
        lambda e: (e.nbr, e.goal, e.ego_next))(esn_arrays(val)), np.zeros((len(val), 16))))
    same = neighbour_use(deaf, val, centers)
    assert same['all']['ade_masked'] == pytest.approx(same['all']['ade_used'])
    assert same['crowded']['ade_reduction'] == pytest.approx(0.0, abs=1e-12)


def test_z0_loss_trains_the_mean_prediction(tiny_data) -> None:
    val, _ = load_split(tiny_data, 'univ', 'val')
    for model in ('ppn', 'esn'):
        cfg = TrainConfig(model=model, z0_weight=1.0)
        params = {k: torch.tensor(v) for k, v in init_params(model, 0).items()}
        terms = loss_terms(cfg, params, prepare(cfg, val), torch.Generator().manual_seed(0))
        assert 'z0_ade' in terms and terms['z0_ade'] > 0
        assert ('z0_endpoint' in terms) == (model == 'ppn')
        off = loss_terms(TrainConfig(model=model, z0_weight=0.0), params, prepare(cfg, val),
                         torch.Generator().manual_seed(0))
        assert 'z0_ade' not in off
    with pytest.raises(ValueError, match='needs PPN weights'):
        prepare(TrainConfig(model='esn', neighbour_futures='ppn'), val)
