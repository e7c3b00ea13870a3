"""2D concrete frames of "Simulation of concrete frame collapse due to dynamic loading" (the
frame paper) and "Simulation of collapse of structures due to earthquakes using the extended
distinct element method" (the collapse paper) shaken into their collapse modes.

A frame is a plane of disks on a square grid of spacing d (the element diameter), two elements
across every column and beam section, as in the frame paper (Case 2); --across N with a finer
element keeps the sections and refines them (the report's resolution check). Per unit thickness
out of plane, like every 2D EDEM model. Rows from the ground up: one fixed footing row, then per
story the column rows and `across` rows of floor beam. Pore springs join nearest neighbours (a square
lattice); each belongs to a member (bond type): the foundation, the columns of each story,
each floor, and the kinds' special members (the Cypress viaduct's hinges). Members get
concrete strengths times a factor, which is how the kinds differ:

  pancake      5 stories, 3 bays, columns weaker upwards (frame paper Fig. 3, collapse paper Fig. 9)
  soft-story   5 stories, 3 bays, a taller and weaker first story under braced stories (the
               columns and floors above 3 times as strong) (collapse paper Fig. 7)
  weak-floor   7 stories, 3 bays, a weak fourth story under and over braced stories, shaken at
               0.9 g (collapse paper Fig. 6)
  slender      12 stories, 1 bay of 3.2 m, strong columns on weak anchors that crack, so that
               the frame rocks on its footing (collapse paper Fig. 5)
  tumbling     12 stories, 2 bays, the fourth story weak along one column line, the columns
               and floors above it 3 times as strong (Hyatt Terrace type, collapse paper Fig. 8)
  cypress      double deck, 1 bay of 10 m, weak hinges (strength factor 0.2) at the bottom ends
               of the upper-deck columns, strong girders and lower columns, shaken at 0.5 g
               (collapse paper Fig. 4)

The floors carry the slabs' weight: floor elements are `floor_mass` times heavier. The input
wave is a horizontal sine at the frame's first sway frequency (modes.Structure), so that it
excites resonance (the frame paper, Case 2: "the input seismic waves ... excite resonance of
the model"), of 0.4 g (the weak-floor frame 0.9 g, the Cypress viaduct 0.5 g, below) for 6 s,
ended at the nearest zero of its acceleration (whole half periods), the frame's modes near it
damped at 2 % of critical (the equation of motion's C_i, materials.STRUCTURAL_DAMPING; the
springs' dashpots alone damp them at 0.01 % or less). The amplitudes of the other kinds were
chosen before the damping, and with it they keep their mode at the defaults, their collapses up
to a few seconds later; the weak-floor frame's amplitude was chosen again with the damping
(below). The run lasts the 6 s and AFTER_SHAKING = 6 s more: a collapse under way when the
ground stops goes on under gravity and is followed past its mode's criterion. The top of the
tallest frame (12 stories, 43 m) falls freely to the ground in 3 s, sqrt(2 h / g), and the
damping, on the velocity relative to the ground, slows a fall (damped at 1 Hz the same fall
takes 3.4 s; the slender frame's damping, at its 0.21 Hz, is a fifth of that, and the rigid
block the report sets beside it is undamped); a part that tips over rotates about its base
first, so it comes down later than a free fall. The slowest collapse measured, the finer
tumbling frame's (--element 0.2 --across 4), passed 30 deg at 9.7 s, 3.7 s after the sine (91 %
of its springs intact, rigid up to 10 deg), so 3 s more were too short for it: with them it had
tipped 24 deg at the run's end. The report judges the mode over the whole run.

The slender frame's resonance is another one. Once its anchors crack it stands on its footing
as a block and rocks (analysis/rocking.py, Housner's inverted pendulum), and a rocking block's
period grows with its amplitude: the frame rocks at 0.2 Hz and slower, while its elastic sway
is at 0.83 Hz. A sine at the sway frequency cannot overturn it: the rigid block of the frame's
masses rotates 1.2 deg at most under 0.4 g there, 0.8 deg under 0.8 g, against an overturning
angle alpha of 5.1 deg, and the EDEM frame tilts as little (1 deg at 0.4 g, 0.8 deg at 0.8 g).
Its sine is therefore at the block's free rocking frequency at a fifth of alpha
(ROCKING_AMPLITUDE), 0.21 Hz: long-period ground motion, as soft basins and near-fault pulses
bring, of 0.25 g (a peak ground velocity near 2 m/s, as in the strongest near-fault records)
for 12 s (and 6 s more). The report gives the rigid block's response beside the frame's.

A soft first story is an open one (shops, parking) under stories that infill walls brace: the
soft-story frame's columns and floors above the first story are UPPER_PART_BRACING times as
strong. Without that, the upper stories, as strong as a bare frame's, broke up in their fall
onto the crushed first story (26 % of their springs intact, before concrete's crushing was
modelled); braced, they come down on it
largely intact, as in the collapse paper's Fig. 7 and Photo 3.

A weak middle floor is the same open story higher up (a floor of shops, offices or parking among
walled ones): the weak-floor frame's other stories are braced too, and its fourth story's
columns are a tenth of theirs. Unbraced, the upper part fell onto its weak story and the bare
stories 3, 5 and 2 were crushed (33 % of the springs intact above story 4, 15 % below):
fracture did not concentrate. Braced, the weak story's columns crack through at every amplitude, and what
brings the stories above down onto them is the shaking: at 0.4 g floor 3 bends down under
them instead, at 0.5 g story 4 comes down to 48 % of its clear height only after 5 s, at 0.6-0.8 g to
26-47 % within 1.6 s, the other stories keeping 95-97 % of their springs. Those runs were
undamped. With the modes damped (2 %) 0.7 g became marginal: story 4 crushed at 2.4 s in one
run and not at all in another that differed only in the damping force's rounding. At 0.8 g it
was not crushed on 1 rank and crushed at 1.7 s on 2; at 0.9 g crushed at 1.5 s on 1 and on 2
ranks, at 1.0 g at 1.8 s, the other stories keeping 96-97 % of their springs (one run each).
The collapse paper gives no amplitude; this frame's sine is 0.9 g (WEAK_FLOOR_AMPLITUDE), the
smallest that crushed it in every run (2 of 2), within the strongest records' peaks (Northridge's
reached 0.9 g and more near the fault; the bridge paper's record has peaks above 0.5 g).

The tumbling frame's upper part tips as a block only where it is stronger than the stories
below it. With every story's members alike it racks and cracks first: it passed 30 deg with 22 %
of its springs intact, and was a rigid block (collapse_modes.RIGID) up to 1 deg only (before
concrete's crushing was modelled). Its
members 3 times as strong (UPPER_PART_BRACING) stand for what braces a building's upper floors
(infill walls, partitions): our choice, as the collapse paper gives no strengths. Then the
stories below give way and the part above tips as a block, rigid up to 11 deg, then deforming
as it comes down; it passes 30 deg with 83 % of its springs intact.

The Cypress viaduct's upper columns stood on hinges at the tops of short pedestals over the
lower deck, and these joints, short of ties, failed in shear: the upper deck came down onto the
lower one, its columns falling aside. The frame's hinges are that joint: the upper columns'
springs within a section's depth of the lower deck (the pedestal) and their joints with it, of
strength factor CYPRESS_HINGES = 0.2 (as every member's factor: on its tensile, shear and
compressive strengths and its bars' yield). The collapse paper gives no strengths; what the
mode needs was measured at 0.4 g, the other members of factor 1 unless named:
  - hinges only at the joints (their row of springs), factor 0.15: they crack under the frame's
    own weight (a hinge passes no moment) and the upper portal stands on them, their bars
    holding it;
  - the same hinges without bars: the portal is a mechanism; it racks sideways and its deck falls
    beside the lower deck (the upper story's clear height -35 %), pulling the lower frame down;
  - those hinges (0.15, barred) under brittle upper columns (0.2-0.5) and girders of 3: the
    columns shatter and the deck comes down, but the lower deck breaks under it and the lower
    story is crushed (down to 11 % of its clear height); upper columns of 0.3 give way under
    the frame's own weight (within 5 s, unshaken);
  - hinges with their pedestals at 0.15, girders and lower columns of 3: unshaken, they crack
    under the frame's own weight and the portal racks 1.4 m within 5 s. At 0.2 nothing fails
    over 9 s unshaken.
So the deck girders and the lower columns have the factor CYPRESS_GIRDERS_AND_LOWER_COLUMNS = 3:
the lower columns carry both decks and the girders the decks' slabs over the 10 m bay, sections
deeper than the two elements that every member has here; the lower girder and columns take the
upper deck's fall, and the upper girder comes down whole. Shaken at 0.4 g the portal racks and
its deck slides over the lower deck's end (6.1-6.6 s, on one or two ranks) and hangs off it. At
CYPRESS_AMPLITUDE = 0.5 g (within the strongest records' peaks, as the bridge paper's record has)
the pedestals break and the deck comes down onto the lower one 2.6-2.7 s after the shaking
starts and rests on it, its columns falling aside and the lower story standing, on one or two
ranks. The finer frame's pedestals crack through but hold the deck (the upper story at 97 % of
its clear height, at 0.5, 0.6 and 0.7 g alike): the report's resolution section gives it.

The strengths are per area of section (the tensile strength as the springs' critical strain,
the shear and compressive strengths and the bars per element face), and the masses per area, so a finer frame
(--element 0.2 --across 4) has the same sections, masses and capacities in tension, shear and
steel. What changes with the rows is bending: a section of n rows of springs bends as n lumped
fibres, with (1 - 1/n^2) of the continuous section's bending stiffness (0.75 at two rows, 0.94
at four) and, its outer rows failing at the tensile strength, a cracking moment (n + 1) / n
times the continuous section's (1.5 at two rows, 1.25 at four). The finer frames' first sway
mode is 6-15 % faster (the bending stiffness alone would give up to 12 %; their sine follows),
and their members crack at a lower moment: the report's resolution section gives what that
does to each collapse.

The pore springs are the frame paper's two-stage springs (bond_style edem two-stage yes): a
failed spring cracks and keeps resisting compression and, by friction, shear, as the frame
paper introduced for collapsing concrete; --no-two-stage removes it instead. The compression
a spring resists, intact or cracked, ends at concrete's compressive strength (`compression`,
30 MPa on the spring's face, times the member's strength factor; crushing_force): the
papers' springs have no such limit, and without it a cracked column carried any load, the
impact of a falling story included. In the default frames it crushes 140-460 springs (the Cypress
viaduct a few), most of them in the debris of a collapse, and changes no collapse mode. Loose elements
touch as concrete debris (materials.Debris: friction and rolling resistance), so that rubble
heaps up instead of flowing. The report tests the collapse paper's mode of the kind
(analysis/collapse_modes.py, its criterion printed beside the verdict, on the positions every
0.1 s: POSITIONS_EVERY, the resolution of its times) and gives the sizes of
the pieces left at the end (analysis/fragments.py).
"""
import json
import math
import pathlib
from dataclasses import asdict, dataclass, replace

