"""Case 1 of "Simulation of concrete frame collapse due to dynamic loading" (the frame paper):
a concrete specimen bent at a constant rate of deformation, plain and reinforced.

The specimen is the standard flexure prism, 400 mm long and 100 mm deep, on supports 300 mm
apart and loaded at the third points (four-point bending: a constant moment between the
loads, shear in the outer thirds), in 2D per unit thickness. Disks of 10 mm (the aggregate)
on a hexagonal lattice, joined by pore springs of concrete strength; supports and loading
heads are fixed disks below and above the beam, touching it through the element springs
only, the heads pushed down at a constant rate. The reinforced specimen has a bar one row
above the bottom face: the springs along that row are steel, stiffer (E_s / E_c), far stronger
and ductile (they fail only at `steel_strain`). The frame paper (Fig. 2): the plain specimen
fails by tensile cracks, the reinforced one by shear.
"""
import json
import math
import pathlib
from dataclasses import asdict, dataclass, replace

import numpy as np

from .. import lammps_input as w
from .. import checkpoints, lammps_run, lattices, materials
from ..analysis import members, pictures
from ..edem_outputs import cause_code, spring_count
from ..errors import ParameterError
from ..lammps_data import write_elements
from ..output import staged_folder, write_run_line
from ..papers import FRAME, cited
from ..scene import Scene, SpringNetwork, parameter, restart_every_option

FREE, SUPPORT, HEAD = 1, 2, 3        # atom types
MEMBER_NAMES = ("concrete", "reinforcement")
THERMO = ("step", "time", "v_deflection", "c_load", spring_count("intact"), spring_count("tension"),
          spring_count("shear"), "cpuremain")


@dataclass
class Beam:
    reinforced: bool = parameter(False, "", "a steel bar one row above the bottom face")
    length: float = 0.40
    depth: float = 0.10
    span: float = 0.30
    element: float = parameter(0.01, "m", "element diameter")
    E: float = 30e9
    nu: float = 0.2
    rho: float = 2400.0
    tension: float = 3.0e6           # Pa, plain concrete
    shear: float = 6.0e6             # Pa
    mu: float = 0.5
    steel_modulus: float = 200e9
    steel_strength: float = 400e6    # Pa on the bar's springs, in tension and shear
    steel_strain: float = 0.02       # strain at which a bar spring fails (ductile)
    damping: float = 0.2
    safety: float = 0.2
    rate: float = parameter(0.02, "m/s", "speed of the loading heads")
    deflection: float = parameter(0.4e-3, "m", "how far the heads travel")
    restart_every: float = restart_every_option()

    def validate(self):
        materials.Material(self.E, self.nu, self.rho)
        checkpoints.check_every(self.restart_every)
        for name in ("length", "depth", "span", "element", "rate", "deflection", "tension", "shear"):
            if not getattr(self, name) > 0:
                raise ParameterError(f"{name} = {getattr(self, name)} must be > 0")
        if self.span >= self.length:
            raise ParameterError(f"span {self.span} m must be shorter than the specimen ({self.length} m)")
        if self.depth < 4 * self.element:
            raise ParameterError(f"element {self.element} m: the depth {self.depth} m needs at least 4 of them")


class BeamGeometry:
    def __init__(self, beam):
        d = beam.element
        rows = int(round(beam.depth / (d * math.sqrt(3) / 2))) + 1
        per_row = int(round(beam.length / d))
        body = lattices.lattice_points("hex", (per_row, rows), d)
        x0 = 0.5 * (beam.length - beam.span)
        supports = [(x, -d, 0.0) for x in (x0, x0 + beam.span)]
        top = body[:, 1].max() + d
        heads = [(x, top, 0.0) for x in (x0 + beam.span / 3, x0 + 2 * beam.span / 3)]
        self.points = np.vstack([body, supports, heads])
        self.types = np.r_[np.full(len(body), FREE), [SUPPORT] * 2, [HEAD] * 2]
        self.row = np.r_[np.rint(body[:, 1] / (d * math.sqrt(3) / 2)).astype(int), [-1] * 4]
        self.d = d

    def springs(self, beam):
        """(pairs, member): nearest neighbours of the body; along row 1 in the reinforced beam
        the bar."""
        body = np.flatnonzero(self.types == FREE)
        pairs = body[lattices.pore_spring_pairs(self.points[body], 0.5 * self.d, 1.05)]
        along_bar = (self.row[pairs[:, 0]] == 1) & (self.row[pairs[:, 1]] == 1)
        member = np.where(along_bar & beam.reinforced, 1, 0)
        return pairs, member


