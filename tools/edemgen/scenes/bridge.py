"""The SR-14 / I-5 south-end frame of "Three dimensional extended distinct element method
applied to bridge collapse analysis" (the bridge paper): abutment, pier 2, pier 3, hinge to
pier 4.

Geometry (x along the bridge, y across, z up; ground at z = 0). Dimensions the bridge paper
gives: pier 2 9.00 m and pier 3 12.25 m high, a five-cell box deck 16.8 m x 2.15 m, seats at
the abutment and the hinge, hinge restrainers of 1382 t axial resistance, pier 2 shear
strength 830 t (the FEM demand was 3110 t and 1390 t peak, Fig. 4; the paper gives no
strength for pier 3, which stood: the scene takes its 1390 t peak). Chosen, as the paper gives
no drawing dimensions: span 1 (abutment seat to pier 2) 50 m and span 2 (pier 2 to pier 3)
55 m, typical of 1970s Caltrans connectors, and 30 m from pier 3 to the hinge (in-span
hinges sat at about a fifth to a quarter of the next span; 30 m also brings the default
model near the paper's 5578 elements); columns 2 m along the bridge and 3 m
across; the deck's grade follows from the pier heights. At the default resolution (r =
0.5 m) the 2.15 m box is two element layers deep and its cells are not resolved.

Members and their pore springs: deck, pier 2, pier 3, the monolithic pier-deck joints, the
hinge restrainers (bond types: these, and the piers' horizontal springs). The deck rests on
the abutment seat and on the hinge seat with contacts only (the paper: simply supported); the
abutment, the hinge-pier 4 part and the pier bases are fixed elements; the restrainers are
created taut once the deck has settled. Member strengths come from the paper's capacities: a
pier's springs across a horizontal section share its shear strength, C = (capacity - mu N) / n,
with N the deck weight the pier carries; the restrainers share 1382 t in tension; the rest get
concrete strengths on the area of one element, with effective tensile strengths for the
deck's prestress and the piers' reinforcement (member_coefficients gives the reasons).
"""
import json
import math
import pathlib
from dataclasses import asdict, dataclass

import numpy as np

from .. import lammps_input as w
from .. import lammps_run, materials
from ..analysis import members, pictures
from ..edem_outputs import spring_count
from ..errors import ParameterError
from ..lammps_data import write_elements
from ..materials import G
from ..output import staged_folder, write_run_line
from ..papers import BRIDGE, cited
from ..scene import Scene, SpringNetwork, parameter

TONNE_FORCE = 1000.0 * G
FREE, FIXED = 1, 2                                    # atom types
HINGE_GAP = 0.1                                       # in element diameters
RESTRAINER_REACH = 1.08    # restrainers join elements up to 1.08 x the unsettled gap apart (no diagonals)
MEMBERS = ("deck", "pier2", "pier3", "joints", "restrainers")
# bond types: the members, then the piers' horizontal springs (their own strength, see
# member_coefficients)
BOND_TYPES = MEMBERS + ("pier2 horizontal", "pier3 horizontal")
THERMO = ("step", "time", spring_count("intact"), spring_count("tension"), spring_count("shear"), "v_hinge_gap",
          "cpuremain")
POSITIONS = ("id", "type", "x", "y", "z")


