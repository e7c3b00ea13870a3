"""The impulse test (the "impulsive numerical experiment" of "Simulation of concrete frame
collapse due to dynamic loading"), shared by the verification report and the calibration, and
the lattice inputs both build on.

The first layer of a long bonded chain or lattice is pushed at a small constant speed v0; the
compression front reaches two probe layers, and the time at which each layer's mean velocity
passes v0 / 2 (the middle of the front, which travels at the long-wave speed even though the
discrete lattice spreads it) gives the front's speed between them. Lateral boundaries are
periodic, so that the wave is plane. Expected:
  chain:    c = d sqrt(K_N / m) = Vp, the chain argument the materials module is built on
            (in compression the element and the pore spring act together, K_N = k_e + k_p);
  lattices: the long-wave longitudinal speed of the lattice's springs, from
            m c^2 = 1/2 sum over neighbours (K_N cos^4 t + K_S cos^2 t sin^2 t) d^2, t the angle
            between a neighbour and the propagation direction. Along a cubic or square axis
            only the two neighbours on the axis count and c = Vp; in the hexagonal lattice
            c / Vp = sqrt((9 + 3 K_S / K_N) / 8) (1.125 at nu = 0.2); in fcc along a cube edge
            c / Vp = sqrt(1 + K_S / K_N) (1.173): computed from the neighbours (lattices.lattice_factor).
"""
import math
import pathlib

import numpy as np

from .. import lammps_input as w
from .. import lammps_run, lattices, materials

CONCRETE = materials.Material(30e9, 0.2, 2400.0)
WAVE_THERMO = ("step", "c_v1", "c_v2")    # the probes' mean velocities

# neighbour unit vectors of the lattices, and the LAMMPS lattice command giving nearest
# distance d (sc, sq: a = d; hex: a = d; fcc: a = d sqrt 2)
LATTICES = {
    "chain": (3, "sc"),
    "square": (2, "sq"),
    "hex": (2, "hex"),
    "sc": (3, "sc"),
    "fcc": (3, "fcc"),
}


def lattice_block(kind, d, box, body, rho):
    """Elements of diameter d on the lattice filling the region `body` of the box `box` (both
    "xlo xhi ylo yhi zlo zhi" in lattice units; nearest distance d)."""
    dim, lattice = LATTICES[kind]
    scale = d * math.sqrt(2.0) if kind == "fcc" else d
    return w.lattice_block(lattice, repr(scale), box, body, repr(d), repr(rho), dim)


def spring_lines(springs, beta=1.1, cohesion=1e30, mu=0.5, pair="edem", bond_options="break no",
                 pore_dashpots=(0.0, 0.0), element_dashpots=(0.0, 0.0), crush=None):
    """Element springs (pair edem, or pair zero for "none"), pore springs on every nearest pair
    (crush: their compressive strength, none if None); every number as it is (repr)."""
    d = 2 * springs.radius
    contact = w.ContactCoefficients(*map(repr, (springs.kn_element, springs.ks_element, mu, *element_dashpots)))
    pore = w.PoreCoefficients(*map(repr, (springs.kn_pore, springs.ks_pore, beta, cohesion, mu, *pore_dashpots)),
                              crush=None if crush is None else repr(crush))
    pair_lines = w.pair_zero(repr(1.2 * d)) if pair == "none" else w.pair_edem(contact)
    return pair_lines + [w.neighbor(repr(0.2 * d)), w.bond_style(bond_options), w.bond_coeff(1, pore),
                         w.create_pore_springs("all", "all", 1, 1.05)]


def lattice_preamble(dim, boundary, d):
    """The preamble of the lattice inputs: ghosts out to 3 d."""
    return w.preamble(dim, boundary, w.ghosts(repr(3 * d)))


