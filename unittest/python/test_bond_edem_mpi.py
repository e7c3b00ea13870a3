"""bond_style edem on a 3D block pulled apart: the same failures on 1, 2 and 4 MPI ranks,
positions equal to round-off, no spring lost or doubled at rank boundaries, and a restart in
the middle equal to the uninterrupted run; for the removal and the two-stage model, without
and with the element springs of pair_style edem (between bonded elements computed by the bond
style, which hands a contact over to the pair style when its spring goes). The element springs
give the same run whether the bond style or the pair style computes them.
"""
import math
import re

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
newton {newton}
comm_modify vel yes cutoff 3.0
special_bonds {special}
read_data block.data extra/bond/per/atom 12 extra/special/per/atom 50
{pair}
neighbor 0.3 bin
bond_style {bond_style} store/local failures 2000 id1 id2 time x y z cause
bond_coeff 1 1e6 5e5 1.003 1400 0.4 {dashpots}{keywords}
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
PAIR_ZERO = "pair_style zero 1.2\npair_coeff * *"
PAIR_EDEM = "pair_style edem\npair_coeff * * 4e5 2e5 0.5 0 0"
BONDED_SKIPPED, ALL_PAIRS = "lj 0 1 1 coul 1 1 1", "lj/coul 1 1 1"
# bond style, pair style, special weights
MODELS = {"removal": ("edem", PAIR_ZERO, BONDED_SKIPPED),
          "two-stage": ("edem two-stage yes", PAIR_ZERO, BONDED_SKIPPED),
          "removal-contacts": ("edem", PAIR_EDEM, BONDED_SKIPPED),
          "two-stage-contacts": ("edem two-stage yes", PAIR_EDEM, BONDED_SKIPPED),
          "removal-contacts-by-pair": ("edem overlay/pair yes", PAIR_EDEM, ALL_PAIRS),
          "two-stage-contacts-by-pair": ("edem two-stage yes overlay/pair yes", PAIR_EDEM, ALL_PAIRS),
          "two-stage-steel-contacts": ("edem two-stage yes", PAIR_EDEM, BONDED_SKIPPED),
          "removal-slip-weakening-contacts": ("edem", PAIR_EDEM, BONDED_SKIPPED)}
# the reinforcement of cracked springs: yields (its plastic elongation is history) and ruptures;
# the cracks slide at a friction of their own
STEEL = {"two-stage-steel-contacts": " steel_k 2e5 steel_yield 300 steel_strain 0.05 crack_mu 0.7"}
# springs that slide and lose their cohesion over 2 mm before they fail (their slip is history)
SLIP_WEAKENING = {"removal-slip-weakening-contacts": " slip_weakening 2e-3"}
DASHPOTS = "500 200"


def after_restart(model):
    """pair_style zero needs its coefficients again after read_restart; edem's are in the file."""
    return "pair_coeff * *\n" if MODELS[model][1] == PAIR_ZERO else ""


def spring_counts(screen):
    """(step, intact, cracked, tension, shear) for each thermo line."""
    rows = []
    for line in screen.splitlines():
        words = line.split()
        if len(words) == 5 and all(w.replace(".", "", 1).isdigit() for w in words):
            rows.append(tuple(int(float(w)) for w in words))
    return rows


def run_block_script(tmp_path, name, script, nprocs, threads=1):
    workdir = tmp_path / name
    workdir.mkdir()
    write_block(workdir / "block.data")
    return workdir, run_lmp(script, workdir, nprocs, threads=threads)


def block_setup(model, dashpots=DASHPOTS, newton="on off"):
    bond_style, pair, special = MODELS[model]
    return SETUP.format(bond_style=bond_style, pair=pair, special=special, dashpots=dashpots,
                        newton=newton, keywords=STEEL.get(model, "") + SLIP_WEAKENING.get(model, ""))


def run_block(tmp_path, name, model, nprocs, script, dashpots=DASHPOTS, newton="on off"):
    return run_block_script(tmp_path, name, block_setup(model, dashpots, newton) + script, nprocs)