@dataclass
class Bridge:
    radius: float = parameter(0.5, "m", "element radius: the resolution")
    E: float = 30e9
    nu: float = 0.2
    rho: float = 2400.0
    damping: float = 0.05
    safety: float = 0.1
    span1: float = 50.0
    span2: float = 55.0
    hinge_offset: float = 30.0       # pier 3 to hinge
    deck_width: float = 16.8
    deck_depth: float = 2.15
    pier2_height: float = 9.00
    pier3_height: float = 12.25
    column: tuple = (2.0, 3.0)      # along, across (m)
    pier2_capacity_t: float = 830.0
    pier3_capacity_t: float = 1390.0
    restrainer_capacity_t: float = 1382.0
    restrainer_elongation: float = 0.005    # m at their capacity (see member_coefficients)
    mu: float = 0.5
    pier_mu: float = 0.1
    pier_tension: float = 2.5e7        # Pa: effective, the columns' reinforcement (see member_coefficients)
    concrete_shear: float = 6.0e6      # Pa, piers
    deck_tension: float = 2.0e7        # Pa: effective, the box is prestressed (see member_coefficients)
    deck_shear: float = 1.0e7          # Pa
    frequency: float = parameter(3.0, "Hz", "sine frequency")
    amplitude_g: float = parameter(0.5, "g", "sine amplitude in x, y, z", flag="--amplitude")
    duration: float = parameter(6.0, "s", "simulated time of shaking")
    settle_time: float = 1.0         # s of damped settling under gravity first

    def validate(self):
        materials.Material(self.E, self.nu, self.rho)
        for name in ("radius", "span1", "span2", "hinge_offset", "pier2_height", "pier3_height",
                     "duration", "frequency"):
            if not getattr(self, name) > 0:
                raise ParameterError(f"{name} = {getattr(self, name)} must be > 0")
        if self.pier2_height >= self.pier3_height:
            raise ParameterError("pier 2 must be lower than pier 3 (the deck rises towards the hinge)")


