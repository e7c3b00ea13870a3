"""`edemgen papers structures`: the structure claims of "Three dimensional extended distinct
element method applied to bridge collapse analysis" (the bridge paper), "Simulation of
concrete frame collapse due to dynamic loading" (the frame paper) and "Simulation of collapse
of structures due to earthquakes using the extended distinct element method" (the collapse
paper) beside what the generator's scenes measure at their defaults; writes structures.md and
its figures in structures/ (the project keeps them in doc/). Every verdict is computed from the
runs: the collapse modes by analysis/collapse_modes.py, the debris by checks/repose.py and
analysis/fragments.py, the bridge's sequence from its failure log.
"""
import json
import math
import pathlib
import shutil
import time
from dataclasses import replace

from .. import lammps_run, materials
from ..analysis import members, pictures
from ..checks import repose
from ..papers import BRIDGE, COLLAPSE, FRAME, cited
from ..scenes import bridge, frames
from .markdown import header_row, row

# the collapse paper's words for each kind's mode, and its figure
PAPER_MODES = {
    "cypress": ("a double-deck bridge with hinges at the bottom ends of the upper-deck columns: the upper deck "
                "comes down onto the lower one (the Cypress viaduct, Loma Prieta 1989)", "Fig. 4"),
    "slender": ("a slender building overturns from resonance", "Fig. 5"),
    "weak-floor": ("a building with a weak middle floor: fracture concentrates in that floor (Philippines 1990)",
                   "Fig. 6"),
    "soft-story": ("a soft-first-story building: the damage is the fracture of the first story", "Fig. 7"),
    "tumbling": ("the Hyatt Terrace Hotel type: the upper part tumbles (Baguio 1990)", "Fig. 8"),
    "pancake": ("pancake collapse, likely where pillars and walls are weak, e.g. brick masonry (Mexico 1985)",
                "Fig. 9; the frame paper's Fig. 3"),
}
BROKEN_CONCRETE = (30.0, 40.0)    # degrees: the angle of repose of broken concrete rubble
HEAP_SEEDS = (1, 2, 3)
SOFT = 0.01                       # the heaps' stiffness factor (see checks/repose.py)


def yes_no(flag):
    return "yes" if flag else "no"


# -- the runs ----------------------------------------------------------------------------------

def case_folder(work, name, changes):
    """The work folder of a case: the scene's name and what differs from its defaults."""
    return pathlib.Path(work) / (name + "".join(f"-{key}{value if isinstance(value, str) else format(value, 'g')}"
                                                for key, value in changes.items()))


def run_frame(work, kind, nprocs, **changes):
    frame = frames.Frame(kind=kind, **changes)
    folder = case_folder(work, f"frame-{kind}", changes)
    summary = frames.generate(frame, folder)
    start = time.perf_counter()
    lammps_run.run("in.frame", folder, nprocs, log="log.frame")
    wall = time.perf_counter() - start
    text = frames.report(folder, summary, frame.layout())
    result = json.loads((folder / "collapse.json").read_text())
    return {"frame": frame, "folder": folder, "summary": summary, "text": text, "wall_s": wall, **result}


def run_heaps(work):
    """Mean angles of the 2D heaps (three packings) and one 3D heap, with the debris' rolling
    resistance and without it, on one rank as the test does (a heap is chaotic: on other rank
    counts round-off makes other packings, with angles within the packings' spread)."""
    heaps = {}
    for label, debris in (("debris", materials.Debris()), ("round", materials.Debris(rolling_mu=0.0))):
        heap = repose.Heap(stiffness_factor=SOFT, debris=debris)
        mean, angles, _ = repose.mean_angle(heap, pathlib.Path(work) / f"heap-2d-{label}", HEAP_SEEDS)
        angle3, height3, _ = repose.angle_of_repose(replace(heap, dim=3, width=14, height=10),
                                                   pathlib.Path(work) / f"heap-3d-{label}")
        heaps[label] = {"2d_mean": mean, "2d": angles, "3d": angle3, "3d_height": height3}
    return heaps


# the bridge again with every element moved by up to a micrometre (bridge.perturbation): how much
# of its collapse one run can say
PERTURB = 1e-6
COPY_SEEDS = (1, 2, 3, 4)


def run_bridge(work, nprocs, **changes):
    scene = replace(bridge.Bridge(), **changes)
    folder = case_folder(work, "bridge", changes)
    summary = bridge.generate(scene, folder)
    start = time.perf_counter()
    lammps_run.run("in.bridge", folder, nprocs, log="log.bridge")
    wall = time.perf_counter() - start
    text = bridge.report(folder, scene, summary["dt"], scene.duration)
    result = json.loads((folder / "failure-sequence.json").read_text())
    return {"scene": scene, "folder": folder, "summary": summary, "text": text, "wall_s": wall, **result}


# the frames with elements half as large and four across each section (the same sections,
# masses and strengths per section), the bridge with elements of 0.7 of the radius: what of the
# collapse the element size decides
FINER_FRAME = {"element": 0.2, "across": 4}
FINER_BRIDGE = {"radius": 0.35}
# and the bridge once more at half the default radius (41,298 elements, about 22 minutes on 2
# ranks): which of the collapse's times the two finer sizes agree on
FINEST_BRIDGE = {"radius": 0.25}
# the deck's punching strength around the columns (Pa on the lattice's section; the scene's module
# gives the default's reasons) in runs beside the defaults: ACI 318's two-way shear of prestressed
# slabs on the box's concrete and, with the nominal concrete strength (without ACI's cap on
# sqrt(f'c)), on a solid bent cap; ACI's upper bound with headed shear studs; the deck's own shear
# strength
ACI_PRESTRESSED_BOX = 7e5
ACI_NOMINAL_CAP = 2.8e6
ACI_STUDDED_CAP = 3.9e6
PUNCHING_SHEARS = (ACI_PRESTRESSED_BOX, ACI_NOMINAL_CAP, ACI_STUDDED_CAP, bridge.Bridge().deck_shear)
# the sine's amplitude the scene took before its default was set by pier 2's demand (g): the
# paper's record's peaks, "more than 0.5 g"; the undamaged bridge is run at it and at the default
RECORD_PEAK_G = 0.5
# the bridge paper's FEM took its record's horizontal and vertical components, its beam resting on
# the hinge's seat: the undamaged bridge with the hinge free, at the default amplitude, shaken
# along the bridge and up, and along it alone (--shaken-axes)
FEM_COMPONENTS = {"xz": "along the bridge and up, as the FEM was", "x": "along it alone"}
SAME_TIME = 0.2       # a member's 10 % time at the finer resolution "the same": within this share


