"""Fault Model A of "Study of fracture process of an earthquake fault" (the fault paper): a
sheared, pressurised packing of log-normal disks.

1800 disks with log-normal radii are packed under all-round pressure (a periodic box
compacted by fix press/berendsen, contacts only, frictionless by default so that the packing
is dense; `packing_friction` packs them looser, as grains settle with friction); the pore
springs are then set between the disks that touch (R0 < alpha (r_i + r_j)), by default weaker
in a band across the middle (`band`, `band_cohesion`: the fault zone of damaged rock; `band` 0:
none), the box opens in y, and the disks of the top and bottom layers become the sides of the
model.
The bottom side is held; the top side moves along x at a constant rate (displacement
control), reached from rest over a few shear-wave transits of the model (ramp_time), and,
servo-controlled, along y so that it keeps the normal pressure. Recorded: the top side's height
(dilatancy), the x force it needs (friction force), and every pore-spring failure (crack map).
The report gives the direction of the crack chains that formed up to the first slip, where the
model first fails as a whole (the paper's echelon cracks at an angle to the shear plane:
crack_chains, first_slip_index).
"""
import json
import math
import pathlib
import re
from dataclasses import asdict, dataclass

import numpy as np

from .. import lammps_input as w
from .. import checkpoints, lammps_run, materials
from ..analysis import cracks, pictures, stick_slip, viewer
from ..edem_outputs import FAILURE_VALUES_IN_PLANE, spring_count
from ..errors import ParameterError
from ..lammps_data import write_data
from ..output import staged_folder, write_run_line
from ..papers import FAULT, cited
from ..scene import Scene, parameter, restart_every_option

NDISKS = 1800
# the top side's speed rises linearly from rest over this many shear-wave transits of the model's
# height: set at once, it would send a shear wave of rho Vs v through the model (1.4 MPa at the
# default 0.3 m/s, 14 MPa, 0.7 of the confinement, at 3 m/s; without the ramp a run at 3 m/s
# showed 0.28 of its peak friction force in its first thermo row), a shock that a slowly sheared
# crust does not feel
RAMP_TRANSITS = 5
PACKING_FRACTION = 0.85    # of the packed disks: the model's area from theirs (ramp_time)
SIDE_LAYER = 2    # sides: the disks within SIDE_LAYER median diameters of the top and bottom
BAND_TYPE = 2    # bond type of the weaker band's springs
PACKED_HEIGHT = "EDEM_PACKED_HEIGHT"    # what the packing prints before its height
# a stick-slip drop: the friction force falls by this share of its largest value, peak to trough.
# The first drop is the first slip: where the model first fails as a whole (not always at its
# largest force, which may be one of the stick-slip peaks that follow, which one a matter of
# chance). The echelon cracks are those that form up to it: the oblique Riedel shears are the
# first structures of a shear zone, the zone through them forms later ("Similarities between
# shear zones of different magnitudes"). A station at a share of the largest force would move
# with the run's length
STICK_SLIP = 0.1
# the first slip's peak is at least this share of the largest force: the drops of a force still
# near zero are the noise of a loose packing at rest (a variant of doc/faults.md, packed with
# friction 0.5: a drop of 11 % of its largest force over its first two thermo rows), not the
# model failing
LOADED = 0.5
# neighbouring failures of one crack: within this many median diameters of each other (the
# springs side by side along a crack, their midpoints about a diameter apart, log-normal sizes)
CHAIN_LINK = 1.4
THERMO = ("step", "time", "v_shear_displacement", "c_side_at[2]", "c_side_x", spring_count("intact"),
          spring_count("tension"), spring_count("shear"), "cpuremain")