def wave_input(kind, springs, cells, probes, v0, steps, polarisation="longitudinal", pair="edem"):
    """A LAMMPS input: `cells` lattice cells along x, whose first layer moves at v0 along x
    (longitudinal) or along y (transverse); the probes' mean velocity along the push. pair:
    edem (element springs too) or none (pore springs only: linear in tension and compression)."""
    dim = LATTICES[kind][0]
    d = 2 * springs.radius
    x1, x2 = probes
    axis, push = ("x", f"{v0!r} 0 0") if polarisation == "longitudinal" else ("y", f"0 {v0!r} 0")
    if kind == "chain":    # one line of spheres along x
        box, body, boundary = f"-1 {cells + 1} -1 1 -1 1", f"-0.25 {cells - 0.5} -0.25 0.25 -0.25 0.25", "s f f"
    else:                  # periodic cross-section, wide enough that no spring reaches half of it
        across = {"square": "0 4 -0.5 0.5", "hex": "0 4 -0.5 0.5", "sc": "0 3 0 3", "fcc": "0 2 0 2"}[kind]
        box, body, boundary = f"-1 {cells + 1} {across}", f"-0.25 {cells - 0.5} INF INF INF INF", "s p p"
    return "\n".join(
        lattice_preamble(2 if dim == 2 else 3, boundary, d) + lattice_block(kind, d, box, body, CONCRETE.rho)
        + spring_lines(springs, pair=pair)
        + ["region pusher block INF 0.25 INF INF INF INF units lattice",
           f"region probe1 block {x1 - 0.25} {x1 + 0.25} INF INF INF INF units lattice",
           f"region probe2 block {x2 - 0.25} {x2 + 0.25} INF INF INF INF units lattice",
           "group pusher region pusher", "group probe1 region probe1", "group probe2 region probe2",
           "group rest subtract all pusher", f"fix push pusher move linear {push} units box",
           *w.integrate("rest", dim),
           f"compute v1 probe1 reduce ave v{axis}", f"compute v2 probe2 reduce ave v{axis}",
           *w.thermo(2, *WAVE_THERMO, modify="format float %.10g"),
           w.timestep(repr(springs.dt)), w.run(steps)]) + "\n"


def crossing_time(times, values, level):
    """Linear interpolation of the first time values reach level."""
    above = np.flatnonzero(values >= level)
    if not len(above) or above[0] == 0:
        raise ValueError("the front never reached the probe")
    k = above[0]
    return times[k - 1] + (level - values[k - 1]) / (values[k] - values[k - 1]) * (times[k] - times[k - 1])


def wave_speed(kind, folder, cells=120, radius=0.5, nprocs=1, safety=0.1):
    """{measured front speed, expected (long-wave) speed, Vp, the probes' mean velocity against
    time, loop time} of a lattice of concrete elements."""
    springs = materials.springs_for(CONCRETE, radius, LATTICES[kind][0], safety=safety)
    return {**wave_speed_with(kind, springs, folder, cells, nprocs), "vp": springs.vp}


def wave_speed_with(kind, springs, folder, cells=120, nprocs=1, polarisation="longitudinal", pair="edem"):
    """The impulse test with the given springs (see wave_speed), of a longitudinal or (pushing
    the first layer along y) a transverse wave. Expected: the long-wave speed of the springs
    that act, K_N and K_S (the element springs touch, so that a compression front sees both),
    or with pair none the pore springs alone. The elements of the test only touch: a transverse
    wave stretches half the springs, where the element springs do not act, and no contact has a
    normal force for friction, so that the lattice of K_N and K_S predicts it only when
    compressed; with pore springs alone it is linear."""
    d = 2 * springs.radius
    cell = d * (math.sqrt(2.0) if kind == "fcc" else 1.0)
    probes = (cells // 4, 3 * cells // 4)
    distance = (probes[1] - probes[0]) * cell
    normal, shear = (springs.KN, springs.KS) if pair == "edem" else (springs.kn_pore, springs.ks_pore)
    chain_speed = d * math.sqrt(normal / springs.mass)
    expected = chain_speed * lattices.lattice_factor(kind, normal, shear, polarisation)
    # long enough for the slower of the chain's and the lattice's front to pass the far probe
    steps = int(1.3 * (probes[1] + 2) * cell / min(chain_speed, expected) / springs.dt)
    v0 = 1.0e-3
    folder = pathlib.Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "in.wave").write_text(wave_input(kind, springs, cells, probes, v0, steps, polarisation, pair))
    out = lammps_run.run("in.wave", folder, nprocs, log="log.wave")
    loop = lammps_run.loop_times(out)[-1]
    thermo = lammps_run.thermo_table(out, WAVE_THERMO)
    times = thermo["step"] * springs.dt
    t1, t2 = (crossing_time(times, thermo[probe], 0.5 * v0) for probe in WAVE_THERMO[1:])
    return {"measured": distance / (t2 - t1), "expected": expected,
            "times": times, "probes": np.c_[thermo["c_v1"], thermo["c_v2"]] / v0, "loop_s": loop, "dt": springs.dt}


