"""Half-space form, containment and area of 2-D zonotopes against brute-force sampling."""
import numpy as np
import pytest
import torch
from scipy.spatial import ConvexHull, Delaunay

from szn_planner.geometry.zonotope import area, collision_margin, contains, halfspace, margin
from szn_planner.geometry import zonotope as Z


def _vertices(c, G):
    corners = np.array(np.meshgrid(*[[-1, 1]] * G.shape[1])).reshape(G.shape[1], -1)
    return c[:, None] + G @ corners


@pytest.mark.parametrize('seed', range(5))
def test_containment_matches_the_convex_hull(seed: int) -> None:
    rng = np.random.default_rng(seed)
    c, G = rng.normal(size=2), rng.normal(size=(2, 4)) * 0.5
    hull = Delaunay(_vertices(c, G).T)
    pts = c + rng.uniform(-2.5, 2.5, size=(4000, 2))
    truth = hull.find_simplex(pts) >= 0
    got = contains(np.broadcast_to(c, pts.shape), np.broadcast_to(G, (len(pts), 2, 4)), pts)
    # points within 1e-9 of the boundary may go either way
    near = np.abs(margin(np.broadcast_to(c, pts.shape), np.broadcast_to(G, (len(pts), 2, 4)),
                         pts)) < 1e-9
    assert np.array_equal(got[~near], truth[~near])


def test_margin_is_the_facet_distance() -> None:
    c, G = np.zeros(2), np.diag([1.0, 0.5])
    assert margin(c, G, np.array([2.0, 0.0])) == pytest.approx(1.0)
    assert margin(c, G, np.array([0.0, 0.0])) == pytest.approx(-0.5)


def test_degenerate_generators_are_ignored() -> None:
    G = np.array([[1.0, 0.0, 0.0], [0.0, 0.5, 0.0]])
    A, b = halfspace(np.zeros(2), G)
    assert np.all(np.isfinite(A)) and np.all(np.isfinite(b))
    assert contains(np.zeros(2), G, np.array([0.9, 0.4]))
    assert not contains(np.zeros(2), G, np.array([1.1, 0.0]))
    # a degenerate generator's all-zero row must not mask how deep inside a point is
    assert margin(np.zeros(2), G, np.array([0.5, 0.0])) == pytest.approx(-0.5)
    assert collision_margin(np.zeros(2), G[:, :1], np.array([0.2, 0.0]), G) < 0


@pytest.mark.parametrize('seed', range(3))
def test_area_matches_the_hull(seed: int) -> None:
    rng = np.random.default_rng(seed)
    G = rng.normal(size=(2, 4))
    assert area(G) == pytest.approx(ConvexHull(_vertices(np.zeros(2), G).T).volume)


def test_torch_and_numpy_agree() -> None:
    rng = np.random.default_rng(0)
    c, G, p = rng.normal(size=(6, 2)), rng.normal(size=(6, 2, 4)), rng.normal(size=(6, 2))
    got = margin(torch.tensor(c), torch.tensor(G), torch.tensor(p)).numpy()
    np.testing.assert_allclose(got, margin(c, G, p), atol=1e-12)


@pytest.mark.parametrize('seed', range(5))
def test_collision_check_matches_sampling(seed: int) -> None:
    from szn_planner.geometry.zonotope import collision_margin
    rng = np.random.default_rng(seed)
    hits = 0
    for _ in range(40):
        c1, c2 = rng.uniform(-1.5, 1.5, size=2), rng.uniform(-1.5, 1.5, size=2)
        G1, G2 = rng.normal(size=(2, 3)) * 0.4, rng.normal(size=(2, 2)) * 0.4
        m = collision_margin(c1, G1, c2, G2)
        if abs(m) < 1e-6:
            continue
        # brute force: points of Z1 on a fine grid of beta, tested against Z2's half-spaces
        beta = np.array(np.meshgrid(*[np.linspace(-1, 1, 21)] * 3)).reshape(3, -1)
        pts = (c1[:, None] + G1 @ beta).T
        inside = margin(np.broadcast_to(c2, pts.shape), np.broadcast_to(G2, (len(pts), 2, 2)),
                        pts) <= 0
        if m < -0.02:
            assert inside.any(), 'margin says they collide but no sampled point overlaps'
            hits += 1
        elif m > 0:
            assert not inside.any(), 'margin says separated but a sampled point overlaps'
    assert hits > 0


@pytest.mark.parametrize('n', [2, 4, 6])
def test_disc_generators_give_the_polygon_around_the_disc(n: int) -> None:
    r = 0.5
    G = Z.disc_generators(r, n)
    assert G.shape == (2, n)
    ang = np.linspace(0, 2 * np.pi, 720, endpoint=False)
    circle = r * np.stack([np.cos(ang), np.sin(ang)], 1)
    # every point of the circle is inside, and the inradius is r: the worst point of the
    # circle touches an edge (margin 0), points 1 % further out along it are outside
    margins = np.array([Z.margin(np.zeros(2), G, p) for p in circle])
    assert margins.max() <= 1e-12
    assert margins.max() >= -1e-9
    assert max(Z.margin(np.zeros(2), G, 1.01 * p) for p in circle) > 0
    with pytest.raises(ValueError):
        Z.disc_generators(-1.0)
