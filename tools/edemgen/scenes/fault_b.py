"""Fault Model B of "Study of fracture process of an earthquake fault" (the fault paper):
rupture incited at the bottom-left corner of a stressed strip.

1500 disks of r = 2.5 m in 5 rows of 300 (model length 1500 m), rows offset by half a disk
(a hexagonal packing, row spacing 5 sqrt(3)/2 m). Boundary elements: the top and bottom rows
(the walls) and the two end elements of each of the three inner rows, held in place as end
walls so that the strip is confined: 606; inner elements: 894. Stages (the fault paper, section 2):
  1. compress: the walls move towards each other, viscous damping brings the strip to rest;
  2. shear: the bottom row moves along x, damping again;
  3. rupture: damping off, the friction of the bottom-left pore springs drops to zero, and every
     failure is recorded with its time and place.
The two end columns of the inner rows are held as end walls; the 30 m next to each end, where
they concentrate the stress, form end zones with strengths of their own, and the incited
patch starts at the bottom left of the region between them (at x = 30 m).
The strengths are calibrated on the stressed state (the fault paper found them "after a
few trials", section 3.2): the cohesion C is set so that the most loaded standard spring is at `strength_ratio`
of its Mohr-Coulomb strength C + mu Fn. The incitation is a patch of a physical length
(`nucleation`, from the left end zone along the bottom of the strip): its springs lose their
friction (the paper) and, so that they fail at once whatever their normal force, their
cohesion. At the paper's r = 2.5 m the default patch is the paper's one spring; at finer
elements the same length along the fault, one row gap high (one spring of r = 0.625 m
releases too little to start a rupture). Springs between two boundary elements never fail.
The ends are held (the paper's boundary elements) or absorbing (`ends`).
The springs (`springs_from`): the papers' formula K = pi/4 rho V^2 is that of a chain of disks,
and the hexagonal lattice of those springs carries P waves at 1.118 Vp. The EDEM papers take
the Vp the springs are estimated by from an impulsive numerical experiment on the assembly (the
frame paper), so by default the springs are scaled (by 0.8, K_S / K_N kept) until the lattice's
long-wave P speed (its closed form, which the impulse test measures within 0.5 %) is the
assumed Vp: the fault paper's rupture speed "about 90 % of the P-wave velocity assumed at the
outset for determining spring-constants" is then one of this lattice's. The rupture run is
then the chain springs' own slowed down by 1.118 (loads and strengths scale with the
stiffness); the stressing stages, of fixed durations, are not, and the stressed states differ
a little.
Barriers (the right half, x > 750 m): C and mu raised by 10, 20 or 30 %, or by a uniformly
random 0-50 % per spring.
With `slip_weakening` D_c > 0 (not in the paper, whose springs are brittle) the fault's springs
slide D_c while their cohesion falls to zero before they fail (bond_coeff slip_weakening): a
fracture energy C D_c / 2 per spring, which the brittle lattice lacks. A spring softens only if
D_c exceeds its elastic slip at the cohesion, C / k_s (1.85 cm for the median class at r = 2.5 m);
doc/faults.md measures it at three element sizes.
"""
import json
import math
import pathlib
from dataclasses import asdict, dataclass

import numpy as np

from .. import lammps_input as w
from .. import checkpoints, lammps_run, lattices, materials
from ..analysis import rupture
from ..edem_outputs import FAILURE_VALUES_IN_PLANE, spring_count
from ..errors import ParameterError
from ..lammps_data import write_elements
from ..output import staged_folder, write_run_line
from ..papers import FAULT, cited
from ..scene import Scene, SpringNetwork, parameter, restart_every_option

# the fault paper's strip: 1500 m long, 5 offset rows of 300 disks of r = 2.5 m (17.3 m between the
# bottom and top rows); a finer resolution keeps the strip and its end zones
LENGTH, HEIGHT = 1500.0, 4 * 2.5 * math.sqrt(3)
INNER, TOP, BOTTOM, END = 1, 2, 3, 4
END_ZONE_LENGTH = 30.0    # m: the stress concentration at the held ends decays over it
BARRIERS = ("0", "10", "20", "30", "random")
ENDS = ("held", "absorbing")
SPRINGS_FROM = ("lattice", "chain")
RANDOM_LEVELS = tuple(range(0, 55, 5))    # % increase of a random-barrier spring
THERMO = ("step", "time", spring_count("intact"), spring_count("tension"), spring_count("shear"), "cpuremain")
PRESTRESS_IDS = ("batom1", "batom2", "btype")
PRESTRESS_FORCES = ("b2", "b3", "b4", "dist")    # Fn, |Fs|, state (doc/src/bond_edem.rst), distance
SPRING_FORCES_DUMP = "spring-forces.dump"


