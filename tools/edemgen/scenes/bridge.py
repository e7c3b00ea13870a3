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

Members and their pore springs: deck, pier 2, pier 3, the monolithic joints of each pier with
the deck, the hinge restrainers, the deck's punching perimeter around each column (bond types:
these, and the piers' horizontal springs). The deck rests on
the abutment seat and on the hinge seat with contacts only (the paper: simply supported); the
abutment, the hinge-pier 4 part and the pier bases are fixed elements; the restrainers are
created taut once the deck has settled. Member strengths come from the paper's capacities: a
pier's springs across a horizontal section carry its shear strength under the bending of double
curvature, C = (capacity x flexure_shear_factor - mu N) / n, with N the deck weight the pier
carries (without the factor, 1.8 for pier 2, the section's tension-face spring would fail at
half the assigned strength); the restrainers share 1382 t in tension; the rest get concrete
strengths on the area of one element, with effective tensile strengths for the deck's prestress
and the piers' reinforcement (member_coefficients gives the reasons). The joints of each pier
are its column's top section. The pore springs are the frame paper's two-stage springs: the
columns' bars (the bridge paper's 40 #18 bars and #4 hoops) hold their cracks (member_bars), and
a crack's faces slide at the friction of concrete on concrete, as the loose elements do
(materials.Debris: 0.6), not at the small mu that sets the intact piers' strength. The deck's
elements weigh what the box weighs (Geometry.densities).

The shaking: the bridge paper's 3 Hz sine in x, y and z (shaken_axes) at 1 g (the paper leaves
the amplitude free: at 1 g the undamaged bridge with the hinge fixed carries in pier 2 near the
3110 t its FEM found with the hinge free, see amplitude_g's comment) for 8 s, then 4 s more
under gravity alone (see the duration's comment); the
bridge's modes near 3 Hz damped at 2 % of critical (the equation of motion's C_i,
materials.STRUCTURAL_DAMPING), which the springs' dashpots alone damp at 0.02 %.
"""
import json
import math
import pathlib
from dataclasses import asdict, dataclass, replace

import numpy as np

from .. import lammps_input as w
from .. import checkpoints, lammps_run, lattices, materials
from ..analysis import members, pictures
from ..analysis.elevation import View, elevation_sheet
from ..analysis.viewer import ELEMENTS_DUMP
from ..edem_outputs import spring_count
from ..errors import ParameterError
from ..lammps_data import write_elements
from ..materials import G
from ..output import staged_folder, write_run_line
from ..papers import BRIDGE, cited
from ..scene import Scene, SpringNetwork, parameter, restart_every_option

TONNE_FORCE = 1000.0 * G
BAR_18, HOOP_4 = 2.581e-3, 1.29e-4                    # m^2: the areas of a #18 and a #4 bar (ASTM A615)
FREE, FIXED, DECK = 1, 2, 3    # atom types: the piers' free elements, the held ones, the deck's (lighter)
HINGE_GAP = 0.1                                       # in element diameters
# elastic_model: the collapse, or the undamaged bridge as the bridge paper's FEM models (Fig. 3)
# with the hinge fixed (1) and free (2)
COLLAPSE, HINGE_FIXED, HINGE_FREE = 0, 1, 2
ELASTIC_MODELS = (COLLAPSE, HINGE_FIXED, HINGE_FREE)
HINGE_LABELS = {HINGE_FIXED: "fixed", HINGE_FREE: "free"}
# the demands the bridge paper's FEM found (t): the peak shears of its Fig. 4, with the hinge free
# (model 2), and the restrainers' tension with it fixed (model 1, in its text)
FEM_DEMANDS_T = {"pier2": (3110.0, HINGE_FREE), "pier3": (1390.0, HINGE_FREE), "restrainers": (2750.0, HINGE_FIXED)}
RESTRAINER_REACH = 1.08    # restrainers join elements up to 1.08 x the unsettled gap apart (no diagonals)
# the members (their springs' groups in the reports): the deck, the piers, their joints with the
# deck, the restrainers and the deck's springs across each column's punching perimeter, where the
# pier can punch through the slab (Geometry.punching_perimeter)
MEMBERS = ("deck", "pier2", "pier3", "pier2 joints", "pier3 joints", "restrainers", "pier2 punching",
           "pier3 punching")
# bond types: the members, then the piers' horizontal springs (their own strength, see
# member_coefficients)
BOND_TYPES = MEMBERS + ("pier2 horizontal", "pier3 horizontal")
RESTRAINER_TYPE = BOND_TYPES.index("restrainers") + 1
THERMO = ("step", "time", spring_count("intact"), spring_count("tension"), spring_count("shear"), "v_hinge_gap",
          "cpuremain")
POSITIONS = ("id", "type", "x", "y", "z")
STANDING_INTACT = 0.5    # pier 3 stands with at least this fraction of its springs intact (and its top in place)
STANDING_TOP_MOVED = 1.0  # m: its top in place, within one element diameter of the default resolution


@dataclass
class Bridge:
    radius: float = parameter(0.5, "m", "element radius: the resolution")
    E: float = 30e9
    nu: float = 0.2
    rho: float = 2400.0
    damping: float = 0.05
    # time step 0.2 D/Vp (the frames' margin): a chain of elements is stable below D/Vp (its
    # highest frequency Vp / r), and the deck's lighter elements bring that to 0.7 D/Vp
    safety: float = 0.2
    span1: float = 50.0
    span2: float = 55.0
    hinge_offset: float = 30.0       # pier 3 to hinge
    deck_width: float = 16.8
    deck_depth: float = 2.15
    pier2_height: float = 9.00
    pier3_height: float = 12.25
    column: tuple = (2.0, 3.0)      # along, across (m)
    deck_area: float = 8.5          # m^2: the box's concrete (see Geometry.densities)
    column_bars: int = 40           # #18 longitudinal bars a column (see member_bars)
    hoop_spacing: float = 0.30      # m, #4 hoops
    steel: materials.Steel = materials.Steel()
    debris: materials.Debris = materials.Debris()    # how broken concrete touches and slides
    two_stage: bool = parameter(True, "", "cracked pore springs keep compression and friction and the columns' "
                                "bars hold their cracks (the frame paper's two stages); --no-two-stage: a failed "
                                "spring is removed")
    pier2_capacity_t: float = 830.0
    pier3_capacity_t: float = 1390.0
    restrainer_capacity_t: float = 1382.0
    restrainer_elongation: float = 0.005    # m at their capacity (see member_coefficients)
    mu: float = 0.5
    pier_mu: float = 0.1
    pier_tension: float = 2.5e7        # Pa: effective, the columns' reinforcement (see member_coefficients)
    concrete_shear: float = 6.0e6      # Pa, piers
    deck_tension: float = 7.0e6        # Pa: effective, the box is prestressed (see member_coefficients)
    deck_shear: float = 1.0e7          # Pa
    punching_shear: float = parameter(3.0e6, "Pa", "the deck's shear strength across the punching perimeter "
                                      "around each column (half the deck's depth from the column's faces, on "
                                      "the lattice's section; ACI 318's two-way shear of prestressed concrete: "
                                      "see member_coefficients)")
    frequency: float = parameter(3.0, "Hz", "sine frequency")
    # 1 g: the paper gives the sine's frequency, not its amplitude (its FEM's record, Newhall,
    # peaked above 0.5 g), and its FEM found pier 2 loaded with 3110 t with the hinge free, 3.7
    # times its 830 t strength. The undamaged bridge (elastic_model, 2 ranks) carries in pier 2
    # at 0.5 g 1504 t with the hinge fixed and 1093 t with it free; at 1 g 2916 t and 1747 t
    # (56 % of the FEM's), and its restrainers 3504 t at 0.5 g and 10657 t at 1 g with the hinge
    # fixed (the FEM's 2750 t): this bridge carries more of the shaking across it than along it,
    # and its piers share it more evenly than the FEM's (doc/structures.md, "The sine's
    # amplitude"). Pier 2 is the stiffer, 2.43 times pier 3 along the bridge and 1.73 times
    # across it (lateral_response, hinge free, 1 g), but across it pier 3's top drifts 1.71
    # times as far as pier 2's (along it 1.05): as if the deck turned in plan about the
    # abutment, from which pier 3 stands 2.1 times as far (shaken_axes gives the sine of the
    # FEM's components). Northridge's records near the site: 0.6 g at Newhall, nearly 1 g
    # horizontally at Sylmar's Olive View hospital (USGS fact sheet 068-03); a record peaks once, the sine
    # holds its amplitude for 24 cycles. At 1 g (the defaults and eight copies moved by 1 um, 2
    # ranks) pier 2 is crushed in the first strong cycle (10 % of its springs at 0.33 s), before
    # the deck punches around pier 3 (half its perimeter at 0.53-0.55 s), pier 3 stands and the
    # slab comes to rest on the ground in 9 of 9, and at r = 0.35 m the same sequence with the
    # same times (at r = 0.25 m pier 3 stands and the slab comes down, but the deck punches
    # around pier 3 at 0.38 s, before pier 2 loses 10 %, at 1.66 s); at 0.5 g that whole
    # sequence held in 1 of 9 (the deck around pier 2 punched first, and pier 2 lost 10 %
    # later), at 1.4 g in 2 of 3
    amplitude_g: float = parameter(1.0, "g", "sine amplitude on each shaken axis (see the module's doc)", flag="--amplitude")
    # the bridge paper's FEM took its record's horizontal and vertical components; the field
    # reports say the motion was mainly along the bridge. The undamaged bridge, hinge free, 1 g
    # (doc/structures.md): pier 2 carries 2.10 times pier 3's peak shear shaken along the bridge
    # and up (xz; the FEM's 2.24), 1.75 times along it alone and 1.06 with all three axes, where
    # across the bridge the piers carry alike; the vertical sine lifts the deck's end off the
    # hinge's seat (349 mm with xz, 1 mm with x alone). At 0.5 g (4 s) the share is another: 1.21
    # shaken xz, 2.01 along alone (the shear's change from rest along the bridge)
    shaken_axes: str = parameter("xyz", "", "the axes the sine shakes: x along the bridge, y across it, z up")
    elastic_model: int = parameter(COLLAPSE, "", "0: the collapse; 1, 2: the undamaged bridge, no spring failing (bond_style "
                                   "edem break no), as the bridge paper's FEM models: 1 the hinge fixed (the "
                                   "restrainers unbreakable), 2 the hinge free (no restrainers); their peak forces, "
                                   "beside the FEM's, are how the sine's amplitude was chosen", choices=ELASTIC_MODELS)
    modal_damping: float = parameter(materials.STRUCTURAL_DAMPING, "", "damping of the bridge's modes near the "
                                     "sine's frequency, a share of critical (the equation of motion's C_i; "
                                     "materials.STRUCTURAL_DAMPING)")
    # 8 s of shaking: the Northridge earthquake's strong motion lasted about 8 s (the bridge
    # paper's FEM peaks come 5.6 s and 5.9 s into the record); then 4 s for the collapse to
    # come to rest under gravity
    duration: float = parameter(12.0, "s", "simulated time after settling")
    shaking: float = parameter(8.0, "s", "how long the sine lasts (at most the duration); the bridge moves on "
                               "freely after it", type=float)
    settle_time: float = 1.0         # s of damped settling under gravity first
    perturb: float = parameter(0.0, "m", "move every free element by up to this much at random before the "
                               "settling (displace_atoms random): a copy of the run that differs by as little as "
                               "wanted, to see how much of the collapse is chaotic")
    seed: int = parameter(1, "", "the perturbation's random seed")
    restart_every: float = restart_every_option()

    @property
    def undamaged(self):
        """The undamaged bridge of the FEM's models (elastic_model 1, 2): no spring fails."""
        return self.elastic_model != COLLAPSE

    def validate(self):
        materials.Material(self.E, self.nu, self.rho)
        materials.check_damping(self.modal_damping)
        checkpoints.check_every(self.restart_every)
        for name in ("radius", "span1", "span2", "hinge_offset", "pier2_height", "pier3_height",
                     "duration", "frequency", "deck_area", "hoop_spacing"):
            if not getattr(self, name) > 0:
                raise ParameterError(f"{name} = {getattr(self, name)} must be > 0")
        if not self.perturb >= 0:
            raise ParameterError(f"perturb = {self.perturb} must be >= 0")
        if not self.seed > 0:
            raise ParameterError(f"seed = {self.seed} must be a positive integer")
        if not self.shaken_axes or set(self.shaken_axes) - set("xyz") or len(set(self.shaken_axes)) < len(self.shaken_axes):
            raise ParameterError(f"shaken_axes = '{self.shaken_axes}' must name each of x, y, z at most once, "
                                 "and one at least")
        if self.elastic_model not in ELASTIC_MODELS:
            raise ParameterError(f"elastic_model = {self.elastic_model} must be one of {', '.join(map(str, ELASTIC_MODELS))}")
        if not self.punching_shear > 0:
            raise ParameterError(f"punching_shear = {self.punching_shear} Pa must be > 0")
        if not self.column_bars >= 0:
            raise ParameterError(f"column_bars = {self.column_bars} must be >= 0")
        if self.shaking is not None:
            self.validate_shaking()
        if self.pier2_height >= self.pier3_height:
            raise ParameterError("pier 2 must be lower than pier 3 (the deck rises towards the hinge)")

    def validate_shaking(self):
        """The sine must stop within the run and at a zero of its acceleration (a whole number
        of half periods), so that the ground moves on at a constant velocity (shaken_run)."""
        if not 0 < self.shaking <= self.duration:
            raise ParameterError(f"shaking = {self.shaking} s must be > 0 and at most the duration "
                                 f"({self.duration} s)")
        half_periods = 2.0 * self.shaking * self.frequency
        if abs(half_periods - round(half_periods)) > 1e-6:
            raise ParameterError(f"shaking = {self.shaking} s must be a whole number of half periods of the "
                                 f"{self.frequency} Hz sine ({0.5 / self.frequency:g} s), so that it stops at a "
                                 "zero of its acceleration")