@dataclass
class FaultA:
    E: float = 2.0e10
    nu: float = 0.25
    rho: float = 2700.0
    radius: float = 2.5            # median radius (m)
    sigma: float = 0.25            # standard deviation of ln(radius)
    aspect: float = 2.0            # width / height of the packing
    pressure: float = parameter(2.0e7, "Pa", "all-round pressure of the packing and normal pressure of the test")
    # packed with friction 1 the disks leave pores that close under the first shear (at the least
    # dilatancy 2892 of the 2893 springs were intact): the dilatancy first decreases by 24 mm, then
    # rises (the fault paper's Fig. 5; a variant of doc/faults.md); the dense packing compacts by
    # 1.4 mm only
    packing_friction: float = parameter(0.0, "", "friction coefficient of the contacts while packing (0: the "
                                        "densest packing)")
    beta: float = 1.005
    # brittle rock: five times the confinement's force on a spring (20 MPa over a 5 m disk,
    # 1e8 N per m), so that the springs break in tension (beta) before they slide, as brittle
    # rock under a moderate confinement does (its tension cracks are those of echelon arrays); at
    # 1e8 they fail by sliding (without the band, a variant of doc/faults.md: 3 of its 814 cracks
    # by tension), and the few cracks up to the first slip have no direction
    cohesion: float = parameter(5.0e8, "N per m thickness", "pore-spring cohesion")
    # a fault is a zone of crushed and fractured rock, weaker than the rock around it, and the
    # fault paper's Model A stands for a fault of the crust. The band is our choice (the paper
    # gives none): the middle fifth of the height, its springs half as cohesive (band_cohesion).
    # Without it (a variant of doc/faults.md) the cracks spread over the model (35 % in the
    # middle fifth) and those up to the first slip have no significant direction; with it 67 %
    # are in the band and those up to the first slip run at -48 deg to the shear plane, on the
    # side of its compression axis
    band: float = parameter(0.2, "", "height of a weaker band across the middle of the model, as a fraction of "
                            "its height (0: none)")
    # half the cohesion: damaged rock of a fault zone, clearly weaker than the rock around it
    band_cohesion: float = parameter(0.5, "", "cohesion of the band's pore springs over the rest's")
    mu: float = parameter(0.5, "", "friction coefficient")
    alpha: float = 1.02
    # quasi-static: a strain of 0.01 (about what breaks a spring of beta 1.005 in simple shear)
    # takes 5 s, some 50 shear-wave transits of the model's 150 m height, so that the stress
    # stays in balance with the sides and each crack's stress concentration decides where the
    # next one forms; at 0.02 (5 transits) this rock had 554 cracks scattered over the whole
    # model by 3.9 m of shear displacement, in no chains that the eye could see
    shear_rate: float = parameter(0.002, "1/s", "top-side speed / model height")
    shear_strain: float = parameter(0.04, "", "final top-side displacement / model height")
    seed: int = parameter(1800, "", "seed of the radii")
    safety: float = 0.1
    restart_every: float = restart_every_option()

    def validate(self):
        materials.Material(self.E, self.nu, self.rho)
        checkpoints.check_every(self.restart_every)
        for name in ("radius", "pressure", "shear_rate", "shear_strain", "aspect"):
            if not getattr(self, name) > 0:
                raise ParameterError(f"{name} = {getattr(self, name)} must be > 0")
        if not 0 <= self.sigma < 1:
            raise ParameterError(f"sigma = {self.sigma} must be in [0, 1)")
        if not self.beta > 1:
            raise ParameterError(f"beta = {self.beta} must be > 1")
        if not 0 <= self.band < 1:
            raise ParameterError(f"band = {self.band} must be in [0, 1) (a fraction of the model's height)")
        if not 0 < self.band_cohesion <= 1:
            raise ParameterError(f"band_cohesion = {self.band_cohesion} must be in (0, 1] (the band is weaker)")
        if not self.packing_friction >= 0:
            raise ParameterError(f"packing_friction = {self.packing_friction} must be >= 0")


def radii(scene):
    """Log-normal radii (median `radius`, ln-standard deviation `sigma`), cut at 3 sigma."""
    rng = np.random.default_rng(scene.seed)
    r = np.exp(np.clip(rng.normal(0.0, scene.sigma, NDISKS), -3 * scene.sigma, 3 * scene.sigma))
    return scene.radius * r