@dataclass
class FaultB:
    E: float = 2.0e10          # Pa: with nu and rho, Vp = 2981 m/s (the fault paper's rupture 2.67 km/s = 0.9 Vp)
    nu: float = 0.25
    rho: float = 2700.0
    s_n: float = 1.0
    s_s: float = 1.0
    beta: float = 1.01
    mu: float = 0.6
    compression: float = parameter(1.0e-3, "", "wall strain of the compression stage (stage 1)")
    shear: float = parameter(4.0e-3, "", "shear strain of the shear stage (stage 2: bottom-row displacement / height)")
    # the paper found its strengths "after a few trials"; doc/faults.md sweeps the ratio: 0.88 is
    # the lowest whose 10 % and 20 % barriers slow the rupture and are passed and whose 30 %
    # barrier stops it (the paper's Fig. 9); lower ratios are slower but stop at 20 % (0.875) or
    # 10 %. The window is narrow: at 0.88 the 20 % front reaches 1441 m, past the 1400 m that counts
    # as through the strip
    strength_ratio: float = parameter(0.88, "", "load / strength of the most loaded spring of each class when "
                                      "stressed")
    barrier: str = parameter("0", "%", "right-half strength increase: 0, 10, 20, 30 or random (0-50 %%)")
    seed: int = parameter(2003, "", "random barrier seed")
    safety: float = 0.1
    # the front reaches the barrier in 0.3 s; a slow one, at 0.3 Vp (0.9 km/s), crosses it in 0.84 s more
    rupture_time: float = parameter(1.2, "s", "simulated time of the rupture run (stage 3)")
    nucleation: float = parameter(2.5, "m", "length of the incited patch along the bottom of the strip, from the "
                                  "left end zone: its springs to the row above lose friction and cohesion (2.5 m: "
                                  "the x-extent of the paper's one spring at r = 2.5 m)")
    ends: str = parameter("held", "", "the strip's ends in the rupture run: held (fixed, they reflect waves) or "
                          "absorbing (their static load and a viscous boundary matched to the lattice's P and S "
                          "impedance)", choices=ENDS)
    springs_from: str = parameter("lattice", "", "the springs from Vp and Vs: lattice (scaled so that the "
                                  "hexagonal lattice carries P waves at Vp, as an impulsive numerical experiment "
                                  "measures them) or chain (the papers' K = pi/4 rho V^2 of a chain of disks; the "
                                  "lattice then carries 1.118 Vp)", choices=SPRINGS_FROM)
    radius: float = parameter(2.5, "m", "disk radius: 2.5 is the paper's 5 rows of 300; smaller keeps the 1500 m strip")
    slip_weakening: float = parameter(0.0, "m", "slip over which a fault spring that reached its strength loses its "
                                      "cohesion (bond_coeff slip_weakening D_c; 0: brittle, the paper's springs)")
    restart_every: float = restart_every_option()

    @property
    def rows(self):
        return int(round(HEIGHT / (self.radius * math.sqrt(3)))) + 1

    @property
    def per_row(self):
        return int(round(LENGTH / (2 * self.radius)))

    def validate(self):
        materials.Material(self.E, self.nu, self.rho)
        checkpoints.check_every(self.restart_every)
        if self.barrier not in BARRIERS:
            raise ParameterError(f"barrier {self.barrier!r} must be one of {', '.join(BARRIERS)}")
        if not 0 < self.strength_ratio < 1:
            raise ParameterError(f"strength_ratio {self.strength_ratio} must be in (0, 1)")
        if not self.beta > 1:
            raise ParameterError(f"beta = {self.beta} must be > 1")
        if not 0 < self.radius <= 2.5:
            raise ParameterError(f"radius {self.radius} must be in (0, 2.5] (2.5 m: the paper's 5 rows)")
        if self.ends not in ENDS:
            raise ParameterError(f"ends {self.ends!r} must be one of {', '.join(ENDS)}")
        if self.springs_from not in SPRINGS_FROM:
            raise ParameterError(f"springs_from {self.springs_from!r} must be one of {', '.join(SPRINGS_FROM)}")
        if not self.radius <= self.nucleation < 0.5 * LENGTH - END_ZONE_LENGTH:
            raise ParameterError(f"nucleation = {self.nucleation} m must be at least the radius ({self.radius} m: "
                                 f"one spring) and end before the strip's middle")
        if not self.slip_weakening >= 0:
            raise ParameterError(f"slip_weakening = {self.slip_weakening} m must be >= 0 (0: brittle springs)")
        for name in ("compression", "shear", "rupture_time"):
            if not getattr(self, name) > 0:
                raise ParameterError(f"{name} = {getattr(self, name)} must be > 0")

    def levels(self):
        """The % strength increases in use: 0 (standard) and the barrier's."""
        if self.barrier == "0":
            return (0,)
        if self.barrier == "random":
            return RANDOM_LEVELS
        return (0, int(self.barrier))