import numpy as np
from scipy.spatial import cKDTree

from .. import lammps_input as w
from .. import checkpoints, lammps_run, lattices, materials
from ..analysis import collapse_modes, fragments, members, modes, rocking
from ..edem_outputs import spring_count
from ..errors import ParameterError
from ..lammps_data import write_elements
from ..materials import G
from ..output import staged_folder, write_run_line
from ..papers import COLLAPSE, FRAME, cited
from ..scene import Scene, SpringNetwork, parameter, restart_every_option

FREE, GROUND, FLOOR = 1, 2, 3      # atom types: floor elements are heavier (the slabs)
ROCKING_AMPLITUDE = 0.2            # a rocking frame's sine: its free rocking frequency at this share of alpha
UPPER_PART_BRACING = 3.0           # strength factor of braced stories (tumbling, soft-story, weak-floor: the module doc)
WEAK_FLOOR_AMPLITUDE = 0.9         # g: what brings the braced stories down onto the weak floor, damped (the module doc)
CYPRESS_HINGES = 0.2               # strength factor of the Cypress viaduct's hinges and their pedestals (the module doc)
CYPRESS_GIRDERS_AND_LOWER_COLUMNS = 3.0   # ... of its deck girders and lower columns: they take the upper deck's fall
CYPRESS_AMPLITUDE = 0.5            # g: what brings its upper deck down to rest on the lower one (the module doc)
AFTER_SHAKING = 6.0                # s the run goes on after the sine: the slowest mode measured is seen (the module doc)
POSITIONS_EVERY = 0.1              # s between the positions the modes are judged on, at most: their times' resolution

