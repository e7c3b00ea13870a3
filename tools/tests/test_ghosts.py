"""The ghost cutoff the scenes write (lammps_input.spring_ghosts): the far element of a cracked
two-stage spring across two ranks stays a ghost until the spring is removed at REMOVE_RATIO
natural lengths, where the pair style's reach alone loses it first."""

import pytest

from edemgen import lammps_input as w
from edemgen import lammps_run
from edemgen.edem_outputs import cause_code
from edemgen.lammps_data import write_data

SPEED = 1.0     # m/s, the moving element's
DT = 1e-4       # s
SKIN = 0.2      # m
# a spring that cracks in tension at once (its shear strength out of reach)
PORE = w.PoreCoefficients(1e6, 1e6, 1.0001, 1e9, "0.5", 0.0, 0.0)


def pulled_apart(folder, comm):
    """Two unit elements touching across the boundary of two ranks (x = 0): the first sits at
    x = -0.05, the second moves away along x; their two-stage spring cracks in tension at once
    and is removed when they are REMOVE_RATIO apart. Returns the failure log: causes, steps."""
    folder.mkdir()
    atoms = [(1, 1, 1.0, 2500.0, -0.05, 0.0, 0.0), (1, 2, 1.0, 2500.0, 0.95, 0.0, 0.0)]
    write_data(folder / "pair.data", "two elements", ((-4.0, 4.0), (-2.0, 2.0), (-2.0, 2.0)), "bpm/sphere", 2, atoms,
               nbondtypes=1, bonds=[(1, 1, 2)])
    steps = round(0.6 / SPEED / DT)    # to 1.6 apart
    lines = [*w.preamble(3, "f f f", comm), w.command("processors", "2 1 1"), w.read_data("pair.data"),
             *w.pair_zero(1.0), w.neighbor(SKIN), w.bond_style(w.two_stage(True) + w.failure_log(steps)),
             w.bond_coeff(1, PORE), w.command("group", "moving type 2"), *w.integrate("moving", 3),
             w.command("velocity", "moving set", SPEED, 0, 0), w.timestep(DT),
             *w.failure_log_dump("failures", steps), w.run(steps)]
    (folder / "in.pair").write_text("\n".join(lines) + "\n")
    lammps_run.run("in.pair", folder, nprocs=2)
    log = lammps_run.read_local_dump(folder / "failures.dump")
    return log["cause"].astype(int), log["time"]


def test_a_cracked_spring_keeps_its_ghost_until_it_is_removed(tmp_path):
    comm = w.spring_ghosts(1.0, [PORE], True, SKIN)
    assert comm == f"vel yes cutoff {1.0 * w.REMOVE_RATIO + SKIN + 1e-6:.10g}"
    causes, times = pulled_apart(tmp_path / "needed", comm)
    assert list(causes) == [cause_code("tension"), cause_code("separation")]
    assert times[1] == pytest.approx((w.REMOVE_RATIO - 1.0) / SPEED / DT, abs=2)


def test_the_pair_styles_reach_alone_loses_the_far_element(tmp_path):
    # without a cutoff of its own the ghosts reach 1.2 (the pair's 1.0 and the skin): the far
    # element is missing at a rebuild of the lists after it passes 1.25, before the spring goes
    with pytest.raises(RuntimeError, match="Bond atoms 1 2 missing"):
        pulled_apart(tmp_path / "pair-reach", w.ghosts())
