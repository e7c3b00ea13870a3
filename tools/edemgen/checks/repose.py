"""The angle of repose of loose elements: does debris heap up like broken concrete?

Once its pore springs have failed, an element is a loose disk (2D) or sphere (3D) of the
structure's material, and a collapsed structure's rubble is a heap of them. Round elements
roll where angular lumps of concrete interlock, so a heap of them spreads; the element
springs' rolling resistance (pair_style edem's rolling keyword, materials.Debris) stands for
the interlocking. Broken concrete rubble rests at about 30-40 degrees.

The test is the lifting-cylinder (here: lifting-gate) measurement of the angle of repose: a
column of elements (diameters uniform in 0.8 d to d, so that they do not stack as a crystal)
settles under gravity between two walls (four in 3D) on a rough floor (a fixed layer of
elements of diameter d); the walls are then lifted slowly (granular region walls moving up
at lift_speed), the elements flow out under them and build a heap, which comes to rest. The
angle is that of a straight line fitted to the heap's surface (the top of each vertical
strip one d wide, over the strips between 15 % and 85 % of the heap's height) against the
distance from the column's axis; in 3D the strips are rings about the axis. One heap of a
few hundred elements gives the angle to a few degrees: mean_angle takes several packings.
"""
import math
import pathlib
from dataclasses import dataclass, replace

import numpy as np

from .. import lammps_input as w
from .. import lammps_run, materials
from ..lammps_data import write_data
from ..materials import G
from .wave import CONCRETE

GRAIN, FLOOR = 1, 2


@dataclass(frozen=True)
class Heap:
    dim: int = 2
    d: float = 0.4                  # m: element diameter (the frames' default)
    debris: materials.Debris = materials.Debris()
    width: int = 20                 # column width in elements (both horizontal axes in 3D)
    height: int = 24                # column height in elements
    stiffness_factor: float = 1.0   # all spring constants scaled (a softer, faster check)
    damping: float = 0.05           # damping ratio of the element springs (the frames')
    settle_time: float = 1.5        # s between the walls
    lift_speed: float = 0.5         # m/s: the gate's, slow against sqrt(g d) = 2 m/s
    rest_time: float = 2.0          # s after the gate is gone
    seed: int = 1

    def material(self):
        """The frames' concrete, its stiffness scaled."""
        return replace(CONCRETE, E=CONCRETE.E * self.stiffness_factor)


def column(heap):
    """(atoms for write_data, box): the loose grains above a floor of fixed elements d apart,
    the column's axis at x = 0 (and y = 0 in 3D)."""
    rng = np.random.default_rng(heap.seed)
    d, n, rho = heap.d, heap.width, CONCRETE.rho
    half_floor = 3 * heap.height + n     # the floor reaches past where the heap can run out
    atoms = []
    for i in range(-half_floor, half_floor + 1):
        for j in (range(-half_floor, half_floor + 1) if heap.dim == 3 else [None]):
            atoms.append((FLOOR, d, rho, i * d, 0.0 if j is None else j * d, 0.0))
    # loose: 1.25 d apart along a row, each row shifted by half of that and every grain jittered
    # by up to 0.12 d, so that the grains fall into a random packing, not into stacks
    pitch = 1.25 * d
    span = np.arange(int(n / 1.25)) * pitch
    span -= 0.5 * span[-1]
    for k in range(int(1.25 * heap.height)):
        shift = 0.25 * pitch * (1 if k % 2 else -1)
        for x in span + shift:
            for y in (span + shift if heap.dim == 3 else [0.0]):
                jitter = rng.uniform(-0.12, 0.12, 2) * d
                atoms.append((GRAIN, d * rng.uniform(0.8, 1.0), rho, x + jitter[0],
                              y + (jitter[1] if heap.dim == 3 else 0.0), (k + 1.05) * d))
    if heap.dim == 2:    # the plane is x-z's counterpart x-y in LAMMPS's 2D
        atoms = [(t, dia, rho, x, z, 0.0) for t, dia, rho, x, y, z in atoms]
    reach = (half_floor + 2) * d
    top = (1.25 * heap.height + 3) * d
    box = ((-reach, reach), (-reach, reach) if heap.dim == 3 else (-d, top), (-d, top) if heap.dim == 3 else (-0.5, 0.5))
    return atoms, box


def contact(heap):
    springs = materials.springs_for(heap.material(), 0.5 * heap.d, heap.dim, damping=heap.damping, safety=0.2)
    return springs, w.debris_contact(springs, heap.debris)


def gate_regions(heap, half, top):
    """The gate's walls: blocks just outside the column (two in 2D, four in 3D) from the
    floor's top to `top`, each as (name, region arguments), lifted by the variable v_lift."""
    d = heap.d
    outer = half + 2 * d
    if heap.dim == 2:
        vertical, blocks = (0.5 * d, top), [(-outer, -half), (half, outer)]
        return [(f"gate{k}", f"block {lo:.6g} {hi:.6g} {vertical[0]:.6g} {vertical[1]:.6g} -0.5 0.5 "
                 "move NULL v_lift NULL side out units box") for k, (lo, hi) in enumerate(blocks)]
    extents = [((-outer, -half), (-outer, outer)), ((half, outer), (-outer, outer)),
               ((-outer, outer), (-outer, -half)), ((-outer, outer), (half, outer))]
    return [(f"gate{k}", f"block {x[0]:.6g} {x[1]:.6g} {y[0]:.6g} {y[1]:.6g} {0.5 * d:.6g} {top:.6g} "
             "move NULL NULL v_lift side out units box") for k, (x, y) in enumerate(extents)]


