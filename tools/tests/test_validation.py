"""Verification cases of doc/validation.md that are fast enough for the test suite: wave
speeds against the chain formula and the lattice's long-wave speed, energy conservation of a
free intact block, the damped pair's closed-form decay."""
import math

import numpy as np
import pytest

from edemgen import lattices
from edemgen.checks import validation, wave


def test_lattice_factors_are_the_closed_forms():
    KN, KS = 1.0, 0.375
    assert lattices.lattice_factor("chain", KN, KS) == pytest.approx(1.0)
    assert lattices.lattice_factor("sc", KN, KS) == pytest.approx(1.0)
    assert lattices.lattice_factor("square", KN, KS) == pytest.approx(1.0)
    assert lattices.lattice_factor("hex", KN, KS) == pytest.approx(math.sqrt((9 + 3 * KS) / 8))
    assert lattices.lattice_factor("fcc", KN, KS) == pytest.approx(math.sqrt(1 + KS))


@pytest.mark.parametrize("kind", ["chain", "hex", "fcc"])
def test_compression_front_travels_at_the_long_wave_speed(kind, tmp_path):
    """Within 1.5 %: the front's middle lags c by a dispersive spreading (t^(1/3)), measured
    at 0.5 to 1.2 % with these probes."""
    front = wave.wave_speed(kind, tmp_path / kind, cells=80, nprocs=2)
    assert front["measured"] == pytest.approx(front["expected"], rel=0.015)
    assert front["measured"] <= front["expected"] * 1.001                 # a lag, never ahead


def test_free_intact_block_keeps_its_energy(tmp_path):
    """Velocity Verlet's energy error is bounded, O((omega dt)^2): below 5e-3 at dt = 0.1 Dmin/Vp
    for 10^4 steps (measured 1.9e-3), and four times smaller at half the step (ratio 3.7)."""
    _, coarse = validation.energy_history("sc", tmp_path / "coarse", counts=(6, 4, 4), steps=10000)
    _, fine = validation.energy_history("sc", tmp_path / "fine", counts=(6, 4, 4), steps=20000, safety=0.05)
    coarse_error = np.abs(coarse / coarse[0] - 1).max()
    fine_error = np.abs(fine / fine[0] - 1).max()
    assert coarse_error < 5e-3
    assert 2.5 < coarse_error / fine_error < 5.5


def test_damped_pair_decays_as_the_closed_form(tmp_path):
    measured, closed = validation.damped_pair_decay(tmp_path)
    assert measured == pytest.approx(closed, rel=1e-3)


def test_cantilever_converges_to_beam_theory(tmp_path):
    """LAMMPS's tip deflection equals the lattice's linear stiffness solution (relaxed to 1e-6),
    and the lattice's deflection and first frequency approach Timoshenko and Euler-Bernoulli as
    the elements shrink (measured 33 % -> 6.6 % and 18 % -> 6.8 % from 2 to 4 elements deep)."""
    coarse, fine = (validation.cantilever(rows, tmp_path / str(rows), nprocs=2) for rows in (2, 4))
    for beam in (coarse, fine):
        assert beam["lammps"] == pytest.approx(beam["lattice"], rel=1e-4)
    deflection_error = [abs(b["lattice"] / b["timoshenko"] - 1) for b in (coarse, fine)]
    frequency_error = [abs(b["frequency"] / b["frequency_euler_bernoulli"] - 1) for b in (coarse, fine)]
    assert deflection_error[1] < deflection_error[0] / 3 and deflection_error[1] < 0.1
    assert frequency_error[1] < frequency_error[0] / 2 and frequency_error[1] < 0.1


def test_quoted_lammps_messages_leave_out_source_lines():
    said = "ERROR: bond_style edem: timestep 0.1 exceeds 0.05: reduce it (src/EDEM/bond_edem.cpp:370) / " \
           "ERROR: Domain too large for neighbor bins (src/domain.cpp:1222)"
    assert validation.without_source_location(said) == \
        "ERROR: bond_style edem: timestep 0.1 exceeds 0.05: reduce it / ERROR: Domain too large for neighbor bins"
    assert validation.without_source_location("atoms 1 and 2 (distance 0)") == "atoms 1 and 2 (distance 0)"


def test_a_tiny_case_reports_its_atoms_springs_and_energy(tmp_path):
    said = validation._tiny_case(tmp_path, ["create_atoms 1 single 0 0 0", "create_atoms 1 single 1 0 0"])
    assert said.startswith("runs: 2 atoms, 1 springs, kinetic energy")