def loose_packing(r, aspect):
    """Disks on a square grid of the largest diameter (no overlaps), in a box of the aspect."""
    spacing = 2.0 * r.max() * 1.05
    ny = int(math.ceil(math.sqrt(len(r) / aspect)))
    nx = int(math.ceil(len(r) / ny))
    k = np.arange(len(r))
    points = np.c_[(k % nx + 0.5) * spacing, (k // nx + 0.5) * spacing, np.zeros(len(r))]
    return points, (nx * spacing, ny * spacing)


def springs_for(scene, r):
    material = materials.Material(scene.E, scene.nu, scene.rho)
    typical = materials.springs_for(material, scene.radius, 2, 1.0, 1.0, 0.0, scene.safety)
    dt = materials.time_step(2 * r.min(), material.vp, scene.safety)
    return typical, dt


def header(scene):
    return [f"# Fault Model A ({cited(FAULT)}), generated by edemgen fault-a: {json.dumps(asdict(scene))}",
            *w.preamble(2)]


def ghost_cutoff(scene):
    return w.command("comm_modify", w.ghosts(f"{8 * scene.radius * math.exp(3 * scene.sigma):.6g}"))


def packing_script(scene, springs, dt):
    """Compaction under all-round pressure (periodic box, frictionless contacts, damping),
    then the pore springs between the touching disks, in a box open in y."""
    damp = 0.5 * springs.mass * springs.vs / (2 * scene.radius)
    pressure = repr(scene.pressure)
    lines = header(scene) + [
        w.command("boundary", "p p p"), ghost_cutoff(scene),
        w.read_data("packing.data", 12, 50), w.density(repr(scene.rho), 2),
        *w.pair_edem(w.ContactCoefficients(springs.kn_element, springs.ks_element, repr(scene.packing_friction), 0, 0)),
        w.neighbor(f"{0.3 * scene.radius:.6g}"),
        *w.integrate("all", 2),
        w.command("fix", "damp all viscous", damp),
        w.command("fix", "squeeze all press/berendsen x", pressure, pressure, "0.0005 y", pressure, pressure,
                  "0.0005 couple none modulus", f"{springs.KN:.6g}", "dilate all"),
        w.timestep(dt), *w.thermo(2000, "step", "press", "pxx", "pyy", "lx", "ly", "ke"),
        w.run(40000),
        w.command("unfix", "squeeze"), w.command("unfix", "damp"),
        w.command("velocity", "all set 0 0 0"), w.command("set", "group all omega 0 0 0"),
        # the packed state: open the box in y and set the pore springs between touching disks
        w.command("change_box", "all boundary p s p"),
        w.bond_style(w.failure_log(shear_production(scene, dt).log_every, FAILURE_VALUES_IN_PLANE)),
        *(w.bond_coeff(k, w.PoreCoefficients(springs.kn_pore, springs.ks_pore, repr(scene.beta), repr(cohesion),
                                             repr(scene.mu), 0, 0))
          for k, cohesion in ((1, scene.cohesion), (BAND_TYPE, scene.cohesion * scene.band_cohesion))),
        w.create_pore_springs("all", "all", 1, repr(scene.alpha)),
        *weak_band(scene),
        w.run(0),
        w.command("print", f'"{PACKED_HEIGHT} $(yhi-ylo)"'),
        w.command("write_restart", "packed.restart")]
    return "\n".join(lines) + "\n"


def weak_band(scene):
    """The springs between two disks of the middle `band` of the model's height get the band's
    bond type (set ... bond: every bond between the selected atoms)."""
    if scene.band == 0:
        return []
    half = 0.5 * scene.band
    return [w.command("region", f"weak_band block INF INF $(0.5*(ylo+yhi)-{half!r}*(yhi-ylo)) "
                                f"$(0.5*(ylo+yhi)+{half!r}*(yhi-ylo)) INF INF"),
            w.command("group", "weak_band region weak_band"), w.command("set", "group weak_band bond", BAND_TYPE)]


def servo_gain(scene, springs, dt):
    """Speed per unit force error of the servo-controlled side (m/s/N): the side and the
    contacts under it (about the side's width over a diameter of springs) relax a force error in
    about 200 steps."""
    stiffness = springs.KN * (NDISKS ** 0.5 * scene.aspect ** 0.5)
    return 1.0 / (stiffness * 200 * dt)


def ramp_time(scene):
    """How long the top side's speed takes to rise from rest (s): RAMP_TRANSITS shear-wave
    transits of the model's height, the height from the disks' area (known before they are
    packed, so that the packing's failure log and the shear run agree on the steps)."""
    height = math.sqrt(np.sum(math.pi * radii(scene) ** 2) / PACKING_FRACTION / scene.aspect)
    return RAMP_TRANSITS * height / materials.Material(scene.E, scene.nu, scene.rho).vs


def shear_duration(scene):
    """How long the top side takes to move shear_strain times the height (s): at the full speed
    it would take strain / rate; the ramp's first T seconds cover as much as T / 2 at the full
    speed, and a shear that ends within the ramp (strain / rate < T / 2) takes sqrt(2 T strain /
    rate), its displacement rate x height x t^2 / (2 T) (the input's shear_displacement)."""
    at_full_speed, ramp = scene.shear_strain / scene.shear_rate, ramp_time(scene)
    return at_full_speed + 0.5 * ramp if at_full_speed >= 0.5 * ramp else math.sqrt(2.0 * ramp * at_full_speed)


def shear_production(scene, dt):
    """The shear run (checkpoints.Production), until the top side has moved shear_strain times
    the height (shear_duration); the failure log it dumps is defined with the packed state's
    bond_style."""
    return checkpoints.Production.of(round(shear_duration(scene) / dt), dt, scene.restart_every)


def packed_height(log):
    """The packed model's height (m), as the packing printed it."""
    return float(re.search(rf"^{PACKED_HEIGHT} (\S+)", log, re.M).group(1))


def shear_script(scene, springs, dt, band, height):
    """The sides of the packed model and the displacement-controlled shear; `height` the packed
    model's (a number, not the box's height when the input is read: a resumed run reads it
    later)."""
    production = shear_production(scene, dt)
    nsteps = production.steps
    lines = header(scene) + [
        w.command("read_restart", "packed.restart"),
        w.command("reset_timestep", 0),
        ghost_cutoff(scene),
        w.pair_coeff(w.ContactCoefficients(springs.kn_element, springs.ks_element, repr(scene.mu), 0, 0)),
        w.neighbor(f"{0.3 * scene.radius:.6g}"),
        w.command("region", f"bottom_band block INF INF INF $(ylo+{band:.6g}) INF INF"),
        w.command("region", f"top_band block INF INF $(yhi-{band:.6g}) INF INF INF"),
        w.command("group", "bottom region bottom_band"), w.command("group", "top region top_band"),
        w.command("group", "inside subtract all bottom top"),
        w.command("variable", f"height equal {height!r}"),
        w.command("variable", f"full_speed equal {scene.shear_rate!r}*v_height"),
        w.command("variable", f"ramp equal {ramp_time(scene):.6g}"),
        w.command("variable", "speed equal v_full_speed*ternary(time<v_ramp,time/v_ramp,1)"),
        w.command("fix", "hold bottom move linear 0 0 0"),
        # the top side moves as one along x at the shear speed and, servo-controlled, along y
        # so that the sample pushes on it with the normal pressure: its height is the dilatancy
        w.command("compute", "side_x top reduce sum fx"), w.command("compute", "side_y top reduce sum fy"),
        w.command("compute", "side_at top com"),
        w.command("variable", f"servo equal {servo_gain(scene, springs, dt):.6g}*(c_side_y-{scene.pressure!r}*lx)"),
        w.command("fix", "side top move variable NULL NULL NULL v_speed v_servo NULL"),
        *w.integrate("inside", 2),
        w.spring_counts(),
        w.command("variable", "shear_displacement equal "
                              "v_full_speed*ternary(time<v_ramp,0.5*time^2/v_ramp,time-0.5*v_ramp)"),
        *w.thermo(max(1, nsteps // 200), *THERMO),
        w.run(0, "post no    # defines the failure log again from the restart file"),
        *production.lines(),
        *w.failure_log_dump("cracks", production.log_every, FAILURE_VALUES_IN_PLANE),
        *w.viewer_dumps(max(1, nsteps // 24)),
        *production.chunked([w.run(nsteps)])]
    return "\n".join(lines) + "\n"


def generate(scene, outdir):
    """Write and pack the scene (all or nothing); returns a summary dict."""
    scene.validate()
    r = radii(scene)
    springs, dt = springs_for(scene, r)
    points, (lx, ly) = loose_packing(r, scene.aspect)
    with staged_folder(outdir) as staging:
        atoms = [(1, 1, 2 * ri, scene.rho, *p) for ri, p in zip(r, points)]
        write_data(staging / "packing.data", f"Fault Model A ({cited(FAULT)}), loose",
                   ((0.0, lx), (0.0, ly), (-r.max(), r.max())), "bpm/sphere", 1, atoms, nbondtypes=BAND_TYPE)
        (staging / "in.packing").write_text(packing_script(scene, springs, dt))
        lammps_run.run_in_library("in.packing", staging, log="log.packing")
        height = packed_height((staging / "log.packing").read_text())
        (staging / "in.shear").write_text(shear_script(scene, springs, dt, SIDE_LAYER * 2 * scene.radius, height))
        summary = {"scene": asdict(scene), "elements": NDISKS, "dt": dt, "vp": springs.vp,
                   "radius_min": float(r.min()), "radius_max": float(r.max())}
        (staging / "scene.json").write_text(json.dumps(summary, indent=2) + "\n")
        write_run_line(staging, "in.shear", "the packed state is in packed.restart")
    return summary


# -- the shear run and its report --------------------------------------------------------------

def run_shear(outdir, nprocs=2, threads=1):
    lammps_run.run("in.shear", outdir, nprocs, log="log.shear", threads=threads)
    return shear_history(outdir)


def shear_history(outdir):
    """Columns of the shear run's thermo output: step, shear displacement, dilatancy (height of the
    top side above its start), friction force (x force the top side needs), intact springs,
    failed by tension, by shear."""
    text = (pathlib.Path(outdir) / "log.shear").read_text()
    thermo = checkpoints.production_thermo(text, THERMO)
    height = thermo["c_side_at[2]"]
    return {"step": thermo["step"], "shear_displacement": thermo["v_shear_displacement"],
            "dilatancy": height - height[0],
            "friction_force": -thermo["c_side_x"], "intact": thermo[spring_count("intact")],
            "tension": thermo[spring_count("tension")], "shear": thermo[spring_count("shear")]}


def first_slip_index(force):
    """The row of the first slip: the peak of the friction force's first drop by STICK_SLIP of its
    largest value from at least LOADED of it (None if there is none)."""
    force = np.asarray(force, float)
    largest = float(np.max(np.abs(force)))
    peaks = [peak for peak, _, _ in stick_slip.drops(force, STICK_SLIP * largest) if force[peak] >= LOADED * largest]
    return peaks[0] if peaks else None


def crack_chains(scene, x, y, candidates=None):
    """The direction of the crack chains among the failures at (x, y) (cracks.chain_orientation;
    candidates: the springs' midpoints, spring_midpoints, for its drawn test)."""
    return cracks.chain_orientation(x, y, link=CHAIN_LINK * 2 * scene.radius, candidates=candidates)


def spring_midpoints(outdir):
    """The midpoints of the intact pore springs at the start of the shear (the viewer dumps'
    first step), where a failure can be: the drawn test's candidates. A spring across the
    periodic x boundary, whose ends are a box apart in the dump, is left out (a few in a
    hundred)."""
    step, elements = lammps_run.read_dump_by_step(pathlib.Path(outdir) / viewer.ELEMENTS_DUMP)[0]
    _, springs = lammps_run.read_dump_by_step(pathlib.Path(outdir) / viewer.SPRINGS_DUMP)[0]
    order = np.argsort(elements["id"])
    pairs = viewer.spring_ends(step, elements["id"][order], springs)
    ends = np.c_[elements["x"], elements["y"]][order][pairs]
    whole = ((np.abs(ends[:, 0, 0] - ends[:, 1, 0]) < 4.0 * float(np.max(elements["radius"])))
             & (np.asarray(springs["state"]) == 0))
    return ends[whole].mean(axis=1)


def chains_up_to(scene, history, log, row, candidates=None):
    """The failures up to the thermo row `row`: (which failures of the log had formed by then,
    the direction of their crack chains)."""
    formed = np.asarray(log["time"]) <= history["step"][row]
    return formed, crack_chains(scene, np.asarray(log["x"])[formed], np.asarray(log["y"])[formed], candidates)


def chains_to_first_slip(scene, history, log, candidates=None):
    """The failures up to the first slip: (its thermo row, which failures of the log had formed
    by then, the direction of their crack chains); without a slip (row None) all the run's."""
    row = first_slip_index(history["friction_force"])
    return (row, *chains_up_to(scene, history, log, len(history["step"]) - 1 if row is None else row, candidates))


def chains_to_first_slip_text(scene, history, outdir):
    """The direction of the crack chains that formed up to the first slip, in words (the paper's
    echelon cracks at an angle to the shear plane, Fig. 6)."""
    log = lammps_run.read_local_dump(pathlib.Path(outdir) / "failures.dump")
    row, formed, found = chains_to_first_slip(scene, history, log, spring_midpoints(outdir))
    return (f"first slip (the friction force's first drop by {STICK_SLIP:.0%} of its largest, from at least "
            f"{LOADED:.0%} of it): {slip_text(history, row)}, {formed.sum()} cracks by then, their chains "
            f"{chains_text(found)}")


def slip_text(history, row):
    """Where the first slip (thermo row, None: none) happened, in words."""
    if row is None:
        return "none by the end of the run"
    force = history["friction_force"]
    return (f"at shear displacement {history['shear_displacement'][row]:.2f} m, the friction force "
            f"{force[row] / np.max(np.abs(force)):.0%} of its largest")


def chains_text(found):
    """The direction of crack chains (crack_chains) in words."""
    if found["mean"] is None:
        return "none (no two failures side by side)"
    chance = f"p {found['p']:.1g}" if found["p"] > 0 else "p < 1e-300"
    drawn = found.get("p_drawn")
    drawn = "" if drawn is None else (f", drawn <= {drawn:.1g}" if drawn <= 1.0 / (cracks.DRAWS + 1) else
                                      f", drawn {drawn:.1g}")
    return f"{found['mean']:.0f} deg (R {found['resultant']:.2f}, {chance}{drawn})"


def plot_report(outdir):
    """The fault paper's Fig. 5 (dilatancy and friction force against shear displacement) and Fig. 6
    (crack map), as PNG files in outdir."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    outdir = pathlib.Path(outdir)
    history = shear_history(outdir)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    top.plot(history["shear_displacement"], history["dilatancy"])
    top.set_ylabel("dilatancy (m)")
    bottom.plot(history["shear_displacement"], history["friction_force"] / 1e9)
    bottom.set_ylabel("friction force (GN per m)")
    bottom.set_xlabel("shear displacement (m)")
    top.set_title("Fault Model A: dilatancy and friction force")
    fig.tight_layout()
    fig.savefig(outdir / "dilatancy-friction.png", dpi=120)
    plt.close(fig)

    cracks = lammps_run.read_local_dump(outdir / "failures.dump")
    pictures.crack_map(outdir / "crack-map.png", cracks["x"], cracks["y"], cracks["cause"],
                       "Fault Model A: cracks (failed pore springs)")
    return history


class FaultAScene(Scene):
    name = "fault-a"
    help = f"Model A of {cited(FAULT)}: log-normal packing under pressure, sheared sides"
    parameters = FaultA
    input_name = "in.shear"
    run_help = "also run the shear and plot the paper's Fig. 5 and 6"

    generate = staticmethod(generate)

    def describe(self, params, summary, outdir):
        return (f"wrote {outdir}: {summary['elements']} log-normal disks (r = {summary['radius_min']:.2f} "
                f"to {summary['radius_max']:.2f} m) packed under {params.pressure:g} Pa, in packed.restart")

    def run(self, outdir, nprocs, threads=1):
        run_shear(outdir, nprocs, threads)

    def report(self, outdir, params, summary):
        history = plot_report(outdir)
        dilatancy = history["dilatancy"]
        return (f"dilatancy: least {dilatancy.min():.4f} m at shear displacement "
                f"{history['shear_displacement'][dilatancy.argmin()]:.3f} m, final {dilatancy[-1]:.4f} m; "
                f"friction force up to {history['friction_force'].max():.4g} N/m; failed springs: "
                f"{history['tension'][-1]:.0f} by tension, {history['shear'][-1]:.0f} by shear\n"
                f"{chains_to_first_slip_text(params, history, outdir)}\n"
                f"wrote {outdir}/dilatancy-friction.png and {outdir}/crack-map.png")