# -- figures -----------------------------------------------------------------------------------

def frame_figure(figures, case):
    """Every third snapshot of a frame run in one row."""
    name = f"frame-{case['frame'].kind}.png"
    pictures.contact_sheet(case["folder"], case["summary"]["dt"], figures / name,
                           f"{case['frame'].kind} frame: white elements keep intact pore springs, red ones have lost "
                           "them", columns=5, every=3, dpi=70)
    return name


def heap_figure(figures, work):
    """The 2D heaps of the first packing with and without rolling resistance."""
    def draw(ax):
        for label, colour in (("debris", "tab:red"), ("round", "tab:blue")):
            _, columns = lammps_run.read_dump_by_step(pathlib.Path(work) / f"heap-2d-{label}" / "seed-1" /
                                                      "heap.dump")[-1]
            ax.scatter(columns["x"], columns["y"], s=4, color=colour,
                       label="with the debris' rolling resistance" if label == "debris" else "round, rolling freely")
        ax.set_aspect("equal")

    pictures.plot(figures / "heaps.png", draw, "x (m)", "height (m)",
                  "Loose elements (d = 0.4 m) let out of a column by a lifting gate")
    return "heaps.png"


# -- the claims --------------------------------------------------------------------------------

def mode_rows(cases):
    lines = []
    for kind, (claim, figure) in PAPER_MODES.items():
        case = cases[kind]
        mode = case["mode"]
        lines.append(row(f"{claim} ({cited(COLLAPSE)}, {figure})", f"`frame --kind {kind}`: {mode['measured']} "
                         f"(criterion: {mode['criterion']})", yes_no(mode["matches"])))
    return lines


def _lost_10(case, name):
    value = case["members"][name]["lost_10pc_s"]
    return math.inf if value is None else value


def first_failed_columns(case):
    """The story whose columns first lost 10 % of their springs."""
    columns = [name for name in case["members"] if name.endswith(" columns")]
    first = min(columns, key=lambda name: _lost_10(case, name))
    return int(first.split()[1]) if _lost_10(case, first) < math.inf else None


def frame_paper_rows(cases):
    case = cases["pancake"]
    story = first_failed_columns(case)
    stories = case["frame"].layout()["stories"]
    upper = story is not None and story > stories / 2
    return [row(f"a five-story frame whose columns taper upwards: fracture begins in the columns of the upper floors "
                f"({cited(FRAME)}, Fig. 3)", f"first columns to lose 10 % of their springs: story {story}",
                yes_no(upper)),
            row(f"... and the frame collapses like a pancake ({cited(FRAME)}, Fig. 3)", case["mode"]["measured"],
                yes_no(case["mode"]["matches"]))]


def debris_rows(heaps, cases):
    low, high = BROKEN_CONCRETE
    angle = heaps["debris"]["2d_mean"]
    pieces = {kind: case["fragments"] for kind, case in cases.items()}
    largest = ", ".join(f"{kind} {max(t['largest'] for t in tables.values())}" for kind, tables in pieces.items())
    return [row("loose elements heap up as broken concrete rubble does, at about 30-40 deg (the angle of repose "
                "of rubble)", f"2D {angle:.1f} deg (mean of {len(HEAP_SEEDS)} packings: "
                f"{', '.join(f'{a:.1f}' for a in heaps['debris']['2d'])}), 3D {heaps['debris']['3d']:.1f} deg; "
                f"without rolling resistance 2D {heaps['round']['2d_mean']:.1f}, 3D {heaps['round']['3d']:.1f} deg",
                yes_no(low <= angle <= high)),
            row(f"the elements are the lumps of material left after the collapse ({cited(COLLAPSE)}, section 1): a "
                "collapse leaves pieces", f"largest piece at the end (elements): {largest}", "see the table below")]


SLAB_ON_GROUND = 0.5    # the slab rests on the ground: at least this fraction of the span's deck on it


def outcomes(runs):
    """{"standing", "on_ground": in how many of the runs pier 3 stands and the slab rests on the
    ground}, and the number of runs."""
    return ({"standing": sum(run["pier3"]["standing"] for run in runs),
             "on_ground": sum(run["span_on_ground"] >= SLAB_ON_GROUND for run in runs)}, len(runs))


def ensemble_verdict(flag, count, total):
    """The verdict of the defaults' run, or, where the perturbed copies disagree with it, in how
    many of all the runs the claim holds."""
    if total <= 1 or count in (0, total):
        return yes_no(flag)
    return f"in {count} of {total} runs"


