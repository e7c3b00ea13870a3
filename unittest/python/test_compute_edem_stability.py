"""compute edem/stability on the generator scenes' lattices: its omega_max equals the largest
eigenvalue that edemgen's modes module finds with SciPy (ARPACK) for the same elements and pore
springs, to 1e-6; and the analysis is the same on 1, 2 and 4 MPI ranks, with newton bond off
and on.
"""
import math
import re

import numpy as np
import pytest

from conftest import read_sorted_dump, run_lmp
from edemgen import lammps_data, scene
from edemgen.analysis import modes

NETWORKS = {label: (a_scene, params) for a_scene in scene.registry().values()
            for label, params in a_scene.checked().items() if a_scene.network(params) is not None}
OUTPUTS = ("omega_max", "undamped_limit", "damped_limit", "mode_atom", "iterations")


def spring_types(network):
    """(bond type per spring, {type: (kn, ks)}): one type per distinct pair of stiffnesses."""
    count = len(network.pairs)
    values = np.c_[np.broadcast_to(network.kn, (count,)), np.broadcast_to(network.ks, (count,))]
    unique, types = np.unique(values, axis=0, return_inverse=True)
    return types.ravel() + 1, {k + 1: tuple(row) for k, row in enumerate(unique)}


def lattice_input(network, folder, newton="on off", group="all"):
    """The network's elements and pore springs (no contacts) in a LAMMPS input that runs the
    stability analysis at setup and prints its vector with 15 digits."""
    radius = network.springs.radius
    volume = math.pi * radius ** 2 if network.dim == 2 else 4.0 / 3.0 * math.pi * radius ** 3
    types, coefficients = spring_types(network)
    lammps_data.write_elements(folder / "lattice.data", "stability", np.asarray(network.points, float),
                               np.ones(len(network.points), int), 2 * radius, np.asarray(network.mass) / volume,
                               1, 3 * radius, z_range=(-radius, radius) if network.dim == 2 else (None, None),
                               nbondtypes=len(coefficients), bonds=(types, network.pairs))
    lines = [f"dimension {network.dim}", "units si", "atom_style bpm/sphere", "atom_modify map array",
             "boundary f f " + ("p" if network.dim == 2 else "f"), f"newton {newton}",
             f"comm_modify vel yes cutoff {6 * radius!r}", "special_bonds lj 0 1 1 coul 1 1 1",
             "read_data lattice.data extra/special/per/atom 60",
             f"pair_style zero {4 * radius!r}", "pair_coeff * *", "neighbor 0.1 bin",
             "bond_style edem" + ("" if newton.endswith("off") else " break no")]
    lines += [f"bond_coeff {t} {kn!r} {ks!r} 1.5 1e12 0.5 0 0" for t, (kn, ks) in coefficients.items()]
    if group != "all":
        held = np.flatnonzero(network.fixed) + 1
        lines += ["group held id " + " ".join(map(str, held)), "group free subtract all held"]
    # the modes module's disks turn as fix nve/sphere disc turns them: I = m r^2 / 2
    lines += ["fix integrate all nve/sphere" + (" disc" if network.dim == 2 else ""),
              f"compute stability {group} edem/stability tol 1e-10 maxiter 3000",
              "thermo_style custom step " + " ".join(f"c_stability[{k}]" for k in range(1, 6)),
              "thermo_modify format float %.15g", f"timestep {1e-3 * network.springs.dt!r}", "run 0 post no",
              "write_dump all custom masses.dump id mass modify sort id format float %.17g"]
    return "\n".join(lines) + "\n"


def analysis(screen):
    """The compute's vector as the thermo line of the run 0 prints it."""
    lines = screen.splitlines()
    header = next(k for k, line in enumerate(lines) if line.split()[:2] == ["Step", "c_stability[1]"])
    return dict(zip(OUTPUTS, map(float, lines[header + 1].split()[1:])))


def modes_omega_max(network, mass, fixed):
    structure = modes.Structure(np.asarray(network.points, float), np.asarray(network.pairs),
                                np.broadcast_to(network.kn, (len(network.pairs),)),
                                np.broadcast_to(network.ks, (len(network.pairs),)), 0.0, 0.0, mass,
                                network.springs.radius, fixed, dim=network.dim)
    return 2.0 * math.pi * structure.highest_frequency()


def lammps_masses(folder):
    """The masses LAMMPS gave the elements (its dump after the run), by atom ID."""
    return np.asarray(read_sorted_dump(folder / "masses.dump"))[:, 1]


@pytest.mark.parametrize("label", sorted(NETWORKS))
@pytest.mark.parametrize("held", [False, True])
def test_omega_max_equals_the_modes_module_on_a_scene_lattice(tmp_path, label, held):
    """All elements free, and with the scene's held elements outside the compute's group."""
    a_scene, params = NETWORKS[label]
    network = a_scene.network(params)
    if held and not np.any(network.fixed):
        pytest.skip(f"{label} holds no element")
    said = analysis(run_lmp(lattice_input(network, tmp_path, group="free" if held else "all"), tmp_path))
    fixed = np.asarray(network.fixed) if held else np.zeros(len(network.points), bool)
    expected = modes_omega_max(network, lammps_masses(tmp_path), fixed)
    assert said["omega_max"] == pytest.approx(expected, rel=1e-6)
    assert said["undamped_limit"] == pytest.approx(2.0 / expected, rel=1e-6)
    assert said["damped_limit"] == said["undamped_limit"]    # no dashpots


@pytest.mark.parametrize("label", ["bridge", "frame (pancake)"])
@pytest.mark.parametrize("newton", ["on off", "on on", "off off"])
def test_the_analysis_is_the_same_on_one_two_and_four_ranks(tmp_path, label, newton):
    """newton pair and bond: with newton bond on a spring is stored by one rank only, and the
    ghosts' terms go back by reverse communication; with both off there is none."""
    a_scene, params = NETWORKS[label]
    network = a_scene.network(params)
    results = []
    for nprocs in (1, 2, 4):
        folder = tmp_path / str(nprocs)
        folder.mkdir()
        screen = run_lmp(lattice_input(network, folder, newton), folder, nprocs)
        results.append(analysis(screen))
        assert re.search(r"stability limit of the time step \S+ ", screen)
    for other in results[1:]:
        for key in ("omega_max", "undamped_limit", "damped_limit"):
            assert other[key] == pytest.approx(results[0][key], rel=1e-10), key
        assert other["mode_atom"] == results[0]["mode_atom"]