# what every kind has unless it says otherwise: story height and bay (m), first-story height
# factor, strength factors of the foundation, the hinges and each floor (None: 1), the weak column line (story from 1,
# column line from 0, factor), floor mass factor, the shaking: the sine's amplitude (g), how
# long it lasts (s; the run lasts AFTER_SHAKING more) and the resonance it excites ("sway": the first sway mode;
# "rocking": see the module's doc)
DEFAULT_LAYOUT = {"story": 3.6, "bay": 6.4, "first_story": 1.0, "foundation": 1.0, "hinges": None, "floors": None,
                  "weak_line": None, "floor_mass": 3.0, "steel_ratio": 0.01, "amplitude_g": 0.4, "shaking": 6.0,
                  "resonance": "sway"}
# kind: stories, bays, the column strength factor of each story (from the ground), and what
# differs from DEFAULT_LAYOUT
THERMO = ("step", "time", spring_count("intact"), spring_count("tension"), spring_count("shear"), "cpuremain")
POSITIONS = ("id", "type", "x", "y")
KINDS = {
    # the collapse paper: pancakes happen "when pillars and walls are weak; for instance, when
    # they are composed of brick masonry": unreinforced
    "pancake": dict(stories=5, bays=3, columns=(1.0, 0.75, 0.55, 0.4, 0.3), steel_ratio=0.0),
    # an open ground floor under stories that walls brace (UPPER_PART_BRACING)
    "soft-story": dict(stories=5, bays=3, columns=(0.35,) + (UPPER_PART_BRACING,) * 4,
                       floors=(UPPER_PART_BRACING,) * 5, first_story=1.6),
    # a weak fourth story among braced ones (UPPER_PART_BRACING)
    "weak-floor": dict(stories=7, bays=3, columns=(UPPER_PART_BRACING,) * 3 + (0.3,) + (UPPER_PART_BRACING,) * 3,
                       floors=(UPPER_PART_BRACING,) * 7, amplitude_g=WEAK_FLOOR_AMPLITUDE),
    "slender": dict(stories=12, bays=1, bay=3.2, columns=(3.0,) * 12, foundation=0.3, amplitude_g=0.25, shaking=12.0,
                    resonance="rocking"),
    # the part above the weak story braced (UPPER_PART_BRACING): it tips as a block
    "tumbling": dict(stories=12, bays=2, columns=(1.0,) * 4 + (UPPER_PART_BRACING,) * 8,
                     floors=(1.0,) * 3 + (UPPER_PART_BRACING,) * 9, weak_line=(4, 0, 0.2)),
    # weak hinges on their pedestals over a strong lower frame (CYPRESS_HINGES, CYPRESS_GIRDERS_AND_LOWER_COLUMNS)
    "cypress": dict(stories=2, bays=1, bay=10.0, story=(7.6, 6.0), columns=(CYPRESS_GIRDERS_AND_LOWER_COLUMNS, 1.0),
                    floors=(CYPRESS_GIRDERS_AND_LOWER_COLUMNS,) * 2, hinges=CYPRESS_HINGES, amplitude_g=CYPRESS_AMPLITUDE),
}


