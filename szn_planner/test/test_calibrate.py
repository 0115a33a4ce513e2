"""PPN and ESN coverage calibration: the baked-in box reaches the target on the
calibration set and leaves the centers alone."""
import numpy as np

from szn_planner.data.eth_ucy import load_split
from szn_planner.geometry.zonotope import margin
from szn_planner.learning.calibrate import calibrate_generators, smallest_box, z0_sets
from szn_planner.learning.evaluate import midpoints, ppn_predict
from szn_planner.networks.szn import decode_numpy
from szn_planner.learning.tensors import ppn_arrays
from szn_planner.networks.weights import init_params


def test_calibrated_weights_cover_the_target_fraction(tiny_data) -> None:
    val, _ = load_split(tiny_data, 'univ', 'val')
    params = init_params('ppn', 0)
    calibrated, report = calibrate_generators(params, val, 0.8)
    a = ppn_arrays(val)
    _, out = ppn_predict(calibrated, a, np.zeros((len(a.past), 16)))
    centers, gens = decode_numpy(out)
    inside = margin(centers, gens, midpoints(a.future)) <= 0
    assert np.all(inside.mean(0) >= 0.8)
    assert np.allclose(report['val_coverage_after'], inside.mean(0))
    r = report['box_half_width_m']
    np.testing.assert_allclose(gens[:, :, :, 2], np.broadcast_to([[r_i, 0] for r_i in r],
                                                                 gens[:, :, :, 2].shape))
    # centers and the learned generators are untouched
    _, raw = ppn_predict(params, a, np.zeros((len(a.past), 16)))
    c0, g0 = decode_numpy(raw)
    np.testing.assert_allclose(centers, c0)
    np.testing.assert_allclose(gens[..., :2], g0[..., :2])


def test_esn_calibration_reaches_the_target_at_every_step(tiny_data) -> None:
    val, _ = load_split(tiny_data, 'univ', 'val')
    params = init_params('esn', 0)
    calibrated, report = calibrate_generators(params, val, 0.85, 'esn')
    centers, gens, mid = z0_sets('esn', calibrated, val)
    inside = margin(centers, gens, mid) <= 0
    assert np.all(inside.mean(0) >= 0.85)
    assert min(report['val_coverage_after']) >= 0.85
    c0, g0, _ = z0_sets('esn', params, val)
    np.testing.assert_allclose(centers, c0)
    np.testing.assert_allclose(gens[..., :2], g0[..., :2])
    assert report['rows'] == len(val)


def test_smallest_box_is_tight() -> None:
    c = np.zeros((4, 2))
    G = np.zeros((4, 2, 4))
    pts = np.array([[0.1, 0.0], [0.0, 0.2], [0.3, 0.3], [0.5, 0.0]])
    r = smallest_box(c, G, pts, 0.75)
    assert abs(r - 0.3) < 1e-3
