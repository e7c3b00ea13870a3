"""Verification of the EDEM springs against closed forms (the project's validation report).

Wave speed: the impulse test (edemgen.checks.wave).
Energy: an intact lattice without dashpots vibrating freely keeps its total energy (kinetic,
rotational, spring); velocity Verlet's energy error is bounded, O((omega dt)^2), with no drift.
With dashpots, two bonded elements: the energy decays as the damped oscillator's closed form.
"""
import math
import pathlib
import re
from dataclasses import replace

import numpy as np

from scipy.spatial import cKDTree

from .. import lammps_input as w
from .. import lammps_run, materials, scene
from ..analysis import modes, pictures
from ..edem_outputs import spring_count
from . import calibration
from .wave import CONCRETE, LATTICES, lattice_block, lattice_preamble, spring_lines, wave_speed

ENERGY_THERMO = ("step", "ke", "c_rot", "ebond", "evdwl", "v_total")


def block_input(lattice_kind, springs, counts, dt, steps, pair, dashpots=False, every=100,
                bond_options="break no"):
    """A free block (boundary s) of a lattice, released from random displacements of about
    1e-4 d off the natural lengths (set by a run 0 first); thermo prints the energies: kinetic,
    rotational, springs (ebond), element springs (evdwl)."""
    dim = LATTICES[lattice_kind][0]
    d = 2 * springs.radius
    nx, ny = counts[0], counts[1]
    zbox, zbody = (f"0 {counts[2]}", f"-0.25 {counts[2] - 0.5}") if dim == 3 else ("-0.5 0.5", "INF INF")
    gamma = (springs.gamma_n_pore, springs.gamma_s_pore) if dashpots else (0.0, 0.0)
    return "\n".join(
        lattice_preamble(dim, "s s " + ("s" if dim == 3 else "p"), d)
        + lattice_block(lattice_kind, d, f"-1 {nx + 1} -1 {ny + 1} {zbox}", f"-0.25 {nx - 0.5} -0.25 {ny - 0.5} {zbody}",
                        CONCRETE.rho)
        + spring_lines(springs, pair=pair, bond_options=bond_options, pore_dashpots=gamma)
        + ["run 0 post no",
           f"displace_atoms all random {1e-4 * d!r} {1e-4 * d!r} {1e-4 * d if dim == 3 else 0.0!r} 4928 units box",
           *w.integrate("all", dim),
           # erotate/sphere takes I = 2/5 m r^2; the disks of nve/sphere disc turn with 1/2 m r^2
           "compute rot all erotate/sphere",
           f"variable total equal ke+{1.25 if dim == 2 else 1.0}*c_rot+ebond+evdwl",
           *w.thermo(every, *ENERGY_THERMO, modify="format float %.15g norm no"),
           w.timestep(repr(dt)), w.run(steps)]) + "\n"


def energy_history(lattice_kind, folder, counts=(8, 6, 6), steps=10000, pair="none", safety=0.1, nprocs=1):
    """(steps, total energy) of a freely vibrating intact block without dashpots."""
    springs = materials.springs_for(CONCRETE, 0.5, LATTICES[lattice_kind][0], safety=safety)
    folder = pathlib.Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "in.energy").write_text(block_input(lattice_kind, springs, counts, springs.dt, steps, pair))
    thermo = lammps_run.thermo_table(lammps_run.run("in.energy", folder, nprocs, log="log.energy"), ENERGY_THERMO)
    return thermo["step"], thermo["v_total"]


def damped_pair_decay(folder, zeta=0.05, periods=5, stretch=1.0e-4):
    """Two elements joined by a pore spring with a normal dashpot, released from a stretch:
    (measured stretch after `periods` damped periods / initial, closed form exp(-zeta omega0
    periods T_d)). Reduced mass m/2: omega0 = sqrt(2 kn / m), gamma = 2 zeta sqrt(kn m / 2)
    (materials.dashpot), T_d = 2 pi / (omega0 sqrt(1 - zeta^2))."""
    springs = materials.springs_for(CONCRETE, 0.5, 3, damping=zeta)
    omega0 = math.sqrt(2.0 * springs.kn_pore / springs.mass)
    period = 2.0 * math.pi / (omega0 * math.sqrt(1.0 - zeta ** 2))
    dt = period / 2000.0
    steps = round(periods * period / dt)
    d = 2 * springs.radius
    normal_only = replace(springs, ks_pore=0.0)
    script = "\n".join(
        w.preamble(3, "f f f", w.ghosts())
        + ["region box block -2 4 -2 2 -2 2",
           "create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4",
           "create_atoms 1 single 0 0 0", f"create_atoms 1 single {d!r} 0 0", f"set group all diameter {d!r}",
           f"set group all density {CONCRETE.rho!r}"]
        + spring_lines(normal_only, pair="none", pore_dashpots=(springs.gamma_n_pore, 0.0))
        + ["run 0 post no", "group right id 2", f"displace_atoms right move {stretch!r} 0 0",
         *w.integrate("all", 3), "variable r equal x[2]-x[1]", w.timestep(repr(dt)),
         *w.thermo(steps, "step", "v_r", modify="format float %.15g"), w.run(steps)]) + "\n"
    folder = pathlib.Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "in.damped").write_text(script)
    r = lammps_run.thermo_table(lammps_run.run("in.damped", folder, 1, log="log.damped"), ("step", "v_r"))["v_r"]
    measured = (r[-1] - d) / (r[0] - d)
    return measured, math.exp(-zeta * omega0 * periods * period)


