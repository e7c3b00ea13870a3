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
            c / Vp = sqrt(1 + K_S / K_N) (1.173): computed from the neighbours (lattice_factor).
"""
import math
import pathlib

import numpy as np

from .. import lammps_input as w
from .. import lammps_run, materials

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


def neighbour_directions(kind):
    if kind == "chain":
        return np.array([[1.0, 0, 0], [-1.0, 0, 0]])
    if kind in ("square", "sc"):
        dim = 2 if kind == "square" else 3
        return np.vstack([np.eye(3)[:dim], -np.eye(3)[:dim]])
    if kind == "hex":
        angles = np.radians(np.arange(0, 360, 60))
        return np.c_[np.cos(angles), np.sin(angles), np.zeros(6)]
    vectors = [v for v in np.array(np.meshgrid([-1, 0, 1], [-1, 0, 1], [-1, 0, 1])).reshape(3, -1).T
               if np.abs(v).sum() == 2]
    return np.array(vectors) / math.sqrt(2.0)


def lattice_factor(kind, KN, KS):
    """Long-wave longitudinal speed along x over d sqrt(K_N / m) (see the module's doc)."""
    cos = neighbour_directions(kind)[:, 0]
    sum_terms = 0.5 * np.sum(KN * cos ** 4 + KS * cos ** 2 * (1.0 - cos ** 2))
    return math.sqrt(sum_terms / KN)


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


def wave_input(kind, springs, cells, probes, v0, steps):
    """A LAMMPS input: `cells` lattice cells along x, pushed at v0 from the left."""
    dim = LATTICES[kind][0]
    d = 2 * springs.radius
    x1, x2 = probes
    if kind == "chain":    # one line of spheres along x
        box, body, boundary = f"-1 {cells + 1} -1 1 -1 1", f"-0.25 {cells - 0.5} -0.25 0.25 -0.25 0.25", "s f f"
    else:                  # periodic cross-section, wide enough that no spring reaches half of it
        across = {"square": "0 4 -0.5 0.5", "hex": "0 4 -0.5 0.5", "sc": "0 3 0 3", "fcc": "0 2 0 2"}[kind]
        box, body, boundary = f"-1 {cells + 1} {across}", f"-0.25 {cells - 0.5} INF INF INF INF", "s p p"
    return "\n".join(
        lattice_preamble(2 if dim == 2 else 3, boundary, d) + lattice_block(kind, d, box, body, CONCRETE.rho)
        + spring_lines(springs)
        + ["region pusher block INF 0.25 INF INF INF INF units lattice",
           f"region probe1 block {x1 - 0.25} {x1 + 0.25} INF INF INF INF units lattice",
           f"region probe2 block {x2 - 0.25} {x2 + 0.25} INF INF INF INF units lattice",
           "group pusher region pusher", "group probe1 region probe1", "group probe2 region probe2",
           "group rest subtract all pusher", f"fix push pusher move linear {v0!r} 0 0 units box",
           *w.integrate("rest", dim),
           "compute v1 probe1 reduce ave vx", "compute v2 probe2 reduce ave vx",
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


def wave_speed_with(kind, springs, folder, cells=120, nprocs=1):
    """The impulse test with the given springs (see wave_speed)."""
    d = 2 * springs.radius
    cell = d * (math.sqrt(2.0) if kind == "fcc" else 1.0)
    probes = (cells // 4, 3 * cells // 4)
    distance = (probes[1] - probes[0]) * cell
    chain_speed = d * math.sqrt(springs.KN / springs.mass)
    steps = int(1.3 * (probes[1] + 2) * cell / chain_speed / springs.dt)
    v0 = 1.0e-3
    folder = pathlib.Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "in.wave").write_text(wave_input(kind, springs, cells, probes, v0, steps))
    out = lammps_run.run("in.wave", folder, nprocs, log="log.wave")
    loop = lammps_run.loop_times(out)[-1]
    thermo = lammps_run.thermo_table(out, WAVE_THERMO)
    times = thermo["step"] * springs.dt
    t1, t2 = (crossing_time(times, thermo[probe], 0.5 * v0) for probe in WAVE_THERMO[1:])
    return {"measured": distance / (t2 - t1), "expected": chain_speed * lattice_factor(kind, springs.KN, springs.KS),
            "times": times, "probes": np.c_[thermo["c_v1"], thermo["c_v2"]] / v0, "loop_s": loop, "dt": springs.dt}