def uninterrupted(tmp_path, model, nprocs, dashpots=DASHPOTS, newton="on off"):
    name = f"{model}-np{nprocs}-{dashpots.replace(' ', '-')}-newton-{newton.replace(' ', '-')}"
    workdir, screen = run_block(tmp_path, name, model, nprocs, RUN + "run 2000\n" + DUMP, dashpots,
                                newton)
    return np.array(read_sorted_dump(workdir / "final.dump")), spring_counts(screen)


@pytest.fixture(scope="module", params=sorted(m for m in MODELS if not m.endswith("-by-pair")))
def reference(request, tmp_path_factory):
    model = request.param
    positions, counts = uninterrupted(tmp_path_factory.mktemp(model), model, 1)
    return model, positions, counts


def test_springs_fail_and_every_spring_is_accounted_for(reference):
    """About a third of the springs fail; with the element springs more do (they push the
    elements apart where they overlap, so the springs carry tension sooner)."""
    model, _, counts = reference
    assert counts[0] == (0, NSPRINGS, 0, 0, 0)
    _, intact, cracked, tension, shear = counts[-1]
    low, high = (0.6, 0.95) if "contacts" in model else (0.25, 0.5)
    assert low * NSPRINGS < tension + shear < high * NSPRINGS
    assert tension > 0 and shear > 0
    for _, intact, cracked, tension, shear in counts:
        assert intact + tension + shear == NSPRINGS    # nothing lost or doubled
        if model.startswith("removal"):
            assert cracked == 0
        elif model in STEEL:
            assert cracked <= tension + shear      # some bars may have ruptured: those springs are gone
        else:
            assert cracked == tension + shear      # all still present, none apart yet
    if model in STEEL:
        _, _, cracked, tension, shear = counts[-1]
        assert cracked < tension + shear           # bars ruptured past 5 % strain


@pytest.mark.parametrize("nprocs", [2, 4])
def test_same_failures_and_positions_on_more_ranks(reference, tmp_path, nprocs):
    model, positions, counts = reference
    other_positions, other_counts = uninterrupted(tmp_path, model, nprocs)
    assert other_counts == counts
    assert np.abs(other_positions - positions).max() < 1e-10


# compute group/group's occasional neighbour list, kept between the thermo steps it is used on
SIDES = "compute sides left group/group right\nthermo_style custom step c_springs[1] c_sides\n"


@pytest.mark.parametrize("nprocs", [2, 4])
def test_springs_fail_beside_an_occasional_neighbour_list(reference, tmp_path, nprocs):
    """The springs that fail leave the special bonds through EDEM's fix (the neighbour lists
    updated, compute group/group's occasional list left to its next build): the same run as
    without the compute."""
    model, positions, _ = reference
    workdir, screen = run_block(tmp_path, f"{model}-sides-np{nprocs}", model, nprocs,
                                RUN + SIDES + "run 2000\n" + DUMP + "info fixes\n")
    assert re.search(r"style = EDEM_UPDATE_SPECIAL_BONDS\b", screen)
    assert np.abs(np.array(read_sorted_dump(workdir / "final.dump")) - positions).max() < 1e-10


@pytest.mark.parametrize("dashpots, tolerance", [("0 0", 1e-10), (DASHPOTS, 1e-6)])
def test_restart_in_the_middle_equals_uninterrupted_run(reference, tmp_path, dashpots, tolerance):
    """Without dashpots the restarted run equals the uninterrupted one to round-off. With them
    it differs slightly, as any velocity-dependent force in LAMMPS does: the run's setup
    recomputes the forces from the full-step velocities of the restart file."""
    model = reference[0]
    positions, counts = uninterrupted(tmp_path, model, 1, dashpots)
    # write_restart straight after the run on 4 ranks: the springs' and the contacts' history as
    # the atoms carry them (fix EDEM_HISTORY_SYNC, fix EDEM_NEIGH_HISTORY)
    nprocs = 4
    workdir, _ = run_block(tmp_path, "restart", model, nprocs,
                           RUN + "run 1000\nwrite_restart half.restart\n", dashpots)
    second = ("read_restart half.restart\n" + after_restart(model) + "neighbor 0.3 bin\n"
              "comm_modify vel yes cutoff 3.0\n" + RUN + "run 1000\n" + DUMP)
    screen = run_lmp(second, workdir, nprocs, name="in.second")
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
    second = ("read_restart mid.restart.1000\n" + after_restart(model) + "neighbor 0.3 bin\n"
              "comm_modify vel yes cutoff 3.0\n" + RUN + "run 1000\n" + DUMP)
    screen = run_lmp(second, workdir, 2, name="in.second")
    assert spring_counts(screen)[-1][1:] == counts[-1][1:]
    restarted = np.array(read_sorted_dump(workdir / "final.dump"))
    assert np.abs(restarted - positions).max() < 1e-10


