"""edemgen writes LAMMPS data files that LAMMPS reads back as written."""
import numpy as np

from edemgen.lammps_data import write_data
from edemgen.packings import granular_column


def test_column_data_file_reads_back_in_lammps(tmp_path):
    from lammps import lammps

    atoms, velocities, box = granular_column(n_floor=3, nx=2, layers=2, radii=(0.3, 0.4),
                                             spacing=1.2, jitter=0.05, seed=1, speed=0.1)
    path = tmp_path / "column.data"
    write_data(path, "test column", box, "sphere", 2, atoms, velocities)
    lmp = lammps(cmdargs=["-nocite", "-log", "none", "-screen", "none"])
    try:
        lmp.commands_string(f"atom_style sphere\natom_modify map array\nread_data {path}")
        assert lmp.get_natoms() == 9 + 8
        radius = np.ctypeslib.as_array(lmp.extract_atom("radius"), shape=(17,))
        tags = np.ctypeslib.as_array(lmp.extract_atom("id"), shape=(17,))
        expected = {n + 1: atom[1] / 2 for n, atom in enumerate(atoms)}
        for tag, r in zip(tags, radius):
            assert r == expected[tag]
        assert radius.min() >= 0.3 and radius.max() <= 0.5
    finally:
        lmp.close()


def test_grains_sit_above_the_floor_without_overlapping_it():
    atoms, _, _ = granular_column(n_floor=4, nx=3, layers=3, radii=(0.35, 0.5), spacing=1.1,
                                  jitter=0.05, seed=2)
    grains = [a for a in atoms if a[0] == 1]
    assert len(grains) == 27
    assert min(a[5] - a[1] / 2 for a in grains) > 1.0    # bottom of the lowest grain above the floor top