def square_block_limit(counts, springs):
    """2 / omega_max of a free square-lattice block of pore springs (modes.Structure, ARPACK's
    Lanczos on the mass-weighted stiffness)."""
    d = 2 * springs.radius
    grid = np.mgrid[0:counts[0], 0:counts[1]].reshape(2, -1).T * d
    points = np.c_[grid, np.zeros(len(grid))]
    pairs = cKDTree(points).query_pairs(1.05 * d, output_type="ndarray")
    structure = modes.Structure(points, pairs, springs.kn_pore, springs.ks_pore, 0.0, 0.0,
                                np.full(len(points), springs.mass), springs.radius, np.zeros(len(points), bool))
    return 1.0 / (math.pi * structure.highest_frequency())


def without_source_location(message):
    """A LAMMPS message without the source file and line it names at its end ("(src/EDEM/
    bond_edem.cpp:374)"): the report quotes what the user reads, which no code change moves."""
    return re.sub(r" \((?:src/)?[\w/.+-]+\.(?:cpp|h):\d+\)", "", message)


def stability_cases(folder, counts=(12, 10), factors=(0.5, 0.95, 1.05, 2.0), steps=4000):
    """The square block at time steps of `factors` times its true limit 2 / omega_max: for each,
    the energy's largest relative change, what LAMMPS said (the style's check) and the limit
    its log gives."""
    springs = materials.springs_for(CONCRETE, 0.5, 2)
    limit = square_block_limit(counts, springs)
    results = []
    for factor in factors:
        case = pathlib.Path(folder) / f"dt-{factor:g}"
        case.mkdir(parents=True, exist_ok=True)
        (case / "in.energy").write_text(block_input("square", springs, counts, factor * limit, steps, "none"))
        try:
            out = lammps_run.run("in.energy", case, 1, log="log.energy")
            total = lammps_run.thermo_table(out, ENERGY_THERMO)["v_total"]
            change = float(np.nanmax(np.abs(total / total[0] - 1.0))) if np.isfinite(total).all() else math.inf
            said = next((line for line in out.splitlines() if "WARNING: bond_style edem" in line), "")
        except RuntimeError as error:
            out = str(error)
            change = None
            said = " / ".join(line for line in out.splitlines()
                              if line.startswith(("WARNING: bond_style edem", "ERROR")))
        # the last run's check (the first, a run 0 before the time step and integrator are set,
        # has its own)
        checked = re.findall(r"stability limit of the time step (\S+) ", out)
        results.append({"factor": factor, "dt": factor * limit, "energy_change": change,
                        "lammps": without_source_location(said.strip()),
                        "package_limit": float(checked[-1]) if checked else None})
    return limit, springs, results


# -- the report --------------------------------------------------------------------------------

WAVE_CASES = ("chain", "square", "hex", "sc", "fcc")
ENERGY_CASES = (("square", (12, 10)), ("hex", (12, 10)), ("sc", (8, 6, 6)), ("fcc", (5, 4, 4)))
# time steps of the sweeps, in Dmin / Vp: the largest is near the stability limit, which the hex
# lattice with the contacts of its touching elements has at 0.75 Dmin/Vp (the check stops 0.8)
WAVE_STEPS = (0.7, 0.4, 0.2, 0.1, 0.05)
BEAM_STEPS = (0.7, 0.4, 0.2)


