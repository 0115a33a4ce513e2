"""The shipped weights: present, loadable, calibrated, and sensible on simple scenes."""
import numpy as np
import pytest

from szn_planner.learning.evaluate import stl_robustness_np
from szn_planner.mpc.shapes import esn_first_zonotope, neighbour_summary
from szn_planner.networks import szn
from szn_planner.networks.backends import NUMPY
from szn_planner.networks.shipped import SHIPPED, resolve
from szn_planner.networks.weights import load_weights


@pytest.mark.parametrize('name', sorted(SHIPPED))
def test_shipped_file_loads(name: str) -> None:
    model, params, card = load_weights(resolve(name))
    assert model == name.split('_')[0]
    assert card['config']['heldout'] == 'univ'
    assert card['validation']['best_epoch'] >= 0
    assert card['data']['train']['files'], 'the card names its training files'
    assert not any('students00' in f for f in card['data']['train']['files']), 'test leaked'


def test_shipped_ppn_is_calibrated_and_follows_a_walker() -> None:
    _, params, card = load_weights(resolve('ppn'))
    assert min(card['calibration']['val_coverage_after']) >= 0.9
    # a pedestrian 2 m ahead of the ego walking +x at 1 m/s
    past = (np.array([2.0, 0.0]) + np.arange(-7, 1)[:, None] * [0.4, 0.0]).reshape(16)
    end, out = szn.ppn_mean(params, NUMPY, past, np.array([0.3, 0.0]))
    centers, _ = szn.decode_numpy(out)
    truth = 2.0 + 0.4 * (np.arange(1, 8) + 0.5)         # midpoints at constant velocity
    assert np.all(np.abs(centers[:, 0] - truth) < 0.5 + 0.1 * np.arange(7))
    assert np.all(np.abs(centers[:, 1]) < 0.5)


@pytest.mark.parametrize('name', ['esn', 'esn_nostl', 'esn_nonbr'])
def test_shipped_esns_are_calibrated(name: str) -> None:
    """The social sets hold 90 % of the validation midpoints at every step (issue 15's
    coverage target is >= 80 % on test; README)."""
    _, _, card = load_weights(resolve(name))
    assert min(card['calibration']['val_coverage_after']) >= 0.9
    radii = card['calibration']['box_half_width_m']
    assert all(a < b for a, b in zip(radii, radii[1:])), 'sets grow along the horizon'


def test_shipped_esn_walks_toward_its_goal() -> None:
    _, params, _ = load_weights(resolve('esn'))
    out = szn.esn_decode(params, NUMPY, np.zeros(params['E_future.0.W'].shape[1]),
                         np.array([6.0, 0.0]),
                         np.array([0.35, 0.0]), np.zeros(szn.N_Z))
    centers, _ = szn.decode_numpy(out)
    assert np.all(np.diff(centers[:, 0]) > 0.1) and np.all(np.abs(centers[:, 1]) < 0.3)
    rho = stl_robustness_np(centers[None])
    assert rho['vel'][0] > 0 and rho['heading'][0] > 0


def test_shipped_esn_sees_the_planner_s_neighbours() -> None:
    """The planner builds the shipped ESN's neighbour input (of the kind its weights take)
    from PPN's predictions; a person 1 m ahead walking at the ego moves the social path
    by less than 1 mm: the shipped ESN ignores its neighbours (docs/experiments, issue 15)."""
    _, params, _ = load_weights(resolve('esn'))
    goal, step = np.array([6.0, 0.0]), np.array([0.35, 0.0])
    alone = esn_first_zonotope(params, np.zeros((1, 2)), step[None], goal, None)[2]
    now = np.array([1.0, 0.0])
    hist = now + np.arange(-7, 1)[:, None] * [-0.4, 0.0]
    future = now + np.arange(1, 9)[:, None] * [-0.4, 0.0]
    nbr = neighbour_summary(0.5 * (future[None, 1:] + future[None, :-1]), future[None, -1],
                            hist[None])
    crowded = esn_first_zonotope(params, np.zeros((1, 2)), step[None], goal, nbr)[2]
    c_alone, c_crowded = szn.decode_numpy(alone[0])[0], szn.decode_numpy(crowded[0])[0]
    assert np.abs(c_alone - c_crowded).max() < 1e-3