def heap_script(heap):
    """Settling between fixed walls, then the walls (as a gate of granular region walls) lifted
    at heap.lift_speed past the column's top, then rest."""
    springs, coefficients = contact(heap)
    d = heap.d
    half = 0.5 * (heap.width + 1) * d     # clear of the outermost grains (jittered, shifted rows)
    top = (1.25 * heap.height + 2) * d
    planes = ["xplane"] + (["yplane"] if heap.dim == 3 else [])
    walls = [w.ground_wall(f"wall_{p}", "grains", coefficients, p, f"{-half:.6g}", f"{half:.6g}") for p in planes]
    gates = gate_regions(heap, half, top)
    lift = 1.25 * heap.height * d
    settle, lifting, rest = (round(t / springs.dt) for t in (heap.settle_time, lift / heap.lift_speed, heap.rest_time))
    lines = [w.command("units", "si"), w.command("dimension", heap.dim),
             w.command("boundary", "f f f" if heap.dim == 3 else "f f p"), w.command("atom_style", "sphere"),
             w.command("atom_modify", "map array"), w.command("comm_modify", "vel yes"),
             w.command("read_data", "heap.data"), w.density(repr(CONCRETE.rho), heap.dim),
             *w.pair_edem(coefficients), w.neighbor(f"{0.2 * d:.6g}"),
             w.command("group", f"grains type {GRAIN}"), *w.integrate("grains", heap.dim),
             w.gravity("grains", heap.dim), *walls, w.timestep(springs.dt),
             w.command("thermo", max(1, lifting // 10)), w.run(settle),
             *[w.command("unfix", f"wall_{p}") for p in planes],
             # ramp(): the gate rises at a constant speed over the lifting run
             w.command("variable", f"lift equal ramp(0,{lift + d:.6g})"),
             *[w.command("region", name, args) for name, args in gates],
             *[w.command("fix", name, "grains wall/gran/region", *w.granular_model(coefficients), "region", name)
               for name, _ in gates],
             w.run(lifting), *[w.command("unfix", name) for name, _ in gates], w.run(rest),
             w.command("write_dump", "grains custom heap.dump id x y z radius vx vy vz modify sort id")]
    return "\n".join(lines) + "\n"


def run(heap, folder, nprocs=1):
    """Slumps the column in folder; returns (positions (N, 3), radii, the grains' mean kinetic
    energy over their weight times d: near 0 when the heap has come to rest)."""
    folder = pathlib.Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    atoms, box = column(heap)
    write_data(folder / "heap.data", "a column of loose elements", box, "sphere", 2, atoms)
    (folder / "in.heap").write_text(heap_script(heap))
    lammps_run.run("in.heap", folder, nprocs)
    _, columns = lammps_run.read_dump_by_step(folder / "heap.dump")[-1]
    points = np.c_[columns["x"], columns["y"], columns["z"]]
    speed2 = columns["vx"] ** 2 + columns["vy"] ** 2 + columns["vz"] ** 2
    return points, columns["radius"], float(np.mean(0.5 * speed2) / (G * heap.d))


def surface_angle(points, radii, dim, d):
    """The heap's angle (degrees) and the surface points (distance from the axis, height of
    the top above the floor) it was fitted to: see the module's doc. Strips beyond the first
    empty one (grains that rolled away on their own) are not part of the heap."""
    height = points[:, 2] if dim == 3 else points[:, 1]
    distance = np.hypot(points[:, 0], points[:, 1]) if dim == 3 else np.abs(points[:, 0])
    top = height + radii - 0.5 * d           # above the floor elements' tops
    strips = np.floor(distance / d).astype(int)
    occupied = np.zeros(strips.max() + 2, dtype=bool)
    occupied[strips] = True
    extent = np.argmin(occupied)             # the first empty strip
    profile = np.array([(d * (s + 0.5), top[strips == s].max()) for s in range(extent)])
    peak = profile[:, 1].max()
    flank = (profile[:, 1] > 0.15 * peak) & (profile[:, 1] < 0.85 * peak)
    if flank.sum() < 3:
        return 0.0, profile
    slope = np.polyfit(profile[flank, 0], profile[flank, 1], 1)[0]
    return math.degrees(math.atan(-slope)), profile[flank]


def angle_of_repose(heap, folder, nprocs=1):
    """(angle in degrees, heap height over d, rest measure of run())."""
    points, radii, rest = run(heap, folder, nprocs)
    angle, _ = surface_angle(points, radii, heap.dim, heap.d)
    top = (points[:, 2 if heap.dim == 3 else 1] + radii).max()
    return angle, top / heap.d, rest


def mean_angle(heap, folder, seeds=(1, 2, 3), nprocs=1):
    """(mean angle, the angles, the largest rest measure) of heaps from packings of the given
    seeds, in folder/seed-N."""
    heaps = [angle_of_repose(replace(heap, seed=seed), pathlib.Path(folder) / f"seed-{seed}", nprocs)
             for seed in seeds]
    angles = [angle for angle, _, _ in heaps]
    return float(np.mean(angles)), angles, max(rest for _, _, rest in heaps)