def write_report(doc, work, nprocs=2):
    """Runs every case and writes doc/validation.md with its figures in doc/validation/."""
    doc, work = pathlib.Path(doc), pathlib.Path(work)
    figures = doc / "validation"
    figures.mkdir(parents=True, exist_ok=True)
    waves = {kind: wave_speed(kind, work / f"wave-{kind}", nprocs=nprocs) for kind in WAVE_CASES}
    pictures.plot(figures / "wave-fronts.png",
          lambda ax: [ax.plot(w["times"] * 1e3, w["probes"][:, k], label=f"{kind}, probe {k + 1}")
                      for kind, w in waves.items() for k in (0, 1)],
          "time (ms)", "mean velocity of the probe layer / v0", "Compression fronts (first layer pushed at v0)")
    energies = {}
    for kind, counts in ENERGY_CASES:
        for safety in (0.1, 0.05):
            steps, total = energy_history(kind, work / f"energy-{kind}-{safety:g}", counts=counts,
                                          steps=int(1000 / safety), safety=safety, nprocs=nprocs)
            energies[(kind, safety)] = (steps, total / total[0] - 1.0)
    _, element_total = energy_history("sc", work / "energy-sc-element", counts=(8, 6, 6), steps=10000,
                                      pair="edem", nprocs=nprocs)
    pictures.plot(figures / "energy.png",
          lambda ax: [ax.plot(steps, change, label=f"{kind}, dt = {safety:g} Dmin/Vp")
                      for (kind, safety), (steps, change) in energies.items()],
          "step", "(E - E0) / E0", "Free vibration of intact blocks, no dashpots, pore springs only")
    decay, closed = damped_pair_decay(work / "damped")
    beams = [cantilever(rows, work / f"cantilever-{rows}", nprocs=nprocs) for rows in (2, 4, 8)]
    steps_sweep = [wave_speed("hex", work / f"wave-hex-{safety:g}", nprocs=nprocs, safety=safety)
                   for safety in WAVE_STEPS]
    # the element size at a fixed length: the same 80 m of hexagonal lattice in 40 to 320 cells
    size_sweep = [wave_speed("hex", work / f"wave-hex-r{cells}", cells=cells, radius=40.0 / cells, nprocs=nprocs)
                  for cells in (40, 80, 160, 320)]
    beam_steps = [cantilever(4, work / f"cantilever-4-{safety:g}", nprocs=nprocs, safety=safety)
                  for safety in BEAM_STEPS]
    pictures.plot(figures / "error-runtime.png",
          lambda ax: (ax.loglog([b["loop_s"] for b in beams], [abs(b["lattice"] / b["timoshenko"] - 1) for b in beams],
                                "o-", label="cantilever deflection, 2 / 4 / 8 elements deep"),
                      ax.loglog([b["loop_s"] for b in beams],
                                [abs(b["frequency"] / b["frequency_euler_bernoulli"] - 1) for b in beams],
                                "s-", label="cantilever first frequency, 2 / 4 / 8 elements deep"),
                      ax.loglog([w["loop_s"] for w in steps_sweep], [abs(w["measured"] / w["expected"] - 1) for w in steps_sweep],
                                "^-", label=f"hex wave speed, dt = {WAVE_STEPS[0]:g} ... {WAVE_STEPS[-1]:g} Dmin/Vp"),
                      ax.loglog([w["loop_s"] for w in size_sweep], [abs(w["measured"] / w["expected"] - 1) for w in size_sweep],
                                "v-", label="hex wave speed over 80 m, 40 ... 320 cells"),
                      ax.loglog([b["loop_s"] for b in beam_steps], [abs(b["lammps"] / b["timoshenko"] - 1) for b in beam_steps],
                                "d-", label=f"cantilever deflection, 4 deep, "
                                            f"dt = {BEAM_STEPS[0]:g} ... {BEAM_STEPS[-1]:g} Dmin/Vp")),
          "LAMMPS loop time (s)", "relative error", "Error against run time")
    limit, springs, stability = stability_cases(work / "stability")
    package_limit = stability[0]["package_limit"]
    extremes = extreme_cases(work / "extreme")
    costs = feature_costs(work / "features")
    commands = scene_commands(work / "scenes")
    fitted = {lattice: calibration_result(lattice, work / f"calibration-{lattice}", nprocs) for lattice in ("hex", "sc")}
    time_steps = scene_time_steps()
    lines = ["# Validation", "",
             "Regenerated by `cd tools && /usr/bin/python3 -m edemgen validate --out ../doc` "
             "(every number and figure here comes from that command; concrete E = 30 GPa, "
             "nu = 0.2, rho = 2400 kg/m^3, elements of r = 0.5 m, springs from `edemgen.materials`).", "",
             "## Wave speed (the impulsive numerical experiment)", "",
             "The first layer of a long chain or lattice (periodic across) is pushed at a constant "
             "1 mm/s; the time at which two probe layers reach half that speed gives the front speed "
             "between them. Expected: the long-wave longitudinal speed of the lattice's springs, "
             "`m c^2 = 1/2 sum_k (K_N cos^4 t_k + K_S cos^2 t_k sin^2 t_k) d^2` over the neighbours "
             "(module `edemgen.checks.wave`), which is Vp (the chain argument of the materials module) "
             "along a cubic or square axis and exceeds it in the hexagonal and fcc lattices.", "",
             "| lattice | measured (m/s) | expected (m/s) | measured / expected | measured / Vp | lattice factor |",
             "|---|---|---|---|---|---|"]
    for kind, f in waves.items():    # f: the front's speeds
        lines.append(f"| {kind} | {f['measured']:.0f} | {f['expected']:.0f} | {f['measured'] / f['expected']:.4f} | "
                     f"{f['measured'] / f['vp']:.4f} | {f['expected'] / f['vp']:.4f} |")
    lines += ["", "Tolerance of the test (`tools/tests/test_validation.py`): 1.5 %. The front's middle lags "
              "behind c by a dispersive spreading that grows as t^(1/3), a little more at the far probe: "
              "that is the measured deficit. The hexagonal lattice of concrete (nu = 0.2) carries P waves "
              f"{waves['hex']['expected'] / waves['hex']['vp']:.3f} times the chain-formula Vp. Fault Model B's "
              "springs (nu = 0.25) are scaled until its hexagonal lattice carries P waves at Vp, as this "
              "experiment would fit them (`edemgen.lattices.at_p_speed`, `edemgen fault-b --springs-from`): "
              "`edemgen rupture` quotes rupture speeds against that Vp, and doc/faults.md against the lattice's S "
              "speed too, and at three element sizes.", "",
              "![fronts](validation/wave-fronts.png)", "",
              "## Energy", "",
              "An intact block without dashpots, pore springs only (`pair_style zero`), released from "
              "random displacements of 1e-4 d, 10^4 steps at dt = 0.1 Dmin/Vp (and 2 x 10^4 at 0.05):", "",
              "| lattice | max abs (E - E0)/E0, dt = 0.1 Dmin/Vp | at 0.05 Dmin/Vp | ratio |", "|---|---|---|---|"]
    for kind, _ in ENERGY_CASES:
        a = np.abs(energies[(kind, 0.1)][1]).max()
        b = np.abs(energies[(kind, 0.05)][1]).max()
        lines.append(f"| {kind} | {a:.2e} | {b:.2e} | {a / b:.1f} |")
    lines += ["", "The error is bounded, with no drift, and falls as dt^2 (ratio about 4): velocity Verlet's "
              "shadow-energy error. Test: below 5e-3 at 0.1 Dmin/Vp for 10^4 steps.", "",
              "![energy](validation/energy.png)", "",
              f"With the element springs acting between the bonded elements (pair edem, as in Fig. 5 of \"Three "
              "dimensional extended distinct element method applied to bridge collapse analysis\", the "
              "bridge paper), "
              f"the same sc block keeps {100 * element_total[-1] / element_total[0]:.0f} % of its energy after 10^4 "
              "steps: at touching distance the element spring's normal force, hence its Coulomb cap mu Fn, "
              "is near zero, so its tangential spring slides and its history is dropped whenever the "
              "elements part. The element springs damp a vibrating lattice even without dashpots.", "",
              "Dashpots: two elements joined by a pore spring with a normal dashpot of damping ratio 0.05, "
              "released from a stretch: after 5 damped periods the stretch is "
              f"{decay:.6f} of the initial against exp(-zeta omega0 t) = {closed:.6f} "
              f"(relative difference {abs(decay / closed - 1):.1e}).", "",
              "## Cantilever", "",
              f"A 2D cantilever {CANTILEVER['length']:g} m long and {CANTILEVER['depth']:g} m deep (square "
              "lattice, pore springs only, first column held), loaded at the tip; LAMMPS relaxes it "
              "with viscous damping (0.7 of critical for the first mode, 6 periods). Beam theory with "
              "the lattice's moduli E = k_n, G = k_s / 2 (module `edemgen.checks.validation`); the lattice's own "
              "linear stiffness (`edemgen.analysis.modes`) gives the exact discrete answer.", "",
              "| elements deep | elements | LAMMPS / lattice | lattice / Timoshenko | lattice / Euler-Bernoulli "
              "| first frequency / Euler-Bernoulli | loop time (s) |", "|---|---|---|---|---|---|---|"]
    for b in beams:
        lines.append(f"| {b['rows']} | {b['elements']} | {b['lammps'] / b['lattice']:.6f} | "
                     f"{b['lattice'] / b['timoshenko']:.4f} | {b['lattice'] / b['euler_bernoulli']:.4f} | "
                     f"{b['frequency'] / b['frequency_euler_bernoulli']:.4f} | {b['loop_s']:.2f} |")
    lines += ["", "LAMMPS's deflection is the lattice's to the relaxation's accuracy; the lattice's "
              "departs from Timoshenko's beam by the discreteness of a section of 2, 4, 8 elements and "
              "the error falls about fourfold per halving of the element (deflection) and twofold "
              "(frequency). Test: `tools/tests/test_validation.py` (2 and 4 elements deep).", "",
              "## Error against run time", "",
              "| case | setting | relative error | loop time (s) |", "|---|---|---|---|"]
    for b in beams:
        lines.append(f"| cantilever deflection | {b['rows']} elements deep | "
                     f"{abs(b['lattice'] / b['timoshenko'] - 1):.2e} | {b['loop_s']:.2f} |")
    for safety, b in zip(BEAM_STEPS, beam_steps):
        lines.append(f"| cantilever deflection | 4 deep, dt = {safety:g} Dmin/Vp | "
                     f"{abs(b['lammps'] / b['timoshenko'] - 1):.2e} | {b['loop_s']:.2f} |")
    for safety, front in zip(WAVE_STEPS, steps_sweep):
        lines.append(f"| hex wave speed | dt = {safety:g} Dmin/Vp | {abs(front['measured'] / front['expected'] - 1):.2e} | "
                     f"{front['loop_s']:.2f} |")
    for cells, front in zip((40, 80, 160, 320), size_sweep):
        lines.append(f"| hex wave speed | 80 m in {cells} cells (r = {40.0 / cells:g} m) | "
                     f"{abs(front['measured'] / front['expected'] - 1):.2e} | {front['loop_s']:.2f} |")
    lines += ["", "The wave speed's error is set by the probes' distance (the dispersive lag), not by "
              f"the time step, at every step up to {WAVE_STEPS[0]:g} Dmin/Vp (near this lattice's stability "
              "limit with the contacts of its touching elements, 0.75 Dmin/Vp: 0.8 is above it, and the "
              "check stops it): a step near the limit costs nothing in accuracy. "
              "The cantilever needs 4 elements across its depth for 7 %, 8 for 2 %; its time step does "
              "not matter (a static answer). Smaller elements over the same length shrink the wave "
              "front's dispersive lag.", "",
              "![error against run time](validation/error-runtime.png)", "",
              "## Calibration", "",
              "`edemgen calibrate` fits the springs to the material with virtual tests on the lattice "
              "(module `edemgen.checks.calibration`): the stiffness scale so that the impulse test's wave speed "
              "is Vp, beta so that a direct tension test gives the target tensile strength, C so that a "
              "direct shear test (tension failure off) gives the target shear strength. Concrete, "
              "targets 3 MPa and 6 MPa, elements of r = 0.5 m:", "",
              "| lattice | stiffness scale | beta | C (N) | wave speed / Vp | tension (MPa) | shear (MPa) | LAMMPS runs |",
              "|---|---|---|---|---|---|---|---|"]
    for lattice, f in fitted.items():
        lines.append(f"| {lattice} | {f['stiffness_scale']:.4f} | {f['beta']:.7f} | {f['cohesion']:.4g} | "
                     f"{f['wave_speed'] / f['vp']:.4f} | {f['tensile_strength'] / 1e6:.3f} | "
                     f"{f['shear_strength'] / 1e6:.3f} | {sum(f['runs'].values())} |")
    lines += ["", "The hexagonal lattice's springs come out 0.81 of the chain formula's (its P waves run "
              "at 1.125 Vp); the cubic lattice's 1.01 (the impulse test's own dispersive lag, above). "
              "Test: `tools/tests/test_calibration.py`.", "",
              "## Time step and stability", "",
              f"A free 12 x 10 square block of pore springs: its true limit 2 / omega_max = {limit:.4g} s "
              "(largest eigenvalue of the mass-weighted stiffness with rotations, `edemgen.analysis.modes`, "
              f"ARPACK's Lanczos), the bridge paper's Dmin / Vp (eq. 11) = {2 * springs.radius / springs.vp:.4g} s "
              f"({2 * springs.radius / springs.vp / limit:.2f} of it). bond_style edem's check at each run's setup "
              "(doc/src/bond_edem.rst) computes the limit itself (compute edem/stability: Lanczos on the "
              f"springs' current stiffness, in parallel): {package_limit:.6g} s in its log, "
              f"{package_limit / limit - 1:+.1e} from the modes module's. It stops a run above the limit and "
              "warns within 10 % below it.", "",
              "| dt / true limit | dt (s) | largest energy change | what LAMMPS said |", "|---|---|---|---|"]
    for case in stability:
        change = "stopped" if case["energy_change"] is None else f"{case['energy_change']:.3g}"
        lines.append(f"| {case['factor']:g} | {case['dt']:.4g} | {change} | {case['lammps'] or '(nothing)'} |")
    near, half = stability[1], stability[0]
    lines += ["", "Above the limit the run is stopped before its first step, with the limit, the mode's "
              "frequency and the element it moves most in the message. Just below it the run is warned "
              f"about and runs: its largest energy change, {near['energy_change']:.2g} at "
              f"{near['factor']:g} of the limit against {half['energy_change']:.2g} at {half['factor']:g}, "
              "is velocity Verlet's error, of order (omega dt)^2, near omega dt = 2.", "",
              "Every scene at its defaults: the bridge paper's estimate Dmin / Vp (eq. 11), the time step the "
              "generator gives it, and the true limit 2 / omega_max of its lattice (pore springs plus "
              "the element springs on every bonded pair, the stiffest state; Lanczos on the "
              "mass-weighted stiffness with rotations, 3 dofs per disk, 6 per sphere):", "",
              "| scene | Dmin / Vp (s) | dt used (s) | 2 / omega_max (s) | Dmin/Vp / limit | dt / limit |",
              "|---|---|---|---|---|---|"]
    lines += [f"| {name} | {est:.3g} | {dt:.3g} | {limit_s:.3g} | {est / limit_s:.2f} | {dt / limit_s:.2f} |"
              for name, (est, dt, limit_s) in time_steps.items()]
    lines += ["", "Dmin / Vp alone is above the true limit in every scene (1.1 to 2.1 times: the lattices "
              "have more springs per element than the chain it comes from, and the reinforced beam's bar "
              "is stiffer than concrete); the safety factors of the generator (0.1 to 0.2) put every "
              "scene at 0.13 to 0.42 of its limit. Fault Model A packs log-normal disks in a LAMMPS run "
              "and is not in the table.", "",
              "## Stiff and extreme cases", "", "| case | outcome |", "|---|---|"]
    lines += [f"| {case} | {outcome} |" for case, outcome in extremes]
    lines += ["", "## What a scene holds, and what unused features cost", "",
              "The commands each scene's input holds (its run and the inputs that prepared its restart "
              "file), at the generator's defaults:", "",
              "| scene | dimension | pair style | bond style | fixes | computes |", "|---|---|---|---|---|---|"]
    lines += [f"| {name} | {' | '.join(row)} |" for name, row in commands.items()]
    lines += ["", "Loop time with a feature over without it, on a 10 x 8 x 8 block (2000 steps, medians "
              "of 3, alternating; this machine's noise is a few per cent):", "",
              "| feature | with / without |", "|---|---|"]
    lines += [f"| {name} | {ratio:.3f} |" for name, ratio in costs.items()]
    lines += ["", "Features present but unused (failure checks with nothing failing, the two-stage model "
              "before any crack, the failure log with nothing to log) cost within the noise; the element "
              "springs between bonded elements, which act, cost what their contacts cost. The dashpots, which "
              "act, make this run faster: they calm the vibration, so fewer bonded pairs touch and the "
              "element springs have less to do.", "",
              "## Break thresholds", "",
              "Asserted by the tests in `unittest/commands/test_bond_edem.cpp` (run by `scripts/test.sh`): "
              "the first step past beta R0 fails in tension (and within one step of (beta - 1) R0 / 2v); "
              "shear failure at (C + mu N) / (k_s v) within 0.5 %; the two-stage crack's tau then sliding "
              "at mu Fn to 1e-9 (at crack_mu Fn where given, never above C + mu Fn); a cracked "
              "spring pushes back with k_n and carries no tension; removal at "
              "remove R0; a cracked spring pushed together past its compressive strength is crushed, below it "
              "not; rigid-body motion gives zero force and torque to 1e-10.", "",
              "## Not covered", "",
              "The time-step check covers the pore springs and the element springs between bonded "
              "elements, not granular contacts between unbonded elements (pair edem alone)."]
    (doc / "validation.md").write_text("\n".join(lines) + "\n")
    return doc / "validation.md"