def elements(scene):
    """(points, types): offset rows of disks (5 of 300 at the fault paper's r = 2.5 m); types INNER,
    TOP, BOTTOM, END."""
    points = lattices.lattice_points("hex", (scene.per_row, scene.rows), 2 * scene.radius)
    row = np.repeat(np.arange(scene.rows), scene.per_row)
    column = np.tile(np.arange(scene.per_row), scene.rows)
    types = np.full(len(points), INNER)
    types[(column == 0) | (column == scene.per_row - 1)] = END
    types[row == 0] = BOTTOM
    types[row == scene.rows - 1] = TOP
    return points, types


def spring_classes(points, pairs, radius):
    """Springs that carry the same load in the stressed strip, away from its ends, form a class:
    the same height (row or pair of rows) and orientation (along x, or one of the two diagonals),
    and whether they lie in an end zone. Returns (class index per spring, number of classes)."""
    a, b = points[pairs[:, 0]], points[pairs[:, 1]]
    height = np.round(0.5 * (a[:, 1] + b[:, 1]) / (radius * math.sqrt(3) / 2)).astype(int)
    d = b - a
    orientation = np.where(np.abs(d[:, 1]) < 1e-6, 0, np.where(d[:, 0] * d[:, 1] > 0, 1, 2))
    x = 0.5 * (a[:, 0] + b[:, 0])
    end_zone = ((x < END_ZONE_LENGTH) | (x > LENGTH - END_ZONE_LENGTH)).astype(int)
    keys = end_zone * 10000 + height * 10 + orientation
    unique, index = np.unique(keys, return_inverse=True)
    return index, len(unique)


def springs_and_types(points, scene, types_of_elements):
    """Pore springs (i < j, 0-based), their bond types and the type of the incited springs.
    Bond type = 1 + class * nlevels + level; the incited springs have the type after the last
    class, the springs between two boundary elements the last type (boundary_type)."""
    pairs = lattices.pore_spring_pairs(points, scene.radius, 1.05)
    boundary = (types_of_elements[pairs] != INNER).all(axis=1)
    classes, nclasses = spring_classes(points, pairs[~boundary], scene.radius)
    levels = scene.levels()
    level = np.zeros(len(pairs), dtype=int)
    if scene.barrier != "0":
        midpoint = 0.5 * (points[pairs[:, 0], 0] + points[pairs[:, 1], 0])
        in_barrier = midpoint > 0.5 * LENGTH
        if scene.barrier == "random":
            rng = np.random.default_rng(scene.seed)
            level[in_barrier] = rng.integers(0, len(levels), in_barrier.sum())
        else:
            level[in_barrier] = 1
    incited_type = 1 + nclasses * len(levels)
    types = np.full(len(pairs), boundary_type(incited_type))
    types[~boundary] = 1 + classes * len(levels) + level[~boundary]
    types[incited_springs(points, pairs, scene)] = incited_type
    return pairs, types, incited_type


def boundary_type(incited_type):
    """The bond type of the springs between two boundary elements (walls, ends): they belong to
    the boundary, not to the fault, and never fail. Held, they carry no load in the stressed
    state; an absorbing end moves, and a class strength calibrated on loaded springs would
    break its unloaded ones at the first step."""
    return incited_type + 1