def whole_elements(length, d):
    """How many elements of diameter d a member's `length` gets: the nearest whole number, at
    least one."""
    return max(1, int(round(length / d)))


def modelled_dimensions(scene):
    """{dimension: (the scene's, the lattice's)} in m: the members come out as whole elements."""
    d = 2.0 * scene.radius
    given = {"deck depth": scene.deck_depth, "deck width": scene.deck_width, "column along the deck": scene.column[0],
             "column across it": scene.column[1], "pier 2 height": scene.pier2_height,
             "pier 3 height": scene.pier3_height}
    return {name: (length, whole_elements(length, d) * d) for name, length in given.items()}


class Geometry:
    """Element centres, atom types, member of each element, and the pore springs."""

    def __init__(self, scene):
        self.scene = scene
        d = 2.0 * scene.radius
        self.d = d
        self.grade = (scene.pier3_height - scene.pier2_height) / scene.span2
        self.ncol = int(round((scene.span1 + scene.span2 + scene.hinge_offset) / d))
        self.ny = whole_elements(scene.deck_width, d)
        self.nz = whole_elements(scene.deck_depth, d)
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
        n_along = whole_elements(self.scene.column[0], self.d)
        n_across = whole_elements(self.scene.column[1], self.d)
        nz = whole_elements(height, self.d)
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

    def deck_density(self):
        """The deck elements' density. The deck's two layers of elements fill the 16.8 m x
        2.15 m box, whose cells they do not resolve; their density gives them the box's mass
        per metre, rho deck_area: 8.5 m^2 of concrete in a five-cell box of a 0.20 m top slab
        16.8 m wide, a 0.15 m bottom slab about 12 m wide (the rest overhangs) and six 0.30 m
        webs (assumed, typical of Caltrans boxes; the bridge paper gives the outline only). The
        solid lattice would weigh twice the box."""
        lattice_volume_per_m = self.ny * self.nz * (4.0 / 3.0) * math.pi * self.scene.radius ** 3 / self.d
        return self.scene.rho * self.scene.deck_area / lattice_volume_per_m

    def densities(self):
        """Each element's density: the deck's (deck_density), the material's elsewhere."""
        return np.where(self.kind == "deck", self.deck_density(), self.scene.rho)

    def fixed(self):
        """The held elements: the abutment, the hinge block and the pier bases."""
        return np.isin(self.kind, ("abutment", "hinge", "base"))

    def atom_types(self):
        """Each element's atom type: FIXED where held, DECK in the deck, FREE elsewhere."""
        return np.where(self.fixed(), FIXED, np.where(self.kind == "deck", DECK, FREE))

    def ids(self, selected):
        """Atom IDs (1-based, the data file's order) of the selected elements."""
        return np.flatnonzero(selected) + 1

    def pier_section(self, pier):
        """(IDs below, IDs above) the horizontal section at the pier's mid-height: the two element
        layers whose springs cross it carry the pier's shear."""
        of_pier = self.kind == pier
        middle = (self.layer[of_pier].max() + 1) // 2    # layers count down from the deck
        return self.ids(of_pier & (self.layer == middle)), self.ids(of_pier & (self.layer == middle - 1))

    def pier_end_arms(self, pier):
        """(distance from the pier's mid-height section down to its base section, up to its top
        section, the joint with the deck) (m)."""
        deepest = self.layer[self.kind == pier].max()    # the column's lowest layer above its base
        middle = (deepest + 1) // 2
        return (deepest + 1 - middle) * self.d, middle * self.d

    def punching_perimeter(self, pier, pairs):
        """Which of the springs `pairs` cross the pier's punching perimeter: deck springs with one
        element in the column's cone (the deck elements above the column or whose centres lie
        within half the deck's depth of its faces, ACI 318's critical section of two-way shear)
        and the other outside it. The perimeter lies between element centres: at r = 0.5 m
        (depth 2 m) 1 m from the faces, at r = 0.35 m (2.1 m, a centre on the line counting
        inside) 1.4 m."""
        deck, in_cone = self.kind == "deck", self.punching_cone(pier)
        return deck[pairs].all(axis=1) & (in_cone[pairs[:, 0]] != in_cone[pairs[:, 1]])

    def over_column(self, pier, kind, reach=0.0):
        """The elements of `kind` whose centres lie over the pier's column, its plan widened by
        `reach` on every side."""
        column = self.points[self.kind == pier, :2]
        margin = reach + 1e-6 * self.d
        lo, hi = column.min(axis=0) - margin, column.max(axis=0) + margin
        return (self.kind == kind) & np.all((self.points[:, :2] > lo) & (self.points[:, :2] < hi), axis=1)

    def footing(self, pier):
        """The fixed elements under the pier's column (its lowest layer, the base)."""
        return self.over_column(pier, "base")

    def punching_cone(self, pier):
        """The deck elements above the pier's column or whose centres lie within half the deck's
        depth of its faces (punching_perimeter)."""
        return self.over_column(pier, "deck", 0.5 * self.d + 0.5 * self.nz * self.d)

    def hinge_sides(self):
        """(IDs of the deck's end column, IDs of the hinge block's face opposite it)."""
        x = self.points[:, 0]
        deck_end = (self.kind == "deck") & np.isclose(x, (self.ncol - 1) * self.d)
        face = (self.kind == "hinge") & np.isclose(x, (self.ncol + HINGE_GAP) * self.d)
        face &= self.points[:, 2] > self.soffit(x)
        return self.ids(deck_end), self.ids(face)

    def springs(self):
        """(pairs, member index into MEMBERS): nearest neighbours within each member (the deck's
        across a punching perimeter its own member), pier tops to the deck above them, and the
        restrainers from the deck's end to the hinge block."""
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
        for pier in ("pier2", "pier3"):
            members[(members == 0) & self.punching_perimeter(pier, pairs)] = MEMBERS.index(f"{pier} punching")
        for pier in ("pier2", "pier3"):    # piers into their bases (a base element holds the column)
            chosen = near & axis_aligned & (np.sort(kinds, axis=1) == sorted(("base", pier))).all(axis=1)
            members[chosen] = MEMBERS.index(pier)
        deck_pier = axis_aligned & np.isin(kinds, ("pier2", "pier3")).any(axis=1) & (kinds == "deck").any(axis=1)
        for pier in ("pier2", "pier3"):
            joint = deck_pier & (kinds == pier).any(axis=1) & (np.abs(delta[:, 2]) > 0.3 * self.d)
            members[joint] = MEMBERS.index(f"{pier} joints")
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