@dataclass
class Frame:
    kind: str = parameter("pancake", "", "pancake, soft-story, weak-floor, slender, tumbling or cypress "
                          "(see the module's doc)", choices=sorted(KINDS))
    element: float = parameter(0.4, "m", "element diameter (a column or beam section is --across elements deep)")
    across: int = parameter(2, "", "elements across a column or beam section, even (the frame paper: 2); its "
                            "depth is across x element, so --element 0.2 --across 4 refines the default frame")
    story_height: float = parameter(None, "m", "floor to floor", type=float)
    bay: float = parameter(None, "m", "column axis to column axis", type=float)
    E: float = 30e9
    nu: float = 0.2
    rho: float = 2400.0
    tension: float = 8.0e6           # Pa: effective tensile strength of a reinforced member
    shear: float = 6.0e6             # Pa
    # Pa: concrete's compressive strength: a spring, intact or cracked, is crushed past it
    compression: float = 30.0e6
    # the reinforcement that holds a cracked spring together (see member_table)
    steel_ratio: float = parameter(None, "", "reinforcement per spring's area, each row of a member "
                                   "(0: plain concrete or masonry, cracked springs carry no tension; "
                                   "the kinds: 0.01, pancake 0)", type=float)
    steel_modulus: float = 200e9     # Pa
    steel_yield: float = 400e6       # Pa
    steel_rupture: float = 0.1       # rupture strain of reinforcing bars (ductile grades: 7.5 % and more)
    mu: float = 0.5                  # the pore springs' Coulomb friction (shear strength C + mu N)
    rolling_mu: float = parameter(materials.Debris().rolling_mu, "", "rolling friction of loose elements "
                                  "(materials.Debris; 0: free rolling)")
    floor_mass: float = None         # floor elements' mass factor (None: the kind's)
    damping: float = 0.05
    modal_damping: float = parameter(materials.STRUCTURAL_DAMPING, "", "damping of the frame's modes near the "
                                     "sine's frequency, a share of critical (the equation of motion's C_i; "
                                     "materials.STRUCTURAL_DAMPING)")
    safety: float = 0.2
    amplitude_g: float = parameter(None, "g", "horizontal sine amplitude (the kinds: 0.4, weak-floor 0.9, cypress 0.5, "
                                   "slender 0.25)",
                                   flag="--amplitude", type=float)
    duration: float = parameter(None, "s", "simulated time after settling", type=float,
                                none_means=f"the shaking and {AFTER_SHAKING:g} s more")
    shaking: float = parameter(None, "s", "how long the sine lasts, rounded to whole half periods (at least "
                               "two) and at most the duration (the kinds: 6, slender 12); the frame moves on under "
                               "gravity after it",
                               type=float)
    two_stage: bool = parameter(True, "", "cracked pore springs keep compression and friction (the frame paper's "
                                "two stages); --no-two-stage: a failed spring is removed")
    settle_time: float = 0.5         # s of damped settling under gravity first
    restart_every: float = restart_every_option()

    def validate(self):
        if self.kind not in KINDS:
            raise ParameterError(f"unknown frame {self.kind!r} (choose from {', '.join(KINDS)})")
        materials.Material(self.E, self.nu, self.rho)
        materials.check_damping(self.modal_damping)
        self.debris()
        checkpoints.check_every(self.restart_every)
        # even: half a section is whole elements (cells), and the bars spread over the rows keep
        # the faces' lever arm (reinforcement)
        if isinstance(self.across, bool) or not isinstance(self.across, int) or self.across < 2 or self.across % 2:
            raise ParameterError(f"across = {self.across!r} must be an even whole number of elements, at least 2")
        if self.steel_ratio is not None and not self.steel_ratio >= 0:
            raise ParameterError(f"steel_ratio = {self.steel_ratio} must be >= 0")
        for name in ("element", "story_height", "bay", "duration", "shaking", "amplitude_g", "floor_mass"):
            value = getattr(self, name)
            if value is not None and not value > 0:
                raise ParameterError(f"{name} = {value} must be > 0")
        if self.shaking is not None and self.duration is not None and self.shaking > self.duration:
            raise ParameterError(f"shaking = {self.shaking:g} s must be at most the duration ({self.duration:g} s)")
        layout = self.layout()
        story = min(np.atleast_1d(layout["story"]))
        if story < 2 * self.section() or layout["bay"] < 2 * self.section():
            raise ParameterError(f"sections of {self.across} x {self.element} m are too deep for stories of {story} m "
                                 f"and bays of {layout['bay']} m (a clear span at least as deep as the section)")

    def section(self):
        """Depth of the columns and beams (m)."""
        return self.across * self.element

    def cells(self, length):
        """Grid cells along a story's height or a bay: the length rounded to half sections, so
        that a finer frame (more elements across the same section) rounds it as the default's
        two elements do."""
        return round(2.0 * length / self.section()) * (self.across // 2)

    def debris(self):
        """How the broken elements touch: concrete debris (materials.Debris)."""
        return materials.Debris(rolling_mu=self.rolling_mu)

    def layout(self):
        """The kind's layout with this frame's story height, bay, floor mass, reinforcement and
        shaking where given; "duration": the run after settling (the shaking and AFTER_SHAKING
        unless given)."""
        given = {"story": self.story_height, "bay": self.bay, "floor_mass": self.floor_mass,
                 "steel_ratio": self.steel_ratio, "amplitude_g": self.amplitude_g, "shaking": self.shaking}
        layout = {**DEFAULT_LAYOUT, **KINDS[self.kind], **{k: v for k, v in given.items() if v is not None}}
        return {**layout, "duration": layout["shaking"] + AFTER_SHAKING if self.duration is None else self.duration}


class FrameGeometry:
    """Grid cells of the frame: points, atom types and each element's part."""

    def __init__(self, frame):
        layout = frame.layout()
        d, across = frame.element, frame.across
        self.frame, self.layout, self.d = frame, layout, d
        stories = layout["stories"]
        story = layout["story"]
        heights = list(story) if isinstance(story, tuple) else [story] * stories
        heights[0] *= layout["first_story"]
        self.rows = [max(2 * across, frame.cells(h)) for h in heights]    # rows per story, `across` of them beam
        self.bay_cells = max(2 * across, frame.cells(layout["bay"]))
        self.width_cells = layout["bays"] * self.bay_cells + across
        self.cells = {}                                            # (i, k) -> (part, story, line)
        foot = set()       # cells of the upper stories' columns within a section's depth of the floor below
        for i in range(-1, self.width_cells + 1):
            self.cells[(i, 0)] = ("ground", -1, -1)
        bottom = 1
        for s, rows in enumerate(self.rows):
            for k in range(bottom, bottom + rows - across):
                for line in range(layout["bays"] + 1):
                    for i in range(line * self.bay_cells, line * self.bay_cells + across):
                        self.cells[(i, k)] = ("column", s, line)
                        if s > 0 and k < bottom + across:
                            foot.add((i, k))
            for k in range(bottom + rows - across, bottom + rows):
                for i in range(self.width_cells):
                    self.cells[(i, k)] = ("floor", s, -1)
            bottom += rows
        keys = sorted(self.cells)
        self.points = np.array([(i * d, k * d, 0.0) for i, k in keys])
        self.part = [self.cells[key] for key in keys]
        self.column_foot = np.array([key in foot for key in keys])
        kind = np.array([p[0] for p in self.part])
        self.types = np.where(kind == "ground", GROUND, np.where(kind == "floor", FLOOR, FREE))
        self.story = np.array([p[1] for p in self.part])
        self.kind = kind

    def member_names(self):
        n = self.layout["stories"]
        names = ["foundation"] + [f"story {s + 1} columns" for s in range(n)] + [f"floor {s + 1}" for s in range(n)]
        if self.layout["hinges"] is not None:
            names.append("hinges")
        return names

    def springs(self):
        """(pairs, member index) of the nearest-neighbour pore springs."""
        names = self.member_names()
        pairs = cKDTree(self.points).query_pairs(1.05 * self.d, output_type="ndarray")
        result = []
        for i, j in pairs:
            member = self._member(i, j, names)
            if member is not None:
                result.append((i, j, member))
        result = np.array(result, dtype=int)
        return result[:, :2], result[:, 2]

    def _member(self, i, j, names):
        a, b = self.part[i], self.part[j]
        kinds = {a[0], b[0]}
        if kinds == {"ground"}:
            return None
        if "ground" in kinds:
            return names.index("foundation")
        if kinds == {"floor"}:
            return names.index(f"floor {a[1] + 1}") if a[1] == b[1] else None
        if self.layout["hinges"] is not None and self._in_hinge(i, j):
            return names.index("hinges")
        column = a if a[0] == "column" else b
        return names.index(f"story {column[1] + 1} columns")

    def _in_hinge(self, i, j):
        """Whether the spring i-j is in the hinge at the bottom end of an upper-deck column: the
        column's foot (a section's depth above the floor below it, the pedestal the hinge is on)
        and its joint with that floor."""
        feet = [k for k in (i, j) if self.column_foot[k]]
        if len(feet) != 1:
            return len(feet) == 2
        foot, other = self.part[feet[0]], self.part[j if feet[0] == i else i]
        return other[0] == "floor" and other[1] == foot[1] - 1

    def strength_factors(self):
        """{member name: factor on the tensile and shear strength}, and the weak column line."""
        layout = self.layout
        factors = {"foundation": layout["foundation"]}
        for s, factor in enumerate(layout["columns"]):
            factors[f"story {s + 1} columns"] = factor
            factors[f"floor {s + 1}"] = layout["floors"][s] if layout["floors"] else 1.0
        if layout["hinges"] is not None:
            factors["hinges"] = layout["hinges"]
        return factors

    def weak_line_pairs(self, pairs):
        """Springs of the weak column line (tumbling): (mask, factor) or (None, 1)."""
        if self.layout["weak_line"] is None:
            return None, 1.0
        story, line, factor = self.layout["weak_line"]
        a = np.array([self.part[i][1:] for i in pairs[:, 0]])
        b = np.array([self.part[j][1:] for j in pairs[:, 1]])
        on_line = ((a[:, 0] == story - 1) & (a[:, 1] == line)) | ((b[:, 0] == story - 1) & (b[:, 1] == line))
        return on_line, factor


def frame_springs(frame):
    material = materials.Material(frame.E, frame.nu, frame.rho)
    return materials.springs_for(material, 0.5 * frame.element, 2, 1.0, 1.0, frame.damping, frame.safety)


def member_table(frame, geometry, springs, pairs, spring_members):
    """Bond types: one per member, and the weak line (if any) as one more type. Returns
    (bond type of each spring, [(name, PoreCoefficients)])."""
    names = geometry.member_names()
    factors = geometry.strength_factors()

    def coefficients(name, factor):
        # beta from the tensile strength on a section of one element (d per unit thickness)
        pore = replace(w.pore_coefficients(springs, 1.0 + factor * frame.tension / springs.kn_pore,
                                           factor * frame.shear * frame.element, repr(frame.mu)),
                       crush=f"{factor * crushing_force(frame, springs):.6g}")
        steel = frame.layout()["steel_ratio"]
        # the bars hold cracks, which only two-stage springs keep (bond_style edem's check)
        return (name, replace(pore, **reinforcement(frame, steel, factor)) if steel > 0 and frame.two_stage else pore)

    table = [coefficients(name, factors[name]) for name in names]
    types = spring_members + 1
    weak, factor = geometry.weak_line_pairs(pairs)
    if weak is not None:
        table.append(coefficients("weak column line", factor))
        types = np.where(weak, len(table), types)
    return types, table


def crushing_force(frame, springs):
    """bond_coeff crush of a member of strength factor 1: the pore spring's share of the force
    that crushes a face of concrete, `compression` x element. The elements of a frame touch
    where their springs are at rest, so in compression the element spring (k_e) and the pore
    spring (k_p) carry the face's force together (K_N = k_e + k_p, eq. 9 of "Three dimensional
    extended distinct element method applied to bridge collapse analysis"), the pore spring
    k_p / (k_e + k_p) of it."""
    share = springs.kn_pore / (springs.kn_pore + springs.kn_element)
    return share * frame.compression * frame.element


def reinforcement(frame, steel_ratio, factor):
    """bond_coeff's steel keywords of a member whose strength is `factor` times the frame's.
    Each row of springs along a member holds an area of steel_ratio x d per unit thickness over
    the spring's length d, so k_s = steel_ratio E_s and F_y = steel_ratio d f_y; a weak member's
    bars yield at `factor` times that force (their stiffness is the same). With two rows (the
    frame paper's sections) the rows are the member's faces, each with steel_ratio of the
    section's half; with an even number of rows the same steel spreads over them, and its mean
    lever arm about the section's axis stays a quarter of the depth, so the section's plastic
    moment and axial capacity do not change with the resolution (its cracked bending stiffness,
    the sum of A y^2, is 1.25 times the two rows' at four, and its outer bars yield first at
    0.83 of the two rows' moment). Before a spring
    cracks its kn stands for concrete and steel together; after, the bars keep the crack's
    faces together until they rupture (the frame paper's reinforced specimen, Fig. 2b)."""
    steel = materials.Steel(frame.steel_modulus, frame.steel_yield, frame.steel_rupture)
    return steel.keywords(steel_ratio * frame.element, frame.element, factor)


def first_frequency(frame, geometry, springs, pairs):
    """First sway frequency (Hz) and omega_max / 2 pi of the gravity-loaded frame."""
    mass = frame_mass(geometry, springs)
    structure = modes.Structure(geometry.points, pairs, springs.kn_pore, springs.ks_pore, springs.kn_element,
                                springs.ks_element, mass, 0.5 * frame.element, geometry.types == GROUND)
    return structure.first_sway_frequency(), structure.highest_frequency()


def rocking_block(frame, geometry, springs):
    """The frame standing free on its footing as a rigid block (rocking.RockingBlock): its
    elements' masses and disks' inertia, rocking on the outer edges of its bottom row, on the
    ground wall's plane (y = d / 2)."""
    standing = geometry.types != GROUND
    points = geometry.points[standing, :2] - [0.0, 0.5 * frame.element]
    mass = frame_mass(geometry, springs)[standing]
    r = 0.5 * frame.element
    corners = (points[:, 0].min() - r, points[:, 0].max() + r)
    return rocking.RockingBlock.of_body(points, mass, 0.5 * mass * r ** 2, corners)


def sine_frequency(frame, geometry, springs, sway):
    """(the input sine's frequency in Hz, the rigid block or None): the first sway mode's, or a
    rocking frame's free rocking frequency at ROCKING_AMPLITUDE of its overturning angle (the
    module's doc) with the block it comes from."""
    if geometry.layout["resonance"] != "rocking":
        return sway, None
    block = rocking_block(frame, geometry, springs)
    return block.frequency_at(ROCKING_AMPLITUDE), block


def sine_seconds(layout, frequency):
    """How long the sine at `frequency` lasts: all the run if the layout's shaking is as long;
    else that shaking rounded to whole half periods, so that it ends at a zero of its
    acceleration (lammps_input.shaken_run), and at least a period, the ramp of its envelope,
    during which the half periods do not end at zeros."""
    if layout["shaking"] >= layout["duration"]:
        return layout["duration"]
    half_period = 0.5 / frequency
    return min(layout["duration"], max(2, round(layout["shaking"] / half_period)) * half_period)


def rigid_block_response(block, layout, sway, frequency):
    """{"scene", "sway": rocking.Rocking} of the rigid block under the scene's sine and under the
    same sine at the elastic sway frequency, each lasting as sine_seconds rounds the layout's
    shaking at its own frequency (so that it too ends at a zero of its acceleration): what
    Housner's model predicts for the frame, overturned past the tilt the slender mode's
    criterion takes (collapse_modes.OVERTURNED)."""
    duration, amplitude = layout["duration"], layout["amplitude_g"] * G

    def sine(f):
        ramped, shaking = rocking.ramped_sine(f, amplitude, 1.0 / f), sine_seconds(layout, f)
        return lambda t: ramped(t) if t < shaking else 0.0
    return {label: block.response(sine(f), duration, overturn=math.radians(collapse_modes.OVERTURNED))
            for label, f in (("scene", frequency), ("sway", sway))}


def positions_every(nsteps, dt):
    """Steps between the positions dumped (frames.dump): POSITIONS_EVERY, and 60 dumps in a
    shorter run."""
    return max(1, min(nsteps // 60, round(POSITIONS_EVERY / dt)))


def frame_script(frame, geometry, springs, table, sine, production, longest_spring):
    """The frame's input; sine: (its first sway mode's frequency, the sine's, in Hz, and how
    long the sine lasts, s); longest_spring: the longest of the data's springs."""
    sway, frequency, shaking = sine
    nsteps = production.steps
    d = frame.element
    settle = round(frame.settle_time / springs.dt)
    contact = w.debris_contact(springs, frame.debris())
    skin = 0.2 * d
    ghosts = w.spring_ghosts(longest_spring, [pore for _, pore in table], frame.two_stage, skin)
    lines = [f"# {frame.kind} frame, generated by edemgen frame: {json.dumps(asdict(frame))}",
             *w.preamble(2, "s s p", ghosts), w.read_data("frame.data", specials_per_atom=30),
             w.density(repr(frame.rho), 2, f"type {FREE}"), w.density(repr(frame.rho), 2, f"type {GROUND}"),
             w.density(repr(frame.rho * geometry.layout["floor_mass"]), 2, f"type {FLOOR}"),
             *w.pair_edem(contact), w.neighbor(f"{skin:.6g}"),
             w.bond_style(w.two_stage(frame.two_stage) + w.failure_log(production.log_every))]
    lines += [w.bond_coeff(t, pore, name) for t, (name, pore) in enumerate(table, start=1)]
    lines += [w.command("group", f"ground type {GROUND}"), w.command("group", f"free type {FREE} {FLOOR}"),
              *w.integrate("free", 2), w.gravity("free", 2),
              # debris lands on the ground: a wall at the footing's top, with the element springs' law
              w.ground_wall("floor", "free", contact, "yplane", f"{0.5 * d:.6g}"),
              w.spring_counts(), *w.thermo(max(1, nsteps // 30), *THERMO), w.timestep(springs.dt),
              # 1. damped settling under the frame's own weight, critical for its first mode
              w.command("fix", "settle free viscous", f"{2.0 * springs.mass * 2.0 * math.pi * sway:.6g}"),
              w.run(settle), w.command("unfix", "settle"), w.command("velocity", "free set 0 0 0"),
              w.command("reset_timestep", 0),
              # 2. the horizontal sine at the resonance (the first sway mode's, or the rocking one's)
              w.excite_sine("free", f"{frequency:.6g}", (f"{geometry.layout['amplitude_g'] * G:.6g}", 0, "NULL"),
                            f"{1.0 / frequency:.6g}"),
              *w.mass_damping("free", frame.modal_damping, frequency,
                              {FREE: springs.mass, FLOOR: springs.mass * geometry.layout["floor_mass"]}),
              w.run(0, "post no"),
              *production.lines(),
              *w.failure_log_dump("failures", production.log_every),
              *w.viewer_dumps(max(1, nsteps // 24)),
              w.positions_dump(positions_every(nsteps, springs.dt), POSITIONS),
              *w.snapshot_images(max(1, nsteps // 12), "zoom 1.6 size 900 900", 4)]
    lines += production.chunked(w.shaken_run(nsteps, springs.dt, shaking))
    return "\n".join(lines) + "\n"


def generate(frame, outdir):
    frame.validate()
    geometry = FrameGeometry(frame)
    springs = frame_springs(frame)
    pairs, spring_members = geometry.springs()
    types, table = member_table(frame, geometry, springs, pairs, spring_members)
    sway, highest = first_frequency(frame, geometry, springs, pairs)
    frequency, block = sine_frequency(frame, geometry, springs, sway)
    shaking = sine_seconds(geometry.layout, frequency)
    production = checkpoints.Production.of(round(geometry.layout["duration"] / springs.dt), springs.dt,
                                           frame.restart_every)
    with staged_folder(outdir) as staging:
        d = frame.element
        write_elements(staging / "frame.data", f"{frame.kind} frame ({cited(FRAME)}; {cited(COLLAPSE)})",
                       geometry.points, geometry.types, d, frame.rho, 3, 2 * d, (-0.5 * d, 0.5 * d), len(table), (types, pairs))
        (staging / "in.frame").write_text(frame_script(frame, geometry, springs, table, (sway, frequency, shaking), production,
                                                       lattices.longest_spring(geometry.points, pairs)))
        members.save(staging / "members.npz", pairs + 1, spring_members, geometry.member_names(),
                     points=geometry.points, story=geometry.story, kind=geometry.kind)
        summary = {"frame": asdict(frame), "elements": len(geometry.points),
                   "springs": {name: int((spring_members == m).sum()) for m, name in enumerate(geometry.member_names())},
                   "rows_per_story": geometry.rows, "first_sway_hz": sway, "sine_hz": frequency,
                   "shaking_s": shaking,
                   "rigid_block": asdict(block) if block else None,
                   "dt": springs.dt, "dt_limit_2_over_omega_max": 1.0 / (math.pi * highest),
                   "steps": production.steps, "bond_types": [row[0] for row in table]}
        (staging / "scene.json").write_text(json.dumps(summary, indent=2) + "\n")
        write_run_line(staging, "in.frame", f"the {frame.kind} frame under gravity and resonant shaking")
    return summary


# -- what the run shows --------------------------------------------------------------------------

def positions_by_step(outdir):
    """[(step, positions (N, 2) in atom ID order)] of frames.dump."""
    result = []
    for step, columns in lammps_run.read_dump_by_step(pathlib.Path(outdir) / "frames.dump"):
        order = np.argsort(columns["id"])
        result.append((step, np.c_[columns["x"], columns["y"]][order]))
    return result


def level_masks(story, kind):
    """The elements of each level from the ground up (FrameGeometry's story and kind): the
    footing row, then every floor."""
    return [kind == "ground"] + [(kind == "floor") & (story == s) for s in range(story.max() + 1)]


def level_centres(points, levels):
    """The centroid of each level's elements."""
    return np.array([points[level].mean(axis=0) for level in levels])


def clear_heights(points, levels):
    """Each story's clear height: from the top of the level below (the footing row, a floor)
    to the bottom of the level above, less an element diameter (their rows are elements'
    centres), for the initial points and the levels' element masks from the ground up."""
    diameter = np.diff(np.unique(points[levels[0], 0])).min()     # the footing row's spacing
    tops = np.array([points[level, 1].max() for level in levels[:-1]])
    bottoms = np.array([points[level, 1].min() for level in levels[1:]])
    return bottoms - tops - diameter


def clear_height_ratios(start, levels, vertical=False):
    """the levels' centres (level_centres) -> each story's clear height over its initial one
    (collapse_modes' story height ratio). The floors' faces follow their centroids: a floor
    keeps its depth, so the distance between two floors' centroids less their half depths
    (face_offsets) is the clear height between them. The distance, not its vertical part: a story
    racked sideways reads as taller than its floors' heights make it. vertical: the height of
    the floor above over the one below instead (negative once it is lower), what a deck that
    came down onto another one, or beside it, lost."""
    def apart(centres):
        steps = np.diff(centres, axis=0)
        return steps[:, 1] if vertical else np.linalg.norm(steps, axis=1)

    clear = clear_heights(start, levels)
    face_offsets = apart(level_centres(start, levels)) - clear

    def ratios(centres):
        return (apart(centres) - face_offsets) / clear
    return ratios


def floors_over_level_below(points, levels):
    """Whether each story's top floor is over the level below it: its centroid within the x
    extent of that level's elements and higher than that level's centroid (a floor that came
    down onto the one below, not beside or below it)."""
    centres = level_centres(points, levels)
    widths = [points[level, 0] for level in levels[:-1]]
    return np.array([x.min() <= above[0] <= x.max() and above[1] > below[1]
                     for x, below, above in zip(widths, centres[:-1], centres[1:])])


def collapse_history(outdir, dt, layout):
    """The measures of collapse_modes (CollapseHistory) of a frame run: story height ratios
    (of the clear height, between the floors' faces), the tilt above every level and the intact
    share of any part."""
    saved = np.load(pathlib.Path(outdir) / "members.npz")
    story, kind = saved["story"], saved["kind"]
    floors = level_masks(story, kind)
    story_ratios = clear_height_ratios(saved["points"][:, :2], floors)
    story_vertical_ratios = clear_height_ratios(saved["points"][:, :2], floors, vertical=True)
    times, ratios, vertical_ratios, over, tilts, snapshots = [], [], [], [], [], []
    for step, points in positions_by_step(outdir):
        snapshots.append(points)
        centres = level_centres(points, floors)
        times.append(step * dt)
        ratios.append(story_ratios(centres))
        vertical_ratios.append(story_vertical_ratios(centres))
        over.append(floors_over_level_below(points, floors))
        axes = centres[-1] - centres[:-1]          # from each level to the roof
        tilts.append(np.degrees(np.arctan2(np.abs(axes[:, 0]), axes[:, 1])))
    times, tilts = np.array(times), np.array(tilts)
    failures = {name: (total, failed_at) for name, total, failed_at in members.failure_times(outdir, dt)}

    def intact(part):
        total = sum(failures[name][0] for name in part)
        lost = sum(np.searchsorted(failures[name][1], times, side="right") for name in part)
        return 1.0 - lost / total

    def rigid_motion(level):
        """The part above level (its floor, counted from the ground, and everything higher)
        against a rigid motion of its places, over time."""
        part = ((kind == "floor") & (story >= level - 1)) | ((kind == "column") & (story >= level))
        start = saved["points"][part, :2]
        measures = np.array([collapse_modes.rigid_deviation(start, points[part]) for points in snapshots])
        return measures[:, 0], measures[:, 1]

    tilt_by_level = {level: tilts[:, level] for level in range(tilts.shape[1])}
    return collapse_modes.CollapseHistory(times, np.array(ratios), tilt_by_level, intact, layout["stories"],
                                          weak_story(layout), rigid_motion, np.array(vertical_ratios),
                                          np.array(over))


def weak_story(layout):
    """The kind's weak story (1-based): the weak column line's, or the one story weaker than
    the rest (the soft first story's too); None where the columns weaken upwards or are even."""
    if layout["weak_line"] is not None:
        return layout["weak_line"][0]
    columns = np.array(layout["columns"])
    weakest = int(np.argmin(columns))
    others = np.delete(columns, weakest)
    return weakest + 1 if len(others) and columns[weakest] < others.min() and np.ptp(others) == 0 else None


def paper_mode(outdir, dt, kind, layout, sequence):
    """The collapse paper's mode for this kind, tested on the run (collapse_modes)."""
    history = collapse_history(outdir, dt, layout)
    if kind == "cypress":
        return collapse_modes.cypress(history, sequence["hinges"]["lost_50pc_s"])
    return collapse_modes.MODES[kind](history)


def report(outdir, summary, layout, two_stage=True):
    """The frame run's failure sequence, collapse mode and pieces (collapse.json), and what the
    rigid block predicts where the frame rocks; returns the text."""
    outdir = pathlib.Path(outdir)
    dt, kind = summary["dt"], summary["frame"]["kind"]
    sequence = members.failure_sequence(outdir, dt)
    grid = np.linspace(0.0, layout["duration"], 301)
    members.plot_intact(outdir / "intact-springs.png", grid, members.intact_fraction(outdir, dt, grid),
                        f"{kind} frame: pore springs intact per member")
    mode = paper_mode(outdir, dt, kind, layout, sequence)
    pieces = final_pieces(outdir, layout["steel_ratio"] > 0 and two_stage)
    settling = settling_failures(outdir, sum(entry["springs"] for entry in sequence.values()))
    rigid = rigid_block_text(summary, layout) if layout["resonance"] == "rocking" else None
    (outdir / "collapse.json").write_text(json.dumps({"members": sequence, "failed_while_settling": settling,
                                                      "mode": mode, "fragments": pieces, "rigid_block": rigid},
                                                     indent=2) + "\n")
    verdict = "matches" if mode["matches"] else "does not match"
    pieces_text = [fragments.summary_text(table, held_by) for held_by, table in pieces.items()]
    return (members.summary_text(sequence) + "\n" + "\n".join(pieces_text) + "\n" +
            f"collapse mode of the collapse paper ({kind}): {verdict}\n  criterion: {mode['criterion']}\n"
            f"  measured: {mode['measured']}" + (f"\n  {rigid}" if rigid else "") +
            (f"\nwarning: {settling} springs failed while settling under gravity" if settling else ""))


def rigid_block_text(summary, layout):
    """What Housner's rigid block of the frame's masses does under the scene's sine and under
    the same sine at the frame's first sway frequency."""
    block = rocking.RockingBlock(**summary["rigid_block"])
    responses = rigid_block_response(block, layout, summary["first_sway_hz"], summary["sine_hz"])

    def said(rocked):
        return (f"tilts past {collapse_modes.OVERTURNED:g} deg at {rocked.overturned_at:.1f} s"
                if rocked.overturned_at is not None else
                f"stands (largest rotation {math.degrees(rocked.largest):.1f} deg)")
    return (f"the rigid block (alpha = {math.degrees(block.alpha):.1f} deg, lifts off at "
            f"{block.uplift_acceleration() / G:.3f} g): at {summary['sine_hz']:.3f} Hz it "
            f"{said(responses['scene'])}; at the first sway frequency "
            f"{summary['first_sway_hz']:.3f} Hz it {said(responses['sway'])}")


def final_pieces(outdir, reinforced):
    """{what holds them: size distribution} of the pieces at the end: held by intact springs,
    and, in a reinforced frame, by the springs still in place (cracked ones held by their bars)."""
    saved = np.load(pathlib.Path(outdir) / "members.npz")
    kind = saved["kind"]
    ways = {"intact springs": False, **({"springs in place (cracked ones by their reinforcement)": True}
                                        if reinforced else {})}
    return {held_by: fragments.size_distribution(fragments.final_fragments(outdir, len(kind), kind != "ground", cracked))
            for held_by, cracked in ways.items()}


def settling_failures(outdir, springs):
    """Springs lost before the shaking: the frame could not carry its own weight."""
    thermo = lammps_run.thermo_table((pathlib.Path(outdir) / "log.frame").read_text(), THERMO)
    start_of_shaking = np.flatnonzero(thermo["step"] == 0)[-1]
    return int(springs - thermo[spring_count("intact")][start_of_shaking])


def frame_mass(geometry, springs):
    """Mass of each element: the floors' carry the slabs."""
    return np.where(geometry.types == FLOOR, geometry.layout["floor_mass"], 1.0) * springs.mass


class FrameScene(Scene):
    name = "frame"
    help = f"a 2D concrete frame shaken at resonance into a collapse mode ({cited(FRAME)}; {cited(COLLAPSE)})"
    parameters = Frame
    input_name = "in.frame"
    run_help = "also run it and report the failure sequence and the collapse mode"
    written = "collapse.json, intact-springs.png, snapshots.png, log.frame"

    def pictures_title(self, params):
        return f"{params.kind} frame: elements by intact pore springs"

    generate = staticmethod(generate)

    def describe(self, params, summary, outdir):
        return (f"wrote {outdir}: {params.kind} frame, {summary['elements']} elements of d = {params.element:g} m "
                f"({params.across} across a section), "
                f"{sum(summary['springs'].values())} pore springs; first sway mode {summary['first_sway_hz']:.3f} Hz, "
                f"the input sine at {summary['sine_hz']:.3f} Hz ({params.layout()['resonance']}) for "
                f"{summary['shaking_s']:.3g} s of {params.layout()['duration']:g} s; dt = {summary['dt']:.3g} s "
                f"(2 / omega_max = {summary['dt_limit_2_over_omega_max']:.3g} s), {summary['steps']} steps")

    def report(self, outdir, params, summary):
        return report(outdir, summary, params.layout(), params.two_stage)

    def checked(self):
        return {"frame (pancake)": Frame()}

    def network(self, params):
        geometry = FrameGeometry(params)
        springs = frame_springs(params)
        pairs, _ = geometry.springs()
        return SpringNetwork(geometry.points, pairs, springs.kn_pore, springs.ks_pore, springs,
                             frame_mass(geometry, springs), geometry.types == GROUND, 2)
