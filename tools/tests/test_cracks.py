"""The crack-orientation measure (edemgen.analysis.cracks) on synthetic crack sets of known
geometry."""
import math

import numpy as np
import pytest

from edemgen.analysis import cracks


def echelon(angle, count=12, per_crack=10, spacing=1.0, noise=0.1, seed=3):
    """`count` straight cracks of `per_crack` failures each at `angle` degrees, their centres
    on a line along x, far enough apart not to touch."""
    rng = np.random.default_rng(seed)
    t = np.radians(angle)
    along = (np.arange(per_crack) - per_crack / 2) * spacing
    x, y = [], []
    for k in range(count):
        x += list(30.0 * k + along * math.cos(t) + rng.normal(0, noise, per_crack))
        y += list(along * math.sin(t) + rng.normal(0, noise, per_crack))
    return np.array(x), np.array(y)


def scattered(count, size, seed):
    rng = np.random.default_rng(seed)
    return rng.uniform(0, size, count), rng.uniform(0, size, count)


@pytest.mark.parametrize("angle", [-40.0, 15.0, 30.0, 75.0])
def test_recovers_the_angle_of_echelon_cracks(angle):
    x, y = echelon(angle)
    found = cracks.chain_orientation(x, y, link=1.5)
    assert found["failures"] == 120
    assert found["mean"] == pytest.approx(angle, abs=2.0)
    assert found["resultant"] > 0.9 and found["spread"] < 15.0
    assert found["p"] < 1e-20


def test_axial_mean_across_the_vertical():
    """Cracks at 85 and -85 degrees are 10 degrees apart, their mean is vertical, not 0."""
    x1, y1 = echelon(85.0, count=6)
    x2, y2 = echelon(-85.0, count=6, seed=4)
    found = cracks.chain_orientation(np.r_[x1, x2 + 1000.0], np.r_[y1, y2], link=1.5)
    assert abs(abs(found["mean"]) - 90.0) < 2.0


def test_scattered_failures_have_no_significant_direction():
    """As dense as a crack map (neighbours within the link), but without cracks: the resultant
    is small and the Rayleigh test does not reject a uniform direction."""
    x, y = scattered(600, 100.0, seed=1)
    found = cracks.chain_orientation(x, y, link=5.0)
    assert found["pairs"] > 1000
    assert found["resultant"] < 0.1 and found["p"] > 0.01


def test_cracks_among_scattered_failures_are_found_with_their_angle():
    """Twelve cracks at -35 degrees with as many failures scattered over the same ground: a
    weaker but significant direction, at the cracks' angle."""
    x1, y1 = echelon(-35.0, spacing=2.5, noise=0.3)
    x2, y2 = scattered(120, 1.0, seed=2)
    x2, y2 = x2 * (x1.max() - x1.min()) + x1.min(), y2 * (y1.max() - y1.min()) + y1.min()
    alone = cracks.chain_orientation(x1, y1, link=3.0)
    found = cracks.chain_orientation(np.r_[x1, x2], np.r_[y1, y2], link=3.0)
    assert found["pairs"] > alone["pairs"] + 20    # the scattered failures pair with the cracks and each other
    assert found["resultant"] < alone["resultant"]
    assert found["mean"] == pytest.approx(-35.0, abs=5.0)
    assert found["p"] < 1e-6


def test_the_rayleigh_chance_is_honest_for_sparse_scattered_failures():
    """Failures scattered without a direction, as sparse as Model A's first cracks (a few pairs
    each): p < 0.01 in about 1 % of the sets, not more."""
    chances = [cracks.chain_orientation(*scattered(80, 1.0, seed), link=0.04)["p"] for seed in range(400)]
    chances = [p for p in chances if p is not None]
    assert len(chances) > 350
    assert np.mean(np.array(chances) < 0.01) < 0.025