def incited_springs(points, pairs, scene):
    """Mask of the springs that incite the rupture: those from the bottom row to the row above
    whose midpoints lie in the nucleation patch, `nucleation` metres from the left end zone
    on. The paper incites one spring; a patch of a physical length incites the same length at
    every resolution (at r = 2.5 m the default 2.5 m holds one spring, at r = 0.625 m four).
    In the end zone itself the held end wall concentrates the stress, the springs are
    calibrated on the peak at the wall, and a rupture started there stops."""
    y = points[pairs, 1]
    row_above = scene.radius * math.sqrt(3)
    between_rows = np.isclose(y.min(axis=1), 0.0) & np.isclose(y.max(axis=1), row_above)
    x = points[pairs, 0].mean(axis=1)
    return between_rows & (x >= END_ZONE_LENGTH) & (x < END_ZONE_LENGTH + scene.nucleation)


# -- the input scripts -----------------------------------------------------------------------

def header(scene, springs):
    height = (scene.rows - 1) * scene.radius * math.sqrt(3)
    lines = [f"# Fault Model B ({cited(FAULT)}), generated by edemgen fault-b: {json.dumps(asdict(scene))}",
             f"# Vp = {springs.vp:.1f} m/s, K_N = {springs.KN / chain_formula_kn(scene):.4g} x pi/4 rho Vp^2 = "
             f"{springs.KN:.6g} N/m per m thickness (springs from the {scene.springs_from})",
             *w.preamble(2, "s s p", w.ghosts(f"{4.4 * scene.radius:g}"))]
    return lines, height


def contact(scene, springs):
    return w.ContactCoefficients(springs.kn_element, springs.ks_element, repr(scene.mu), 0, 0)


def pore(scene, springs, cohesion, mu, beta=None, slip_weakening=None):
    beta = repr(scene.beta) if beta is None else beta
    return w.PoreCoefficients(springs.kn_pore, springs.ks_pore, beta, cohesion, mu, 0, 0,
                              slip_weakening=slip_weakening)


# the strengths of a spring that no load of the model reaches: a stretch to a million times
# its length, a cohesion of 1e30 N per m
UNBREAKABLE = {"beta": "1e6", "cohesion": "1e30"}


def walls(ends="held"):
    """The strip between its walls (top and bottom rows, end elements), the ends held or, with
    ends="absorbing", free to move (absorbing_ends then loads them) but not to turn: their
    rotation stays held as in the stressed state, whose reaction torques no fix carries."""
    lines = [w.command("group", f"top type {TOP}"), w.command("group", f"bottom type {BOTTOM}"),
             w.command("group", f"ends type {END}"),
             w.command("group", "walls union top bottom ends"), w.command("group", "strip subtract all walls"),
             *w.integrate("strip", 2)]
    if ends == "held":
        return lines + [w.command("fix", "hold_ends ends move linear 0 0 0")]
    return lines + [w.command("fix", "move_ends ends nve")]


def absorbing_ends(springs):
    """The ends of a long fault rather than walls (the fault paper's strip is a piece of one):
    each end element carries the load the held end gave it in the stressed state and a viscous
    boundary ("Finite dynamic model for infinite media", Lysmer and Kuhlemeyer) matched to the
    lattice's impedance: rho c h per element, h = sqrt(3) d / 2 the rows' spacing and
    rho = m / (sqrt(3) d^2 / 2), which is m c / d, with the lattice's own long-wave P speed
    normal to the end and S speed along it. The S speed is that of turning elements; the end
    elements are kept from turning (walls), so S waves are matched less well than P waves. The
    end column stays joined to the walls by its unbreakable boundary springs, so no end element
    is broken off and pushed away by its load. Run after a run 0 (the end elements' forces are
    the stressed state's)."""
    vp, vs = (lattices.lattice_speed("hex", springs, polarisation) for polarisation in ("longitudinal", "transverse"))
    d = 2 * springs.radius
    return w.viscous_boundary("ends", springs.mass * vp / d, springs.mass * vs / d, "x")


