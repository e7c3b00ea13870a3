"""fix edem/excite gives the same answer on 1, 2 and 4 MPI ranks and across a restart.

The base group is driven by the shipped three-component record, scaled so that the ground
moves by several processor sub-domains: the stored base positions must migrate with their
atoms. The free group feels the inertial load of a sine. Atoms do not interact, so each
trajectory is computed by the same arithmetic on any rank count and must agree to the bit
(the atoms come from a data file: LAMMPS's create_atoms numbers atoms by rank).
"""
import shutil

import numpy as np
import pytest

from conftest import SOURCE_DIR, read_sorted_dump, run_lmp

RECORD = SOURCE_DIR / "examples" / "edem" / "excite" / "synthetic-xyz.txt"

NATOMS = 512


def write_data_file(path):
    """Atoms on a jittered 8^3 grid in a 20 m periodic box, types 1 and 2 alternating."""
    rng = np.random.default_rng(4711)
    grid = np.stack(np.meshgrid(*[np.arange(8)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
    positions = 2.5 * (grid + 0.5) + rng.uniform(-0.4, 0.4, size=grid.shape)
    lines = ["EDEM excite MPI test", "", f"{NATOMS} atoms", "2 atom types", "",
             "0 20 xlo xhi", "0 20 ylo yhi", "0 20 zlo zhi", "", "Atoms # atomic", ""]
    lines += [f"{i + 1} {1 + i % 2} {x:.17g} {y:.17g} {z:.17g}" for i, (x, y, z) in enumerate(positions)]
    path.write_text("\n".join(lines) + "\n")


SETUP = """
units si
atom_style atomic
atom_modify map array
boundary p p p
read_data atoms.data
mass 1 2.0
mass 2 5.0
pair_style zero 1.0
pair_coeff * *
neigh_modify every 1 delay 0 check no
group base type 1
group free type 2
velocity free set 2.0 -1.5 1.0
timestep 0.01
"""

FIXES = """
fix ground base edem/excite file synthetic-xyz.txt scale 6000.0 apply base
fix shake free edem/excite sine 3.0 400.0 -200.0 100.0 phase 20 ramp 0.1
fix move free nve
thermo_style custom step f_ground[7] f_ground[8] f_shake[1]
thermo 10
"""

DUMP = "write_dump all custom {name} id x y z ix iy iz vx vy vz modify sort id format float %.17g\n"


def prepare(tmp_path, name):
    workdir = tmp_path / name
    workdir.mkdir()
    shutil.copy(RECORD, workdir)
    write_data_file(workdir / "atoms.data")
    return workdir


def uninterrupted(tmp_path, nprocs):
    workdir = prepare(tmp_path, f"np{nprocs}")
    screen = run_lmp(SETUP + FIXES + "run 1000\n" + DUMP.format(name="final.dump"), workdir, nprocs)
    return read_sorted_dump(workdir / "final.dump"), screen


def test_ground_displacement_crosses_subdomains(tmp_path):
    """The test's premise: the base moves by more than a 4-rank sub-domain (10 m)."""
    _, screen = uninterrupted(tmp_path, 1)
    rows = [line.split() for line in screen.splitlines()]
    disp_x = [abs(float(r[1])) for r in rows if len(r) == 4 and r[0].isdigit()]
    assert len(disp_x) == 101
    assert max(disp_x) > 10.0


@pytest.mark.parametrize("nprocs", [2, 4])
def test_same_trajectories_on_more_ranks(tmp_path, nprocs):
    reference, _ = uninterrupted(tmp_path, 1)
    assert len(reference) == NATOMS
    assert uninterrupted(tmp_path, nprocs)[0] == reference


def test_restart_on_four_ranks_equals_uninterrupted_run(tmp_path):
    reference, _ = uninterrupted(tmp_path, 1)
    workdir = prepare(tmp_path, "restart")
    run_lmp(SETUP + FIXES + "run 500\nwrite_restart half.restart\n", workdir, 4, name="in.first")
    second = ("read_restart half.restart\npair_coeff * *\nneigh_modify every 1 delay 0 check no\n"
              + FIXES + "run 500\n" + DUMP.format(name="final.dump"))
    run_lmp(second, workdir, 4, name="in.second")
    assert read_sorted_dump(workdir / "final.dump") == reference