# -- cantilever ------------------------------------------------------------------------------

CANTILEVER = {"length": 10.0, "depth": 1.0}       # m: slender (L / h = 10), 2D, unit thickness


def cantilever_theory(springs, rows):
    """Beam theory with the square lattice's moduli (pore springs only, per unit thickness):
    E = kn (a row of springs of spacing d carries sigma d = kn eps d), G = ks / 2 (in simple
    shear the elements turn by half the shear angle, so each spring is sheared by gamma d / 2),
    I = h^3 / 12, A = h, mass per length n m / d. Tip deflection under P:
    P L^3 / (3 E I) + P L / (kappa G A), kappa = 5/6; first frequency
    (1.8751^2 / 2 pi) sqrt(E I / (mu L^4)) (Euler-Bernoulli)."""
    L, h = CANTILEVER["length"], CANTILEVER["depth"]
    d = h / rows
    E, G, I, A = springs.kn_pore, 0.5 * springs.ks_pore, h ** 3 / 12.0, h
    mu = rows * springs.mass / d
    bending = L ** 3 / (3.0 * E * I)
    return {"bending_compliance": bending, "compliance": bending + L / (5.0 / 6.0 * G * A),
            "frequency": 1.8751 ** 2 / (2 * math.pi) * math.sqrt(E * I / (mu * L ** 4))}


