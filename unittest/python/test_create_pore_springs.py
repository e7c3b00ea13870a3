"""create_pore_springs finds every pair within alpha (r_i + r_j), once, across MPI ranks and
periodic images: a periodic simple-cubic lattice of N spheres gets exactly 3 N springs (every
atom has 6 neighbours at one spacing, and the 12 at sqrt(2) spacings are out of reach)."""
import pytest

from conftest import run_lmp

LATTICE = """
units si
atom_style bpm/sphere
atom_modify map array
boundary p p p
newton on off
comm_modify vel yes
lattice sc 1.0
region box block 0 6 0 5 0 4
create_box 2 box bond/types 2 extra/bond/per/atom 8 extra/special/per/atom 30
create_atoms 1 box
set group all diameter {diameter}
set group all density 1000
pair_style zero 1.2
pair_coeff * *
neighbor 0.4 bin
special_bonds lj 0 1 1 coul 1 1 1
bond_style edem
bond_coeff * 1e6 5e5 1.01 100 0.5 0 0
create_pore_springs all all 1 {alpha}
create_pore_springs all all 2 {alpha}
compute springs all edem/springs
thermo_style custom step atoms bonds c_springs[1]
run 0
"""

NATOMS = 6 * 5 * 4


def spring_count(screen):
    for line in screen.splitlines():
        words = line.split()
        if len(words) == 4 and words[0] == "0":
            return int(words[2]), float(words[3])
    raise AssertionError("no thermo line in:\n" + screen)


@pytest.mark.parametrize("nprocs", [1, 2, 4])
def test_periodic_lattice_gets_three_springs_per_atom(tmp_path, nprocs):
    screen = run_lmp(LATTICE.format(diameter=1.0, alpha=1.05), tmp_path, nprocs)
    assert spring_count(screen) == (3 * NATOMS, 3 * NATOMS)    # the second call adds none


@pytest.mark.parametrize("nprocs", [1, 4])
def test_radius_aware_reach(tmp_path, nprocs):
    """Diameter 0.7: alpha (r_i + r_j) = 1.05 * 0.7 < 1, no pair is within reach; with
    alpha = 1.5 the reach 1.05 takes the nearest neighbours only."""
    assert spring_count(run_lmp(LATTICE.format(diameter=0.7, alpha=1.05), tmp_path, nprocs)) == (0, 0)
    assert spring_count(run_lmp(LATTICE.format(diameter=0.7, alpha=1.5), tmp_path, nprocs)) == \
        (3 * NATOMS, 3 * NATOMS)
