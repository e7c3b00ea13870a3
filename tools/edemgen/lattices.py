"""Regular lattices of equal elements, clipped to shapes, and the pore springs between them."""
import math

import numpy as np
from scipy.spatial import cKDTree

from . import materials
from .errors import ParameterError

KINDS = {"square": 2, "hex": 2, "sc": 3, "fcc": 3}


def lattice_points(kind, counts, spacing):
    """Points of a block: counts = sites per axis (square: nx ny, rows of a hex lattice: nx
    per row and ny rows, sc: nx ny nz cells, fcc: nx ny nz conventional cells of 4 sites).
    spacing = nearest-neighbour distance. Returns an (N, 3) array (z = 0 in 2D)."""
    if kind not in KINDS:
        raise ParameterError(f"unknown lattice {kind!r} (choose from {', '.join(KINDS)})")
    dim = KINDS[kind]
    if len(counts) != dim or any(int(c) != c or c < 1 for c in counts):
        raise ParameterError(f"lattice {kind} needs {dim} whole counts >= 1, got {list(counts)}")
    if not spacing > 0:
        raise ParameterError(f"spacing {spacing} must be > 0")
    if kind == "square":
        grid = np.mgrid[0:counts[0], 0:counts[1]].reshape(2, -1).T.astype(float)
        return np.c_[grid * spacing, np.zeros(len(grid))]
    if kind == "hex":
        rows = []
        for j in range(counts[1]):
            x = spacing * (np.arange(counts[0]) + 0.5 * (j % 2))
            rows.append(np.c_[x, np.full(counts[0], j * spacing * math.sqrt(3) / 2), np.zeros(counts[0])])
        return np.vstack(rows)
    cells = np.mgrid[0:counts[0], 0:counts[1], 0:counts[2]].reshape(3, -1).T.astype(float)
    if kind == "sc":
        return cells * spacing
    basis = np.array([[0, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5], [0, 0.5, 0.5]])
    a = spacing * math.sqrt(2)    # cubic cell of an fcc lattice with nearest distance `spacing`
    return ((cells[:, None, :] + basis[None, :, :]).reshape(-1, 3)) * a


def clip(points, inside):
    """Keep the points for which inside(x, y, z) is true (a shape: beam, column, slab...)."""
    keep = np.array([bool(inside(*p)) for p in points], dtype=bool)
    return points[keep]


def pore_spring_pairs(points, radii, alpha):
    """Pairs (i < j) with centre distance < alpha (r_i + r_j): the pore springs of eq. 3 of
    "Three dimensional extended distinct element method applied to bridge collapse analysis",
    as create_pore_springs makes them."""
    radii = np.broadcast_to(np.asarray(radii, dtype=float), (len(points),))
    tree = cKDTree(points)
    candidates = tree.query_pairs(2 * alpha * radii.max(), output_type="ndarray")
    if len(candidates) == 0:
        return candidates.reshape(0, 2)
    d = np.linalg.norm(points[candidates[:, 0]] - points[candidates[:, 1]], axis=1)
    return candidates[d < alpha * (radii[candidates[:, 0]] + radii[candidates[:, 1]])]


def longest_spring(points, pairs):
    """The longest distance between the elements of `pairs` (indices into points)."""
    return float(np.linalg.norm(points[pairs[:, 1]] - points[pairs[:, 0]], axis=1).max())


def nearest_neighbour_bond_count(kind, counts):
    """Closed-form number of nearest-neighbour pairs of a block of lattice_points()."""
    if kind == "square":
        nx, ny = counts
        return (nx - 1) * ny + nx * (ny - 1)
    if kind == "hex":
        nx, ny = counts
        return (nx - 1) * ny + (ny - 1) * (2 * nx - 1)    # along rows + two diagonals per site
    if kind == "sc":
        nx, ny, nz = counts
        return (nx - 1) * ny * nz + nx * (ny - 1) * nz + nx * ny * (nz - 1)
    raise ParameterError(f"no closed form for lattice {kind!r}")


# -- long-wave speeds (the impulse test of checks/wave.py measures the longitudinal one) --------

def neighbour_directions(kind):
    if kind == "chain":
        return np.array([[1.0, 0, 0], [-1.0, 0, 0]])
    if kind in ("square", "sc"):
        dim = 2 if kind == "square" else 3
        return np.vstack([np.eye(3)[:dim], -np.eye(3)[:dim]])
    if kind == "hex":
        angles = np.radians(np.arange(0, 360, 60))
        return np.c_[np.cos(angles), np.sin(angles), np.zeros(6)]
    vectors = [v for v in np.array(np.meshgrid([-1, 0, 1], [-1, 0, 1], [-1, 0, 1])).reshape(3, -1).T
               if np.abs(v).sum() == 2]
    return np.array(vectors) / math.sqrt(2.0)


def lattice_factor(kind, KN, KS, polarisation="longitudinal"):
    """Long-wave speed along x over d sqrt(K_N / m): of a longitudinal wave,
    m c^2 = 1/2 sum over the neighbours (K_N cos^4 t + K_S cos^2 t sin^2 t) d^2, t the angle
    between a neighbour and x; of a transverse wave of a 2D lattice (displacement along y),
    where the moment balance turns each element with the lattice's rotation so that a shear
    spring sees the symmetric strain only, m c^2 = 1/2 sum (K_N cos^2 t sin^2 t
    + K_S (cos^2 t - sin^2 t)^2 / 4) d^2: in the hexagonal lattice (3/8) (K_N + K_S) d^2. A
    chain has no transverse long wave (it bends as a beam)."""
    n = neighbour_directions(kind)
    cos = n[:, 0]
    if polarisation == "longitudinal":
        sum_terms = 0.5 * np.sum(KN * cos ** 4 + KS * cos ** 2 * (1.0 - cos ** 2))
    elif kind in ("hex", "square"):
        sin = n[:, 1]
        sum_terms = 0.5 * np.sum(KN * cos ** 2 * sin ** 2 + KS * (0.5 * (cos ** 2 - sin ** 2)) ** 2)
    else:
        raise ParameterError(f"the transverse long-wave speed is that of a 2D lattice (hex, square), not {kind}")
    return math.sqrt(sum_terms / KN)


def lattice_speed(kind, springs, polarisation="longitudinal"):
    """The lattice's long-wave speed (m/s) along x, of its compressed springs (K_N, K_S)."""
    d = 2 * springs.radius
    return d * math.sqrt(springs.KN / springs.mass) * lattice_factor(kind, springs.KN, springs.KS, polarisation)


def at_p_speed(kind, springs):
    """The springs stiffened (materials.stiffened) so that the lattice's long-wave P speed, its
    closed form above, is springs.vp (the frame paper estimates the normal spring "by Vp, which
    is obtained from the impulsive numerical experiment"; the impulse test measures the closed
    form within 0.5 %, its front lagging by the lattice's dispersion); K_S / K_N kept."""
    return materials.stiffened(springs, (springs.vp / lattice_speed(kind, springs)) ** 2)