def assigned_strengths(scene):
    """{member: the strength the scene assigns it (t)}: the piers' shear, the restrainers' tension."""
    return {"pier2": scene.pier2_capacity_t, "pier3": scene.pier3_capacity_t,
            "restrainers": scene.restrainer_capacity_t}


def column_section(scene, d):
    """(elements along the bridge, across it) of a column's section."""
    return tuple(max(1, round(size / d)) for size in scene.column)


def pier_axial_load(scene, pier):
    """The deck's weight on the pier (N): the box's weight per metre over half of each span
    beside it."""
    tributary = {"pier2": 0.5 * (scene.span1 + scene.span2), "pier3": 0.5 * (scene.span2 + scene.hinge_offset)}
    return tributary[pier] * scene.rho * scene.deck_area * G


def flexure_shear_factor(scene, geometry, pier):
    """How much the pier's bending lowers the shear its section carries, 1 + mu n a c / sum x^2.

    The springs across a horizontal section share its shear V evenly, V / n each, and each
    fails at C + mu Fn (eq. 6). Fn is the axial load's share N / n less the bending's: the
    column, held by the deck at its top and its footing at its bottom, bends in double
    curvature, M = V a at its ends with the shear span a half the column's free height (from
    its base section, on the held base elements, to the deck: double_curvature_span), and the
    spring at the section's tension face, c from its axis, takes M c / sum x^2 (x: each spring's
    distance from the axis along the bridge, the direction the bridge paper's field reports say
    the motion mainly had). That spring fails first, at V = (n C + mu N) / factor; the scene's C
    puts that at the assigned strength. The sine shakes across the bridge as much: bending
    about both axes at once, the corner spring fails sooner, at 0.90 of it for a shear at 45
    degrees (1 + mu n a (c_x / sum x^2 + c_y / sum y^2) / sqrt 2 = 1.99 against 1.80 for pier 2)."""
    x, _ = column_offsets(scene, geometry.d)
    inertia = np.sum(x * x)
    if inertia == 0.0:
        return 1.0
    return 1.0 + scene.pier_mu * x.size * double_curvature_span(geometry, pier) * x.max() / inertia


def column_offsets(scene, d):
    """(x, y): each spring's offset (m) from the column's axis across a horizontal section, along
    the bridge and across it, as two arrays of the section's shape."""
    n_along, n_across = column_section(scene, d)
    return np.meshgrid((np.arange(n_along) - 0.5 * (n_along - 1)) * d, (np.arange(n_across) - 0.5 * (n_across - 1)) * d)


def double_curvature_span(geometry, pier):
    """Half the column's free height (m), between its base section and the deck."""
    return 0.5 * free_height(geometry, pier)


