"""The equation of motion's damping term C_i du/dt ("Simulation of concrete frame collapse due
to dynamic loading", eq. 1) as lammps_input.mass_damping writes it: a mode at the frequency it
is given decays at the share of critical damping it is given (the logarithmic decrement of a
free vibration), and loose elements of every type, whatever their mass, lose their speed at the same rate."""
import math

import numpy as np
import pytest

from edemgen import lammps_input as w
from edemgen import lammps_data, lammps_run, materials
from edemgen.checks import wave
from edemgen.errors import ParameterError
from edemgen.scenes import bridge, frames

SPRINGS = materials.springs_for(wave.CONCRETE, 0.5, 3)
D = 2.0 * SPRINGS.radius


def run_thermo(folder, lines, keywords, steps):
    """Run the lines, then `steps` steps with the thermo keywords every 5; their table and times."""
    lines = lines + [*w.thermo(5, *keywords, modify="format float %.12g"), w.timestep(repr(SPRINGS.dt)), w.run(steps)]
    (folder / "in.damping").write_text("\n".join(lines) + "\n")
    table = lammps_run.thermo_table(lammps_run.run("in.damping", folder, 1, log="log.damping"), keywords)
    return table["step"] * SPRINGS.dt, table


def oscillator(folder, ratio, frequency, steps):
    """Two elements along x on a pore spring (no element springs, no gravity), the first held,
    the second set moving along the spring at 1 cm/s (the springs take their natural lengths at
    the first step): its displacement against time."""
    lines = [*wave.lattice_preamble(3, "s f f", D),
             *wave.lattice_block("chain", D, "-1 3 -1 1 -1 1", "-0.25 1.5 -0.25 0.25 -0.25 0.25", wave.CONCRETE.rho),
             *wave.spring_lines(SPRINGS, pair="none"),
             "group held id 1", "group free id 2", "velocity free set 0.01 0 0 units box",
             *w.integrate("free", 3), *w.mass_damping("free", ratio, frequency, {1: SPRINGS.mass}),
             f"variable dx equal x[2]-{D!r}"]
    times, table = run_thermo(folder, lines, ("step", "v_dx"), steps)
    return times, table["v_dx"]


@pytest.mark.parametrize("ratio", [0.02, 0.1])
def test_a_mode_at_the_given_frequency_gets_the_given_damping_ratio(tmp_path, ratio):
    natural = math.sqrt(SPRINGS.kn_pore / SPRINGS.mass) / (2.0 * math.pi)
    _, dx = oscillator(tmp_path, ratio, natural, int(6.0 / natural / SPRINGS.dt))
    inner = dx[1:-1]
    peaks = inner[(inner > dx[:-2]) & (inner >= dx[2:]) & (inner > 0)]
    decrement = np.log(peaks[:-1] / peaks[1:]).mean()
    assert len(peaks) >= 5
    # the decrement of a damped oscillator: 2 pi zeta / sqrt(1 - zeta^2)
    assert decrement / math.sqrt(4.0 * math.pi ** 2 + decrement ** 2) == pytest.approx(ratio, rel=0.03)


def test_loose_elements_of_each_type_slow_down_at_the_same_rate(tmp_path):
    """Two elements of two types, the second of half the density, moving apart freely."""
    ratio, frequency = 0.05, 3.0
    points = np.array([[0.0, 0.0, 0.0], [2.0 * D, 0.0, 0.0]])
    lammps_data.write_elements(tmp_path / "two.data", "two loose elements", points, [1, 2], D,
                               [wave.CONCRETE.rho, 0.5 * wave.CONCRETE.rho], 2, 5.0 * D)
    lines = [*wave.lattice_preamble(3, "s f f", D), w.read_data("two.data"), *w.pair_zero(repr(1.2 * D)),
             "velocity all set 1 0 0 units box", *w.integrate("all", 3),
             *w.mass_damping("all", ratio, frequency, {1: SPRINGS.mass, 2: 0.5 * SPRINGS.mass}),
             "variable heavy equal vx[1]", "variable light equal vx[2]"]
    times, table = run_thermo(tmp_path, lines, ("step", "v_heavy", "v_light"), int(0.3 / SPRINGS.dt))
    expected = np.exp(-2.0 * ratio * 2.0 * math.pi * frequency * times)
    assert table["v_heavy"] == pytest.approx(expected, rel=1e-4)
    assert table["v_light"] == pytest.approx(expected, rel=1e-4)


def test_the_shaken_structures_damp_their_free_elements_near_the_sines_frequency(tmp_path):
    assert w.mass_damping("free", 0.0, 3.0, {1: SPRINGS.mass}) == []
    scene = bridge.Bridge(radius=1.0, duration=0.01, shaking=None)
    bridge.generate(scene, tmp_path / "bridge")
    gamma = 2.0 * materials.STRUCTURAL_DAMPING * 2.0 * math.pi * scene.frequency * bridge.bridge_springs(scene).mass
    deck = bridge.Geometry(scene).deck_density() / scene.rho
    assert (f"fix             modal_damping free viscous {gamma:.10g} scale {bridge.DECK} {deck:.10g}"
            in (tmp_path / "bridge/in.bridge").read_text())
    with pytest.raises(ParameterError):
        bridge.Bridge(modal_damping=-0.01).validate()
    with pytest.raises(ParameterError):
        frames.Frame(kind="pancake", modal_damping=-0.01).validate()