def prestress_script(scene, springs, data_name):
    lines, height = header(scene, springs)
    dt = springs.dt
    stage = 0.05    # s per loading and damping stage: the strip is 17 m high, 2 wave transits are 12 ms
    v_wall = 0.5 * scene.compression * height / stage
    v_shear = scene.shear * height / stage
    damp = 2.0 * springs.mass * (2 * math.pi * springs.vs / (4 * height))    # about the first shear mode
    lines += [w.read_data(data_name, specials_per_atom=20), w.density(repr(scene.rho), 2),
              *w.pair_edem(contact(scene, springs)),
              w.neighbor(f"{0.4 * scene.radius:g}"),
              # the failure log of the rupture run is defined here: it goes with the restart file
              # (issuing bond_style again would start new springs)
              w.bond_style(w.failure_log(rupture_production(scene, springs).log_every, FAILURE_VALUES_IN_PLANE)),
              # stages 1-2 with a cohesion no load reaches (the rupture input sets the calibrated
              # ones); a spring stretched past beta while stressing breaks then (a few next to the
              # held ends at the finest resolution), not at the rupture's first step
              w.bond_coeff("*", pore(scene, springs, UNBREAKABLE["cohesion"], repr(scene.mu))),
              *walls(),
              w.command("fix", "damp strip viscous", damp),
              w.timestep(dt),
              w.command("thermo", 500),
              "# 1. compress: the walls approach each other, then the strip comes to rest",
              w.command("fix", "press_top top move linear 0", -v_wall, 0),
              w.command("fix", "press_bottom bottom move linear 0", v_wall, 0),
              w.run(round(stage / dt)),
              w.command("unfix", "press_top"), w.command("unfix", "press_bottom"),
              w.command("fix", "hold_top top move linear 0 0 0"),
              w.command("fix", "hold_bottom bottom move linear 0 0 0"),
              w.run(round(stage / dt)),
              "# 2. shear: the bottom row moves along x, then rest again",
              w.command("unfix", "hold_bottom"),
              w.command("fix", "shear_bottom bottom move linear", v_shear, "0 0"),
              w.run(round(stage / dt)),
              w.command("unfix", "shear_bottom"),
              w.command("fix", "hold_bottom bottom move linear 0 0 0"),
              w.run(round(2 * stage / dt)),
              w.local_compute("forces", "all", "bond/local", PRESTRESS_FORCES),
              w.local_compute("pair_ids", "all", "property/local", PRESTRESS_IDS),
              *w.local_dump("forces", "all", 1, "prestress-springs.dump",
                            [("c_pair_ids", PRESTRESS_IDS), ("c_forces", PRESTRESS_FORCES)]),
              w.run(0),
              w.command("undump", "forces"),
              w.command("write_restart", "prestressed.restart")]
    return "\n".join(lines) + "\n"


def fault_slip_weakening(scene):
    """bond_coeff's slip_weakening of the fault's springs: None for the paper's brittle ones."""
    return repr(scene.slip_weakening) if scene.slip_weakening > 0 else None


def rupture_production(scene, springs):
    """The rupture run (checkpoints.Production): the failure log it dumps is defined with the
    stressed state's bond_style."""
    return checkpoints.Production.of(round(scene.rupture_time / springs.dt), springs.dt, scene.restart_every)