def member_coefficients(scene, geometry, springs):
    """(kn, ks, beta, C, mu) of each member: see the module's doc."""
    d = geometry.d
    area = d * d
    # the piers are reinforced: with plain concrete's 3 MPa the 2 x 3 element columns would
    # crack in bending at a fifth of their shear capacity, whereas the bridge paper's piers failed in
    # shear. 25 MPa on the springs gives pier 2 a flexural capacity (about 3 d^2 sigma_t per
    # metre of lever arm, 75 MN m) near that of a 2 x 3 m column with 2 % of steel (80 MN m),
    # above its 830 t shear capacity times half its height.
    pier_beta = 1.0 + scene.pier_tension * area / (springs.kn_pore * d)
    # the prestressed box carries its own weight over 55 m uncracked; two element layers of
    # plain concrete would not (bending stress w L^2 / 8 / (b h^2 / 6) = 6 MPa > 3 MPa), so
    # the deck gets an effective tensile strength that stands for the prestress: deck_tension,
    # 7 MPa, which gives the two layers (17 sigma d^3) about the ultimate moment of such a box
    # (some 115 MN m from a typical 5 MPa of prestress). Over the 105 m from the abutment to pier
    # 3 that pier 2's loss leaves, the box's own weight needs some 280 MN m (w L^2 / 8): that
    # span breaks, the bridge paper's step 3. Before the structure's modes were damped
    # (materials.STRUCTURAL_DAMPING) the 3 Hz vertical sine, at resonance and undamped, broke
    # this deck at both mid-spans by 3.5 s with pier 2 still standing, and the scene took 20 MPa,
    # with which the damped deck, once pier 2 is crushed, hangs from pier 3 over the whole 105 m
    # and none of it reaches the ground (one run: pier 3 standing, all its springs intact).
    # Tried, with the modes damped, for pier 3 to stand (the bridge paper: it did), on 2 ranks,
    # the defaults and two copies moved by 1 um: deck_tension 12 MPa with punching_shear 5 MPa,
    # pier 3 standing in none of the three (its top 1.2-8.6 m from its place), and the same with
    # the perimeter's cracks sliding freely (crack_mu 0), in 1 of 2. Tried before, undamped,
    # one run each (pier 3's top moved at the end, then 4.2 m at the defaults): deck_tension 12
    # and 15 MPa, 3.0 and 1.7 m; deck_shear 5 MPa, 12.7 m; deck_shear 2.5 MPa, the deck
    # shattered under the vertical sine; the joints at plain concrete's 3 MPa, 9.0 m (they
    # cracked at 0.27 s and pier 3, a cantilever under the deck, was crushed); the sine 5 s
    # instead of 8, 3.3 m; the vertical sine at 2/3 of the horizontal, 7.4 m
    deck_beta = 1.0 + scene.deck_tension * area / (springs.kn_pore * d)
    deck = (springs.kn_pore, springs.ks_pore, deck_beta, scene.deck_shear * area, scene.mu)
    n_section = np.prod(column_section(scene, d))
    # around each column the deck can punch: fail in two-way shear across a perimeter half its
    # depth from the column's faces (ACI 318's critical section; the bridge paper's step 4, "the
    # pier punched through the slab"). Over a single-column bent the box is a solid bent cap,
    # which the perimeter cuts through its whole section, so the strength acts on the lattice's
    # section. Its value is ACI 318's two-way shear of prestressed slabs, 0.29 sqrt(f'c) + 0.3
    # f_pc, carried over to the bent cap (ACI writes it for slabs): f_pc at ACI's cap of 3.5 MPa
    # (the box's prestress is some 5 MPa, see deck_tension), and the concrete at its expected
    # strength, not its design value, as a simulation of what happened should take it: 1.3 f'c
    # (the ratio of Caltrans's Seismic Design Criteria) = 45.5 MPa for the girders' f'c = 35
    # MPa, which gives 3.0 MPa (2.8 MPa at the nominal 35 MPa; 2.7 MPa with ACI's design cap of
    # 5.8 MPa on sqrt(f'c)). The deck's own shear strength (deck_shear, 10 MPa, the scene's
    # default there before) is above ACI's upper bound even with headed shear studs (0.66
    # sqrt(f'c) = 3.9 MPa at 35 MPa, 4.5 MPa at 45.5). Measured on 2 ranks with the sine at 0.5 g,
    # before amplitude_g was set by pier 2's demand (at 1 g, amplitude_g's comment; "punched": half
    # the perimeter's springs failed; copies: every element moved by up to 1 um, `--seed` 1 to 4):
    # at 3.0 MPa, the defaults and four copies, pier 2's first spring fails at 0.47 s and its
    # joints at 0.49 s, the deck punches around pier 3 at 0.90 s in three runs and pier 3 stands
    # in those three; in the other two it punches at 1.17 and 1.35 s and pier 3 ends leaning or
    # fallen, its top 4.4 and 11.4 m from its place (in seed 2, standing free, its base's first
    # spring fails at 2.97 s at a mid-height shear of 199 t, a seventh of its strength: the
    # span falling beside it strikes its column low down, see below), and pier 2 loses
    # 10 % of its springs at 0.5-1.35 s, after that punch in the three standing runs, so the
    # paper's order (pier 2 crushed, then the connection) holds only up to pier 2's first
    # failures. Four more copies (`--seed` 5 to 8): pier 3 stands in three (6 of 9 in all); in
    # the three runs where it falls pier 2 has lost 10 % of its springs by 0.64 s and the punch
    # around pier 3 comes at 1.17-1.36 s, after that loss (the paper's order). At 2.8 MPa (the
    # defaults and copies 1, 2, 4) pier 3 stands in all four, but the deck's perimeters around
    # both piers lose 10 % of their springs at 0.45-0.47 s and pier 2 keeps more than 88 % of
    # its springs in three (the paper: pier 2 crushed); at 3.5 MPa (copies 1 to 4) pier 3 stands
    # in one; at 10 MPa in none of five. Where pier 3 falls at 3.0 MPa, debris knocks it over:
    # the report's debris force on its column (DEBRIS_FILE) is 2440-3430 t within 0.1 s of its
    # first failure at 2.97-3.23 s (`--seed` 2, 3, 6: 1.8-2.5 times its 1390 t, most of it along
    # the bridge), and it tips as a body, 85-91 % of its springs intact; where it stands, the
    # largest debris force on it over the whole run is 965 t (the defaults), 146 and 767 t
    # (`--seed` 1, 4). Whether the falling span's slab comes down against the column is the draw.
    punching = deck[:3] + (scene.punching_shear * area, scene.mu)
    coefficients = {"deck": deck, "pier2 punching": punching, "pier3 punching": punching}
    for pier in ("pier2", "pier3"):
        axial = pier_axial_load(scene, pier)
        capacity = assigned_strengths(scene)[pier] * TONNE_FORCE * flexure_shear_factor(scene, geometry, pier)
        cohesion = (capacity - scene.pier_mu * axial) / n_section
        if cohesion <= 0:
            raise ParameterError(f"{pier}: friction on the deck's weight ({scene.pier_mu * axial / TONNE_FORCE:.0f} t) "
                                 f"exceeds the section's strength under its bending; lower pier_mu")
        coefficients[pier] = (springs.kn_pore, springs.ks_pore, pier_beta, cohesion, scene.pier_mu)
        # the joints are the column's top section, its bars running on into the deck: the
        # column's springs. Across the joint the bars' shear friction (ACI 318: 1.4 A_s f_y for
        # concrete cast monolithically, 6100 t for the 40 #18 bars, capped at 0.2 f'c A_c, about
        # 3400 t for the 6 m^2 section at 28 MPa) is above the column's shear strength, so the
        # column, not the joint, limits the shear; the connection fails in tension, torn by the
        # deck's moment over the pier (the bridge paper's step 3)
        coefficients[f"{pier} joints"] = coefficients[pier]
        # inside the column the horizontal springs carry the vertical shear of spreading the
        # deck's weight and its vertical shaking over the section; the pier's shear capacity
        # is that of a horizontal section, so they get the concrete's shear strength
        coefficients[f"{pier} horizontal"] = (springs.kn_pore, springs.ks_pore, pier_beta,
                                              scene.concrete_shear * area, scene.mu)
    # steel cables, no shear stiffness, installed taut once the deck has settled: they share
    # 1382 t at an opening of the hinge of restrainer_elongation. 5 mm: taut high-strength
    # cables about a metre long at their 0.5 % yield strain; stiffer than pier 2 (about 1e9 N/m
    # laterally, 830 t at ~8 mm), as the bridge paper's sequence (restrainers first) needs.
    # Pore springs resist compression: when the hinge closes the cables, intact or broken
    # (a two-stage spring cracks), push as a soft spring (34 x 8e7 N/m) over the gap of
    # HINGE_GAP element diameters, until the elements touch at a hundred times that stiffness.
    pull = scene.restrainer_capacity_t * TONNE_FORCE / (geometry.ny * geometry.nz)
    length = (1.0 + HINGE_GAP) * d
    kn = pull / scene.restrainer_elongation
    coefficients["restrainers"] = (kn, 0.0, 1.0 + scene.restrainer_elongation / length, 1e30, 0.0)
    return coefficients


def member_bars(scene, geometry):
    """{bond type name: bond_coeff's steel keywords} of the reinforced members. The bridge paper
    gives the columns' bars: 40 #18 (57 mm) longitudinal bars, shared by the vertical springs
    across a horizontal section and running on into the deck through the joints, and #4
    (13 mm) hoops every 30 cm, which the horizontal springs carry: a hoop's two legs cross a
    vertical plane, shared by the springs crossing it in one layer (n_across of them for a
    plane across the bridge, n_along for one along it; the springs of both directions have
    one bond type, so they take the mean), hoop_spacing apart over the layer's height d. The
    light hoops are why the columns fail in shear; the heavy bars keep a cracked column in one
    piece. The springs' effective tensile strength (pier_tension) stands for the bars in the
    intact column; once a spring cracks its bars act alone."""
    d = geometry.d
    n_along, n_across = column_section(scene, d)
    vertical = scene.steel.keywords(scene.column_bars * BAR_18 / (n_along * n_across), d)
    legs = 2.0 * (d / scene.hoop_spacing) * 0.5 * (1.0 / n_across + 1.0 / n_along)
    horizontal = scene.steel.keywords(legs * HOOP_4, d)
    return {"pier2": vertical, "pier3": vertical, "pier2 joints": vertical, "pier3 joints": vertical,
            "pier2 horizontal": horizontal, "pier3 horizontal": horizontal}


def id_group(name, ids):
    return w.command("group", name, "id", *(int(i) for i in ids))


SECTION_IDS = ("batom1", "batom2")
# on the first atom: the pore spring's normal and tangential force, the element spring's (touching)
SECTION_FORCES = ("fx", "fy", "fz", "b5", "b6", "b7", "b8", "b9", "b10")
# the sections whose forces are recorded: the piers' at mid-height (shear), the restrainers
# across the hinge (tension); the axis the springs cross
SECTIONS = {"pier2": 2, "pier3": 2, "restrainers": 0}


def section_lines(geometry):
    """Groups and computes of the sections (see section_force) and the hinge gap."""
    deck_end, face = geometry.hinge_sides()
    elements = {pier: np.r_[geometry.pier_section(pier)] for pier in ("pier2", "pier3")}
    elements["restrainers"] = np.r_[deck_end, face]
    lines = []
    for name in SECTIONS:
        lines += [id_group(f"section_{name}", elements[name]),
                  w.local_compute(f"force_{name}", f"section_{name}", "bond/local", SECTION_FORCES),
                  w.local_compute(f"ids_{name}", f"section_{name}", "property/local", SECTION_IDS)]
    lines += [id_group("deck_end", deck_end), id_group("hinge_face", face),
              w.command("variable", "hinge_gap equal xcm(hinge_face,x)-xcm(deck_end,x)")]
    return lines


# the force that debris press on each column with: any element but the column's own, its
# footing's and the deck's in its punching cone (so a column bearing on its footing or its cap
# once their springs fail is not counted), the normal forces of their contacts (compute
# group/group of pair_style edem's element springs), sampled with the sections (every
# section_every steps; an impact shorter than that can be missed): what a falling slab's impact
# puts on a pier
PIERS = ("pier2", "pier3")
DEBRIS_FILE = "debris_{}.txt"


def debris_lines(geometry):
    """Groups and computes of the debris forces on the columns."""
    lines = []
    for pier in PIERS:
        column = geometry.kind == pier
        body = column | geometry.footing(pier) | geometry.punching_cone(pier)
        lines += [id_group(f"{pier}_column", geometry.ids(column)), id_group(f"{pier}_body", geometry.ids(body)),
                  w.command("group", f"{pier}_debris subtract all {pier}_body"),
                  w.command("compute", f"debris_{pier} {pier}_column group/group {pier}_debris")]
    return lines


def debris_records(every):
    return [w.command("fix", f"debris_{pier} all ave/time {every} 1 {every}",
                      *(f"c_debris_{pier}[{k}]" for k in (1, 2, 3)), "file", DEBRIS_FILE.format(pier))
            for pier in PIERS]


def debris_force(outdir, pier, dt):
    """(times (s), the debris force on the pier's column (t)) of its record."""
    rows = np.loadtxt(pathlib.Path(outdir) / DEBRIS_FILE.format(pier), ndmin=2)
    return rows[:, 0] * dt, np.linalg.norm(rows[:, 1:4], axis=1) / TONNE_FORCE


