#!/usr/bin/env python3
"""Write data.edem: a small bonded cluster of spheres for LAMMPS's force-style harness.

18 spheres (3 x 3 x 2, spacing 1.0, radius 0.5, jittered by up to 0.04) with nearest-
neighbour bonds (type 1 along x, type 2 otherwise), random velocities and rotations, so that
normal, tangential, dashpot and rotation terms all contribute. Deterministic (fixed seed).
    make_data_edem.py > data.edem
"""
import itertools
import random

random.seed(20250204)
N = (3, 3, 2)
sites = list(itertools.product(range(N[0]), range(N[1]), range(N[2])))
index = {site: k + 1 for k, site in enumerate(sites)}
bonds = []
for site in sites:
    for axis in range(3):
        other = list(site)
        other[axis] += 1
        if tuple(other) in index:
            bonds.append((1 if axis == 0 else 2, index[site], index[tuple(other)]))

print("EDEM force-style test cluster (make_data_edem.py)\n")
print(f"{len(sites)} atoms\n2 atom types\n{len(bonds)} bonds\n2 bond types\n")
print("-2 5 xlo xhi\n-2 5 ylo yhi\n-2 4 zlo zhi\n")
print("Atoms # bpm/sphere\n")
for site in sites:
    k = index[site]
    x = [c + random.uniform(-0.04, 0.04) for c in site]
    atom_type = 1 + (k % 2)
    print(f"{k} 1 {atom_type} 1.0 {1000.0 + 100.0 * atom_type} {x[0]:.6f} {x[1]:.6f} {x[2]:.6f}")
print("\nVelocities\n")
for site in sites:
    v = [random.uniform(-0.1, 0.1) for _ in range(3)]
    w = [random.uniform(-0.2, 0.2) for _ in range(3)]
    print(f"{index[site]} " + " ".join(f"{c:.6f}" for c in v + w))
print("\nBonds\n")
for n, (bond_type, i, j) in enumerate(bonds, start=1):
    print(f"{n} {bond_type} {i} {j}")