def test_no_neighbours_no_direction():
    for x, y in (([], []), ([0.0], [0.0]), ([0.0, 10.0], [0.0, 0.0])):
        found = cracks.chain_orientation(x, y, link=1.5)
        assert found["pairs"] == 0 and found["mean"] is None and found["p"] is None
    one_pair = cracks.chain_orientation([0.0, 1.0], [0.0, 1.0], link=1.5)
    assert one_pair["mean"] == pytest.approx(45.0) and one_pair["spread"] == pytest.approx(0.0, abs=1e-3)


def jittered_grid(nx, ny, dy, jitter, seed):
    """Points on a grid of spacing 1 along x and dy along y, each moved at random by up to
    `jitter`: with a link between 1 and dy the neighbours are mostly those along x."""
    rng = np.random.default_rng(seed)
    gx, gy = np.meshgrid(np.arange(nx, dtype=float), dy * np.arange(ny))
    return np.c_[gx.ravel(), gy.ravel()] + rng.uniform(-jitter, jitter, (nx * ny, 2))


def test_the_drawn_test_takes_the_springs_own_directions_into_account():
    """Failures drawn at random from springs that run in one direction only (points 1 apart
    along x and 1.3 along y, so that only the neighbours along x are within the link): the
    Rayleigh test finds that direction, the drawn test among those springs does not; cracks at
    -45 deg among springs without a preferred direction are found by both."""
    rows = jittered_grid(60, 30, 1.3, 0.0, seed=0)
    picked = rows[np.random.default_rng(0).choice(len(rows), 200, replace=False)]
    found = cracks.chain_orientation(picked[:, 0], picked[:, 1], link=1.2, candidates=rows)
    assert found["mean"] == pytest.approx(0.0, abs=1e-9) and found["p"] < 1e-6
    assert found["p_drawn"] > 0.5
    x, y = echelon(-45.0, count=4, noise=0.05)
    corner, size = np.array([x.min() - 5.0, y.min() - 5.0]), np.array([np.ptp(x) + 10.0, np.ptp(y) + 10.0])
    everywhere = corner + np.c_[scattered(4000, 1.0, seed=5)] * size
    found = cracks.chain_orientation(x, y, link=1.5, candidates=np.r_[everywhere, np.c_[x, y]])
    assert found["mean"] == pytest.approx(-45.0, abs=3.0)
    assert found["p"] < 1e-6 and found["p_drawn"] == pytest.approx(1.0 / (cracks.DRAWS + 1))
    assert cracks.chain_orientation(x, y, link=1.5)["p_drawn"] is None
    # candidates too sparse to draw from: no drawn test
    assert cracks.chain_orientation(x, y, link=1.5, candidates=[[0.0, 0.0], [100.0, 0.0]])["p_drawn"] is None


def test_the_drawn_test_is_honest_among_springs_with_a_preferred_direction():
    """Failures placed at random among springs mostly along x, as sparse as Model A's first
    cracks: the Rayleigh test calls them directed far more often than 5 % of the sets at 5 %,
    the drawn test about 5 %; and cracks at -40 deg among those springs, along no direction of
    their own, are found by both."""
    springs = jittered_grid(40, 20, 1.15, 0.08, seed=1)
    rng = np.random.default_rng(2)
    sets = [springs[rng.choice(len(springs), 150, replace=False)] for _ in range(60)]
    found = [cracks.chain_orientation(f[:, 0], f[:, 1], link=1.2, candidates=springs) for f in sets]
    found = [f for f in found if f["p"] is not None]
    assert len(found) > 50
    assert np.mean([f["p"] < 0.05 for f in found]) > 0.2
    assert np.mean([f["p_drawn"] < 0.05 for f in found]) < 0.12
    x, y = echelon(-40.0, count=3, per_crack=8, noise=0.05)
    found = cracks.chain_orientation(x + 5.0, y + 10.0, link=1.2, candidates=np.r_[springs, np.c_[x + 5.0, y + 10.0]])
    assert found["p_drawn"] < 0.01