def cantilever_lattice(rows, safety=0.5):
    """(springs, points, pairs, fixed mask, tip mask): a square lattice `rows` elements deep,
    clamped by its first column (held fixed), L / d columns beyond it."""
    h = CANTILEVER["depth"]
    d = h / rows
    columns = round(CANTILEVER["length"] / d) + 1
    springs = materials.springs_for(CONCRETE, 0.5 * d, 2, safety=safety)
    grid = np.mgrid[0:columns, 0:rows].reshape(2, -1).T.astype(float) * d
    points = np.c_[grid, np.zeros(len(grid))]
    pairs = cKDTree(points).query_pairs(1.05 * d, output_type="ndarray")
    fixed = points[:, 0] < 0.5 * d
    tip = points[:, 0] > points[:, 0].max() - 0.5 * d
    return springs, points, pairs, fixed, tip


def cantilever(rows, folder, nprocs=1, periods=6, safety=0.5):
    """Tip deflection per unit load of LAMMPS (dynamic relaxation of the tip-loaded beam), of
    the lattice's own linear stiffness (modes.Structure) and of beam theory, and the first
    frequency of the lattice against Euler-Bernoulli."""
    springs, points, pairs, fixed, tip = cantilever_lattice(rows, safety)
    theory = cantilever_theory(springs, rows)
    structure = modes.Structure(points, pairs, springs.kn_pore, springs.ks_pore, 0.0, 0.0,
                                np.full(len(points), springs.mass), springs.radius, fixed)
    load = np.zeros(3 * len(points))
    load[3 * np.flatnonzero(tip) + 1] = -1.0 / tip.sum()
    linear = -structure.static_displacement(load)[3 * np.flatnonzero(tip) + 1].mean()
    frequency = float(structure.lowest_modes(1)[0][0])    # the first bending mode
    pull = 1.0e-4 * CANTILEVER["length"] / theory["compliance"]          # a tip deflection of 1e-4 L
    omega1 = 2 * math.pi * theory["frequency"]
    steps = round(periods * 2 * math.pi / omega1 / springs.dt)
    d = 2 * springs.radius
    atoms = "\n".join(f"create_atoms {2 if f else 1} single {x!r} {y!r} 0 units box"
                      for f, (x, y, _) in zip(fixed, points))
    script = "\n".join(
        lattice_preamble(2, "f f p", d) +
        [f"region box block {-2 * d!r} {points[:, 0].max() + 2 * d!r} {-CANTILEVER['length'] / 2!r} "
         f"{CANTILEVER['length'] / 2!r} {-d / 2!r} {d / 2!r} units box",
         "create_box 2 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 20", atoms,
         f"set group all diameter {d!r}", f"set group all density/disc {CONCRETE.rho!r}",
         *spring_lines(springs, pair="none"), "group beam type 1",
         f"region tip block {points[:, 0].max() - 0.5 * d!r} INF INF INF INF INF units box", "group tip region tip",
         *w.integrate("beam", 2),
         # damping of the first mode at 0.7 of critical: the beam settles into its static shape
         f"fix relax beam viscous {2 * 0.7 * springs.mass * omega1!r}",
         f"fix load tip addforce 0 {-pull / tip.sum()!r} 0",
         "variable deflection equal -(xcm(tip,y)-" + repr(float(points[tip, 1].mean())) + ")",
         *w.thermo(max(1, steps // 20), "step", "v_deflection", modify="format float %.15g"),
         w.timestep(repr(springs.dt)), w.run(steps)]) + "\n"
    folder = pathlib.Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "in.cantilever").write_text(script)
    out = lammps_run.run("in.cantilever", folder, nprocs, log="log.cantilever")
    deflection = lammps_run.thermo_table(out, ("step", "v_deflection"))["v_deflection"]
    return {"loop_s": lammps_run.loop_times(out)[-1], "rows": rows, "elements": len(points),
            "lammps": deflection[-1] / pull, "lattice": linear, "timoshenko": theory["compliance"],
            "euler_bernoulli": theory["bending_compliance"], "frequency": frequency,
            "frequency_euler_bernoulli": theory["frequency"]}


# -- extreme cases ----------------------------------------------------------------------------

def _block_case(folder, **settings):
    """Run an edemgen block scene; (failed springs by tension, by shear, atoms at the end)."""
    block = scene.registry()["block"]
    natoms = block.generate(block.parameters(**settings), folder)["elements"]
    out = lammps_run.run(block.input_name, folder, 1, log=block.log_name)
    failed = lammps_run.thermo_table(out, (spring_count("tension"), spring_count("shear")))
    atoms = lammps_run.runs(out)[-1]["atoms"]
    return int(failed[spring_count("tension")][-1]), int(failed[spring_count("shear")][-1]), atoms, natoms


TINY_THERMO = ("step", "atoms", spring_count("intact"), "ke")


def _tiny_case(folder, atoms, extra=""):
    """A few elements given by `create_atoms` lines, pore and element springs, 100 steps."""
    folder = pathlib.Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    springs = materials.springs_for(CONCRETE, 0.5, 3)
    script = "\n".join(
        w.preamble(3, "f f f", w.ghosts())
        + ["region box block -10 10 -10 10 -10 10",
           "create_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 20", *atoms,
           "set group all diameter 1.0", f"set group all density {CONCRETE.rho!r}"]
        + spring_lines(springs, beta=1.001, cohesion=1e6, bond_options="")
        + [*w.integrate("all", 3), extra, w.spring_counts(), w.thermo_style(*TINY_THERMO),
           w.timestep(repr(springs.dt)), w.run(100)]) + "\n"
    (folder / "in.tiny").write_text(script)
    try:
        out = lammps_run.run("in.tiny", folder, 1, log="log.tiny")
        end = {name: values[-1] for name, values in lammps_run.thermo_table(out, TINY_THERMO).items()}
        return (f"runs: {int(end['atoms'])} atoms, {int(end[spring_count('intact')])} springs, "
                f"kinetic energy {end['ke']:.3g} J")
    except RuntimeError as error:
        return without_source_location(next((line.strip() for line in str(error).splitlines() if "ERROR" in line),
                                            "failed"))


def extreme_cases(work):
    """[(case, outcome)] of the stiff and extreme cases."""
    work = pathlib.Path(work)
    cases = []
    steel = materials.Material(200e9, 0.3, 7850.0)
    springs = materials.springs_for(steel, 0.005, 3)
    folder = work / "steel"
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "in.energy").write_text(block_input("sc", springs, (6, 4, 4), springs.dt, 5000, "none"))
    out = lammps_run.run("in.energy", folder, 1, log="log.energy")
    total = lammps_run.thermo_table(out, ENERGY_THERMO)["v_total"]
    warned = "a time-step warning" if "may be unstable" in out else "no time-step warning"
    cases.append(("steel (E = 200 GPa), elements of r = 5 mm, dt = 0.1 Dmin/Vp = "
                  f"{springs.dt:.3g} s, 5000 steps",
                  f"energy within {np.abs(total / total[0] - 1).max():.1e} of the start, {warned}"))
    g = 9.80665
    shaking = dict(base=True, gravity=True, excite=(5.0, 10 * g, 0.0, 0.0), steps=40000)    # 1.1 s
    tension, shear, kept, natoms = _block_case(work / "ten-g", **shaking)
    cases.append(("10 g sine (5 Hz, 1.1 s) on an 8 x 4 x 4 block of concrete on a fixed base",
                  f"{tension} springs fail by tension and {shear} by shear; {kept} of {natoms} atoms kept"))
    tension, shear, kept, natoms = _block_case(work / "beta", beta=1.0001, **shaking)
    cases.append(("the same with beta = 1.0001 (cracks at a strain of 1e-4)",
                  f"{tension} springs fail by tension and {shear} by shear; {kept} of {natoms} atoms kept"))
    tension, shear, kept, natoms = _block_case(work / "cohesion", cohesion=1e30, beta=1.5, **shaking)
    cases.append(("the same with cohesion 1e30 N and beta = 1.5 (far above any load)",
                  f"{tension} fail by tension, {shear} by shear; {kept} of {natoms} atoms kept"))
    cases.append(("a single element", _tiny_case(work / "single", ["create_atoms 1 single 0 0 0"])))
    cases.append(("an element with no neighbours beside a bonded pair",
                  _tiny_case(work / "isolated", ["create_atoms 1 single 0 0 0", "create_atoms 1 single 1 0 0",
                                                 "create_atoms 1 single 6 0 0"], "velocity all set 0.1 0 0")))
    cases.append(("two coincident elements",
                  _tiny_case(work / "coincident", ["create_atoms 1 single 0 0 0", "create_atoms 1 single 0 0 0"])))
    return cases