def bridge_rows(case, copies=()):
    counts, total = outcomes([case, *copies])

    def runs(claim):
        return (f"; in {counts[claim]} of {total} runs (the defaults and copies moved by up to {PERTURB * 1e6:g} um)"
                if copies else "")

    sequence = case["members"]
    order = members.failed_in_order(sequence)
    pier3 = case["pier3"]
    pier2 = case["forces_at_failure"]["pier2"]
    shear, capacity = pier2["at_first_failure_t"] or 0.0, pier2["assigned_t"]
    restrainers_first = bool(order) and order[0] == "restrainers"
    pier2_before_3 = "pier2" in order and ("pier3" not in order or order.index("pier2") < order.index("pier3"))
    connection = [name for name in ("pier3 joints", "pier3 punching") if name in order]
    connection_after_pier2 = ("pier2" in order and bool(connection)
                              and all(order.index("pier2") < order.index(name) for name in connection))
    joints_lost = lost_share("pier 3's joints", sequence["pier3 joints"]["lost_10pc_s"])
    perimeter_lost = lost_share("the deck's punching perimeter around it", sequence["pier3 punching"]["lost_10pc_s"])
    return [row(f"the hinge restrainers fail first ({cited(BRIDGE)})", "members by the time they lost 10 % of their "
                f"springs: {' -> '.join(order) or 'none'}", yes_no(restrainers_first)),
            row(f"pier 2 fails (the paper: crushed in shear) before pier 3 ({cited(BRIDGE)})",
                f"{lost_share('pier 2', sequence['pier2']['lost_10pc_s'])}, "
                f"{lost_share('pier 3', sequence['pier3']['lost_10pc_s'])}",
                yes_no(pier2_before_3)),
            row(f"then the pier-3 connection fails, the long span's moment tearing it (its joints, or the deck "
                f"punching around it, whichever goes first) ({cited(BRIDGE)})",
                f"{joints_lost}, {perimeter_lost}",
                yes_no(connection_after_pier2)),
            row(f"the slab comes down and rests on the ground ({cited(BRIDGE)})",
                f"{100 * case['span_on_ground']:.0f} % of the span's deck elements on the ground at the end "
                f"(criterion: at least {100 * SLAB_ON_GROUND:.0f} %)" + runs("on_ground"),
                ensemble_verdict(case["span_on_ground"] >= SLAB_ON_GROUND, counts["on_ground"], total)),
            row(f"pier 3 remains standing ({cited(BRIDGE)})",
                f"pier 3 keeps {100 * pier3['intact']:.0f} % of its springs intact, its top "
                f"{pier3['top_moved_m']:.1f} m from its place (standing: at least "
                f"{100 * bridge.STANDING_INTACT:.0f} % and its top within {bridge.STANDING_TOP_MOVED:g} m)" + runs("standing"),
                ensemble_verdict(pier3["standing"], counts["standing"], total)),
            row(f"pier 2's shear strength is 830 t ({cited(BRIDGE)}; the scene assigns it): it fails near it",
                f"mid-height shear of pier 2 (its pore and element springs) when its first spring failed: "
                f"{shear:.0f} t ({shear / capacity:.2f} of {capacity:.0f} t){pier_loads(case, 'pier2')}",
                yes_no(abs(shear / capacity - 1.0) < 0.2))]


def demand_rows(elastic, amplitude, components):
    """The bridge paper's FEM demands beside the undamaged bridge's peak forces under the sine of
    `amplitude` (elastic: {(FEM model, amplitude): run}): that the restrainers and pier 2 were
    loaded beyond their strengths, and how the shear was shared between the piers, also under
    the FEM's components of the sine (components: {shaken axes: run}, FEM_COMPONENTS)."""
    fixed, free = (elastic[(model, amplitude)] for model in (bridge.HINGE_FIXED, bridge.HINGE_FREE))
    peak_fixed, peak_free = fixed["peak_force_t"], free["peak_force_t"]
    strengths = bridge.assigned_strengths(fixed["scene"])
    (pier2_demand, _), (pier3_demand, _), (restrainer_demand, _) = (bridge.FEM_DEMANDS_T[name] for name in
                                                                      ("pier2", "pier3", "restrainers"))
    exceeded = peak_fixed["restrainers"] > strengths["restrainers"] and peak_free["pier2"] > strengths["pier2"]
    fem_ratio, ratio = pier2_demand / pier3_demand, peak_free["pier2"] / peak_free["pier3"]
    (along2, across2), (along3, across3) = (free["peak_shear_along_across_t"][pier] for pier in bridge.PIERS)
    return [row(f"the restrainers are loaded beyond their strength (the FEM with the hinge fixed: "
                f"{restrainer_demand:.0f} t against {strengths['restrainers']:.0f} t), and then pier 2 (with it free: "
                f"{pier2_demand:.0f} t against {strengths['pier2']:.0f} t, Fig. 4) ({cited(BRIDGE)})",
                f"the undamaged bridge (`--elastic-model 1`, `2`) under the scene's sine ({amplitude:g} g): the "
                f"restrainers {peak_fixed['restrainers']:.0f} t with the hinge fixed; pier 2 "
                f"{peak_free['pier2']:.0f} t with it free ({peak_fixed['pier2']:.0f} t fixed)", yes_no(exceeded)),
            row(f"pier 2, the shorter, carries {fem_ratio:.2f} times pier 3's shear ({pier2_demand:.0f} t / "
                f"{pier3_demand:.0f} t, Fig. 4, the hinge free) ({cited(BRIDGE)})",
                f"the undamaged bridge with the hinge free: {peak_free['pier2']:.0f} t / {peak_free['pier3']:.0f} t "
                f"= {ratio:.2f} (fixed: {peak_fixed['pier2'] / peak_fixed['pier3']:.2f}); along the bridge "
                f"{along2:.0f} t / {along3:.0f} t = {along2 / along3:.2f}, across it {across2:.0f} t / "
                f"{across3:.0f} t = {across2 / across3:.2f}; " + bridge.sharing_text(free["lateral_response"])
                + "; " + components_text(components), yes_no(abs(ratio / fem_ratio - 1.0) < 0.2))]


def components_text(components):
    """The piers' share of the shear under the FEM's components of the sine (demand_rows), and how
    far the deck's end rose off the hinge's seat."""
    def share(run):
        peaks = run["peak_force_t"]
        return (f"{peaks['pier2']:.0f} t / {peaks['pier3']:.0f} t = {peaks['pier2'] / peaks['pier3']:.2f}, the deck's "
                f"end rising {run['lateral_response']['hinge_lift_mm']:.0f} mm off the hinge's seat")
    return "; ".join(f"shaken {label} (`--shaken-axes {axes}`): {share(components[axes])}"
                     for axes, label in FEM_COMPONENTS.items())