@pytest.mark.parametrize("newton", ["on off", "off"])
@pytest.mark.parametrize("model", ["removal-contacts", "two-stage-contacts"])
def test_element_springs_by_the_bond_style_equal_those_by_the_pair_style(tmp_path, model, newton):
    """Between bonded elements the bond style computes the element springs (overlay/pair no) or
    pair_style edem does (overlay/pair yes): the same physics, summed in another order, so the
    same failures and positions to round-off. A spring that goes while its elements touch
    (removal model, shear failures in compression) hands its contact's history to the pair
    style; with newton pair off both ranks that hold such a pair take it over."""
    by_bond, counts = uninterrupted(tmp_path, model, 2, newton=newton)
    by_pair, pair_counts = uninterrupted(tmp_path, model + "-by-pair", 2, newton=newton)
    assert pair_counts == counts
    assert np.abs(by_bond - by_pair).max() < 1e-10


UPSTREAM = pytest.mark.xfail(strict=True, reason="LAMMPS 4 Feb 2025: write_restart migrates atoms, then "
                             "fix NEIGH_HISTORY packs the contacts' history with the old neighbor list")
GRANULAR = ("pair_style granular\npair_coeff * * hooke 4e5 0 tangential linear_history 2e5 0 0.5 "
            "damping velocity limit_damping")


@pytest.mark.parametrize("pair, before_writing", [pytest.param(GRANULAR, "", marks=UPSTREAM),
                                                  (GRANULAR, "run 0 post no\n"), (PAIR_EDEM, "")],
                         ids=["granular", "granular-run-0-first", "edem"])
def test_contact_history_across_write_restart_on_four_ranks(tmp_path, pair, before_writing):
    """The block with contacts only (no pore springs), 'run 1010' against 'run 1000',
    write_restart, read_restart, 'run 10' on 4 ranks. With LAMMPS's pair granular, straight after
    a run some contacts' history is garbled (an upstream limitation, kept visible; on 1 to 3
    ranks here it is not); a 'run 0 post no' before write_restart (atoms already on their ranks,
    lists fresh) makes it exact. pair_style edem's own history fix (EDEM_NEIGH_HISTORY) writes
    the history the atoms carry: exact without the workaround. Restart files written during a
    run (the restart command) are not affected."""
    script = SETUP.format(bond_style="edem", pair=pair, special=BONDED_SKIPPED, dashpots="0 0",
                          newton="on off", keywords="")
    script = script.replace("create_pore_springs all all 1 1.05\n", "")
    whole, _ = run_block_script(tmp_path, "whole", script + RUN + "run 1010\n" + DUMP, 4)
    halves, _ = run_block_script(tmp_path, "halves", script + RUN + "run 1000\n" + before_writing +
                                 "write_restart half.restart\n", 4)
    run_lmp("read_restart half.restart\nneighbor 0.3 bin\ncomm_modify vel yes cutoff 3.0\n" + RUN +
            "run 10\n" + DUMP, halves, 4, name="in.second")
    ends = [np.array(read_sorted_dump(folder / "final.dump")) for folder in (whole, halves)]
    assert np.abs(ends[0] - ends[1]).max() < 1e-10


