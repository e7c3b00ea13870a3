"""The crack-orientation measure (edemgen.analysis.cracks) on synthetic crack sets of known
geometry."""
import math

import numpy as np
import pytest

from edemgen.analysis import cracks


def echelon(angle, count=12, per_segment=10, spacing=1.0, noise=0.1, seed=3):
    """`count` straight cracks of `per_segment` failures each at `angle` degrees, their centres
    on a line along x, far enough apart not to touch."""
    rng = np.random.default_rng(seed)
    t = np.radians(angle)
    along = (np.arange(per_segment) - per_segment / 2) * spacing
    x, y = [], []
    for k in range(count):
        x += list(30.0 * k + along * math.cos(t) + rng.normal(0, noise, per_segment))
        y += list(along * math.sin(t) + rng.normal(0, noise, per_segment))
    return np.array(x), np.array(y)


@pytest.mark.parametrize("angle", [-40.0, 15.0, 30.0, 75.0])
def test_recovers_the_angle_of_echelon_segments(angle):
    x, y = echelon(angle)
    found = cracks.orientation(x, y, link=1.5)
    assert found["segments"] == 12
    assert found["mean"] == pytest.approx(angle, abs=2.0)
    assert found["spread"] < 3.0
    assert np.allclose(found["lengths"], 9.0, atol=1.0)


def test_axial_mean_across_the_vertical():
    """Segments at 85 and -85 degrees are 10 degrees apart, their mean is vertical, not 0."""
    x1, y1 = echelon(85.0, count=6)
    x2, y2 = echelon(-85.0, count=6, seed=4)
    found = cracks.orientation(np.r_[x1, x2 + 1000.0], np.r_[y1, y2], link=1.5)
    assert abs(abs(found["mean"]) - 90.0) < 2.0
    assert found["spread"] == pytest.approx(5.0, abs=1.5)


def test_scattered_failures_have_no_orientation():
    rng = np.random.default_rng(1)
    x, y = rng.uniform(0, 1000, 300), rng.uniform(0, 1000, 300)
    found = cracks.orientation(x, y, link=1.5)
    assert found["segments"] == 0 and found["mean"] is None


def test_a_round_cluster_is_not_a_crack_segment():
    """A dense disk of failures is one connected set but not elongated: no direction."""
    rng = np.random.default_rng(2)
    radius, angle = np.sqrt(rng.uniform(0, 25, 200)), rng.uniform(0, 2 * np.pi, 200)
    x, y = radius * np.cos(angle), radius * np.sin(angle)
    assert len(cracks.segments(x, y, 1.5)[0]) > 150
    assert cracks.orientation(x, y, link=1.5)["segments"] == 0


def test_segments_are_connected_sets():
    x, y = np.array([0.0, 1.0, 2.0, 10.0, 11.0]), np.zeros(5)
    assert [len(s) for s in cracks.segments(x, y, 1.5)] == [3, 2]
    assert cracks.segments([], [], 1.5) == []