def papers_whole_sequence(run):
    """The bridge paper's sequence to its end: pier 2 lost 10 % of its springs before the deck
    punched around pier 3 (half its perimeter's springs failed), pier 3 standing, the slab on
    the ground."""
    sequence = run["members"]
    pier2, punched = sequence["pier2"]["lost_10pc_s"], sequence["pier3 punching"]["lost_50pc_s"]
    return (pier2 is not None and punched is not None and pier2 < punched and run["pier3"]["standing"]
            and run["span_on_ground"] >= SLAB_ON_GROUND)


def punching_label(run):
    """A run's punching strength, or its seed where it is a copy of the defaults."""
    scene = run["scene"]
    if scene.perturb > 0:
        return f"seed {scene.seed}"
    label = f"{scene.punching_shear / 1e6:g} MPa"
    if scene.punching_shear == bridge.Bridge().punching_shear:
        label += " (the defaults)"
    elif scene.punching_shear == scene.deck_shear:
        label += " (the deck's)"
    return label


def punching_row(runs):
    """The bridge paper's step 4 over the defaults' run and its copies: in how many of them the
    whole sequence happened (papers_whole_sequence), and what each came to."""
    def came_to(run, whole):
        pier2 = run["members"]["pier2"]
        return (f"{punching_label(run)}: pier 3 {'standing' if run['pier3']['standing'] else 'down'}, pier 2 lost "
                f"{100 * pier2['failed'] / pier2['springs']:.0f} % in all ({lost_share('it', pier2['lost_10pc_s'])}), "
                + lost_share("the perimeter around pier 3", run["members"]["pier3 punching"]["lost_50pc_s"], "half")
                + (" (the whole sequence)" if whole else ""))

    whole = [papers_whole_sequence(run) for run in runs]
    verdict = f"in {sum(whole)} of {len(runs)} runs" if any(whole) else "no"
    return row(f"the pier punches through the slab after pier 2 is crushed; the slab comes down and rests on the "
               f"ground, pier 3 standing ({cited(BRIDGE)}, step 4)",
               "the defaults and their copies (the whole sequence: pier 2 lost 10 % of its springs before the "
               "perimeter around pier 3 lost half of its, pier 3 standing, the slab on the ground): "
               + "; ".join(came_to(run, flag) for run, flag in zip(runs, whole)), verdict)


def pier_loads(case, pier):
    """The pier's loads at its first failure and its section's strength under them (the bridge's
    pier_interaction), as a clause; empty where the run has none."""
    entry = case.get("pier_loads_at_first_failure", {}).get(pier)
    return "" if entry is None else "; " + bridge.section_loads_clause(entry)


def outcome(case):
    """What a case's collapse came to: a frame's verdict on its paper mode, the bridge's pier 3
    and slab."""
    if "mode" in case:
        return f"the paper's mode: {yes_no(case['mode']['matches'])}"
    return (f"pier 3 {'standing' if case['pier3']['standing'] else 'down'}, the slab "
            f"{'on the ground' if case['span_on_ground'] >= SLAB_ON_GROUND else 'up'}")


def resolution_comparisons(cases, finer, bridge_case, finer_bridge):
    """{scene: (the default case, the finer one, members.compare_sequences of the two)}."""
    pairs = {**{f"frame {kind}": (cases[kind], finer[kind]) for kind in cases}, "bridge": (bridge_case, finer_bridge)}
    return {name: (default, fine, members.compare_sequences(default["members"], fine["members"], SAME_TIME))
            for name, (default, fine) in pairs.items()}


def resolution_row(comparisons):
    """The frame paper's two elements across a section, against four: of the frames whose
    defaults show the paper's mode, how many show it at the finer elements too (a frame showing
    it at neither size says nothing of the claim, and is named)."""
    frame_pairs = {name.split()[1]: entry for name, entry in comparisons.items() if name.startswith("frame ")}
    total = len(frame_pairs)

    def shows(case):
        return case["mode"]["matches"]

    shown = [kind for kind, (default, _, _) in frame_pairs.items() if shows(default)]
    kept = [kind for kind in shown if shows(frame_pairs[kind][1])]
    others = {"lost at the finer size": [kind for kind in shown if kind not in kept],
              "at neither size": [kind for kind, (d, f, _) in frame_pairs.items() if not shows(d) and not shows(f)],
              "at the finer size only": [kind for kind, (d, f, _) in frame_pairs.items() if not shows(d) and shows(f)]}
    same_sequence = sum(compared["same_sequence"] for _, _, compared in frame_pairs.values())
    within = sum(compared["all_within"] for _, _, compared in frame_pairs.values())
    measured = (f"with {FINER_FRAME['across']} across (elements of {FINER_FRAME['element']:g} m): the paper's mode, "
                f"which {len(shown)} of {total} frames show at the defaults, kept by {len(kept)} of them" +
                "".join(f"; {label}: {', '.join(kinds)}" for label, kinds in others.items() if kinds) +
                f"; the failure sequence the same in {same_sequence} of {total}; every member's 10 % time within "
                f"{100 * SAME_TIME:.0f} % in {within} of {total}")
    verdict = yes_no(bool(shown)) if len(kept) == len(shown) else f"in {len(kept)} of {len(shown)} frames"
    return row(f"two elements across the sections of the columns and beams are enough for the global collapse mode "
               f"({cited(FRAME)}, Case 2: the local fracture given up for the global mode)", measured, verdict)


def _seconds(value):
    return f"{value:.2f}" if value is not None else "never"


def _time(value):
    return f"{_seconds(value)} s" if value is not None else _seconds(value)


def lost_share(name, time, share="10 %"):
    """"pier 2 lost 10 % at 0.49 s" / "pier 3 never lost 10 %": when a member lost that share of
    its springs."""
    return f"{name} lost {share} at {_time(time)}" if time is not None else f"{name} never lost {share}"


