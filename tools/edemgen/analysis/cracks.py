"""Crack patterns from the failure log: the direction of the crack chains (the en-echelon
fissures "at a certain angle to the shear plane" of "Study of fracture process of an earthquake
fault", Fig. 6).

The failures of one crack are springs side by side along it, their midpoints about an element
diameter apart: the directions between failures within `link` of each other (neighbours) are
the cracks' directions. Directions are axial (theta and theta + 180 degrees are one), so their
mean, resultant length R and spread are those of the doubled angles (the axial statistics of
"Statistics of Directional Data"). R is near 0 for failures scattered without a preferred
direction and 1 for straight parallel cracks. The Rayleigh test of the same book gives the
chance p that failures without a preferred direction show a resultant as long: exp(-n R^2) for n
directions (large-n form). n is the number of pairs where the failures are scattered (the
directions of pairs that share a failure are then independent), and at most the number of
failures with a neighbour, so that a dense cluster, whose many pairs repeat its few failures,
does not count as more evidence than it holds: n = min(pairs, failures).

The Rayleigh test's null is directions spread evenly over the half circle. The springs of a
packing have preferred directions of their own (a lattice's rows, a poured packing's vertical
contacts), and neighbouring failures placed at random among them inherit those. Given the
springs that could fail (their midpoints, `candidates`), the drawn test replaces the even spread
by theirs: it draws as many directions as the Rayleigh test counts (n) from those between
neighbouring candidates, DRAWS times, and gives the share of draws whose mean doubled direction
is at least as far from the candidates' own as the failures' is, (k + 1) / (DRAWS + 1) (a Monte
Carlo test, "Bootstrap Methods and their Application", ch. 4). Far from the candidates' mean, not
a long resultant: failures along the springs' own preferred direction are no evidence, failures
at an angle to it are.
"""
import math

import numpy as np
from scipy.spatial import cKDTree

DRAWS = 999     # random draws of the drawn test: its smallest p is 1 / (DRAWS + 1)


def neighbour_pairs(points, link):
    """The index pairs of the points within `link` of each other, as an (n, 2) array."""
    if len(points) < 2:
        return np.empty((0, 2), int)
    return cKDTree(points).query_pairs(link, output_type="ndarray")


def doubled_directions(points, pairs):
    """exp(2 i theta) of the directions theta between the pairs' points: their mean's length is
    the resultant R, its angle twice the axial mean."""
    step = points[pairs[:, 1]] - points[pairs[:, 0]]
    return np.exp(2j * np.arctan2(step[:, 1], step[:, 0]))


def drawn_p(count, doubled_mean, candidates, link, seed=1):
    """The share of DRAWS random draws of `count` directions between neighbouring candidates
    (points; without repeats within a draw) whose mean doubled direction is at least as far from
    all the candidates' as `doubled_mean` is, as (k + 1) / (DRAWS + 1); None where the candidates
    have fewer neighbour pairs than `count`."""
    directions = doubled_directions(candidates, neighbour_pairs(candidates, link))
    if len(directions) < count:
        return None
    own = directions.mean()
    far = abs(doubled_mean - own) - 1e-9      # a draw as far counts (a lattice's directions tie, to round-off)
    rng = np.random.default_rng(seed)
    at_least = sum(abs(directions[rng.choice(len(directions), count, replace=False)].mean() - own) >= far
                   for _ in range(DRAWS))
    return (at_least + 1) / (DRAWS + 1)


def chain_orientation(x, y, link, candidates=None):
    """The direction of the crack chains among failures at (x, y): {mean (degrees from the x
    axis, axial, in (-90, 90]), resultant (R), spread (degrees, axial circular standard
    deviation), p (Rayleigh), p_drawn (the drawn test among `candidates`, an (m, 2) array of
    the springs' midpoints; None without them), pairs, failures (those with a neighbour)};
    mean, resultant, spread and the chances None when no two failures are neighbours."""
    points = np.c_[np.asarray(x, float), np.asarray(y, float)]
    pairs = neighbour_pairs(points, link)
    result = {"pairs": len(pairs), "failures": len(np.unique(pairs)), "mean": None, "resultant": None,
              "spread": None, "p": None, "p_drawn": None}
    if len(pairs) == 0:
        return result
    doubled = doubled_directions(points, pairs).mean()
    resultant = min(abs(doubled), 1.0)
    mean = 0.5 * math.degrees(np.angle(doubled))
    result.update(mean=mean + 180.0 if mean <= -90.0 else mean, resultant=resultant,
                  spread=0.5 * math.degrees(math.sqrt(-2.0 * math.log(max(resultant, 1e-12)))),
                  p=math.exp(-min(result["pairs"], result["failures"]) * resultant ** 2))
    if candidates is not None:
        result["p_drawn"] = drawn_p(min(result["pairs"], result["failures"]), doubled,
                                    np.asarray(candidates, float), link)
    return result