# a falling slab's impact lasts some hundredths of a second: the window after a pier's first
# failure in which the report gives the largest debris force on it
DEBRIS_WINDOW = 0.1


def debris_at_failure(record, when):
    """The debris force on a column (t) at `when` (its first failure; the last record up to it)
    and the largest in the DEBRIS_WINDOW after it."""
    times, force = record
    before = np.flatnonzero(times <= when)
    largest, _ = largest_debris_force(record, when, when + DEBRIS_WINDOW)
    return {"debris_t": float(force[before[-1]]) if len(before) else 0.0, "largest_debris_after_t": largest}


def largest_debris_force(record, start=-math.inf, end=math.inf):
    """The largest debris force (t) of a record (debris_force) between start and end (s), and
    when; (0, None) where none was recorded or none pressed."""
    times, force = record
    within = np.flatnonzero((times >= start) & (times <= end))
    if len(within) == 0 or not force[within].max() > 0.0:
        return 0.0, None
    k = within[np.argmax(force[within])]
    return float(force[k]), float(times[k])


# the drift of each pier's top (its highest layer, under the deck) over its held base, recorded
# in the undamaged bridge (Bridge.undamaged) with the sections: the piers' lateral stiffness
# (pier_stiffness), which shares the deck's inertia between them
DRIFT_FILE = "drift.txt"
# a top that moved less than this (m) did not drift: no stiffness or drift ratio is read from it
STILL = 1e-6


def top_layer(kind, layer, pier):
    """Which elements are the pier's top layer, under the deck (layers count down from it)."""
    return (kind == pier) & (layer == 0)


def drift_lines(geometry):
    """Groups of the piers' top layers and variables of their centres along and across the bridge."""
    lines = []
    for pier in PIERS:
        lines.append(id_group(f"{pier}_top", geometry.ids(top_layer(geometry.kind, geometry.layer, pier))))
        lines += [w.command("variable", f"{pier}_top_{axis} equal xcm({pier}_top,{axis})") for axis in "xy"]
    return [*lines, w.command("variable", "deck_end_z equal xcm(deck_end,z)")]


def drift_records(every):
    """The record of the piers' tops (pier_drift), every `every` steps from the shaking's start."""
    return [w.command("fix", f"drift all ave/time {every} 1 {every}",
                      *(f"v_{pier}_top_{axis}" for pier in PIERS for axis in "xy"), "v_deck_end_z", "file", DRIFT_FILE)]


def pier_drift(outdir, dt):
    """(times (s), {pier: its top's drift along and across the bridge (m), one row a record},
    the rise of the deck's end at the hinge (m)), from the settled state of the first record."""
    rows = np.loadtxt(pathlib.Path(outdir) / DRIFT_FILE, ndmin=2)
    drift = rows[:, 1:] - rows[0, 1:]
    return rows[:, 0] * dt, {pier: drift[:, 2 * k:2 * k + 2] for k, pier in enumerate(PIERS)}, drift[:, 2 * len(PIERS)]


def pier_stiffness(record, times, drift, start):
    """A pier's lateral stiffness along and across the bridge: [(k in N/m, the fit's R^2)], the
    least-squares ratio of the change of its mid-height shear from the settled state's (its
    SectionRecord's first row: the piers on the deck's grade carry a shear at rest) to its top's
    drift (pier_drift: the base is held), from `start` (s) to the drift record's end; the force
    on the column above the section opposes the drift. (None, None) where the top did not drift
    in that time (by STILL: a run that ends within the sine's ramp, an axis not shaken)."""
    keep = (record.times >= start) & (record.times <= times[-1])
    fits = []
    for axis in (0, 1):
        u = np.interp(record.times[keep], times, drift[:, axis])
        change = record.force[keep, axis] - record.force[0, axis]
        if not np.abs(u).max(initial=0.0) > STILL:
            fits.append((None, None))
            continue
        k = -float(np.dot(change, u) / np.dot(u, u))
        spread = change - change.mean()
        fits.append((k, 1.0 - float(np.sum((change + k * u) ** 2) / np.dot(spread, spread))))
    return fits


def free_height(geometry, pier):
    """The column's free height in the lattice (m), from its base section to the deck."""
    return sum(geometry.pier_end_arms(pier))


def lateral_response(outdir, scene, geometry, records, dt):
    """The undamaged bridge's piers after the sine's ramp: {"stiffness_GN_per_m": {pier: [along,
    across]}, "fit_r2": {pier: [along, across]} (pier_stiffness), "peak_drift_mm": {pier: [along,
    across]}, "height_cubed_ratio": pier 3's free height cubed over pier 2's (their stiffnesses'
    ratio if bending alone deformed them, their ends held alike: a reference, not a prediction;
    the columns' shear deformation and the deck's rotation at their tops lower it), "hinge_lift_mm":
    how far the deck's end rose off the hinge's seat}."""
    times, drift, rise = pier_drift(outdir, dt)
    fits = {pier: pier_stiffness(records[pier], times, drift[pier], 1.0 / scene.frequency) for pier in PIERS}
    return {"stiffness_GN_per_m": {pier: [None if k is None else k / 1e9 for k, _ in fits[pier]] for pier in PIERS},
            "fit_r2": {pier: [r2 for _, r2 in fits[pier]] for pier in PIERS},
            "peak_drift_mm": {pier: [float(u) for u in 1000.0 * np.abs(drift[pier]).max(axis=0)] for pier in PIERS},
            "height_cubed_ratio": (free_height(geometry, "pier3") / free_height(geometry, "pier2")) ** 3,
            "hinge_lift_mm": 1000.0 * float(rise.max())}


def or_dash(value, digits=2):
    return "-" if value is None else f"{value:.{digits}f}"


def sharing_text(response):
    """How the piers of a lateral_response share the shear: their stiffnesses' ratio and their
    drifts'."""
    stiffness, drift = response["stiffness_GN_per_m"], response["peak_drift_mm"]

    def over(a, b, smallest=0.0):
        return or_dash(a / b if a is not None and b is not None and b > smallest else None)

    def drifts(axis):
        return over(drift["pier3"][axis], drift["pier2"][axis], 1000.0 * STILL)
    return (f"pier 2 is {over(stiffness['pier2'][0], stiffness['pier3'][0])} times as stiff as pier 3 along the "
            f"bridge and {over(stiffness['pier2'][1], stiffness['pier3'][1])} times across it (the change of its "
            f"mid-height shear over its top's drift; the cube of their free heights: "
            f"{response['height_cubed_ratio']:.2f}), and pier 3's top drifts {drifts(0)} times as far as pier 2's "
            f"along the bridge, {drifts(1)} times across it")


def lateral_text(response):
    """The summary's line of the undamaged bridge's piers (lateral_response)."""
    stiffness, fit, drift = response["stiffness_GN_per_m"], response["fit_r2"], response["peak_drift_mm"]
    return ("the piers after the ramp: " + "; ".join(
                f"{pier.replace('pier', 'pier ')} {or_dash(stiffness[pier][0], 3)} GN/m along (R^2 "
                f"{or_dash(fit[pier][0])}), {or_dash(stiffness[pier][1], 3)} GN/m across (R^2 {or_dash(fit[pier][1])}), "
                f"peak drift {drift[pier][0]:.1f} / {drift[pier][1]:.1f} mm" for pier in PIERS)
            + "; " + sharing_text(response)
            + f"; the deck's end rose up to {response['hinge_lift_mm']:.0f} mm off the hinge's seat")


def section_dumps(every):
    return [line for name in SECTIONS
            for line in w.local_dump(f"section_{name}", f"section_{name}", every, f"section_{name}.dump",
                                     [(f"c_ids_{name}", SECTION_IDS), (f"c_force_{name}", SECTION_FORCES)])]


def member_pores(scene, geometry, springs, coefficients):
    """The pore springs' coefficients of each bond type (BOND_TYPES' order)."""
    bars = member_bars(scene, geometry)
    pores = []
    for member in BOND_TYPES:
        kn, ks, beta, cohesion, mu = coefficients[member]
        pore = w.PoreCoefficients(kn, ks, beta, cohesion, repr(mu), springs.gamma_n_pore,
                                  springs.gamma_s_pore if ks > 0 else 0.0)
        if scene.two_stage and member != "restrainers":
            # a crack's faces slide as the debris do, concrete on concrete
            pore = replace(pore, crack_mu=repr(scene.debris.mu), **bars.get(member, {}))
        pores.append(pore)
    return pores


def restrainer_alpha(scene, geometry):
    """create_pore_springs' alpha for the restrainers, as the input writes it: elements up to
    RESTRAINER_REACH x the unsettled hinge gap apart."""
    return f"{RESTRAINER_REACH * (1.0 + HINGE_GAP) * geometry.d / (2.0 * scene.radius):.6g}"


def longest_natural_length(scene, longest_in_data, alpha):
    """The longest natural length a spring of the run takes: the data's longest, each end moved
    by up to the perturbation's perturb in x, y and z before the springs take their lengths
    (perturbation), or a restrainer, which create_pore_springs makes up to alpha (r_i + r_j)."""
    return max(longest_in_data + 2.0 * math.sqrt(3.0) * scene.perturb, float(alpha) * 2.0 * scene.radius)