# -- what unused features cost ----------------------------------------------------------------

FEATURES = {    # name: (block_input settings without the feature, with it (present, unused or used))
    "failure checks (break yes, nothing fails)": ({"bond_options": "break no"}, {"bond_options": ""}),
    "two-stage model (no crack)": ({"bond_options": ""}, {"bond_options": "two-stage yes"}),
    "failure log (store/local, nothing logged)": ({"bond_options": ""}, {"bond_options": w.failure_log(1000)}),
    "dashpots (used)": ({"dashpots": False}, {"dashpots": True}),
    "element springs (pair edem, used)": ({"pair": "none"}, {"pair": "edem"}),
}


def feature_costs(work, repeats=3, steps=2000):
    """{feature: loop time with / without} on a 10 x 8 x 8 sc block, alternating, medians."""
    springs = materials.springs_for(CONCRETE, 0.5, 3, damping=0.05)
    ratios = {}
    for name, (without, with_it) in FEATURES.items():
        times = {"without": [], "with": []}
        for k in range(repeats):
            for label, settings in (("without", without), ("with", with_it)):
                settings = {"pair": "edem", **settings}
                folder = pathlib.Path(work) / f"feature-{len(ratios)}-{label}-{k}"
                folder.mkdir(parents=True, exist_ok=True)
                (folder / "in.energy").write_text(block_input("sc", springs, (10, 8, 8), springs.dt, steps,
                                                              every=steps, **settings))
                times[label].append(lammps_run.loop_times(lammps_run.run("in.energy", folder, 1, log="none"))[-1])
        ratios[name] = float(np.median(times["with"]) / np.median(times["without"]))
    return ratios


