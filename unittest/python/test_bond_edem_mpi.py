"""bond_style edem on a 3D block pulled apart: the same failures on 1, 2 and 4 MPI ranks,
positions equal to round-off, no spring lost or doubled at rank boundaries, and a restart in
the middle equal to the uninterrupted run; for both the removal and the two-stage model.
"""
import numpy as np
import pytest

from conftest import read_sorted_dump, run_lmp

NX, NY, NZ = 8, 5, 5
NSPRINGS = (NX - 1) * NY * NZ + NX * (NY - 1) * NZ + NX * NY * (NZ - 1)    # simple cubic


def write_block(path):
    """An 8 x 5 x 5 simple-cubic block of unit spheres, jittered, with small random velocities."""
    rng = np.random.default_rng(7)
    grid = np.stack(np.meshgrid(np.arange(NX), np.arange(NY), np.arange(NZ), indexing="ij"),
                    axis=-1).reshape(-1, 3).astype(float)
    positions = grid + rng.uniform(-0.02, 0.02, grid.shape)
    velocities = rng.uniform(-0.05, 0.05, grid.shape)
    lines = ["EDEM pulled block", "", f"{len(grid)} atoms", "1 atom types", "1 bond types", "",
             "-2 10 xlo xhi", "-2 7 ylo yhi", "-2 7 zlo zhi", "", "Atoms # bpm/sphere", ""]
    lines += [f"{i + 1} 1 1 1.0 1000.0 {x:.12f} {y:.12f} {z:.12f}" for i, (x, y, z) in enumerate(positions)]
    lines += ["", "Velocities", ""]
    lines += [f"{i + 1} {a:.12f} {b:.12f} {c:.12f} 0 0 0" for i, (a, b, c) in enumerate(velocities)]
    path.write_text("\n".join(lines) + "\n")


SETUP = """
units si
atom_style bpm/sphere
atom_modify map array
boundary s s s
newton on off
comm_modify vel yes cutoff 3.0
special_bonds lj/coul 1 1 1
read_data block.data extra/bond/per/atom 12 extra/special/per/atom 50
pair_style zero 1.2
pair_coeff * *
neighbor 0.3 bin
bond_style {bond_style} store/local failures 2000 id1 id2 time x y z cause
bond_coeff 1 1e6 5e5 1.003 1400 0.4 {dashpots}
create_pore_springs all all 1 1.05
region leftend block INF 0.5 INF INF INF INF
region rightend block 6.5 INF INF INF INF INF
group left region leftend
group right region rightend
group middle subtract all left right
velocity middle ramp vx -1.0 1.0 x 0 7 sum yes units box
timestep 1e-4
"""

RUN = """
fix pull_left left move linear -1.0 0 0.3
fix pull_right right move linear 1.0 0.6 -0.3
fix integrate middle nve/sphere
compute springs all edem/springs
thermo_style custom step c_springs[1] c_springs[2] c_springs[3] c_springs[4]
thermo 100
"""

DUMP = "write_dump all custom final.dump id x y z vx vy vz modify sort id format float %.17g\n"
MODELS = {"removal": "edem", "two-stage": "edem two-stage yes"}
DASHPOTS = "500 200"


def spring_counts(screen):
    """(step, intact, cracked, tension, shear) for each thermo line."""
    rows = []
    for line in screen.splitlines():
        words = line.split()
        if len(words) == 5 and all(w.replace(".", "", 1).isdigit() for w in words):
            rows.append(tuple(int(float(w)) for w in words))
    return rows


def run_block(tmp_path, name, model, nprocs, script, dashpots=DASHPOTS):
    workdir = tmp_path / name
    workdir.mkdir()
    write_block(workdir / "block.data")
    screen = run_lmp(SETUP.format(bond_style=MODELS[model], dashpots=dashpots) + script, workdir, nprocs)
    return workdir, screen


def uninterrupted(tmp_path, model, nprocs, dashpots=DASHPOTS):
    workdir, screen = run_block(tmp_path, f"{model}-np{nprocs}-{dashpots.replace(' ', '-')}", model,
                                nprocs, RUN + "run 2000\n" + DUMP, dashpots)
    return np.array(read_sorted_dump(workdir / "final.dump")), spring_counts(screen)


@pytest.fixture(scope="module", params=sorted(MODELS))
def reference(request, tmp_path_factory):
    model = request.param
    positions, counts = uninterrupted(tmp_path_factory.mktemp(model), model, 1)
    return model, positions, counts


def test_about_a_third_fail_and_every_spring_is_accounted_for(reference):
    model, _, counts = reference
    assert counts[0] == (0, NSPRINGS, 0, 0, 0)
    _, intact, cracked, tension, shear = counts[-1]
    assert 0.25 * NSPRINGS < tension + shear < 0.5 * NSPRINGS
    assert tension > 0 and shear > 0
    for _, intact, cracked, tension, shear in counts:
        assert intact + tension + shear == NSPRINGS    # nothing lost or doubled
        if model == "removal":
            assert cracked == 0
        else:
            assert cracked == tension + shear      # all still present, none apart yet


@pytest.mark.parametrize("nprocs", [2, 4])
def test_same_failures_and_positions_on_more_ranks(reference, tmp_path, nprocs):
    model, positions, counts = reference
    other_positions, other_counts = uninterrupted(tmp_path, model, nprocs)
    assert other_counts == counts
    assert np.abs(other_positions - positions).max() < 1e-10


@pytest.mark.parametrize("dashpots, tolerance", [("0 0", 1e-10), (DASHPOTS, 1e-6)])
def test_restart_in_the_middle_equals_uninterrupted_run(reference, tmp_path, dashpots, tolerance):
    """Without dashpots the restarted run equals the uninterrupted one to round-off. With them
    it differs slightly, as any velocity-dependent force in LAMMPS does: the run's setup
    recomputes the forces from the full-step velocities of the restart file."""
    model = reference[0]
    positions, counts = uninterrupted(tmp_path, model, 1, dashpots)
    workdir, _ = run_block(tmp_path, "restart", model, 4, RUN + "run 1000\nwrite_restart half.restart\n",
                           dashpots)
    second = ("read_restart half.restart\npair_coeff * *\nneighbor 0.3 bin\n"
              "comm_modify vel yes cutoff 3.0\n" + RUN + "run 1000\n" + DUMP)
    screen = run_lmp(second, workdir, 4, name="in.second")
    assert spring_counts(screen)[-1][1:] == counts[-1][1:]
    restarted = np.array(read_sorted_dump(workdir / "final.dump"))
    assert np.abs(restarted - positions).max() < tolerance


def test_restart_written_during_a_run_equals_uninterrupted_run(reference, tmp_path):
    """A restart file written by the restart command in the middle of a run (step 1000 of
    1500) carries the history of that step: continued from it, the run ends where the
    uninterrupted one does (no dashpots: to round-off)."""
    model = reference[0]
    positions, counts = uninterrupted(tmp_path, model, 1, "0 0")
    workdir, _ = run_block(tmp_path, "restart-during", model, 2,
                           RUN + "restart 1000 mid.restart\nrun 1500\n", "0 0")
    second = ("read_restart mid.restart.1000\npair_coeff * *\nneighbor 0.3 bin\n"
              "comm_modify vel yes cutoff 3.0\n" + RUN + "run 1000\n" + DUMP)
    screen = run_lmp(second, workdir, 2, name="in.second")
    assert spring_counts(screen)[-1][1:] == counts[-1][1:]
    restarted = np.array(read_sorted_dump(workdir / "final.dump"))
    assert np.abs(restarted - positions).max() < 1e-10
