"""Calibration: the papers' "trial and error" as a command.

Three virtual tests on the scene's own lattice, run through build/lmp, and a fourth on request:
  wave speed      the impulse test of edemgen.checks.wave (front of a pushed first layer);
                  c grows as the square root of the springs' stiffness, so the stiffness scale
                  s = (Vp / c)^2 is found in one step and checked with a second run;
  direct tension  a block pulled apart by its end layers at a slow rate; the peak force over
                  the cross-section is the tensile strength, proportional to beta - 1 (the
                  springs are linear up to R = beta R0), so beta - 1 is scaled by the ratio of
                  target to measured and checked;
  direct shear    the block's top layer dragged along its fixed bottom layer, with tension
                  failure switched off (beta large) so that the shear criterion decides; the
                  peak force over the sheared area is proportional to C (no confinement, so mu N
                  does not enter), scaled and checked;
  direct compression  (a target compressive strength given) the end layers pushed together,
                  with the fitted beta and C: the stress over the cross-section when the first
                  springs are crushed (the end of the linear range; the crushed block goes on
                  carrying load through its element springs, a granular skeleton, which is not
                  part of the fit) is proportional to the springs' compressive strength `crush`
                  (bond_coeff keyword); scaled and checked. A block in which springs fail by
                  shear or tension before any is crushed cannot reach the target: an error
                  that says so.
Each fit is repeated (scaled again from the last measurement) until it meets its tolerance or
runs out of tries. The result says the fitted values, what they achieve and how many LAMMPS
runs it took.
"""
import math
import pathlib
from dataclasses import dataclass

import numpy as np

from .. import lammps_input as w
from .. import lammps_run, materials
from ..edem_outputs import CRITERIA, spring_count
from ..errors import ParameterError
from . import wave

# compute edem/springs' failure counts the compression test watches
FAILURE_COUNTS = {name: spring_count(name) for name in CRITERIA}

# virtual test blocks: lattice cells along the pull (x) and across (y; z in 3D)
TEST_BLOCK = {"square": (12, 8), "hex": (12, 8), "sc": (8, 5, 5), "fcc": (6, 4, 4)}


@dataclass
class Targets:
    lattice: str = "hex"
    radius: float = 0.5
    E: float = 30e9
    nu: float = 0.2
    rho: float = 2400.0
    tension: float = 3.0e6     # Pa
    shear: float = 6.0e6       # Pa
    mu: float = 0.5
    compression: float = None  # Pa; None: no compressive strength (springs never crushed)

    def validate(self):
        if self.lattice not in TEST_BLOCK:
            raise ParameterError(f"unknown lattice {self.lattice!r} (choose from {', '.join(TEST_BLOCK)})")
        materials.Material(self.E, self.nu, self.rho)
        for name in ("radius", "tension", "shear"):
            if not getattr(self, name) > 0:
                raise ParameterError(f"{name} = {getattr(self, name)} must be > 0")
        if self.compression is not None and not self.compression > self.tension:
            raise ParameterError(f"compression = {self.compression} must be > the tensile strength "
                                 f"{self.tension} (concrete: about ten times)")

    @property
    def dim(self):
        return 2 if self.lattice in ("square", "hex") else 3


def scaled_springs(targets, scale):
    springs = materials.springs_for(materials.Material(targets.E, targets.nu, targets.rho), targets.radius,
                                    targets.dim, damping=0.1)
    return materials.stiffened(springs, scale)