# the reflection test: a chain of CHAIN_ELEMENTS, a pulse PULSE spacings long
CHAIN_ELEMENTS, PULSE = 300, 20
CHAIN_ENERGY = ("step", "time", "ke", "ebond")


def chain_input(springs, end):
    """A row of disks joined by pore springs only (linear in tension and compression), the first
    pushed through one half sine of velocity; `end` = held or absorbing."""
    d = 2 * springs.radius
    c = d * math.sqrt(springs.kn_pore / springs.mass)
    pulse_time = PULSE * d / c
    box, body = f"-1 {CHAIN_ELEMENTS + 1} -2 2 -0.5 0.5", f"-0.25 {CHAIN_ELEMENTS - 0.5} -0.25 0.25 INF INF"
    impedance = (math.sqrt(springs.kn_pore * springs.mass), math.sqrt(springs.ks_pore * springs.mass))
    end_lines = (["fix hold last move linear 0 0 0"] if end == "held" else
                 ["fix move_last last nve", "run 0 post no",
                  *w.viscous_boundary("last", *impedance, "x")])
    lines = [*lattice_preamble(2, "s f p", d), *lattice_block("square", d, box, body, CONCRETE.rho),
             *spring_lines(springs, pair="none"),
             "region first block INF 0.25 INF INF INF INF units lattice",
             f"region last block {CHAIN_ELEMENTS - 1.25} INF INF INF INF INF units lattice",
             "group first region first", "group last region last", "group rest subtract all first last",
             f"variable push equal 1.0e-3*sin(PI*time/{pulse_time!r})*(time<{pulse_time!r})",
             "fix push first move variable NULL NULL NULL v_push NULL NULL",
             *w.integrate("rest", 2), w.timestep(repr(springs.dt)),
             *w.thermo(max(1, round(0.5 * d / c / springs.dt)), *CHAIN_ENERGY, modify="format float %.10g"),
             *end_lines,
             w.run(round((pulse_time + 1.4 * CHAIN_ELEMENTS * d / c) / springs.dt))]
    return "\n".join(lines) + "\n", pulse_time, d / c


def reflected_energy(springs, end, folder):
    """The reflection test of an end of a chain (held or absorbing, w.viscous_boundary): energy
    in the chain when the reflected pulse is back in its middle over the energy when the
    incident pulse was there."""
    folder = pathlib.Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    text, pulse_time, crossing = chain_input(springs, end)
    (folder / "in.chain").write_text(text)
    thermo = lammps_run.thermo_table(lammps_run.run("in.chain", folder), CHAIN_ENERGY)
    energy = thermo["ke"] + thermo["ebond"]
    incident = np.interp(pulse_time + 0.4 * CHAIN_ELEMENTS * crossing, thermo["time"], energy)
    reflected = np.interp(pulse_time + 1.4 * CHAIN_ELEMENTS * crossing, thermo["time"], energy)
    return reflected / incident
