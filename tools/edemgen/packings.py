"""Packings of spheres used by tests, benchmarks and scenes."""
import numpy as np


def granular_column(n_floor, nx, layers, radii, spacing, jitter, seed, density=2500.0,
                    speed=0.0, spin=0.0):
    """A floor of n_floor x n_floor fixed unit spheres (type 2) at z = 0.5 under a column of
    nx x nx x layers grains (type 1) on a grid of the given spacing, jittered, with radii drawn
    uniformly from `radii` = (rmin, rmax) and random velocities up to `speed` and rotations up
    to `spin`. Returns (atoms, velocities, box) for lammps_data.write_data with style sphere."""
    rng = np.random.default_rng(seed)
    atoms = [(2, 1.0, density, 0.5 + i, 0.5 + j, 0.5) for i in range(n_floor) for j in range(n_floor)]
    velocities = [(0.0,) * 6 for _ in atoms]
    offset = 0.5 + 0.5 * (spacing - 1.0)
    for layer in range(layers):
        for i in range(nx):
            for j in range(nx):
                x = offset + spacing * i + rng.uniform(-jitter, jitter)
                y = offset + spacing * j + rng.uniform(-jitter, jitter)
                z = 1.0 + offset + spacing * layer
                atoms.append((1, 2.0 * rng.uniform(*radii), density, x, y, z))
                velocities.append((*rng.uniform(-speed, speed, 3), *rng.uniform(-spin, spin, 3)))
    height = 2.0 + spacing * layers
    box = ((0.0, float(n_floor)), (0.0, float(n_floor)), (-1.0, height))
    return atoms, velocities, box


# LAMMPS commands that settle a granular_column(): the floor (type 2) held, the grains under
# gravity; the pair style and the run lines are the caller's.
COLUMN_DYNAMICS = """
group floor type 2
group grains type 1
neighbor 0.2 bin
neigh_modify delay 0
fix move grains nve/sphere
fix weight grains gravity 9.81 vector 0 0 -1
timestep 1e-4
"""