class Geometry:
    """Element centres, atom types, member of each element, and the pore springs."""

    def __init__(self, scene):
        self.scene = scene
        d = 2.0 * scene.radius
        self.d = d
        self.grade = (scene.pier3_height - scene.pier2_height) / scene.span2
        self.ncol = int(round((scene.span1 + scene.span2 + scene.hinge_offset) / d))
        self.ny = int(round(scene.deck_width / d))
        self.nz = max(1, int(round(scene.deck_depth / d)))
        self.x_pier2 = scene.span1
        self.x_pier3 = scene.span1 + scene.span2
        self.points, self.kind, self.layer = [], [], []    # layer: a pier element's level from the top
        self._deck()
        self._pier("pier2", self.x_pier2, scene.pier2_height)
        self._pier("pier3", self.x_pier3, scene.pier3_height)
        self._support("abutment", -3, 0)
        self._support("hinge", self.ncol - 1, self.ncol)
        self.points = np.array(self.points)
        self.kind = np.array(self.kind)
        self.layer = np.array(self.layer)

    def soffit(self, x):
        """Height of the deck's underside at x."""
        return self.scene.pier2_height + self.grade * (x - self.x_pier2)

    def y_values(self, n):
        return (np.arange(n) - 0.5 * (n - 1)) * self.d

    def _add(self, x, y, z, kind, layer=-1):
        self.points.append((x, y, z))
        self.kind.append(kind)
        self.layer.append(layer)

    def _deck(self):
        for i in range(self.ncol):
            x = i * self.d
            for y in self.y_values(self.ny):
                for k in range(self.nz):
                    self._add(x, y, self.soffit(x) + (k + 0.5) * self.d, "deck")

    def _pier(self, name, x_axis, height):
        n_along = max(1, int(round(self.scene.column[0] / self.d)))
        n_across = max(1, int(round(self.scene.column[1] / self.d)))
        nz = int(round(height / self.d))
        first = int(math.floor(x_axis / self.d - 0.5 * (n_along - 1) + 0.5))
        for a in range(n_along):
            x = (first + a) * self.d
            for y in self.y_values(n_across):
                for k in range(nz):
                    self._add(x, y, self.soffit(x) - (k + 0.5) * self.d, name if k < nz - 1 else "base", k)

    def _support(self, name, first, last):
        """A fixed block under (and, at the hinge, beside) the deck: columns first..last. The
        hinge block's part beside the deck stands HINGE_GAP element diameters off the deck's end
        (the hinge opens and closes; the restrainers bridge it)."""
        for i in range(first, last + 1):
            beside_deck = name == "hinge" and i >= self.ncol
            x = (i + (HINGE_GAP if beside_deck else 0.0)) * self.d
            top = self.soffit(x) + (self.nz * self.d if beside_deck else 0.0)
            nz = int(math.floor(top / self.d))
            for y in self.y_values(self.ny):
                for k in range(nz):
                    z = top - (k + 0.5) * self.d
                    if z > 0:
                        self._add(x, y, z, name)

    def fixed(self):
        """The held elements: the abutment, the hinge block and the pier bases."""
        return np.isin(self.kind, ("abutment", "hinge", "base"))

    def ids(self, selected):
        """Atom IDs (1-based, the data file's order) of the selected elements."""
        return np.flatnonzero(selected) + 1

    def pier_section(self, pier):
        """(IDs below, IDs above) the horizontal section at the pier's mid-height: the two element
        layers whose springs cross it carry the pier's shear."""
        of_pier = self.kind == pier
        middle = (self.layer[of_pier].max() + 1) // 2    # layers count down from the deck
        return self.ids(of_pier & (self.layer == middle)), self.ids(of_pier & (self.layer == middle - 1))

    def hinge_sides(self):
        """(IDs of the deck's end column, IDs of the hinge block's face opposite it)."""
        x = self.points[:, 0]
        deck_end = (self.kind == "deck") & np.isclose(x, (self.ncol - 1) * self.d)
        face = (self.kind == "hinge") & np.isclose(x, (self.ncol + HINGE_GAP) * self.d)
        face &= self.points[:, 2] > self.soffit(x)
        return self.ids(deck_end), self.ids(face)

    def springs(self):
        """(pairs, member index 0..4): nearest neighbours within each member, pier tops to the
        deck above them, and the restrainers from the deck's end to the hinge block."""
        from scipy.spatial import cKDTree

        tree = cKDTree(self.points)
        pairs = tree.query_pairs(1.3 * self.d, output_type="ndarray")
        kinds = self.kind[pairs]
        delta = self.points[pairs[:, 1]] - self.points[pairs[:, 0]]
        axis_aligned = np.sum(np.abs(delta) > 0.3 * self.d, axis=1) == 1
        members = np.full(len(pairs), -1)
        same = kinds[:, 0] == kinds[:, 1]
        near = np.linalg.norm(delta, axis=1) < 1.05 * self.d
        for m, name in enumerate(("deck", "pier2", "pier3")):
            members[same & near & (kinds[:, 0] == name)] = m
        for pier in ("pier2", "pier3"):    # piers into their bases (a base element holds the column)
            chosen = near & axis_aligned & (np.sort(kinds, axis=1) == sorted(("base", pier))).all(axis=1)
            members[chosen] = MEMBERS.index(pier)
        deck_pier = axis_aligned & np.isin(kinds, ("pier2", "pier3")).any(axis=1) & (kinds == "deck").any(axis=1)
        members[deck_pier & (np.abs(delta[:, 2]) > 0.3 * self.d)] = MEMBERS.index("joints")
        end_x = (self.ncol - 1) * self.d
        across_hinge = np.linalg.norm(delta, axis=1) < (1.05 + HINGE_GAP) * self.d
        restrainer = (np.sort(kinds, axis=1) == ["deck", "hinge"]).all(axis=1) & axis_aligned & across_hinge
        restrainer &= np.abs(delta[:, 0]) > 0.5 * self.d
        restrainer &= np.isclose(np.minimum(self.points[pairs[:, 0], 0], self.points[pairs[:, 1], 0]), end_x)
        members[restrainer] = MEMBERS.index("restrainers")
        keep = members >= 0
        return pairs[keep], members[keep]


# -- strengths, script, generation -------------------------------------------------------------

def bond_types(geometry, pairs, spring_members):
    """Bond type (1-based) of each spring: its member's, or a pier's horizontal springs' type."""
    names = np.array(MEMBERS)[spring_members]
    dz = np.abs(geometry.points[pairs[:, 1], 2] - geometry.points[pairs[:, 0], 2])
    horizontal = np.isin(names, ("pier2", "pier3")) & (dz < 0.3 * geometry.d)
    names = np.where(horizontal, np.char.add(names, " horizontal"), names)
    return np.array([BOND_TYPES.index(str(name)) + 1 for name in names])