def bridge_script(scene, geometry, springs, coefficients, production, longest_spring):
    """The bridge's input; longest_spring: the longest of the data's springs."""
    d, nsteps = geometry.d, production.steps
    contact = w.debris_contact(springs, scene.debris)
    pores = member_pores(scene, geometry, springs, coefficients)
    alpha = restrainer_alpha(scene, geometry)
    skin = 0.2 * d
    ghosts = w.spring_ghosts(longest_natural_length(scene, longest_spring, alpha), pores, scene.two_stage, skin)
    lines = [f"# SR-14 / I-5 south-end frame ({cited(BRIDGE)}), generated by edemgen bridge: {json.dumps(asdict(scene))}",
             *w.preamble(3, "s s s", ghosts), w.read_data("bridge.data", 2, 60),
             *w.pair_edem(contact), w.neighbor(f"{skin:.6g}"),
             w.bond_style(("break no " if scene.undamaged else "") + w.two_stage(scene.two_stage)
                          + w.failure_log(production.log_every))]
    lines += [w.bond_coeff(t, pore, member) for t, (member, pore) in enumerate(zip(BOND_TYPES, pores), start=1)]
    settle = round(scene.settle_time / springs.dt)
    amplitude = f"{scene.amplitude_g * G:.6g}"
    lines += [w.command("group", f"fixed type {FIXED}"), w.command("group", f"free type {FREE} {DECK}"),
              *w.integrate("free", 3), w.gravity("free", 3),
              # the ground, with the element springs' contact law (pair granular's equivalent)
              w.ground_wall("ground", "free", contact, "zplane", "0.0"),
              w.spring_counts(),
              *section_lines(geometry),
              *debris_lines(geometry),
              *(drift_lines(geometry) if scene.undamaged else []),
              *w.thermo(max(1, nsteps // 60), *THERMO),
              w.timestep(springs.dt),
              *perturbation(scene),
              # 1. the bridge settles under its own weight, damped, before the shaking
              w.command("fix", "settle free viscous", f"{settle_damping(springs, scene, geometry.deck_density()):.6g}"),
              w.run(settle),
              w.command("unfix", "settle"),
              w.command("velocity", "free set 0 0 0"),
              # the restrainers, taut on the settled deck (none with the FEM's free hinge)
              *([] if scene.elastic_model == HINGE_FREE else
                [w.create_pore_springs("deck_end", "hinge_face", RESTRAINER_TYPE, alpha)]),
              w.command("reset_timestep", 0),
              # 2. the shaking: the bridge paper's 3 Hz sine on the shaken axes
              w.excite_sine("free", repr(scene.frequency), [amplitude if axis in scene.shaken_axes else "NULL"
                                                            for axis in "xyz"], f"{1.0 / scene.frequency:.6g}"),
              *w.mass_damping("free", scene.modal_damping, scene.frequency,
                              {FREE: springs.mass, DECK: springs.mass * geometry.deck_density() / scene.rho}),
              w.run(0, "post no"),
              *production.lines(),
              *w.failure_log_dump("failures", production.log_every),
              *w.viewer_dumps(max(1, nsteps // 24)),
              *section_dumps(section_every(nsteps)),
              *debris_records(section_every(nsteps)),
              *(drift_records(section_every(nsteps)) if scene.undamaged else []),
              w.positions_dump(max(1, nsteps // 24), POSITIONS),
              *w.snapshot_images(max(1, nsteps // 12), "view 70 -70 zoom 3.0 size 1400 600 center s 0.5 0.5 0.3", 6),
              *production.chunked(w.shaken_run(nsteps, springs.dt, scene.shaking))]
    return "\n".join(lines) + "\n"


def perturbation(scene):
    """The elements moved at random by up to scene.perturb before the pore springs take their
    natural lengths (which they do at the first step): the same bridge, a little different, its
    pore springs stress-free (neighbours moved closer than their radii touch: their element
    springs push them apart, which the settling damps). LAMMPS seeds each atom's displacement by
    its position, so the copy is the same on any number of ranks."""
    if scene.perturb == 0.0:
        return []
    return [w.command("displace_atoms", "free random", *[f"{scene.perturb:.6g}"] * 3, scene.seed, "units box")]


def settle_damping(springs, scene, deck_density):
    """Viscous damping (force per velocity) that damps the deck's first bending mode, of period
    about 2 L^2 / (pi c h) for span L, depth h and the deck's wave speed c, within a few
    periods: 2 m omega for a deck element of mass m. The deck's lighter elements carry the
    material's stiffness: c = Vp sqrt(rho / deck_density)."""
    span = max(scene.span1, scene.span2)
    ratio = deck_density / scene.rho
    omega = math.pi * springs.vp / math.sqrt(ratio) * scene.deck_depth / (2.0 * span * span) * math.pi
    return 2.0 * springs.mass * ratio * omega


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
    production = checkpoints.Production.of(round(scene.duration / springs.dt), springs.dt, scene.restart_every)
    with staged_folder(outdir) as staging:
        # the restrainers are created on the settled deck (bridge_script)
        in_data = types != RESTRAINER_TYPE
        write_elements(staging / "bridge.data", f"SR-14 / I-5 south-end frame ({cited(BRIDGE)})", geometry.points,
                       geometry.atom_types(), geometry.d, geometry.densities(), 3, 2 * geometry.d, (-geometry.d, None),
                       len(BOND_TYPES), (types[in_data], pairs[in_data]))
        (staging / "in.bridge").write_text(bridge_script(scene, geometry, springs, coefficients, production,
                                                         lattices.longest_spring(geometry.points, pairs[in_data])))
        members.save(staging / "members.npz", pairs + 1, spring_members, MEMBERS, kind=geometry.kind,
                     points=geometry.points, layer=geometry.layer, spacing=geometry.d)
        summary = {"scene": asdict(scene), "elements": len(geometry.points),
                   "by_part": {k: int((geometry.kind == k).sum()) for k in sorted(set(geometry.kind))},
                   "springs": {name: int((spring_members == m).sum()) for m, name in enumerate(MEMBERS)},
                   "dt": springs.dt, "steps": production.steps,
                   "cohesion_N": {name: coefficients[name][3] for name in BOND_TYPES},
                   "beta": {name: coefficients[name][2] for name in BOND_TYPES}}
        (staging / "scene.json").write_text(json.dumps(summary, indent=2) + "\n")
        write_run_line(staging, "in.bridge", "the bridge under gravity and the 3 Hz shaking")
    return summary


# -- what the run shows ----------------------------------------------------------------------------

def section_every(nsteps):
    """Steps between section-force records: about 3000 over the shaking (2 ms by default)."""
    return max(1, nsteps // 3000)


@dataclass
class SectionRecord:
    """A section's record (section_force): at each time, the force (N) on the part beyond the
    section along its axis and its moment (N m) about the section's centre, of all the springs
    crossing it, and of their pore springs alone; and the largest pore spring's share of the
    pore springs' force across the section (in its plane) over an even share."""
    times: np.ndarray
    force: np.ndarray
    moment: np.ndarray
    pore_force: np.ndarray
    pore_moment: np.ndarray
    pore_peak_share: np.ndarray

    def at(self, when):
        """(force, moment, pore force, pore moment) interpolated at `when` (s)."""
        return tuple(np.array([np.interp(when, self.times, values[:, k]) for k in range(3)])
                     for values in (self.force, self.moment, self.pore_force, self.pore_moment))

    def peak_share_at(self, when):
        return float(np.interp(when, self.times, self.pore_peak_share))


def section_force(outdir, name, dt):
    """The SectionRecord of the section `name`: at each record, the sum over the springs
    crossing it of their force on the element beyond it along its axis (SECTIONS: above a pier's
    section, on the hinge's side of the restrainers): the pore spring's normal and tangential
    parts (compute bond/local fx fy fz, b5 b6 b7) and the element spring's where the elements
    touch (b8 b9 b10); and the moment of those forces about the section's centre, the mean of
    the crossing springs' midpoints in their places at the start, with their arms in the
    section's plane. A spring removed leaves the
    record: the contact of its elements, which pair_style edem then computes, is not in it."""
    outdir = pathlib.Path(outdir)
    saved = np.load(outdir / "members.npz")
    points = saved["points"]
    along = points[:, SECTIONS[name]]
    by_step = lammps_run.read_dump_by_step(outdir / f"section_{name}.dump")
    sums, shares, centre = {"force": [], "moment": [], "pore_force": [], "pore_moment": []}, [], None
    for _, columns in by_step:
        id1, id2 = (columns[key].astype(int) for key in SECTION_IDS)
        crossing = np.abs(along[id1 - 1] - along[id2 - 1]) > 0.5 * saved["spacing"]
        midpoints = 0.5 * (points[id1 - 1] + points[id2 - 1])
        if centre is None and crossing.any():
            centre = midpoints[crossing].mean(axis=0)
        # the force on the first atom; on the element beyond it has the sign of (first atom beyond)
        sign = np.where(along[id1 - 1] > along[id2 - 1], 1.0, -1.0) * crossing
        pore, element = (sum(np.c_[tuple(columns[key] for key in SECTION_FORCES[k:k + 3])] for k in first)
                         * sign[:, None] for first in ((0, 3), (6,)))
        # arms in the section's plane (a pier's column steps with the deck's grade, 6 cm across it)
        arms = midpoints - (centre if centre is not None else 0.0)
        arms[:, SECTIONS[name]] = 0.0
        for label, force in (("force", pore + element), ("pore_force", pore)):
            sums[label].append(force.sum(axis=0))
            sums[label.replace("force", "moment")].append(np.cross(arms, force).sum(axis=0))
        shares.append(peak_share(pore[crossing], SECTIONS[name]))
    return SectionRecord(np.array([step for step, _ in by_step]) * dt,
                         **{label: np.reshape(values, (-1, 3)) for label, values in sums.items()},
                         pore_peak_share=np.array(shares))


def peak_share(forces, axis):
    """The largest of these springs' forces in the plane normal to `axis` over their mean's
    magnitude (1: shared evenly; 0 without springs or force)."""
    in_plane = np.delete(forces, axis, axis=1)
    total = np.linalg.norm(in_plane.sum(axis=0))
    return float(np.linalg.norm(in_plane, axis=1).max() * len(in_plane) / total) if total > 0 else 0.0


def section_records(outdir, dt):
    """{section name: its SectionRecord (section_force)} of every recorded section."""
    return {name: section_force(outdir, name, dt) for name in SECTIONS}


def member_forces(records):
    """{member: (times, force in tonnes-force)} from section_records: the piers' horizontal
    shear at mid-height and the restrainers' tension (they pull the hinge's side towards the
    deck, -x)."""
    forces = {}
    for name, record in records.items():
        times, force = record.times, record.force
        # 0 - f, not -f: a section without springs (the free hinge's restrainers) reads 0 t, not -0 t
        value = np.hypot(force[:, 0], force[:, 1]) if SECTIONS[name] == 2 else 0.0 - force[:, 0]
        forces[name] = (times, value / TONNE_FORCE)
    return forces


def forces_at_failure(sequence, forces, scene):
    """Per member with a recorded section: the force when its first spring failed and the
    largest before it had lost 10 % of its springs, against the strength the scene assigns."""
    result = {}
    for name, (times, force) in forces.items():
        entry = sequence[name]
        first, lost = entry["first_failure_s"], entry["lost_10pc_s"]
        before = times <= (np.inf if lost is None else lost)
        at_first = float(np.interp(first, times, force)) if first is not None and len(times) else None
        result[name] = {"assigned_t": assigned_strengths(scene)[name], "at_first_failure_t": at_first,
                        "largest_before_10pc_t": float(force[before].max()) if before.any() else None}
    return result


def end_section_loads(geometry, pier, force, moment):
    """{"base", "top": the moment (N m) on the part of the column above that section, about its
    centre}, from the mid-height section's force and moment on the part above it: the column
    between carries the same force (its own inertia, some 60 t of elements at 1 g, is under a
    tenth of the shear the deck puts on it), so the moment changes by the force's lever
    arm along the column."""
    below, above = geometry.pier_end_arms(pier)
    lever = np.array([-force[1], force[0], 0.0])    # (0, 0, 1) x force
    return {"base": moment + below * lever, "top": moment - above * lever}


def section_strength(scene, geometry, pier, force, moment):
    """The shear (N) at which the first spring of a section of the pier's column reaches
    C + mu Fn (eq. 6) when the section's shear and moment grow together from `force` and
    `moment` (on the part above, about the section's centre), its axial load held: the
    interaction of shear, bending in both directions and axial load that the scene's strength
    assumes in flexure_shear_factor, with the measured loads instead of double curvature. The
    springs share the shear evenly; the moment puts a normal force linear in each spring's
    offset from the axis."""
    x, y = column_offsets(scene, geometry.d)
    _, _, _, cohesion, mu = member_coefficients(scene, geometry, bridge_springs(scene))[pier]
    n = x.size
    # the compression each spring gets from the moment (the moment is that of the springs'
    # forces on the part above: M_x = sum y Fz, M_y = -sum x Fz)
    bending = np.zeros_like(x)
    if np.sum(x * x) > 0:
        bending -= moment[1] * x / np.sum(x * x)
    if np.sum(y * y) > 0:
        bending += moment[0] * y / np.sum(y * y)
    # the tangential force of each spring: the shear's even share and the torsion's, M_z r / sum r^2
    torsion = moment[2] / np.sum(x * x + y * y)
    tangential = np.hypot(force[0] / n - torsion * y, force[1] / n + torsion * x)
    growth = np.max(tangential - mu * bending)    # the weakest spring: the loads' scale at failure is smallest
    if not growth > 0.0:
        return None    # no load, or one whose growth fails no spring by eq. 6
    return math.hypot(force[0], force[1]) * (cohesion + mu * force[2] / n) / growth


def first_failed_end(outdir, pier):
    """Where the pier's first spring failed: "base" (a spring into its held base elements),
    "top" (one of its joints with the deck) or None (elsewhere in the column, or none)."""
    saved = np.load(pathlib.Path(outdir) / "members.npz")
    names = [str(name) for name in saved["names"]]
    member_of = members.spring_members(saved)
    springs, first = members.first_failure_log(outdir)
    failed = [(first["time"][k], key) for k, key in enumerate(springs)
              if key in member_of and names[member_of[key]] in (pier, f"{pier} joints")]
    if not failed:
        return None
    _, key = min(failed)
    if names[member_of[key]] == f"{pier} joints":
        return "top"
    return "base" if "base" in saved["kind"][np.array(key) - 1] else None


def pier_interaction(scene, geometry, pier, record, when, end=None):
    """The pier's loads at `when` (s, its first failure; the record interpolated) and what they
    mean for its strength. The springs that fail are the pore springs, by eq. 6 on their own
    forces; where the column's elements touch, the element springs carry part of the section's
    load beside them. So: the mid-height shear of all the springs and of the pore springs (t),
    the pore springs' axial load (t), and for the weaker end section (the base or the top,
    end_section_loads; `end`, where the first spring failed, if given) the moment over shear of
    the pore springs' loads (m; double curvature: half the column's free height) and the pore
    springs' shear at which the first of them fails under those loads (section_strength, t; None
    if none would)."""
    force, _, pore, pore_moment = record.at(when)
    ends = end_section_loads(geometry, pier, pore, pore_moment)
    strength = {name: section_strength(scene, geometry, pier, pore, m) for name, m in ends.items()}
    chosen = end or min(strength, key=lambda name: math.inf if strength[name] is None else strength[name])
    pore_shear = math.hypot(pore[0], pore[1])
    return {"time_s": float(when), "shear_t": math.hypot(force[0], force[1]) / TONNE_FORCE,
            "pore_shear_t": pore_shear / TONNE_FORCE, "pore_axial_t": float(pore[2]) / TONNE_FORCE, "end": chosen,
            "end_failed_first": end is not None, "mid_height_peak_share": record.peak_share_at(when),
            "shear_span_m": float(np.linalg.norm(ends[chosen][:2])) / pore_shear if pore_shear > 0 else None,
            "double_curvature_m": double_curvature_span(geometry, pier),
            "strength_t": None if strength[chosen] is None else strength[chosen] / TONNE_FORCE}


def final_positions(outdir, indices):
    """Positions (m) at the last view dump of the elements at these 0-based indices."""
    _, last = lammps_run.read_dump_by_step(pathlib.Path(outdir) / ELEMENTS_DUMP)[-1]
    where = dict(zip(last["id"].astype(int).tolist(), np.c_[last["x"], last["y"], last["z"]]))
    return np.array([where[i + 1] for i in indices]).reshape(-1, 3)


def pier_top_displacement(outdir, pier="pier3"):
    """How far (m) the top layer of the pier has moved from its place by the last view dump."""
    saved = np.load(pathlib.Path(outdir) / "members.npz")
    top = np.flatnonzero(top_layer(saved["kind"], saved["layer"], pier))
    return float(np.linalg.norm(final_positions(outdir, top).mean(axis=0) - saved["points"][top].mean(axis=0)))


def span_on_the_ground(outdir):
    """Fraction of the span's deck elements (from the abutment to two element diameters short of
    pier 3's column) at the end within the deck's depth and half an element of the ground (a
    slab lying flat has its top layer half an element below its depth): how much of the slab
    has come to rest on the ground."""
    saved = np.load(pathlib.Path(outdir) / "members.npz")
    d = float(saved["spacing"])
    points, deck = saved["points"], saved["kind"] == "deck"
    x_pier3 = points[saved["kind"] == "pier3", 0].min()
    first_column = deck & np.isclose(points[:, 0], points[deck, 0].min())
    depth = len(np.unique(np.round(points[first_column, 2] / d))) * d
    span = np.flatnonzero(deck & (points[:, 0] < x_pier3 - 2.0 * d))
    return float(np.mean(final_positions(outdir, span)[:, 2] < depth + 0.5 * d))


def pier3_state(outdir, sequence, tolerance=STANDING_TOP_MOVED):
    """Pier 3 at the end: its springs intact (fraction), how far its top moved (m) and whether it
    stands: at least STANDING_INTACT of its springs intact and its top within `tolerance` (m)
    of its place."""
    entry = sequence["pier3"]
    intact = 1.0 - entry["failed"] / entry["springs"]
    moved = pier_top_displacement(outdir)
    return {"intact": intact, "top_moved_m": moved, "standing": bool(intact >= STANDING_INTACT and moved <= tolerance)}


def plot_member_forces(path, forces, scene):
    def draw(ax):
        for name, strength in assigned_strengths(scene).items():
            times, force = forces[name]
            line, = ax.plot(times, force, label=f"{name} (strength {strength:.0f} t)", lw=0.8)
            ax.axhline(strength, color=line.get_color(), ls=":")

    pictures.plot(path, draw, "time (s)", "force (t): piers' shear at mid-height, restrainers' tension",
                  "SR-14 / I-5: member forces (the bridge paper's Fig. 4: FEM peak shears "
                  f"{FEM_DEMANDS_T['pier2'][0]:.0f} t and {FEM_DEMANDS_T['pier3'][0]:.0f} t)")


def elevation(outdir, scene, geometry, dt, duration):
    """elevation.png: the whole frame and a close-up of pier 3, from the side, over the run."""
    top = geometry.points[:, 2].max() + 2.0 * geometry.d
    lo, hi = geometry.points[:, 0].min() - 2.0 * geometry.d, geometry.points[:, 0].max() + 2.0 * geometry.d
    views = [View((lo, hi), (-4.0, top), "SR-14 / I-5, seen from the side"),
             View((geometry.x_pier3 - 13.0, geometry.x_pier3 + 13.0), (-4.0, top), "pier 3")]
    labels = [("abutment", lo + 4.0), ("pier 2", geometry.x_pier2), ("pier 3", geometry.x_pier3),
              ("hinge", geometry.ncol * geometry.d)]
    times = np.linspace(0.0, duration, 8)
    elevation_sheet(pathlib.Path(outdir), dt, pathlib.Path(outdir) / "elevation.png",
                    f"SR-14 / I-5 under the {scene.frequency:g} Hz, {scene.amplitude_g:g} g sine", times, views,
                    labels, held_types=(FIXED,))


def report(outdir, scene, dt, duration):
    """Writes failure-sequence.json, intact-springs.png, member-forces.png and elevation.png;
    returns the text summary: the failure sequence, the forces at failure against the
    strengths, pier 3's state at the end and the peak pier shears."""
    outdir = pathlib.Path(outdir)
    sequence = members.failure_sequence(outdir, dt)
    records = section_records(outdir, dt)
    forces = member_forces(records)
    geometry = Geometry(scene)
    debris = {pier: debris_force(outdir, pier, dt) for pier in PIERS}
    loads = {pier: {**pier_interaction(scene, geometry, pier, records[pier], sequence[pier]["first_failure_s"],
                                       first_failed_end(outdir, pier)),
                    **debris_at_failure(debris[pier], sequence[pier]["first_failure_s"])}
             for pier in PIERS if sequence[pier]["first_failure_s"] is not None}
    peaks = {name: float(force.max()) if len(force) else 0.0 for name, (_, force) in forces.items()}
    along_across = {pier: peak_shear_along_across(records[pier]) for pier in PIERS}
    at_failure = forces_at_failure(sequence, forces, scene)
    pier3 = pier3_state(outdir, sequence)
    pier3["largest_debris_t"], pier3["largest_debris_at_s"] = largest_debris_force(debris["pier3"])
    on_ground = span_on_the_ground(outdir)
    lateral = lateral_response(outdir, scene, geometry, records, dt) if scene.undamaged else None
    (outdir / "failure-sequence.json").write_text(json.dumps(
        {"members": sequence, "peak_force_t": peaks, "peak_shear_along_across_t": along_across,
         "forces_at_failure": at_failure,
         "pier_loads_at_first_failure": loads, "pier3": pier3,
         "span_on_ground": on_ground, "lateral_response": lateral}, indent=2) + "\n")
    grid = np.linspace(0.0, duration, 301)
    members.plot_intact(outdir / "intact-springs.png", grid, members.intact_fraction(outdir, dt, grid),
                        "SR-14 / I-5: pore springs intact per member")
    plot_member_forces(outdir / "member-forces.png", forces, scene)
    elevation(outdir, scene, geometry, dt, duration)
    ratio = peaks["pier2"] / peaks["pier3"] if peaks["pier3"] > 0 else float("nan")
    (fem_pier2, _), (fem_pier3, _) = FEM_DEMANDS_T["pier2"], FEM_DEMANDS_T["pier3"]
    return "\n".join([members.summary_text(sequence), forces_text(at_failure), loads_text(loads),
                      pier3_text(pier3),
                      f"the span from the abutment to pier 3 at the end: {100 * on_ground:.0f} % of its deck "
                      "elements on the ground",
                      "peak shear at mid-height: " + ", ".join(
                          f"{pier.replace('pier', 'pier ')} {peaks[pier]:.0f} t (along the bridge "
                          f"{along_across[pier][0]:.0f} t, across it {along_across[pier][1]:.0f} t)" for pier in PIERS)
                      + f", ratio {ratio:.2f} (the FEM of {cited(BRIDGE)}, Fig. 4: {fem_pier2:.0f} t / "
                      f"{fem_pier3:.0f} t = {fem_pier2 / fem_pier3:.2f}); "
                      f"the restrainers' peak tension {peaks['restrainers']:.0f} t",
                      *([lateral_text(lateral)] if scene.undamaged else [])])


def peak_shear_along_across(record):
    """A pier's largest mid-height shear along the bridge (x) and across it (y), each on its own
    (t), from its SectionRecord."""
    if not len(record.force):
        return [0.0, 0.0]
    return [float(np.abs(record.force[:, axis]).max()) / TONNE_FORCE for axis in (0, 1)]


def forces_text(at_failure):
    def tonnes(value):
        return f"{value:.0f} t" if value is not None else "-"

    lines = ["forces at failure (piers: shear at mid-height; restrainers: tension), against the strengths assigned:",
             f"{'member':14s} {'strength':>9s} {'at 1st failure':>15s} {'largest to 10 %':>16s}"]
    for name, entry in at_failure.items():
        lines.append(f"{name:14s} {tonnes(entry['assigned_t']):>9s} {tonnes(entry['at_first_failure_t']):>15s} "
                     f"{tonnes(entry['largest_before_10pc_t']):>16s}")
    return "\n".join(lines)


def loads_text(loads):
    """What the piers carried when their first spring failed, and the strength of their weaker
    end section under those loads (pier_interaction)."""
    return "\n".join(f"{pier} at its first failure ({entry['time_s']:.2f} s): mid-height shear {entry['shear_t']:.0f} t, "
                     + section_loads_clause(entry) + f"; {debris_clause(entry)}" for pier, entry in loads.items())


def debris_clause(entry):
    """The debris force on a pier at its first failure (debris_at_failure), as a clause."""
    return (f"debris (elements neither the column's, its footing's nor the deck's over it) pressed on the column with "
            f"{entry['debris_t']:.0f} t then, {entry['largest_debris_after_t']:.0f} t at most in the "
            f"{DEBRIS_WINDOW:g} s after")


def section_loads_clause(entry):
    """The part of a pier's loads at its first failure (a pier_interaction entry) that its pore
    springs carried, and their strength under those loads, as a clause."""
    span = f"{entry['shear_span_m']:.1f} m" if entry["shear_span_m"] is not None else "-"
    strength = f"{entry['strength_t']:.0f} t" if entry["strength_t"] is not None else "-"
    return (f"{entry['pore_shear_t']:.0f} t of it in the pore springs (the rest in the element springs of touching "
            f"elements), their axial load {entry['pore_axial_t']:.0f} t; at the {entry['end']} "
            f"({'where its first spring failed' if entry['end_failed_first'] else 'its weaker end'}) their moment / "
            f"shear {span} (double curvature: {entry['double_curvature_m']:.1f} m); with their shear shared evenly, "
            f"the first of them would fail (eq. 6) at {strength} of it; the most loaded of them at mid-height carried "
            f"{entry['mid_height_peak_share']:.1f} times an even share")


def pier3_text(state):
    verdict = "standing" if state["standing"] else "not standing"
    when = state["largest_debris_at_s"]
    debris = f", at {when:.2f} s" if when is not None else ""
    return (f"pier 3 at the end: {100 * state['intact']:.0f} % of its springs intact, its top "
            f"{state['top_moved_m']:.1f} m from its place: {verdict} (standing: at least "
            f"{100 * STANDING_INTACT:.0f} % intact and the top within {STANDING_TOP_MOVED:g} m); the largest "
            f"force of debris on its column {state['largest_debris_t']:.0f} t{debris}")


class BridgeScene(Scene):
    name = "bridge"
    help = f"the SR-14 / I-5 south-end frame of {cited(BRIDGE)} under gravity and 3 Hz shaking"
    parameters = Bridge
    input_name = "in.bridge"
    run_help = "also run it and print the failure sequence"
    written = "failure-sequence.json, intact-springs.png, member-forces.png, elevation.png, snapshots.png, log.bridge"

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
        mass = springs.mass * geometry.densities() / params.rho
        return SpringNetwork(geometry.points, pairs, kn, ks, springs, mass,
                             geometry.fixed(), 3)