def strength_test(targets, springs, mode, beta, cohesion, folder, nprocs, crush=None):
    """Strength (Pa; per unit thickness in 2D) in a direct tension or shear test (the peak stress)
    or a direct compression test (the stress at the first crushing; see the module's doc)."""
    dim = targets.dim
    d = 2 * springs.radius
    scale = d * math.sqrt(2.0) if targets.lattice == "fcc" else d
    counts = TEST_BLOCK[targets.lattice]
    nx, ny = counts[0], counts[1]
    zrange = "-0.5 0.5" if dim == 2 else f"0 {counts[2]}"
    body_z = "INF INF" if dim == 2 else f"-0.25 {counts[2] - 0.5}"
    # the block's size: LAMMPS's hex cell is a x sqrt(3) a (two rows), the others' a per axis
    size_x = nx * scale
    size_y = ny * scale * (math.sqrt(3.0) if targets.lattice == "hex" else 1.0)
    size_z = 1.0 if dim == 2 else counts[2] * scale        # per unit thickness in 2D
    if mode in ("tension", "compression"):    # the end layers in x pulled apart (pushed together)
        ends = ["region left block INF 0.25 INF INF INF INF units lattice",
                f"region right block {nx - 1.25} INF INF INF INF INF units lattice"]
        area, length = size_y * size_z, size_x
    else:                    # the top layer dragged in x over the fixed bottom one: area normal to y
        ends = ["region left block INF INF INF 0.25 INF INF units lattice",
                f"region right block INF INF {ny - 1.25} INF INF INF units lattice"]
        area, length = size_x * size_z, size_y
    failure_strain = {"tension": beta - 1.0, "shear": cohesion / (springs.ks_pore * d),
                      "compression": (crush or 0.0) / (springs.kn_pore * d)}[mode]
    duration = 40.0 * length / springs.vp                    # 40 wave transits to failure: quasi-static
    speed = 3.0 * failure_strain * length / duration         # the test runs to three times failure
    if mode == "compression":
        speed = -speed
    steps = int(duration / springs.dt)
    script = "\n".join(
        wave.lattice_preamble(dim, "s s " + ("p" if dim == 2 else "s"), d)
        + wave.lattice_block(targets.lattice, d, f"-1 {nx + 1} -1 {ny + 1} {zrange}",
                             f"-0.25 {nx - 0.5} -0.25 {ny - 0.5} {body_z}", targets.rho)
        + wave.spring_lines(springs, beta=beta, cohesion=cohesion, mu=targets.mu, bond_options="",
                            pore_dashpots=(springs.gamma_n_pore, springs.gamma_s_pore),
                            element_dashpots=(springs.gamma_n_element, springs.gamma_s_element), crush=crush)
        + [*ends, "group left region left", "group right region right", "group middle subtract all left right",
           "fix hold left move linear 0 0 0", f"fix pull right move linear {speed!r} 0 0 units box",
           *w.integrate("middle", dim),
           "compute load right reduce sum fx", w.spring_counts(),
           *w.thermo(max(1, steps // 400), "step", "c_load", *FAILURE_COUNTS.values(), modify="format float %.12g"),
           w.timestep(repr(springs.dt)), w.run(steps)]) + "\n"
    folder = pathlib.Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "in.test").write_text(script)
    table = lammps_run.thermo_table(lammps_run.run("in.test", folder, nprocs, log="log.test"),
                                    ("step", "c_load", *FAILURE_COUNTS.values()))
    load = np.abs(np.asarray(table["c_load"]))
    if mode != "compression":
        return float(load.max()) / area
    return stress_at_first_crushing(table, load, area)


def stress_at_first_crushing(table, load, area):
    """The stress of the last record before the first crushing; a ParameterError if springs
    failed otherwise first or none was crushed."""
    crushed = np.asarray(table[FAILURE_COUNTS["crushing"]]) > 0
    other = sum(np.asarray(table[keyword]) for name, keyword in FAILURE_COUNTS.items() if name != "crushing") > 0
    first_crushed = np.argmax(crushed) if crushed.any() else len(load)
    if other[:first_crushed + 1].any():
        at = load[max(np.argmax(other) - 1, 0)] / area
        raise ParameterError(f"direct compression: springs failed by shear or tension at {at:.4g} Pa, before any was "
                             f"crushed: the block's compressive strength is limited to about that by its shear and "
                             f"tensile strength (raise --shear or --tension, or lower --compression)")
    if not crushed.any():
        raise ParameterError(f"direct compression: no spring was crushed up to {load.max() / area:.4g} Pa")
    return float(load[max(first_crushed - 1, 0)]) / area


def fit(measure, start, target, exponent, tolerance, tries):
    """Scale a parameter p until measure(p) is within tolerance of target, assuming
    measure ~ p^exponent. Returns (p, achieved, runs)."""
    value, runs = start, 0
    for _ in range(tries):
        achieved = measure(value)
        runs += 1
        if abs(achieved / target - 1.0) <= tolerance:
            break
        value *= (target / achieved) ** (1.0 / exponent)
    return value, achieved, runs


def calibrate(targets, work, nprocs=2):
    """{stiffness scale, beta, C (and crush, with a target compression), what they achieve; runs}."""
    targets.validate()
    work = pathlib.Path(work)
    counter = iter(range(1000))
    vp = materials.Material(targets.E, targets.nu, targets.rho).vp

    def speed_at(scale):
        springs = scaled_springs(targets, scale)
        # the impulse test's own wave_speed, with the scaled springs
        return wave.wave_speed_with(targets.lattice, springs, work / f"wave-{next(counter)}",
                                          nprocs=nprocs)["measured"]

    scale, speed, wave_runs = fit(speed_at, 1.0, vp, 0.5, 0.002, 4)
    springs = scaled_springs(targets, scale)
    d = 2 * targets.radius
    beta0 = 1.0 + targets.tension * d * (d if targets.dim == 3 else 1.0) / (springs.kn_pore * d)
    beta_minus_1, tension, tension_runs = fit(
        lambda b: strength_test(targets, springs, "tension", 1.0 + b, 1e30, work / f"tension-{next(counter)}", nprocs),
        beta0 - 1.0, targets.tension, 1.0, 0.01, 5)
    beta = 1.0 + beta_minus_1
    cohesion0 = targets.shear * d * (d if targets.dim == 3 else 1.0)
    cohesion, shear, shear_runs = fit(
        lambda c: strength_test(targets, springs, "shear", 1.5, c, work / f"shear-{next(counter)}", nprocs),
        cohesion0, targets.shear, 1.0, 0.02, 5)
    result = {"stiffness_scale": scale, "kn_pore": springs.kn_pore, "ks_pore": springs.ks_pore,
              "kn_element": springs.kn_element, "ks_element": springs.ks_element, "wave_speed": speed, "vp": vp,
              "beta": beta, "tensile_strength": tension, "cohesion": cohesion, "shear_strength": shear,
              "runs": {"wave": wave_runs, "tension": tension_runs, "shear": shear_runs}}
    if targets.compression is not None:
        result.update(fit_compression(targets, springs, beta, cohesion, lambda: work / f"compression-{next(counter)}",
                                      nprocs))
        result["runs"]["compression"] = result.pop("compression_runs")
    return result


def fit_compression(targets, springs, beta, cohesion, folder, nprocs, tolerance=0.02):
    """The springs' compressive strength `crush` (N) that gives the block the target compressive
    strength, with the fitted beta and C: {crush, compressive_strength, compression_runs}."""
    d = 2 * targets.radius
    # the first guess from below (a spring's share of the section, about a quarter of its
    # element's area once the element springs and the oblique springs take theirs), so that the
    # first test crushes springs before any fails otherwise
    crush0 = 0.25 * targets.compression * d * (d if targets.dim == 3 else 1.0)
    crush, strength, runs = fit(
        lambda c: strength_test(targets, springs, "compression", beta, cohesion, folder(), nprocs, crush=c),
        crush0, targets.compression, 1.0, tolerance, 5)
    return {"crush": crush, "compressive_strength": strength, "compression_runs": runs}
