"""Online calibration of the predicted pedestrian sets."""
import numpy as np
import pytest

from szn_planner.geometry.zonotope import margin
from szn_planner.networks.weights import init_params, save_weights
from szn_planner.prediction import PedestrianPredictor, TrackInput
from szn_planner.set_calibration import distance_to_zonotope, OnlineSetCalibration


@pytest.mark.parametrize('seed', range(4))
def test_distance_to_zonotope_matches_dense_sampling(seed: int) -> None:
    rng = np.random.default_rng(seed)
    c, G = rng.normal(size=2), rng.normal(scale=0.4, size=(2, 4))
    # every edge of a 2-D zonotope: all coefficients +-1 but one, which sweeps [-1, 1]
    n = 40000
    beta = rng.choice([-1.0, 1.0], size=(n, 4))
    beta[np.arange(n), rng.integers(0, 4, n)] = rng.uniform(-1, 1, n)
    pts = c + beta @ G.T
    for p in rng.normal(scale=2.0, size=(10, 2)):
        d = distance_to_zonotope(c, G, p)
        sampled = np.min(np.linalg.norm(pts - p, axis=1))
        if margin(c, G, p) <= 0:
            assert d == 0.0
        else:
            assert d <= sampled + 1e-9 and sampled - d < 0.02


def _box(h: int = 7, half: float = 0.1):
    G = np.zeros((h, 2, 4))
    G[:, 0, 0] = G[:, 1, 1] = half
    return G


def test_calibration_learns_the_miss_radius_and_covers_it() -> None:
    cal = OnlineSetCalibration(coverage=0.9, steps=2, min_samples=20)
    rng = np.random.default_rng(0)
    for k in range(60):
        t = 0.4 * k
        if k:    # everyone lands 0.3 m beside the set predicted one step ago (0.1 m box)
            cal.observe(t, {i: np.array([t, 0.4 + 0.01 * rng.normal()]) for i in range(5)})
        centers = np.stack([[t + 0.4 * (h + 1), 0.0] for h in range(7)])
        cal.record(t, {i: (centers, _box()) for i in range(5)})
    r = cal.inflation()
    assert r.shape == (2,) and cal.sample_counts()[0] >= 100
    assert 0.3 - 0.03 < r[0] < 0.3 + 0.03   # 0.4 m off a 0.1 m box: 0.3 m out
    assert r[1] >= r[0]
    G = cal.inflate(_box())
    assert G.shape == (7, 2, 8)
    assert np.all(G[2:, :, 4:] == 0)        # later sets are PPN's own
    assert margin(np.zeros(2), G[0], np.array([0.0, 0.4])) <= 0.0


def test_perfect_predictions_inflate_nothing_and_mismatched_times_are_not_scored() -> None:
    cal = OnlineSetCalibration(min_samples=5)
    for k in range(20):
        t = 0.4 * k
        cal.observe(t, {1: np.array([t, 0.0])})
        cal.record(t, {1: (np.stack([[t + 0.4 * (h + 1), 0.0] for h in range(7)]), _box())})
    assert np.all(cal.inflation() == 0.0)
    late = OnlineSetCalibration(min_samples=1)
    late.record(0.0, {1: (np.zeros((7, 2)), _box())})
    late.observe(0.55, {1: np.array([5.0, 5.0])})   # not one step later
    assert late.sample_counts() == [0, 0]
    with pytest.raises(ValueError):
        OnlineSetCalibration(coverage=1.0)


def test_predictor_inflates_only_with_a_time(tmp_path) -> None:
    path = tmp_path / 'ppn.npz'
    save_weights(path, 'ppn', init_params('ppn', 0), {})
    pred = PedestrianPredictor(path, calibration=OnlineSetCalibration(min_samples=1))
    hist = np.arange(8)[:, None] * np.array([0.4, 0.0])
    track = TrackInput(1, hist, np.ones(8, bool))
    plain = pred.predict([0.0, 0.0], [0.3, 0.0], [track])
    assert plain.predictions[0].generators.shape == (7, 2, 4) and plain.inflation is None
    res = pred.predict([0.0, 0.0], [0.3, 0.0], [track], time=0.0)
    assert res.predictions[0].generators.shape == (7, 2, 8)
    far = TrackInput(1, hist + [0.4, 3.0], np.ones(8, bool))   # 3 m off the prediction
    res = pred.predict([0.0, 0.0], [0.3, 0.0], [far], time=0.4)
    assert res.inflation[0] == pytest.approx(1.0)   # 3 m out, capped at max_inflation