# -- the report --------------------------------------------------------------------------------

def introduction(nprocs):
    return ["# The structure papers' results, reproduced", "",
            "Written by `edemgen papers structures --out doc` (from `tools/`; every verdict below is computed "
            f"from the runs, on {nprocs} MPI ranks). Each claim of {cited(BRIDGE)} (the bridge paper), "
            f"{cited(FRAME)} (the frame paper) and {cited(COLLAPSE)} (the collapse paper) is given in our words "
            "beside the measured figure of the generator's scene at its defaults, and whether it matches. "
            "Where it does not, the report says so: these are the scenes as they stand.", ""]


def frames_section(cases, figures, names):
    damping = " or ".join(f"{100 * ratio:g}" for ratio in sorted({case["frame"].modal_damping
                                                                    for case in cases.values()}))
    lines = ["## The frames", "",
             "Each frame: the frame paper's two-stage pore springs (a cracked spring keeps resisting compression, up "
             "to concrete's compressive strength, and friction), with the reinforcement of reinforced concrete "
             "across its cracks (bond_style edem's steel keywords: 1 % of steel per face, yielding at 400 MPa, "
             "rupturing at 10 % strain; none in the pancake frame, whose columns the collapse paper calls "
             "masonry), loose elements touching as concrete debris, and the horizontal sine at the frame's first "
             f"sway frequency, {frames.DEFAULT_LAYOUT['amplitude_g']:g} g for {frames.DEFAULT_LAYOUT['shaking']:g} s "
             f"(the weak-floor frame {frames.WEAK_FLOOR_AMPLITUDE:g} g: the smallest that brought its upper part "
             "down onto its weak story in every run with the modes damped (2 of 2); the Cypress viaduct "
             f"{frames.CYPRESS_AMPLITUDE:g} g: what "
             "brings its upper deck down to rest on the lower one); the slender frame's at its rocking frequency, "
             "0.25 g for 12 s (once "
             "its anchors crack it rocks on its footing as a block, Housner's inverted pendulum, whose resonance "
             "is far below the elastic sway: the scene's module gives the numbers). The modes near the sine's "
             f"frequency are damped at {damping} % of critical (the equation of "
             "motion's C_i; `materials.STRUCTURAL_DAMPING` gives why). Each run goes on "
             f"{frames.AFTER_SHAKING:g} s after the sine: a collapse under way when the ground stops is followed past "
             "its mode's criterion (the scene's module gives the slowest measured), and the mode is judged over the "
             "whole run. The stories above the "
             "tumbling frame's weak story, above the soft-story frame's first story and around the weak-floor "
             "frame's fourth story are braced: their columns "
             f"and floors {frames.UPPER_PART_BRACING:g} times as strong, for the walls that brace such stories. The "
             f"Cypress viaduct's hinges, with their pedestals a section deep, have {frames.CYPRESS_HINGES:g} times the "
             "reference strengths (tension, shear, compression, the bars' yield), and its deck girders and lower "
             f"columns {frames.CYPRESS_GIRDERS_AND_LOWER_COLUMNS:g} times, to take the upper deck's fall (our "
             "choices: the collapse paper gives no strengths; the scene's module gives what the frames did without "
             "them). The criterion of each mode is printed with its measure.", "",
             *header_row("frame", "elements", "mode matches", "criterion", "measured", "pieces at the end", "wall (s)")]
    for kind, case in cases.items():
        tables = case["fragments"]
        pieces = "; ".join(f"by {held_by}: {t['fragments']} pieces, largest {t['largest']}, loose "
                           f"{100 * t['classes']['1'][1]:.0f} %" for held_by, t in tables.items())
        lines.append(row(kind, case["summary"]["elements"], yes_no(case["mode"]["matches"]), case["mode"]["criterion"],
                         case["mode"]["measured"], pieces, f"{case['wall_s']:.0f}"))
    lines += ["", "Pieces: elements joined by intact pore springs (a loose element is a piece of one); in the "
              "reinforced frames also by the springs still in place, whose cracks the bars hold together.", "",
              *rigid_block_lines(cases)]
    for kind, name in names.items():
        lines += [f"![{kind} frame](structures/{name})", ""]
    return lines


def rigid_block_lines(cases):
    """What the rigid block of each rocking frame's masses does (frames.rigid_block_text)."""
    return [f"The {kind} frame against Housner's rigid block of its masses (analysis/rocking.py): "
            f"{case['rigid_block']}.\n" for kind, case in cases.items() if case.get("rigid_block")]


def debris_section(heaps):
    return ["## Debris", "",
            "Loose elements let out of a column by a slowly lifted gate (checks/repose.py) heap up at the angle of "
            "repose. Round elements roll where lumps of broken concrete interlock; the element springs' rolling "
            "resistance (pair_style edem's rolling keyword, materials.Debris: friction 0.6, rolling friction 0.5) "
            f"stands for the lumps' shape. The heaps' springs are {SOFT:g} times concrete's (the angle depends on "
            "friction and shape while the overlaps stay small; the check is 10 times faster).", "",
            *header_row("elements", "2D angle (deg)", "3D angle (deg)"),
            row("with the debris' rolling resistance", f"{heaps['debris']['2d_mean']:.1f}",
                f"{heaps['debris']['3d']:.1f}"),
            row("rolling freely", f"{heaps['round']['2d_mean']:.1f}", f"{heaps['round']['3d']:.1f}"), "",
            "![heaps](structures/heaps.png)", ""]


def bridge_section(case, copies):
    return ["## The bridge", "",
            f"`edemgen bridge` at its defaults ({case['summary']['elements']} elements of r = "
            f"{case['scene'].radius:g} m; {case['wall_s']:.0f} s on the report's ranks): two-stage pore springs, "
            "the columns' bars holding their cracks, the deck weighing what the box weighs, the piers' "
            "springs as strong as the section's assigned shear strength under the bending of double curvature "
            f"(the scene's module gives the reasons), the modes near the sine's {case['scene'].frequency:g} Hz damped at "
            f"{100 * case['scene'].modal_damping:g} % of critical, as the frames' are; this report does not change "
            "the scene.", "",
            "```", case["text"], "```", "",
            "![bridge](structures/bridge.png)", "", *copies_section(case, copies)]


