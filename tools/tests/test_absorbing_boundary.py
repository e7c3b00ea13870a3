"""The viscous (absorbing) boundary of edemgen.lammps_input (checks.wave.reflected_energy: a
smooth pulse along a chain of pore springs into its far end): a held end returns all of its
energy, an end with the generator's boundary (gamma = m c / d, the chain's exact long-wave
impedance sqrt(K m)) almost none. Also the lattice's long-wave speeds the boundary uses."""
import math

import pytest

from edemgen import lattices, materials
from edemgen.checks import wave
from edemgen.errors import ParameterError


def test_absorbing_end_returns_almost_no_energy_a_held_end_all(tmp_path):
    springs = materials.springs_for(wave.CONCRETE, 0.5, 2)
    held = wave.reflected_energy(springs, "held", tmp_path / "held")
    absorbing = wave.reflected_energy(springs, "absorbing", tmp_path / "absorbing")
    assert held == pytest.approx(1.0, abs=0.02)
    assert absorbing < 0.01


def test_hexagonal_lattice_speeds_are_the_closed_forms():
    springs = materials.springs_for(wave.CONCRETE, 0.5, 2)
    chain = 2 * springs.radius * math.sqrt(springs.KN / springs.mass)
    ratio = springs.KS / springs.KN
    assert lattices.lattice_speed("hex", springs) == pytest.approx(chain * math.sqrt(3 / 8 * (3 + ratio)))
    assert lattices.lattice_speed("hex", springs, "transverse") == pytest.approx(chain * math.sqrt(3 / 8 * (1 + ratio)))
    with pytest.raises(ParameterError):
        lattices.lattice_speed("chain", springs, "transverse")


@pytest.mark.parametrize("polarisation", ["longitudinal", "transverse"])
def test_hexagonal_lattice_carries_its_long_waves_at_the_predicted_speeds(tmp_path, polarisation):
    """The impulse test on pore springs alone (linear): the front between the probes within
    1.5 % of the long-wave speed, the transverse one with the elements turning (the S speed the
    absorbing boundary is matched to)."""
    springs = materials.springs_for(wave.CONCRETE, 0.5, 2)
    front = wave.wave_speed_with("hex", springs, tmp_path, cells=120, nprocs=2, polarisation=polarisation, pair="none")
    assert front["measured"] == pytest.approx(front["expected"], rel=0.015)
