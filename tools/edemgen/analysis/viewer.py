"""Output other tools read: every scene run writes view.dump (a LAMMPS dump custom of the
elements: id, type, position, radius, intact and cracked pore springs) and view-springs.dump
(a dump local of the springs: the two atom IDs, the bond type, the state: 0 intact, else the
cause of its crack, and the distance of the two elements), at the same steps. OVITO opens both
directly (view.dump as the particles, view-springs.dump through its Load trajectory modifier
as the bonds). For ParaView, write_vtk turns them into one legacy VTK file per step
(view/edem_<step>.vtk: the elements as points with their radius, type and spring counts, the
springs as lines with their state, type and length), which ParaView opens as a time series.

The dump lines come from lammps_input.viewer_dumps; the names of their columns are here."""
import pathlib

import numpy as np

from ..lammps_run import read_dump_by_step

ELEMENT_COLUMNS = ("id", "type", "x", "y", "z", "radius", "intact_springs", "cracked_springs")
SPRING_COLUMNS = ("atom1", "atom2", "bond_type", "state", "distance")
ELEMENTS_DUMP, SPRINGS_DUMP = "view.dump", "view-springs.dump"


def write_vtk(outdir):
    """view/edem_<step>.vtk for every step of the scene's view dumps; returns the files."""
    outdir = pathlib.Path(outdir)
    springs_by_step = dict(read_dump_by_step(outdir / SPRINGS_DUMP))
    folder = outdir / "view"
    folder.mkdir(exist_ok=True)
    written = []
    for step, elements in read_dump_by_step(outdir / ELEMENTS_DUMP):
        path = folder / f"edem_{step:09d}.vtk"
        path.write_text(vtk_polydata(step, elements, springs_by_step.get(step)))
        written.append(path)
    return written


def spring_ends(step, sorted_ids, springs):
    """Each spring's two ends as rows of a dump step's elements sorted by ID (sorted_ids: their
    IDs in that order); ValueError naming springs whose atoms are not among the elements."""
    ids = np.asarray(sorted_ids).astype(int)
    ends = np.c_[springs["atom1"], springs["atom2"]].astype(int)
    pairs = np.minimum(np.searchsorted(ids, ends), len(ids) - 1)
    missing = ends[ids[pairs] != ends]
    if len(missing):
        raise ValueError(f"step {step}: springs join atoms that are not among the elements: {missing[:5].tolist()}")
    return pairs


def vtk_polydata(step, elements, springs):
    """A legacy VTK POLYDATA text: the elements as vertices, the springs (if any) as lines."""
    order = np.argsort(elements["id"])
    points = np.c_[elements["x"], elements["y"], elements["z"]][order]
    n = len(order)
    lines = ["# vtk DataFile Version 3.0", f"EDEM elements and pore springs at step {step}", "ASCII",
             "DATASET POLYDATA", f"POINTS {n} double", *(f"{x!r} {y!r} {z!r}" for x, y, z in points),
             f"VERTICES {n} {2 * n}", *(f"1 {k}" for k in range(n))]
    pairs = np.empty((0, 2), dtype=int)
    if springs is not None and len(springs["atom1"]):
        pairs = spring_ends(step, elements["id"][order], springs)
        lines += [f"LINES {len(pairs)} {3 * len(pairs)}", *(f"2 {a} {b}" for a, b in pairs)]
    lines += [f"POINT_DATA {n}"]
    for name in ("radius", "type", "intact_springs", "cracked_springs"):
        lines += [f"SCALARS {name} double 1", "LOOKUP_TABLE default", *map(repr, elements[name][order])]
    # cell data: the vertices first, then the lines (VTK's order); a vertex has state -1
    ncells = n + len(pairs)
    lines += [f"CELL_DATA {ncells}"]
    for name, vertex_value in (("state", -1.0), ("bond_type", 0.0), ("distance", 0.0)):
        values = np.full(ncells, vertex_value)
        if len(pairs):
            values[n:] = springs[name]
        lines += [f"SCALARS {name} double 1", "LOOKUP_TABLE default", *map(repr, values)]
    return "\n".join(lines) + "\n"