# a bridge run's cells in the tables of its copies and of its element sizes (bridge_run_cells)
BRIDGE_RUN_COLUMNS = (*(f"{name} 10 %" for name in bridge.MEMBERS if name != "deck"), "deck springs failed",
                      "pier 3 intact", "pier 3's top moved (m)", "largest debris force on pier 3 (t)",
                      "span on the ground")


def bridge_run_cells(run):
    """When each member but the deck lost 10 % of its springs (s), the deck's failed springs, and
    pier 3 (with the largest force debris pressed on its column) and the span at the end
    (BRIDGE_RUN_COLUMNS)."""
    sequence = run["members"]
    return (*(_seconds(sequence[name]["lost_10pc_s"]) for name in bridge.MEMBERS if name != "deck"),
            sequence["deck"]["failed"], f"{100 * run['pier3']['intact']:.0f} %", f"{run['pier3']['top_moved_m']:.1f}",
            f"{run['pier3']['largest_debris_t']:.0f}", f"{100 * run['span_on_ground']:.0f} %")


def copies_section(case, copies):
    """The defaults' run beside copies of it whose elements were moved by up to PERTURB: which
    of its results one run can say."""
    lines = ["### One run is one draw", "",
             f"The same bridge with every free element moved by up to {PERTURB * 1e6:g} um at random before it "
             f"settles (`edemgen bridge --perturb {PERTURB:g} --seed N`; its pore springs stress-free, as they take "
             "their lengths at the first step). When each member lost 10 % of its springs (s), and the end:", "",
             *header_row("run", *BRIDGE_RUN_COLUMNS)]
    for label, run in (("defaults", case), *((f"seed {run['scene'].seed}", run) for run in copies)):
        lines.append(row(label, *bridge_run_cells(run)))
    counts, total = outcomes([case, *copies])
    lines += ["", f"Pier 3 stands in {counts['standing']} of {total} runs; the slab rests on the ground (at least "
              f"{100 * SLAB_ON_GROUND:.0f} % of the span) in {counts['on_ground']} of {total}. {spread_text(case, copies)}",
              ""]
    return lines


def punching_section(case, punching):
    """The defaults beside the runs with other punching strengths around the columns
    (PUNCHING_SHEARS)."""
    lines = ["### The deck punching around the columns", "",
             "The deck's springs across each column's punching perimeter (half the deck's depth from the column's "
             "faces, ACI 318's critical section of two-way shear) have their own shear strength (Pa, on the "
             f"lattice's section), {case['scene'].punching_shear / 1e6:g} MPa at the defaults: ACI 318's two-way "
             "shear of prestressed slabs carried over to a solid bent cap, with the concrete's expected strength "
             "(the scene's module gives the reasons). `edemgen bridge --punching-shear S` gives another: "
             f"{ACI_PRESTRESSED_BOX / 1e6:g} MPa is ACI 318's strength on the box's concrete, "
             f"{ACI_NOMINAL_CAP / 1e6:g} MPa on the solid cap with the nominal concrete strength (2.7 with ACI's "
             "cap on sqrt(f'c)), "
             f"{ACI_STUDDED_CAP / 1e6:g} MPa ACI's upper bound with headed shear studs, "
             f"{case['scene'].deck_shear / 1e6:g} MPa the deck's own shear strength (the scene's default there "
             "before). When each member lost 10 % of its springs (s), the end, and whether the paper's whole "
             "sequence happened (pier 2 lost 10 % of its springs before the perimeter around pier 3 lost half of "
             "its, pier 3 standing, the slab on the ground):", "",
             *header_row("punching shear", *BRIDGE_RUN_COLUMNS, "outcome", "the whole sequence")]
    lines += [sequence_row(punching_label(run), run) for run in (case, *punching)]
    return [*lines, ""]


def sequence_row(label, run):
    """A bridge run's row in the tables that end with whether the paper's whole sequence
    happened (BRIDGE_RUN_COLUMNS, the outcome, papers_whole_sequence)."""
    return row(label, *bridge_run_cells(run), outcome(run), yes_no(papers_whole_sequence(run)))


def demand_cell(run, member):
    """A member's peak force in an undamaged bridge's run (t), a pier's along and across the
    bridge in brackets; "none" for the restrainers of the free hinge, which has none."""
    if member == "restrainers" and run["scene"].elastic_model == bridge.HINGE_FREE:
        return "none"
    parts = run["peak_shear_along_across_t"].get(member)
    return f"{run['peak_force_t'][member]:.0f}" + (f" ({parts[0]:.0f}, {parts[1]:.0f})" if parts else "")


