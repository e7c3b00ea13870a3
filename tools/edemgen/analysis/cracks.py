"""Crack patterns from the failure log: cracked springs joined into crack segments, and the
segments' orientation (the en-echelon fissures "at a certain angle to the shear plane" of
"Study of fracture process of an earthquake fault", Fig. 6).

A crack segment is a connected set of failures whose midpoints lie within `link` of each
other (about one element diameter: neighbouring springs of one crack). Its direction is the
principal axis of its points (the largest eigenvector of their covariance) and its elongation
the ratio of the axes; directions are axial (theta and theta + 180 degrees are one), so their
mean and spread are those of the doubled angles (the axial statistics of "Statistics of
Directional Data").
"""
import math

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree


def segments(x, y, link):
    """The crack segments: a list of index arrays into (x, y), largest first."""
    points = np.c_[np.asarray(x, float), np.asarray(y, float)]
    if len(points) == 0:
        return []
    pairs = cKDTree(points).query_pairs(link, output_type="ndarray")
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(len(points), len(points)))
    _, label = connected_components(graph, directed=False)
    found = [np.flatnonzero(label == k) for k in np.unique(label)]
    return sorted(found, key=len, reverse=True)


def direction(x, y):
    """(angle in degrees in (-90, 90] from the x axis, elongation, length) of a set of points."""
    points = np.c_[x, y] - np.mean(np.c_[x, y], axis=0)
    values, vectors = np.linalg.eigh(np.cov(points.T))
    major = vectors[:, 1]
    angle = math.degrees(math.atan2(major[1], major[0]))
    angle = angle - 180.0 if angle > 90.0 else angle + 180.0 if angle <= -90.0 else angle
    elongation = math.sqrt(values[1] / max(values[0], 1e-30 * values[1]))
    projected = points @ major
    return angle, elongation, float(projected.max() - projected.min())


def orientation(x, y, link, min_size=5, min_elongation=2.0):
    """The orientation of the elongated crack segments of at least `min_size` failures: {mean
    angle (degrees from the x axis, axial), spread (degrees, axial circular standard deviation),
    segment count, their angles, elongations and lengths}, the mean weighted by the segments'
    failure counts; mean and spread None when no segment qualifies."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    rows = [(*direction(x[k], y[k]), len(k)) for k in segments(x, y, link) if len(k) >= min_size]
    rows = [r for r in rows if r[1] >= min_elongation]
    result = {"segments": len(rows), "angles": [r[0] for r in rows], "elongations": [r[1] for r in rows],
              "lengths": [r[2] for r in rows], "mean": None, "spread": None}
    if rows:
        doubled = np.radians(2 * np.array(result["angles"]))
        weights = np.array([r[3] for r in rows], float)
        resultant = np.sum(weights * np.exp(1j * doubled)) / weights.sum()
        result["mean"] = 0.5 * math.degrees(np.angle(resultant))
        result["spread"] = 0.5 * math.degrees(math.sqrt(-2.0 * math.log(max(abs(resultant), 1e-12))))
    return result