def test_springs_created_between_touching_elements_take_their_contact_history(tmp_path):
    """The pore springs are created after 500 steps of contacts only (create_pore_springs
    between runs): with overlay/pair no the bond style takes each touching pair's history from
    pair_style edem, so the run equals the one where pair_style edem keeps computing them."""
    ends = []
    for model in ("two-stage-contacts", "two-stage-contacts-by-pair"):
        script = block_setup(model, "0 0")
        script = script.replace("create_pore_springs all all 1 1.05\n", "")
        script += RUN + "run 500\ncreate_pore_springs all all 1 1.05\nrun 1500\n" + DUMP
        workdir, screen = run_block_script(tmp_path, model, script, 2)
        ends.append((np.array(read_sorted_dump(workdir / "final.dump")), spring_counts(screen)[-1][1:]))
    (by_bond, counts), (by_pair, pair_counts) = ends
    assert counts == pair_counts and counts[2] + counts[3] > 0    # springs failed after creation
    assert np.abs(by_bond - by_pair).max() < 1e-10


def test_rebalancing_during_the_run_carries_the_springs_history(reference, tmp_path):
    """fix balance (defined after bond_style edem) moves the subdomain walls and migrates atoms
    every 200 steps: the springs' history goes with them, the run equals the 1-rank one."""
    model, positions, counts = reference
    balance = "fix rebalance all balance 200 1.0 shift x 10 1.0\n"
    workdir, screen = run_block(tmp_path, "rebalanced", model, 2, RUN + balance + "run 2000\n" + DUMP)
    assert spring_counts(screen) == counts
    assert np.abs(np.array(read_sorted_dump(workdir / "final.dump")) - positions).max() < 1e-10


def test_fix_balance_before_bond_style_is_an_error(tmp_path):
    script = block_setup("removal").replace("bond_style", "fix rebalance all balance 200 1.0 shift x 10 1.0\nbond_style", 1)
    with pytest.raises(RuntimeError, match="bond_style edem must be defined before fix rebalance balance"):
        run_block_script(tmp_path, "balance-first", script + RUN + "run 10\n", 2)


CHAIN = """
units si
atom_style bpm/sphere
atom_modify map array
boundary f f f
newton on on
comm_modify vel yes cutoff 3.0
processors * 1 1
special_bonds lj 0 1 1 coul 1 1 1
region box block -0.6 2.4 -1 1 -1 1
create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 10
create_atoms 1 single 0 0 0
create_atoms 1 single 1 0 0
create_atoms 1 single 2 0 0
set type 1 diameter 1.0 density 1000
pair_style zero 1.2
pair_coeff * *
bond_style edem break no
bond_coeff 1 1e6 5e5 1.003 1400 0.4 0 0
create_pore_springs all all 1 1.05
fix integrate all nve/sphere
timestep 0.01
run 0
"""


@pytest.mark.parametrize("nprocs", [1, 2])
def test_the_stability_limit_sums_the_springs_stored_on_other_ranks(tmp_path, nprocs):
    """With newton bond on (break no) a spring is stored once, by its lower-ID sphere. In the
    chain 1-2-3 on 2 ranks, sphere 2's owner stores only spring 2-3; spring 1-2 is on the
    other rank, where sphere 2 is a ghost, and reverse communication adds its part of the
    stiffness. The chain's stiffest mode, tangential with rotations, has omega^2 = 8.5 ks / m
    (unittest/commands/test_bond_edem.cpp derives it): the limit 2 / omega on every rank count."""
    mass = 1000.0 * math.pi / 6.0
    limit = 2.0 / math.sqrt(8.5 * 5e5 / mass)
    workdir = tmp_path / f"chain-{nprocs}"
    workdir.mkdir()
    screen = run_lmp(CHAIN, workdir, nprocs)
    said = float(re.search(r"stability limit of the time step (\S+) ", screen).group(1))
    assert said == pytest.approx(limit, rel=1e-5)    # the log's six digits


CONTINUED = "neighbor 0.3 bin\ncomm_modify vel yes cutoff 3.0\n" + RUN + "run 1000\n" + DUMP