def amplitude_section(case, elastic, weaker):
    """The sine's amplitude: the undamaged bridge's peak forces at the paper's record's peaks and
    at the default (elastic: {(FEM model, amplitude): run}) beside the FEM's demands, and the
    collapse at the record's peaks (the run `weaker`) beside the defaults'."""
    amplitude, record_peak = case["scene"].amplitude_g, weaker["scene"].amplitude_g
    runs = [((model, amp), elastic[(model, amp)]) for amp in (record_peak, amplitude) for model in bridge.HINGE_LABELS]
    pier2_demand, pier2_model = bridge.FEM_DEMANDS_T["pier2"]
    strength = bridge.assigned_strengths(case["scene"])["pier2"]
    lines = ["### The sine's amplitude", "",
             "The bridge paper gives the sine's frequency, 3 Hz, not its amplitude; its FEM's record (Newhall) "
             f"peaked above 0.5 g and loaded pier 2 with {pier2_demand:.0f} t with the hinge "
             f"{bridge.HINGE_LABELS[pier2_model]}, {pier2_demand / strength:.1f} times its strength. The undamaged "
             "bridge (`edemgen bridge --elastic-model 1` with the hinge fixed, `2` with it free, as the FEM's models; "
             "no spring fails) carries at the peaks of its members (t; the piers' mid-height shear, along and "
             "across the bridge in brackets, the restrainers' tension):", "",
             *header_row("member", "the FEM's demand",
                         *(f"hinge {bridge.HINGE_LABELS[model]}, {amp:g} g" for (model, amp), _ in runs))]
    for name, (demand, model) in bridge.FEM_DEMANDS_T.items():
        lines.append(row(name, f"{demand:.0f} (hinge {bridge.HINGE_LABELS[model]})",
                         *(demand_cell(run, name) for _, run in runs)))
    fixed, free = (elastic[(model, amplitude)]["peak_force_t"]["pier2"] for model in bridge.HINGE_LABELS)
    lines += ["", f"At the default, {amplitude:g} g, pier 2 carries {fixed:.0f} t with the hinge fixed, "
              f"{100 * fixed / pier2_demand:.0f} % of the FEM's {pier2_demand:.0f} t, and {free:.0f} t with it free "
              f"({100 * free / pier2_demand:.0f} %). The collapse at {record_peak:g} g beside the defaults (when each "
              "member lost 10 % of its springs, s):", "",
              *header_row("amplitude", *BRIDGE_RUN_COLUMNS, "outcome", "the whole sequence")]
    lines += [sequence_row(f"{run['scene'].amplitude_g:g} g", run) for run in (weaker, case)]
    return [*lines, ""]


def spread_text(case, copies):
    """How far the members' 10 % times of the copies are from the defaults' (largest difference,
    s): the early, loaded sequence against the late collapse."""
    parts = []
    for name in bridge.MEMBERS:
        times = [run["members"][name]["lost_10pc_s"] for run in (case, *copies)]
        if all(t is not None for t in times):
            parts.append(f"{name} {max(times) - min(times):.2f} s")
    return ("Spread of the 10 % times over the runs (latest less earliest): " + ", ".join(parts) + "."
            if parts else "")


def change_text(default, fine):
    """How much a time changed at the finer size, in whole per cent (no "-0 %"); "" without both."""
    if default is None or fine is None:
        return ""
    return f" ({round(100 * (fine / default - 1.0)):+d} %)"


def resolution_section(comparisons):
    lines = ["## The same answer at a finer resolution", "",
             f"Each frame again with elements of {FINER_FRAME['element']:g} m, {FINER_FRAME['across']} across every "
             f"section (`edemgen frame --kind K --element {FINER_FRAME['element']:g} --across "
             f"{FINER_FRAME['across']}`): the same sections, masses and reinforcement, the springs' strengths per "
             "area of section (the scene's module); and the bridge at r = "
             f"{FINER_BRIDGE['radius']:g} m (`edemgen bridge --radius {FINER_BRIDGE['radius']:g}`; pier 3 standing: "
             f"its top within {bridge.STANDING_TOP_MOVED:g} m). Each cell: the defaults, then the finer elements. "
             "A member's 10 % "
             f"time is the same where the finer run's is within {100 * SAME_TIME:.0f} % of the defaults'.", "",
             *header_row("scene", "elements", "wall (s)", "outcome", "failure sequence (members by their 10 % time)",
                         "10 % times (s)", f"all within {100 * SAME_TIME:.0f} %")]
    for name, (default, fine, compared) in comparisons.items():
        first, second = (" -> ".join(sequence) or "none" for sequence in compared["sequences"])
        sequence = f"the same: {first}" if compared["same_sequence"] else f"{first} / {second}"
        times = ", ".join(f"{member} {_seconds(a)} / {_seconds(b)}{change_text(a, b)}"
                          for member, (a, b) in compared["times_s"].items())
        lines.append(row(name, f"{default['summary']['elements']} / {fine['summary']['elements']}",
                         f"{default['wall_s']:.0f} / {fine['wall_s']:.0f}", f"{outcome(default)} / {outcome(fine)}",
                         sequence, times or "none", yes_no(compared["all_within"])))
    if "bridge" in comparisons:
        lines += ["", rounding_text([case["scene"] for case in comparisons["bridge"][:2]])]
    return lines + [""]


def bridge_sizes_section(default, finer, finest):
    """The bridge at its default element size and two finer ones: the members' 10 % times, pier
    3 and the span at the end, pier 2's shear at its first failure against its strength; and
    the members whose 10 % times the two finer runs agree on (within SAME_TIME)."""
    def pier2_shear(run):
        force = run["forces_at_failure"]["pier2"]
        return f"{force['at_first_failure_t']:.0f} t of {force['assigned_t']:.0f} t" \
            if force["at_first_failure_t"] is not None else "never failed"

    runs = (default, finer, finest)
    if not default["scene"].radius > finer["scene"].radius > finest["scene"].radius:
        raise ValueError("bridge_sizes_section: the runs go from the coarsest elements to the finest")
    radii = ", ".join(f"{run['scene'].radius:g}" for run in runs)
    lines = ["### The bridge at three element sizes", "",
             f"`edemgen bridge --radius R` at r = {radii} m: when each member lost 10 % of its springs (s), pier 3 "
             "and the span at the end, and pier 2's mid-height shear when its first spring failed against the "
             "strength the scene assigns it.", "",
             *header_row("r (m)", "elements", "wall (s)", *BRIDGE_RUN_COLUMNS, "outcome",
                         "pier 2's shear at its first failure")]
    for run in runs:
        lines.append(row(f"{run['scene'].radius:g}", str(run["summary"]["elements"]), f"{run['wall_s']:.0f}",
                         *bridge_run_cells(run), outcome(run), pier2_shear(run)))
    compared = members.compare_sequences(finer["members"], finest["members"], SAME_TIME)
    agree = [name for name, same in compared["within"].items() if same]
    differ = [name for name, same in compared["within"].items() if not same]
    lines += ["", f"Between r = {finer['scene'].radius:g} and {finest['scene'].radius:g} m the 10 % times agree within "
              f"{100 * SAME_TIME:.0f} % for {', '.join(agree) or 'no member'}"
              + (f", not for {', '.join(differ)}" if differ else "") + "; the failure sequence is "
              + ("the same" if compared["same_sequence"] else "not the same") + ".", ""]
    return lines


