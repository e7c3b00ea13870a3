"""Writing LAMMPS data files."""
import pathlib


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