def member_coefficients(scene, geometry, springs):
    """(kn, ks, beta, C, mu) of each member: see the module's doc."""
    d = geometry.d
    area = d * d
    m = springs.mass
    deck_weight_per_m = geometry.ny * geometry.nz * m * G / d
    # the piers are reinforced: with plain concrete's 3 MPa the 2 x 3 element columns would
    # crack in bending at a fifth of their shear capacity, whereas the bridge paper's piers failed in
    # shear. 25 MPa on the springs gives pier 2 a flexural capacity (about 3 d^2 sigma_t per
    # metre of lever arm, 75 MN m) near that of a 2 x 3 m column with 2 % of steel (80 MN m),
    # above its 830 t shear capacity times half its height.
    pier_beta = 1.0 + scene.pier_tension * area / (springs.kn_pore * d)
    # the prestressed box carries its own weight over 55 m uncracked; two element layers of
    # plain concrete would not (bending stress w L^2 / 8 / (b h^2 / 6) = 14 MPa > 3 MPa), so
    # the deck gets an effective tensile strength that stands for the prestress
    deck_beta = 1.0 + scene.deck_tension * area / (springs.kn_pore * d)
    deck = (springs.kn_pore, springs.ks_pore, deck_beta, scene.deck_shear * area, scene.mu)
    # the joints: the column bars run into the deck (tension as the piers), the slab around the
    # column heads is plain concrete in shear: where the slab punches through
    joints = (springs.kn_pore, springs.ks_pore, pier_beta, scene.concrete_shear * area, scene.mu)
    n_section = max(1, round(scene.column[0] / d)) * max(1, round(scene.column[1] / d))
    tributary = {"pier2": 0.5 * (scene.span1 + scene.span2),
                 "pier3": 0.5 * scene.span2 + 0.5 * scene.hinge_offset}
    capacity = {"pier2": scene.pier2_capacity_t, "pier3": scene.pier3_capacity_t}
    coefficients = {"deck": deck, "joints": joints}
    for pier in ("pier2", "pier3"):
        axial = tributary[pier] * deck_weight_per_m
        cohesion = (capacity[pier] * TONNE_FORCE - scene.pier_mu * axial) / n_section
        if cohesion <= 0:
            raise ParameterError(f"{pier}: friction on the deck's weight ({scene.pier_mu * axial / TONNE_FORCE:.0f} t) "
                                 f"exceeds its shear capacity; lower pier_mu")
        coefficients[pier] = (springs.kn_pore, springs.ks_pore, pier_beta, cohesion, scene.pier_mu)
        # inside the column the horizontal springs carry the vertical shear of spreading the
        # deck's weight and its vertical shaking over the section; the pier's shear capacity
        # is that of a horizontal section, so they get the concrete's shear strength
        coefficients[f"{pier} horizontal"] = (springs.kn_pore, springs.ks_pore, pier_beta,
                                              scene.concrete_shear * area, scene.mu)
    # steel cables, no shear stiffness, installed taut once the deck has settled: they share
    # 1382 t at an opening of the hinge of restrainer_elongation. 5 mm: taut high-strength
    # cables about a metre long at their 0.5 % yield strain; stiffer than pier 2 (about 1e9 N/m
    # laterally, 830 t at ~8 mm), as the bridge paper's sequence (restrainers first) needs.
    pull = scene.restrainer_capacity_t * TONNE_FORCE / (geometry.ny * geometry.nz)
    length = (1.0 + HINGE_GAP) * d
    kn = pull / scene.restrainer_elongation
    coefficients["restrainers"] = (kn, 0.0, 1.0 + scene.restrainer_elongation / length, 1e30, 0.0)
    return coefficients


def id_group(name, ids):
    return w.command("group", name, "id", *(int(i) for i in ids))


