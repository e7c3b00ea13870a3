"""Writing LAMMPS data files."""
import pathlib

import numpy as np


def write_data(path, title, box, style, ntypes, atoms, velocities=None, nbondtypes=0, bonds=()):
    """Write a LAMMPS data file.

    box: ((xlo, xhi), (ylo, yhi), (zlo, zhi)); style: the atom style named in the Atoms
    section; atoms: one sequence per atom with the style's columns after the atom ID (e.g.
    type, diameter, density, x, y, z for sphere); velocities: optional, one sequence per atom
    (vx vy vz, and wx wy wz for finite-size styles); bonds: (type, atom1, atom2) with 1-based
    atom IDs. Atom IDs are 1, 2, ... in list order.
    """
    lines = [title, "", f"{len(atoms)} atoms", f"{ntypes} atom types"]
    if bonds:
        lines.append(f"{len(bonds)} bonds")
    if nbondtypes:
        lines.append(f"{nbondtypes} bond types")
    lines.append("")
    lines += [f"{lo!r} {hi!r} {axis}lo {axis}hi" for (lo, hi), axis in zip(box, "xyz")]
    lines += ["", f"Atoms # {style}", ""]
    lines += [f"{n} " + " ".join(_format(value) for value in atom) for n, atom in enumerate(atoms, 1)]
    if velocities is not None:
        lines += ["", "Velocities", ""]
        lines += [f"{n} " + " ".join(_format(value) for value in v) for n, v in enumerate(velocities, 1)]
    if bonds:
        lines += ["", "Bonds", ""]
        lines += [f"{n} {t} {i} {j}" for n, (t, i, j) in enumerate(bonds, 1)]
    pathlib.Path(path).write_text("\n".join(lines) + "\n")


def _format(value):
    if isinstance(value, (int,)) and not isinstance(value, bool):
        return str(value)
    return repr(float(value))


def write_elements(path, title, points, types, diameter, rho, ntypes, margin, z_range=(None, None), nbondtypes=0,
                   bonds=None):
    """A bpm/sphere data file of elements of one diameter: points (N, 3) with their atom types
    and densities (rho: one for all, or one each); the box is their extent plus `margin`, its z
    range replaced where z_range says (the slab of 2D disks, a floor); bonds: (bond type of
    each, pairs (0-based)) or None."""
    lo, hi = points.min(axis=0) - margin, points.max(axis=0) + margin
    for bound, value in zip((lo, hi), z_range):
        if value is not None:
            bound[2] = value
    densities = np.broadcast_to(np.asarray(rho, dtype=float), (len(points),))
    atoms = [(1, int(t), diameter, float(r), *p) for t, r, p in zip(types, densities, points)]
    bond_rows = () if bonds is None else [(int(t), int(i) + 1, int(j) + 1) for t, (i, j) in zip(*bonds)]
    write_data(path, title, tuple(zip(lo, hi)), "bpm/sphere", ntypes, atoms, nbondtypes=nbondtypes, bonds=bond_rows)