def rupture_script(scene, springs, cohesion):
    """cohesion[c]: the calibrated cohesion of spring class c."""
    lines, _ = header(scene, springs)
    production = rupture_production(scene, springs)
    nsteps = production.steps
    levels = scene.levels()
    lines += [w.command("read_restart", "prestressed.restart"),
              w.command("reset_timestep", "0    # the rupture starts at time zero"),
              w.pair_coeff(contact(scene, springs)),
              w.neighbor(f"{0.4 * scene.radius:g}"),
              f"# cohesion of each spring class calibrated on the stressed state: its most loaded "
              f"spring at {scene.strength_ratio:g} of C + mu Fn; barrier levels (%) {list(levels)}"]
    for c, class_cohesion in enumerate(cohesion):
        for k, percent in enumerate(levels):
            up = 1.0 + percent / 100.0
            lines.append(w.bond_coeff(1 + c * len(levels) + k, pore(scene, springs, class_cohesion * up, scene.mu * up,
                                                                    slip_weakening=fault_slip_weakening(scene))))
    # 3. incite: the bottom-left patch loses its friction (the fault paper) and its cohesion, so that
    # it fails at the first step whatever its normal force
    incited_type = 1 + len(cohesion) * len(levels)
    lines += [w.bond_coeff(incited_type, pore(scene, springs, 0, 0)),
              w.bond_coeff(boundary_type(incited_type), pore(scene, springs, mu=repr(scene.mu), **UNBREAKABLE)),
              *walls(scene.ends),
              w.command("fix", "hold_top top move linear 0 0 0"),
              w.command("fix", "hold_bottom bottom move linear 0 0 0"),
              w.spring_counts(),
              *w.thermo(200, *THERMO),
              w.run(0, "post no    # defines the failure log again from the restart file"),
              *(absorbing_ends(springs) if scene.ends == "absorbing" else []),
              *production.lines(),
              # one log of every failure of the run, dumped at its end (and at its checkpoints)
              *w.failure_log_dump("cracks", production.log_every, FAILURE_VALUES_IN_PLANE),
              *w.viewer_dumps(max(1, nsteps // 24)),
              *spring_forces_dump(max(1, nsteps // 24)),
              *production.chunked([w.run(nsteps)])]
    return "\n".join(lines) + "\n"


def spring_forces_dump(every):
    """spring-forces.dump: each spring's ends and type (viewer_dumps' property/local) with its
    normal and shear force (the fault paper's force fields, Fig. 8 and 10)."""
    return [w.local_compute("spring_forces", "all", "bond/local", ("b2", "b3")),
            *w.local_dump("forces", "all", every, SPRING_FORCES_DUMP,
                          [("c_view_ends", PRESTRESS_IDS), ("c_spring_forces", ("Fn", "Fs"))])]


# -- generation: write, run the stressing stages, calibrate, write the rupture input -----------

def calibrate_cohesion(dump_path, scene, nclasses):
    """The cohesion of each spring class such that, in the stressed state, its most loaded
    spring has |Fs| / (C + mu Fn) = strength_ratio (0 where friction alone keeps the class
    below that). Springs of one class carry the same load away from the ends, so the whole
    strip starts equally close to failure; the end zones, where the held end walls concentrate
    the stress, are classes of their own."""
    springs = lammps_run.read_local_dump(dump_path)
    fn, fs, btype = springs["b2"], springs["b3"], springs["btype"].astype(int)    # b2 Fn, b3 |Fs|
    spring_class = (btype - 1) // len(scene.levels())
    cohesion = np.zeros(nclasses)
    for c in range(nclasses):
        chosen = spring_class == c
        cohesion[c] = max(0.0, float(np.max(fs[chosen] / scene.strength_ratio - scene.mu * fn[chosen])))
    return cohesion


def fault_springs(scene):
    """The springs of the strip: the chain formula's, scaled until the hexagonal lattice carries P
    waves at Vp (springs_from lattice) or not (chain)."""
    material = materials.Material(scene.E, scene.nu, scene.rho)
    chain = materials.springs_for(material, scene.radius, 2, scene.s_n, scene.s_s, 0.0, scene.safety)
    return lattices.at_p_speed("hex", chain) if scene.springs_from == "lattice" else chain


def chain_formula_kn(scene):
    """K_N of the chain formula, pi/4 rho Vp^2 (per m thickness)."""
    return materials.composite_stiffness(materials.Material(scene.E, scene.nu, scene.rho), scene.radius, 2)[0]


def generate(scene, outdir):
    """Write the scene into outdir (all or nothing); returns a summary dict."""
    scene.validate()
    springs = fault_springs(scene)
    points, types = elements(scene)
    pairs, bond_types, incited_type = springs_and_types(points, scene, types)
    nclasses = (incited_type - 1) // len(scene.levels())
    with staged_folder(outdir) as staging:
        r = scene.radius
        write_elements(staging / "fault-b.data", f"Fault Model B ({cited(FAULT)})", points, types, 2 * r, scene.rho, 4, 3 * r,
                       (-r, r), boundary_type(incited_type), (bond_types, pairs))
        (staging / "in.prestress").write_text(prestress_script(scene, springs, "fault-b.data"))
        lammps_run.run_in_library("in.prestress", staging, log="log.prestress")
        cohesion = calibrate_cohesion(staging / "prestress-springs.dump", scene, nclasses)
        if not cohesion.max() > 0:
            raise ParameterError("the stressed strip needs no cohesion to hold: lower --mu or "
                                 "raise --shear")
        (staging / "in.rupture").write_text(rupture_script(scene, springs, cohesion))
        summary = {"scene": asdict(scene), "elements": len(points),
                   "inner": int((types == INNER).sum()), "boundary": int((types != INNER).sum()),
                   "pore_springs": len(pairs), "vp": springs.vp, "dt": springs.dt,
                   "spring_classes": nclasses, "cohesion_range": [float(cohesion.min()), float(cohesion.max())],
                   "class_cohesion": [float(c) for c in cohesion]}
        (staging / "scene.json").write_text(json.dumps(summary, indent=2) + "\n")
        write_run_line(staging, "in.rupture", "the stressed state is in prestressed.restart")
    return summary


# -- the rupture run and its report ------------------------------------------------------------

def run_rupture(outdir, nprocs=2, threads=1):
    """Run in.rupture of a generated scene; returns (times, x, y, causes) of every failure."""
    outdir = pathlib.Path(outdir)
    summary = json.loads((outdir / "scene.json").read_text())
    lammps_run.run("in.rupture", outdir, nprocs, log="log.rupture", threads=threads)
    return failures(outdir, summary["dt"])


def failures(outdir, dt):
    """(times, x, y, causes) of every failure of the rupture run."""
    log = lammps_run.read_local_dump(pathlib.Path(outdir) / "failures.dump")
    return log["time"] * dt, log["x"], log["y"], log["cause"].astype(int)


def barrier_label(barrier):
    """How the rupture report names a case: "0 %", "10 %", ... or "random"."""
    return barrier + " %" if barrier != "random" else "random"


def front_speeds(times, x):
    """The front's speed (m/s) before the barrier region (x < 750 m) and in it, None where the
    front covers too little of it for a fit: {"before_barrier": ..., "in_barrier": ...}."""
    speeds = {}
    for part, x_range in (("before_barrier", (0.0, 0.5 * LENGTH)), ("in_barrier", (0.5 * LENGTH, LENGTH))):
        try:
            speeds[part], _ = rupture.rupture_velocity(times, x, x_range=x_range)
        except ParameterError:
            speeds[part] = None
    return speeds


def report_rupture(cases, vp, outdir):
    """The rupture velocity of each case {label: (times, x)}, before the barrier region
    (x < 750 m) and in it, and how far the front got: rupture.json, rupture-front.png and the
    text."""
    results, lines = {}, []
    for label, (times, x) in cases.items():
        entry = {"failures": len(times), "reach_m": float(max(x, default=0.0))}
        for part, velocity in front_speeds(times, x).items():
            entry[part] = None if velocity is None else {"velocity_m_s": velocity, "velocity_over_vp": velocity / vp}
        results[label] = entry
        speeds = ", ".join(f"{part.replace('_', ' ')} {v['velocity_m_s']:.0f} m/s = "
                           f"{v['velocity_over_vp']:.2f} Vp" if v else f"{part.replace('_', ' ')}: stopped"
                           for part, v in ((p, entry[p]) for p in ("before_barrier", "in_barrier")))
        lines.append(f"{label}: {len(times)} failures, front reaches x = {entry['reach_m']:.0f} m; {speeds}")
    (outdir / "rupture.json").write_text(json.dumps({"vp": vp, "cases": results}, indent=2) + "\n")
    rupture.plot_front(outdir / "rupture-front.png", cases, vp, "Fault Model B: crack location")
    return "\n".join(lines + [f"wrote {outdir / 'rupture.json'} and {outdir / 'rupture-front.png'}"])


class FaultBScene(Scene):
    name = "fault-b"
    help = f"Model B of {cited(FAULT)}: stressed strip, rupture incited at the bottom left"
    parameters = FaultB
    input_name = "in.rupture"
    run_help = "also run the rupture and report its velocity"
    length = LENGTH    # m: the strip

    generate = staticmethod(generate)

    def describe(self, params, summary, outdir):
        return (f"wrote {outdir}: {summary['elements']} elements ({summary['inner']} inner, "
                f"{summary['boundary']} boundary), {summary['pore_springs']} pore springs, "
                f"Vp = {summary['vp']:.0f} m/s; stressed state in prestressed.restart")

    def run(self, outdir, nprocs, threads=1):
        run_rupture(outdir, nprocs, threads)

    def failures(self, outdir, summary):
        """(times, x) of every failure of the rupture run."""
        times, x, _, _ = failures(outdir, summary["dt"])
        return times, x

    def report(self, outdir, params, summary):
        times, x = self.failures(outdir, summary)
        return report_rupture({params.barrier: (times, x)}, summary["vp"], pathlib.Path(outdir))

    def network(self, params):
        points, types = elements(params)
        pairs, _, _ = springs_and_types(points, params, types)
        springs = fault_springs(params)
        return SpringNetwork(points, pairs, springs.kn_pore, springs.ks_pore, springs, np.full(len(points), springs.mass),
                             types == END, 2)