def beam_springs(beam):
    return materials.springs_for(materials.Material(beam.E, beam.nu, beam.rho), 0.5 * beam.element, 2,
                                 1.0, 1.0, beam.damping, beam.safety)


def coefficient_rows(beam, springs):
    """PoreCoefficients of concrete and of the bar, strengths on a section of one element."""
    d = beam.element
    concrete = w.pore_coefficients(springs, 1.0 + beam.tension * d / (springs.kn_pore * d), beam.shear * d,
                                   repr(beam.mu))
    ratio = beam.steel_modulus / beam.E
    steel = replace(concrete, kn=ratio * springs.kn_pore, ks=ratio * springs.ks_pore, beta=1.0 + beam.steel_strain,
                    cohesion=beam.steel_strength * d)
    return concrete, steel


def beam_script(beam, springs, production, longest_spring):
    """The specimen's input; longest_spring: the longest of the data's springs."""
    d, nsteps, log_every = beam.element, production.steps, production.log_every
    pores, skin = coefficient_rows(beam, springs), 0.2 * d
    lines = [f"# {'reinforced' if beam.reinforced else 'plain'} concrete specimen in four-point bending "
             f"(Case 1 of {cited(FRAME)}), generated by edemgen beam: {json.dumps(asdict(beam))}",
             *w.preamble(2, "s s p", w.spring_ghosts(longest_spring, pores, two_stage=False, skin=skin)),
             w.read_data("beam.data", specials_per_atom=30),
             w.density(repr(beam.rho), 2),
             *w.pair_edem(w.contact_coefficients(springs, repr(beam.mu))), w.neighbor(f"{skin:.6g}"),
             w.bond_style(w.failure_log(log_every))]
    lines += [w.bond_coeff(t, pore, name) for t, (pore, name) in enumerate(zip(pores, MEMBER_NAMES), 1)]
    lines += [w.command("group", f"body type {FREE}"), w.command("group", f"heads type {HEAD}"),
              *w.integrate("body", 2),
              # the heads move down at the constant rate; supports stay put (no fix: never integrated)
              w.command("fix", "press heads move linear 0", repr(-beam.rate), 0),
              w.spring_counts(),
              w.command("compute", "load heads reduce sum fy"),
              w.command("variable", "deflection equal step*dt*" + repr(beam.rate)),
              *w.thermo(max(1, nsteps // 200), *THERMO), w.timestep(springs.dt),
              *production.lines(),
              *w.failure_log_dump("failures", log_every),
              *w.viewer_dumps(max(1, nsteps // 24)),
              *w.snapshot_images(max(1, nsteps // 4), "zoom 1.2 size 900 300", 6),
              *production.chunked([w.run(nsteps)])]
    return "\n".join(lines) + "\n"


def generate(beam, outdir):
    beam.validate()
    geometry = BeamGeometry(beam)
    springs = beam_springs(beam)
    pairs, member = geometry.springs(beam)
    nsteps = round(beam.deflection / beam.rate / springs.dt)
    production = checkpoints.Production.of(nsteps, springs.dt, beam.restart_every, log_every=max(1, nsteps // 50))
    with staged_folder(outdir) as staging:
        d = beam.element
        write_elements(staging / "beam.data", f"concrete specimen in four-point bending ({cited(FRAME)}, Case 1)",
                       geometry.points, geometry.types, d, beam.rho, 3, 2 * d, (-0.5 * d, 0.5 * d), 2, (member + 1, pairs))
        (staging / "in.beam").write_text(beam_script(beam, springs, production, lattices.longest_spring(geometry.points, pairs)))
        members.save(staging / "members.npz", pairs + 1, member, MEMBER_NAMES, points=geometry.points)
        summary = {"beam": asdict(beam), "elements": int((geometry.types == FREE).sum()),
                   "springs": {name: int((member == m).sum()) for m, name in enumerate(MEMBER_NAMES)},
                   "dt": springs.dt, "steps": production.steps}
        (staging / "scene.json").write_text(json.dumps(summary, indent=2) + "\n")
        write_run_line(staging, "in.beam", "the specimen bent at a constant rate")
    return summary


def crack_types(outdir, beam):
    """Springs failed by tension and by shear (their first failure), where they are (between
    the loading heads, the constant-moment zone where flexural cracks form, or in the shear
    spans between heads and supports, where diagonal shear cracks form), and the peak load
    (N per m of thickness) with the deflection at which it came. Returns (counts, the failure
    log's columns of the first failures, the thermo columns)."""
    outdir = pathlib.Path(outdir)
    _, cracks = members.first_failure_log(outdir)
    history = lammps_run.thermo_table((outdir / "log.beam").read_text(), THERMO)
    peak = int(np.argmax(history["c_load"]))
    x0 = 0.5 * (beam.length - beam.span)
    between_heads = np.abs(cracks["x"] - (x0 + 0.5 * beam.span)) < beam.span / 6
    counts = {"tension": int((cracks["cause"] == cause_code("tension")).sum()),
              "shear": int((cracks["cause"] == cause_code("shear")).sum()),
              "moment_zone": int(between_heads.sum()), "shear_spans": int((~between_heads).sum()),
              "peak_load_N_per_m": float(history["c_load"][peak]),
              "deflection_at_peak_m": float(history["v_deflection"][peak])}
    return counts, cracks, history


def report(outdir, beam):
    outdir = pathlib.Path(outdir)
    counts, cracks, history = crack_types(outdir, beam)
    label = "reinforced" if beam.reinforced else "plain"
    pictures.crack_map(outdir / "crack-map.png", cracks["x"], cracks["y"], cracks["cause"],
                       f"{label} specimen: cracks (failed pore springs)")
    plot_load(outdir / "load-deflection.png", history, label)
    (outdir / "cracks.json").write_text(json.dumps(counts, indent=2) + "\n")
    mode = ("no" if counts["moment_zone"] + counts["shear_spans"] == 0 else
            "flexural" if counts["moment_zone"] > counts["shear_spans"] else "shear (diagonal)")
    return (f"{label} specimen: {counts['tension']} springs failed in tension, {counts['shear']} in shear; "
            f"{counts['moment_zone']} cracks between the loading heads, {counts['shear_spans']} in the shear spans: "
            f"{mode} failure; peak load {counts['peak_load_N_per_m'] / 1e3:.1f} kN per m at "
            f"{counts['deflection_at_peak_m'] * 1e3:.3f} mm")


def plot_load(path, history, label):
    pictures.plot(path, lambda ax: ax.plot(history["v_deflection"] * 1e3, history["c_load"] / 1e3),
                  "deflection of the loading heads (mm)", "load (kN per m of thickness)",
                  f"{label} specimen in four-point bending", size=(6, 4), legend=False)


class BeamScene(Scene):
    name = "beam"
    help = f"Case 1 of {cited(FRAME)}: a concrete specimen in four-point bending, plain or reinforced"
    parameters = Beam
    input_name = "in.beam"
    run_help = "also run it and report the crack types and the peak load"
    written = "cracks.json, crack-map.png, load-deflection.png, snapshots.png, log.beam"

    generate = staticmethod(generate)

    def describe(self, params, summary, outdir):
        return (f"wrote {outdir}: {'reinforced' if params.reinforced else 'plain'} specimen, {summary['elements']} "
                f"elements, springs {', '.join(f'{k} {v}' for k, v in summary['springs'].items())}; "
                f"dt = {summary['dt']:.3g} s, {summary['steps']} steps")

    def report(self, outdir, params, summary):
        return report(outdir, params)

    def pictures_title(self, params):
        return "concrete specimen: elements by intact pore springs"

    def checked(self):
        return {"beam (reinforced)": Beam(reinforced=True)}

    def network(self, params):
        geometry = BeamGeometry(params)
        springs = beam_springs(params)
        pairs, member = geometry.springs(params)
        coefficients = coefficient_rows(params, springs)
        kn = np.array([coefficients[m].kn for m in member])
        ks = np.array([coefficients[m].ks for m in member])
        return SpringNetwork(geometry.points, pairs, kn, ks, springs, np.full(len(geometry.points), springs.mass),
                             geometry.types != FREE, 2)