def rounding_text(scenes):
    """How the bridge's members come out as whole elements at each scene's resolution."""
    def rounded(scene):
        changed = [f"{name} {modelled:.2f} m ({given:g})" for name, (given, modelled)
                   in bridge.modelled_dimensions(scene).items() if abs(modelled - given) > 1e-9]
        return f"r = {scene.radius:g} m: {', '.join(changed) or 'as given'}"
    return ("The bridge's members come out as whole elements (the lattice's size, the scene's in brackets): " +
            "; ".join(rounded(scene) for scene in scenes) + ".")


def write_report(doc, work, nprocs=2):
    """Runs every case and writes doc/structures.md with its figures in doc/structures/."""
    doc, work = pathlib.Path(doc), pathlib.Path(work)
    figures = doc / "structures"
    figures.mkdir(parents=True, exist_ok=True)
    cases = {kind: run_frame(work, kind, nprocs) for kind in PAPER_MODES}
    heaps = run_heaps(work)
    bridge_case = run_bridge(work, nprocs)
    copies = [run_bridge(work, nprocs, perturb=PERTURB, seed=seed) for seed in COPY_SEEDS]
    finer = {kind: run_frame(work, kind, nprocs, **FINER_FRAME) for kind in PAPER_MODES}
    finer_bridge = run_bridge(work, nprocs, **FINER_BRIDGE)
    finest_bridge = run_bridge(work, nprocs, **FINEST_BRIDGE)
    punching = [run_bridge(work, nprocs, punching_shear=strength) for strength in PUNCHING_SHEARS]
    elastic = {(model, amplitude): run_bridge(work, nprocs, elastic_model=model, amplitude_g=amplitude)
               for model in bridge.HINGE_LABELS for amplitude in (RECORD_PEAK_G, bridge.Bridge().amplitude_g)}
    weaker = run_bridge(work, nprocs, amplitude_g=RECORD_PEAK_G)
    components = {axes: run_bridge(work, nprocs, elastic_model=bridge.HINGE_FREE, shaken_axes=axes)
                  for axes in FEM_COMPONENTS}
    comparisons = resolution_comparisons(cases, finer, bridge_case, finer_bridge)
    names = {kind: frame_figure(figures, case) for kind, case in cases.items()}
    heap_figure(figures, work)
    shutil.copyfile(bridge_case["folder"] / "elevation.png", figures / "bridge.png")
    modes = mode_rows(cases)
    lines = [*introduction(nprocs), "## The papers' claims", "",
             *header_row("claim (the paper, in our words)", "measured here", "matches"),
             *demand_rows(elastic, bridge_case["scene"].amplitude_g, components), *bridge_rows(bridge_case, copies),
             punching_row([bridge_case, *copies]),
             *frame_paper_rows(cases),
             resolution_row(comparisons), *modes,
             *debris_rows(heaps, cases), "", *frames_section(cases, figures, names), *debris_section(heaps),
             *bridge_section(bridge_case, copies), *amplitude_section(bridge_case, elastic, weaker),
             *punching_section(bridge_case, punching),
             *resolution_section(comparisons),
             *bridge_sizes_section(bridge_case, finer_bridge, finest_bridge)]
    report = doc / "structures.md"
    report.write_text("\n".join(lines))
    numbers = {"frames": {kind: {k: case[k] for k in ("mode", "fragments", "members", "wall_s")}
                          for kind, case in cases.items()},
               "heaps": heaps, "bridge": {k: bridge_case[k] for k in ("members", "peak_force_t", "forces_at_failure",
                                                      "pier_loads_at_first_failure", "pier3",
                                                      "span_on_ground", "wall_s")},
               "bridge_copies": [{"seed": run["scene"].seed, **{k: run[k] for k in ("members", "pier3", "span_on_ground")}}
                                 for run in copies],
               "resolution": {name: {**compared, "outcomes": [outcome(default), outcome(fine)],
                                     "elements": [default["summary"]["elements"], fine["summary"]["elements"]],
                                     "wall_s": [default["wall_s"], fine["wall_s"]]}
                              for name, (default, fine, compared) in comparisons.items()},
               "bridge_sizes": [{"radius": run["scene"].radius, "elements": run["summary"]["elements"],
                                 **{k: run[k] for k in ("members", "forces_at_failure", "pier3", "span_on_ground", "wall_s")}}
                                for run in (bridge_case, finer_bridge, finest_bridge)],
               "bridge_punching": [{"punching_shear": run["scene"].punching_shear, "seed": run["scene"].seed,
                                    "perturb": run["scene"].perturb,
                                    **{k: run[k] for k in ("members", "pier3", "span_on_ground")}} for run in punching],
               "bridge_undamaged": [{"elastic_model": model, "amplitude_g": amplitude,
                                     **{k: run[k] for k in ("peak_force_t", "peak_shear_along_across_t")}}
                                    for (model, amplitude), run in elastic.items()],
               "bridge_undamaged_components": [{"shaken_axes": axes, **{k: run[k] for k in ("peak_force_t", "lateral_response")}}
                                               for axes, run in components.items()],
               "bridge_record_peak": {"amplitude_g": RECORD_PEAK_G,
                                      **{k: weaker[k] for k in ("members", "pier3", "span_on_ground")}}}
    (figures / "structures.json").write_text(json.dumps(numbers, indent=2) + "\n")
    for case in (*cases.values(), bridge_case, *copies, *finer.values(), finer_bridge, finest_bridge, *punching,
                 *elastic.values(), weaker, *components.values()):
        shutil.rmtree(case["folder"] / "view", ignore_errors=True)
    return report