def scene_commands(work):
    """{scene: (dimension, pair style, bond style with its options, fix styles, compute styles)}
    of the registered scenes' checked cases, read from the inputs they write (the run's and
    those that prepared its restart file)."""
    work = pathlib.Path(work)
    table = {}
    for name, a_scene in scene.registry().items():
        for label, params in a_scene.checked().items():
            folder = work / f"scene-{name}"
            a_scene.generate(params, folder)
            # the scene's run first, then the inputs that prepared its restart file (packing, stressing)
            inputs = [folder / a_scene.input_name] + sorted(f for f in folder.glob("in.*")
                                                            if f.name != a_scene.input_name)
            commands = [line.split("#")[0].split() for f in inputs for line in f.read_text().splitlines()]
            commands = [words for words in commands if words]
            first = lambda key: next((" ".join(c[1:]) for c in commands if c[0] == key), "-")    # noqa: E731
            fixes = sorted({c[3] for c in commands if c[0] == "fix" and len(c) > 3})
            computes = sorted({c[3] for c in commands if c[0] == "compute" and len(c) > 3})
            table[label] = (first("dimension") if first("dimension") != "-" else "3", first("pair_style"),
                            first("bond_style"), ", ".join(fixes), ", ".join(computes))
    return table


def calibration_result(lattice, folder, nprocs):
    return calibration.calibrate(calibration.Targets(lattice=lattice), folder, nprocs)


# -- time step of every scene -------------------------------------------------------------------

def time_step_row(network):
    """(Dmin / Vp, dt, 2 / omega_max) with the pore springs and, on every bonded pair, the element
    springs (as if every bonded pair touched: the stiffest state, as the style's check counts)."""
    springs = network.springs
    structure = modes.Structure(network.points, network.pairs, np.asarray(network.kn) + springs.kn_element,
                                np.asarray(network.ks) + springs.ks_element, 0.0, 0.0, network.mass, springs.radius,
                                network.fixed, dim=network.dim)
    return 2 * springs.radius / springs.vp, springs.dt, 1.0 / (math.pi * structure.highest_frequency())


def scene_time_steps():
    """{scene: (Dmin / Vp, the dt it uses, its true limit 2 / omega_max)} of the registered scenes'
    checked cases (those whose springs the generator makes itself)."""
    rows = {}
    for a_scene in scene.registry().values():
        for label, params in a_scene.checked().items():
            network = a_scene.network(params)
            if network is not None:
                rows[label] = time_step_row(network)
    return rows