@pytest.mark.parametrize("model", ["removal-contacts", "two-stage-contacts"])
def test_restarts_written_between_the_pieces_of_a_run_on_four_ranks(tmp_path, model):
    """'run 2000 every 500 "write_restart ..."' on 4 ranks: the file of step 1000, continued for
    1000 steps, ends where the uninterrupted 2000 steps do (no dashpots: to round-off)."""
    positions, counts = uninterrupted(tmp_path, model, 4, "0 0")
    workdir, _ = run_block(tmp_path, "every", model, 4, RUN + 'run 2000 every 500 "write_restart every.*.restart"\n',
                           "0 0")
    screen = run_lmp("read_restart every.1000.restart\n" + after_restart(model) + CONTINUED, workdir, 4,
                     name="in.second")
    assert spring_counts(screen)[-1][1:] == counts[-1][1:]
    assert np.abs(np.array(read_sorted_dump(workdir / "final.dump")) - positions).max() < 1e-10


@pytest.mark.parametrize("model", ["removal-contacts", "two-stage-contacts"])
def test_write_restart_straight_after_read_restart_keeps_every_history(tmp_path, model):
    """read_restart, write_restart with no run between: the springs' and the contacts' history
    the atoms carry go into the second file as they came from the first, so the run from it
    equals the run from the first (2 ranks, no dashpots; the ranks' atom order differs, so to
    round-off)."""
    workdir, _ = run_block(tmp_path, "first", model, 2, RUN + "run 1000\nwrite_restart half.restart\n", "0 0")
    run_lmp("read_restart half.restart\nwrite_restart again.restart\n", workdir, 2, name="in.rewrite")
    ends = []
    for name in ("half", "again"):
        screen = run_lmp(f"read_restart {name}.restart\n" + after_restart(model) + CONTINUED, workdir, 2,
                         name=f"in.{name}")
        ends.append((np.array(read_sorted_dump(workdir / "final.dump")), spring_counts(screen)[-1][1:]))
    (direct, direct_counts), (rewritten, rewritten_counts) = ends
    assert rewritten_counts == direct_counts
    assert np.abs(rewritten - direct).max() < 1e-12


def test_a_second_read_restart_after_clear_runs_as_the_first(tmp_path):
    """read_restart, clear, read_restart of the same file in one LAMMPS process, then the run:
    it equals the run straight from the file. pair_style edem's history fix has the same ID in
    both (numbered among the pair edem styles that exist, not by LAMMPS's count of the pair
    styles ever made, which clear does not reset), so the restart file's contacts find it."""
    model = "removal-contacts"
    workdir, _ = run_block(tmp_path, "first", model, 1, RUN + "run 1000\nwrite_restart half.restart\n", "0 0")
    ends = []
    for name, start in (("direct", ""), ("cleared", "read_restart half.restart\nclear\n")):
        run_lmp(start + "read_restart half.restart\n" + CONTINUED, workdir, 1, name=f"in.{name}")
        ends.append(np.array(read_sorted_dump(workdir / "final.dump")))
    assert np.abs(ends[0] - ends[1]).max() < 1e-12


@pytest.mark.parametrize("model", ["removal-contacts", "two-stage-contacts"])
def test_a_restart_written_after_a_minimization_continues_it(tmp_path, model):
    """minimize (the springs' history is read and written back by fix EDEM_HISTORY_SYNC, as no
    LAMMPS history fix follows a minimization), then write_restart: a run from that file equals
    the run straight after the minimization (2 ranks, no dashpots)."""
    minimize = "min_style fire\nminimize 0 1e-12 200 2000\n"
    whole, _ = run_block(tmp_path, "whole", model, 2, minimize + RUN + "run 1000\n" + DUMP, "0 0")
    halves, _ = run_block(tmp_path, "halves", model, 2, minimize + "write_restart minimized.restart\n", "0 0")
    run_lmp("read_restart minimized.restart\n" + after_restart(model) + CONTINUED, halves, 2, name="in.second")
    ends = [np.array(read_sorted_dump(folder / "final.dump")) for folder in (whole, halves)]
    assert np.abs(ends[0] - ends[1]).max() < 1e-10