SECTION_IDS = ("batom1", "batom2")
SECTION_FORCES = ("fx", "fy", "fz", "b5", "b6", "b7")    # normal and tangential force on the first atom


def section_lines(geometry):
    """Groups and computes of the pier sections (see pier_shear) and the hinge gap."""
    lines = []
    for pier in ("pier2", "pier3"):
        below, above = geometry.pier_section(pier)
        lines += [id_group(f"section_{pier}", np.r_[below, above]),
                  w.local_compute(f"force_{pier}", f"section_{pier}", "bond/local", SECTION_FORCES),
                  w.local_compute(f"ids_{pier}", f"section_{pier}", "property/local", SECTION_IDS)]
    deck_end, face = geometry.hinge_sides()
    lines += [id_group("deck_end", deck_end), id_group("hinge_face", face),
              w.command("variable", "hinge_gap equal xcm(hinge_face,x)-xcm(deck_end,x)")]
    return lines


def section_dumps(every):
    return [line for pier in ("pier2", "pier3")
            for line in w.local_dump(f"section_{pier}", f"section_{pier}", every, f"section_{pier}.dump",
                                     [(f"c_ids_{pier}", SECTION_IDS), (f"c_force_{pier}", SECTION_FORCES)])]


def bridge_script(scene, geometry, springs, coefficients, nsteps):
    d = geometry.d
    contact = w.contact_coefficients(springs, repr(scene.mu))
    lines = [f"# SR-14 / I-5 south-end frame ({cited(BRIDGE)}), generated by edemgen bridge: {json.dumps(asdict(scene))}",
             *w.preamble(3, "s s s", w.ghosts(f"{4.0 * d:.6g}")), w.read_data("bridge.data", 2, 60),
             *w.pair_edem(contact), w.neighbor(f"{0.2 * d:.6g}"), w.bond_style(w.failure_log(nsteps))]
    for t, member in enumerate(BOND_TYPES, start=1):
        kn, ks, beta, cohesion, mu = coefficients[member]
        pore = w.PoreCoefficients(kn, ks, beta, cohesion, repr(mu), springs.gamma_n_pore,
                                  springs.gamma_s_pore if ks > 0 else 0.0)
        lines.append(w.bond_coeff(t, pore, member))
    settle = round(scene.settle_time / springs.dt)
    amplitude = f"{scene.amplitude_g * G:.6g}"
    lines += [w.command("group", f"fixed type {FIXED}"), w.command("group", f"free type {FREE}"),
              *w.integrate("free", 3), w.gravity("free", 3),
              # the ground, with the element springs' contact law (pair granular's equivalent)
              w.ground_wall("ground", "free", contact, "zplane", "0.0"),
              w.spring_counts(),
              *section_lines(geometry),
              *w.thermo(max(1, nsteps // 60), *THERMO),
              w.timestep(springs.dt),
              # 1. the bridge settles under its own weight, damped, before the shaking
              w.command("fix", "settle free viscous", f"{settle_damping(springs, scene):.6g}"),
              w.run(settle),
              w.command("unfix", "settle"),
              w.command("velocity", "free set 0 0 0"),
              # the restrainers, taut on the settled deck
              w.create_pore_springs("deck_end", "hinge_face", MEMBERS.index("restrainers") + 1,
                                    f"{RESTRAINER_REACH * (1.0 + HINGE_GAP) * d / (2.0 * scene.radius):.6g}"),
              w.command("reset_timestep", 0),
              # 2. the shaking: the bridge paper's 3 Hz sine in x, y and z
              w.excite_sine("free", repr(scene.frequency), [amplitude] * 3, f"{1.0 / scene.frequency:.6g}"),
              w.run(0, "post no"),
              *w.failure_log_dump("failures", nsteps),
              *w.viewer_dumps(max(1, nsteps // 24)),
              *section_dumps(section_every(nsteps)),
              w.positions_dump(max(1, nsteps // 24), POSITIONS),
              *w.snapshot_images(max(1, nsteps // 12), "view 70 -70 zoom 3.0 size 1400 600 center s 0.5 0.5 0.3", 6),
              w.run(nsteps)]
    return "\n".join(lines) + "\n"


def settle_damping(springs, scene):
    """Viscous damping (force per velocity) that damps the deck's first bending mode, of period
    about 2 L^2 / (pi c h) for span L, depth h and wave speed c, within a few periods."""
    span = max(scene.span1, scene.span2)
    omega = math.pi * springs.vp * scene.deck_depth / (2.0 * span * span) * math.pi
    return 2.0 * springs.mass * omega


def bridge_springs(scene):
    material = materials.Material(scene.E, scene.nu, scene.rho)
    return materials.springs_for(material, scene.radius, 3, 1.0, 1.0, scene.damping, scene.safety)


def generate(scene, outdir):
    scene.validate()
    geometry = Geometry(scene)
    springs = bridge_springs(scene)
    pairs, spring_members = geometry.springs()
    types = bond_types(geometry, pairs, spring_members)
    coefficients = member_coefficients(scene, geometry, springs)
    nsteps = round(scene.duration / springs.dt)
    fixed = geometry.fixed()
    with staged_folder(outdir) as staging:
        # the restrainers are created on the settled deck (bridge_script)
        in_data = types != BOND_TYPES.index("restrainers") + 1
        write_elements(staging / "bridge.data", f"SR-14 / I-5 south-end frame ({cited(BRIDGE)})", geometry.points,
                       np.where(fixed, FIXED, FREE), geometry.d, scene.rho, 2, 2 * geometry.d, (-geometry.d, None),
                       len(BOND_TYPES), (types[in_data], pairs[in_data]))
        (staging / "in.bridge").write_text(bridge_script(scene, geometry, springs, coefficients, nsteps))
        members.save(staging / "members.npz", pairs + 1, spring_members, MEMBERS, kind=geometry.kind,
                            points=geometry.points, spacing=geometry.d)
        summary = {"scene": asdict(scene), "elements": len(geometry.points),
                   "by_part": {k: int((geometry.kind == k).sum()) for k in sorted(set(geometry.kind))},
                   "springs": {name: int((spring_members == m).sum()) for m, name in enumerate(MEMBERS)},
                   "dt": springs.dt, "steps": nsteps,
                   "cohesion_N": {name: coefficients[name][3] for name in BOND_TYPES},
                   "beta": {name: coefficients[name][2] for name in BOND_TYPES}}
        (staging / "scene.json").write_text(json.dumps(summary, indent=2) + "\n")
        write_run_line(staging, "in.bridge", "the bridge under gravity and the 3 Hz shaking")
    return summary


# -- what the run shows ----------------------------------------------------------------------------

def section_every(nsteps):
    """Steps between section-force records: about 3000 over the shaking (2 ms by default)."""
    return max(1, nsteps // 3000)


def pier_shear(outdir, dt):
    """(times, {pier: horizontal shear force across its mid-height section, in tonnes-force}):
    the sum over the springs crossing the section of their horizontal force on the element
    above it (normal plus tangential part, compute bond/local fx fy fz b5 b6 b7)."""
    outdir = pathlib.Path(outdir)
    saved = np.load(outdir / "members.npz")
    height = saved["points"][:, 2]
    times, shear = None, {}
    for pier in ("pier2", "pier3"):
        by_step = lammps_run.read_dump_by_step(outdir / f"section_{pier}.dump")
        times = np.array([step for step, _ in by_step]) * dt
        values = []
        for _, columns in by_step:
            id1, id2 = (columns[name].astype(int) for name in SECTION_IDS)
            crossing = np.abs(height[id1 - 1] - height[id2 - 1]) > 0.5 * saved["spacing"]
            # force on the first atom; on the upper element it is the same with the sign of
            # (first atom above)
            sign = np.where(height[id1 - 1] > height[id2 - 1], 1.0, -1.0)
            normal = np.c_[columns["fx"], columns["fy"], columns["fz"]]
            tangential = np.c_[columns["b5"], columns["b6"], columns["b7"]]
            force = (normal + tangential) * (sign * crossing)[:, None]
            values.append(np.hypot(*force[:, :2].sum(axis=0)) / TONNE_FORCE)
        shear[pier] = np.array(values)
    return times, shear


def plot_pier_shear(path, times, shear, scene):
    def draw(ax):
        for pier, capacity in (("pier2", scene.pier2_capacity_t), ("pier3", scene.pier3_capacity_t)):
            line, = ax.plot(times, shear[pier], label=f"{pier} (capacity {capacity:.0f} t)")
            ax.axhline(capacity, color=line.get_color(), ls=":")

    pictures.plot(path, draw, "time of shaking (s)", "horizontal shear at mid-height (t)",
                  "SR-14 / I-5: pier shear (the bridge paper's Fig. 4: FEM peaks 3110 t and 1390 t)")


def report(outdir, scene, dt, duration):
    """Writes failure-sequence.json, intact-springs.png and pier-shear.png; returns the text
    summary: the failure sequence, the peak pier shears and their ratio."""
    outdir = pathlib.Path(outdir)
    sequence = members.failure_sequence(outdir, dt)
    times, shear = pier_shear(outdir, dt)
    peaks = {pier: float(values.max()) if len(values) else 0.0 for pier, values in shear.items()}
    (outdir / "failure-sequence.json").write_text(json.dumps(
        {"members": sequence, "peak_shear_t": peaks}, indent=2) + "\n")
    grid = np.linspace(0.0, duration, 301)
    members.plot_intact(outdir / "intact-springs.png", grid, members.intact_fraction(outdir, dt, grid),
                        "SR-14 / I-5: pore springs intact per member")
    plot_pier_shear(outdir / "pier-shear.png", times, shear, scene)
    ratio = peaks["pier2"] / peaks["pier3"] if peaks["pier3"] > 0 else float("nan")
    return (members.summary_text(sequence) + "\n" +
            f"peak shear at mid-height: pier 2 {peaks['pier2']:.0f} t, pier 3 {peaks['pier3']:.0f} t, "
            f"ratio {ratio:.2f} (the FEM of {cited(BRIDGE)}, Fig. 4: 3110 t / 1390 t = 2.24)")


class BridgeScene(Scene):
    name = "bridge"
    help = f"the SR-14 / I-5 south-end frame of {cited(BRIDGE)} under gravity and 3 Hz shaking"
    parameters = Bridge
    input_name = "in.bridge"
    run_help = "also run it and print the failure sequence"
    written = "failure-sequence.json, intact-springs.png, pier-shear.png, snapshots.png, log.bridge"

    generate = staticmethod(generate)

    def describe(self, params, summary, outdir):
        return (f"wrote {outdir}: {summary['elements']} elements of r = {params.radius:g} m "
                f"({', '.join(f'{k} {v}' for k, v in summary['by_part'].items())}), pore springs "
                f"{', '.join(f'{k} {v}' for k, v in summary['springs'].items())}; dt = {summary['dt']:.3g} s, "
                f"{summary['steps']} steps")

    def report(self, outdir, params, summary):
        return report(outdir, params, summary["dt"], params.duration)

    def pictures_title(self, params):
        return "SR-14 / I-5 south-end frame: elements by intact pore springs"

    def network(self, params):
        geometry = Geometry(params)
        springs = bridge_springs(params)
        pairs, spring_members = geometry.springs()
        types = bond_types(geometry, pairs, spring_members)
        coefficients = member_coefficients(params, geometry, springs)
        kn = np.array([coefficients[BOND_TYPES[t - 1]][0] for t in types])
        ks = np.array([coefficients[BOND_TYPES[t - 1]][1] for t in types])
        return SpringNetwork(geometry.points, pairs, kn, ks, springs, np.full(len(geometry.points), springs.mass),
                             geometry.fixed(), 3)
