"""The cases of the fault paper's report (reports/faults.py): Model A and Model B run with changes
to their defaults, what is measured on each, the tests each claim of the paper asks of a case,
and the pictures."""
import pathlib
import time
from dataclasses import replace

import numpy as np

from .. import lammps_run
from ..analysis import rupture, stick_slip
from ..edem_outputs import cause_code
from ..scenes import fault_a, fault_b

STOPPED = 1400.0     # m: a front that gets this far (of 1500) has run through the strip
# s: a front short of STOPPED whose farthest failure is this recent at the run's end is still
# running (25 m further on takes a quarter of that at 0.3 Vp), one whose farthest is older has stopped
RUNNING = 0.1
# s: a failure this long after the front first broke a spring near it is a later event (the
# front crosses 25 m in 10 ms; 50 ms is five times that)
LATE = 0.05
# a front whose time per 50 m of the barrier varies by more than this (std / mean) zigzags
ZIGZAG = 0.2
# s: the force fields' times (Fig. 8 and 10), the standard front a third and two thirds along the strip
FIELD_TIMES = (0.2, 0.4)
STICK_SLIP = fault_a.STICK_SLIP
STICK_SLIP_EVENTS = 3    # stick-slip, not one peak and its fall: at least this many drops
# the cracks have a direction: the Rayleigh test's chance that failures without one show it, and
# the drawn test's against the springs' own directions (analysis/cracks.py), are both under this;
# at an angle to the shear plane: between the two limits (degrees) on the side of the
# shear's compression axis (the top side moves along +x over the held bottom: that axis is at
# -45 deg, the tension cracks along it and the Riedel shears at -10 to -20 deg; at positive angles
# lie the P shears, which form later, and the cracks of the opposite sense of shear). Over the
# report's five Model A cases, a 1 % test in each is a 5 % chance that one of them shows a
# direction by chance (Bonferroni). Along the plane: within ALONG degrees of it
SIGNIFICANCE, ANGLE_LIMITS, ALONG = 0.01, (-85.0, -5.0), 5.0


def case_folder(work, model, changes):
    """The run folder of a case: the model and its changes to the defaults."""
    return pathlib.Path(work) / "-".join([model, *(f"{k}{v}" for k, v in sorted(changes.items()))])


# -- Model B -------------------------------------------------------------------------------------

def model_b(work, nprocs, **changes):
    """Generate and run Model B with these changes to its defaults; returns its measures, the
    front's speeds over the left half and the barrier half as fractions of the assumed Vp."""
    scene = replace(fault_b.FaultB(), **changes)
    folder = case_folder(work, "model-b", changes)
    summary = fault_b.generate(scene, folder)
    start = time.perf_counter()
    times, x, y, causes = fault_b.run_rupture(folder, nprocs)
    wall = time.perf_counter() - start
    speeds = {part: None if speed is None else speed / summary["vp"]
              for part, speed in zip(("left", "barrier"), fault_b.front_speeds(times, x).values())}
    reach = float(max(x, default=0.0))
    return {"scene": scene, "folder": folder, "summary": summary, "times": times, "x": x, "y": y, "causes": causes,
            "speed": speeds, "reach": reach, **front_end(times, x, scene.rupture_time), "wall_s": wall,
            "springs": fault_b.fault_springs(scene)}


def front_end(times, x, run_time):
    """How a front ends: {"stopped": it halted short of STOPPED, "running": it is short of it and
    still advancing at the run's end (the run too short to tell)}; neither: it ran through."""
    short = float(max(x, default=0.0)) < STOPPED
    running = short and len(x) > 0 and float(times[np.argmax(x)]) > run_time - RUNNING
    return {"stopped": short and not running, "running": running}


def through(case):
    """The front ran through the strip (to STOPPED)."""
    return not (case["stopped"] or case["running"])


def speed_text(fraction):
    """A front speed over Vp in words: "-" where none was fitted, and a front that comes from
    the far end (a negative fit) said so."""
    if fraction is None:
        return "-"
    return f"{fraction:.2f} Vp" + (" (the front runs back from the far end)" if fraction < 0 else "")


def short_of_the_end(case):
    """Where a front that did not run through ended, in words; None for one that did."""
    if case["stopped"]:
        return f"stops at {case['reach']:.0f} m"
    if case["running"]:
        return f"still running at {case['reach']:.0f} m when the run ends"
    return None


def outcome(case):
    """How a barrier case ends, in words: the speed in the barrier or where it ended."""
    return short_of_the_end(case) or f"passes, {speed_text(case['speed']['barrier'])}"


def failed_zone(case, share=0.9):
    """The height (m) that holds the middle `share` of a case's failures: how many rows of the
    strip slip."""
    if len(case["y"]) == 0:
        return 0.0
    low, high = np.percentile(case["y"], [50 * (1 - share), 50 * (1 + share)])
    return float(high - low)


def barrier_name(case):
    return "standard case" if case["scene"].barrier == "0" else f"{fault_b.barrier_label(case['scene'].barrier)} barrier"


def late_breaks(case):
    """Failures in the barrier region more than LATE after the front first broke a spring within
    25 m of them: unbroken patches that break later (the paper's aftershock analogy)."""
    x, t = np.asarray(case["x"]), np.asarray(case["times"])
    if len(x) == 0:
        return 0
    centres, first = rupture.front(t, x, 25.0)
    front_time = np.interp(x, centres, first)
    return int(((x > 0.5 * fault_b.LENGTH) & (t > front_time + LATE)).sum())


def zigzag(case):
    """How unevenly the front crosses the barrier region: the standard deviation over the mean
    of the time it takes for each 50 m (a front that jumps ahead takes less than none);
    None when it crosses fewer than three."""
    centres, first = rupture.front(case["times"], case["x"], 50.0)
    keep = (centres > 0.5 * fault_b.LENGTH) & (centres < case["reach"])
    steps = np.diff(first[keep])
    return float(np.std(steps) / abs(np.mean(steps))) if len(steps) > 2 and np.mean(steps) != 0 else None


def random_signs(case):
    """The signs of the fault paper's random barrier (Fig. 11) in one draw of its strengths: the
    front stops, zigzags (zigzag() above ZIGZAG) and leaves patches that break later."""
    zig = zigzag(case)
    return {"stops": case["stopped"], "zigzag": zig, "zigzags": zig is not None and zig > ZIGZAG,
            "late": late_breaks(case)}


def as_in_fig_11(signs):
    return signs["stops"] and signs["zigzags"] and signs["late"] > 0


def first_beyond(case, position):
    """When the front first broke a spring beyond `position` (m); None if it never did."""
    beyond = np.asarray(case["x"]) > position
    return float(np.asarray(case["times"])[beyond].min()) if beyond.any() else None


def front_at(case, t):
    """The rupture front's position at time t: the farthest failure so far."""
    before = np.asarray(case["times"]) <= t
    return float(np.max(np.asarray(case["x"])[before], initial=0.0))


def front_arrival(case):
    """(position, time) of the front's farthest 25 m bin: when it got as far as it got."""
    centres, first = rupture.front(case["times"], case["x"], 25.0)
    return float(centres[-1]), float(first[-1])


def spring_snapshots(case):
    """Every snapshot of the intact springs' forces: [(time, x, y of each spring's midpoint, its
    normal force and |shear force|, and those of the stressed state, the run's first step)],
    forces in N per m."""
    forces = dict(lammps_run.read_dump_by_step(case["folder"] / fault_b.SPRING_FORCES_DUMP))
    atoms = dict(lammps_run.read_dump_by_step(case["folder"] / "view.dump"))
    steps = sorted(set(forces) & set(atoms))
    first = forces[steps[0]]
    stressed = dict(zip(spring_keys(first), zip(first["Fn"], np.abs(first["Fs"]))))
    snapshots = []
    for step in steps:
        springs, elements = forces[step], atoms[step]
        where = {int(i): k for k, i in enumerate(elements["id"])}
        ends = [np.array([where[int(i)] for i in springs[name]]) for name in ("batom1", "batom2")]
        x = 0.5 * (elements["x"][ends[0]] + elements["x"][ends[1]])
        y = 0.5 * (elements["y"][ends[0]] + elements["y"][ends[1]])
        before = np.array([stressed[key] for key in spring_keys(springs)]).reshape(-1, 2)
        snapshots.append((step * case["summary"]["dt"], x, y, springs["Fn"], np.abs(springs["Fs"]),
                          before[:, 0], before[:, 1]))
    return snapshots


def force_field(case, times=FIELD_TIMES):
    """How much the shear force of each intact spring has grown over the stressed state, at its
    midpoint, at the snapshots nearest these times and at the run's end: [(time, x, y, growth of
    |Fs| in MN per m, position of the largest growth)]."""
    snapshots = spring_snapshots(case)
    nearest = [int(np.argmin([abs(snapshot[0] - t) for snapshot in snapshots])) for t in times]
    fields = []
    for index in (*nearest, len(snapshots) - 1):
        t, x, y, _, fs, _, fs0 = snapshots[index]
        growth = (fs - fs0) / 1e6
        fields.append((t, x, y, growth, float(x[np.argmax(growth)])))
    return fields


def total_force_growth(snapshot):
    """(growth, stressed value) of each spring's total force, its normal and shear force together
    (the fault paper's total force vectors), in a spring_snapshots() entry (N per m)."""
    _, _, _, fn, fs, fn0, fs0 = snapshot
    stressed = np.hypot(fn0, fs0)
    return np.hypot(fn, fs) - stressed, stressed


def total_force_reach(front, arrival, snapshots):
    """How far beyond a front that stopped at `front` (m) at time `arrival` (s) the total force of
    a spring (its normal and shear force together: the fault paper's total force vectors,
    Fig. 10) grew over the stressed state by a tenth of the largest growth of any spring, at any
    snapshot from the arrival on (m; 0 if nowhere). Earlier snapshots would count the moving
    front's own stress concentration, which runs ahead of it (Fig. 8)."""
    growths = [(snapshot[1], total_force_growth(snapshot)[0])
               for snapshot in snapshots if snapshot[0] >= arrival and len(snapshot[1])]
    largest = max([float(growth.max()) for _, growth in growths], default=0.0)
    if largest <= 0.0:
        return 0.0
    return max([float(x[grown].max() - front) for x, growth in growths
                for grown in [(growth > 0.1 * largest) & (x > front)] if grown.any()], default=0.0)


def vibration_ahead(front, quiet_until, snapshots, width=50.0):
    """What reaches the springs beyond a front stopped at `front` (m), at the last snapshot, in
    bins of `width` m along x from one bin beyond the front on (the first holds the stopped tip's
    own concentration): the bins' mean |change| of the total force over the stressed state (MN
    per m). {"floor": its largest value in the snapshots before `quiet_until` (s; the front not
    yet at the barrier: the stressed strip's own fluctuation), "reach": the far edge of the
    farthest bin where it exceeds three times that (m beyond the front, 0 if none), "largest":
    its largest value, "share": that over the bin's mean load, "mean": the mean signed change};
    None before the front reached the barrier (quiet_until None), without a snapshot before it
    but the first, or without springs beyond the first bin."""
    def binned(snapshot):
        change, load = total_force_growth(snapshot)
        bins = np.floor((snapshot[1] - front) / width).astype(int) - 1
        ahead = bins >= 0
        change, bins, load = change[ahead], bins[ahead], load[ahead]
        count = np.maximum(np.bincount(bins, minlength=1), 1)
        return (np.bincount(bins, np.abs(change), minlength=1) / count / 1e6,
                np.bincount(bins, load, minlength=1) / count / 1e6, change)

    if quiet_until is None:
        return None
    early = [binned(snapshot)[0].max() for snapshot in snapshots[1:] if snapshot[0] < quiet_until]
    size, load, change = binned(snapshots[-1])
    if not early or len(change) == 0:
        return None
    floor = float(max(early))
    over = np.flatnonzero(size > 3 * floor)
    largest = int(np.argmax(size))
    return {"floor": floor, "reach": float((over.max() + 2) * width) if len(over) else 0.0,
            "largest": float(size[largest]), "share": float(size[largest] / load[largest]) if load[largest] > 0 else 0.0,
            "mean": float(change.mean() / 1e6)}


def spring_keys(springs):
    return list(zip(springs["batom1"].astype(int), springs["batom2"].astype(int)))


def force_ahead(front, field):
    """The growth of the shear force ahead of a front stopped at `front`, at the field's last
    time: {mean growth over the springs 10-200 m beyond it (MN per m, None if there are none),
    how far beyond it the force grew by a tenth of the largest growth (m)}."""
    _, x, _, growth, _ = field[-1]
    ahead = (x > front + 10) & (x < front + 200)
    grown = growth > 0.1 * growth.max() if growth.max() > 0 else np.zeros(len(x), bool)
    return {"mean": float(growth[ahead].mean()) if ahead.any() else None,
            "reach_ahead": float(x[grown].max() - front) if grown.any() else 0.0}


# -- Model A -------------------------------------------------------------------------------------

def model_a(work, nprocs, **changes):
    """Model A with these changes to its defaults: the dilatancy, friction force and cracks of
    its shear run, the share of the cracks in the middle fifth of the model's height (where a
    band forms or is weakened) and the direction of the crack chains, of those that formed up to
    the first slip, up to the largest friction force and of all."""
    scene = replace(fault_a.FaultA(), **changes)
    folder = case_folder(work, "model-a", changes)
    summary = fault_a.generate(scene, folder)
    start = time.perf_counter()
    fault_a.run_shear(folder, nprocs)
    wall = time.perf_counter() - start
    history = fault_a.plot_report(folder)
    dilatancy, force = history["dilatancy"], history["friction_force"]
    log = lammps_run.read_local_dump(folder / "failures.dump")
    first_frame = lammps_run.read_dump_by_step(folder / "view.dump")[0][1]
    bottom, top = float(first_frame["y"].min()), float(first_frame["y"].max())
    middle = np.abs(np.asarray(log["y"]) - 0.5 * (bottom + top)) < 0.1 * (top - bottom)
    peak = int(np.argmax(force))
    candidates = fault_a.spring_midpoints(folder)
    slipped, formed, to_slip = fault_a.chains_to_first_slip(scene, history, log, candidates)
    return {"scene": scene, "folder": folder, "history": history, "wall_s": wall, "log": log,
            "compaction": max(0.0, float(-dilatancy.min())), "rise": float(dilatancy[-1] - min(0.0, dilatancy.min())),
            "drop_sizes": stick_slip.drop_sizes(force, STICK_SLIP),
            "cracks": len(log["y"]), "tension": int(history["tension"][-1]),
            "in_middle": float(middle.mean()) if len(middle) else 0.0,
            "peak_displacement": float(history["shear_displacement"][peak]),
            "slip_row": slipped, "peak_row": peak,
            "slip_displacement": None if slipped is None else float(history["shear_displacement"][slipped]),
            "cracks_to_slip": int(formed.sum()),
            "orientation": fault_a.crack_chains(scene, log["x"], log["y"], candidates), "orientation_to_slip": to_slip,
            "orientation_to_peak": fault_a.chains_up_to(scene, history, log, peak, candidates)[1],
            "candidates": candidates,
            "elements": summary["elements"]}


def sticks_and_slips(a):
    return len(a["drop_sizes"]) >= STICK_SLIP_EVENTS


def dips_then_rises(a):
    """Model A's Fig. 5: a visible compaction (at least 5 % of the rise after it), then a larger
    rise."""
    return 0.05 * a["rise"] <= a["compaction"] < a["rise"]


def localised(a):
    """Twice the cracks an even spread would put in the middle fifth."""
    return a["in_middle"] >= 0.4


def directed(found):
    """The cracks' mean direction if they have one (the chance p of the Rayleigh test and that of
    the drawn test among the springs, where it was made, under SIGNIFICANCE), else None."""
    chances = [found.get(key) for key in ("p", "p_drawn") if found.get(key) is not None]
    return found["mean"] if chances and max(chances) < SIGNIFICANCE else None


def oblique(found):
    """Cracks with a direction (directed) at an angle to the shear plane, within ANGLE_LIMITS."""
    angle = directed(found)
    return angle is not None and ANGLE_LIMITS[0] < angle < ANGLE_LIMITS[1]


def echelon(a):
    """Model A's Fig. 6: the cracks that form up to the first slip run at an angle to
    the shear plane (later they join into the shear zone: first the oblique Riedel shears, then
    the zone through them, as in "Similarities between shear zones of different magnitudes")."""
    return oblique(a["orientation_to_slip"])


def along_the_plane(a):
    angle = directed(a["orientation_to_slip"])
    return angle is not None and abs(angle) <= ALONG


def which(cases, test):
    """The labels of the cases that pass a claim's test, in words."""
    passing = [label for label, case in cases.items() if test(case)]
    return "yes: " + ", ".join(passing) if passing else "no"


# -- the pictures ------------------------------------------------------------------------------

def strip_panels(path, panels, title, colour_label):
    """One picture of the 1500 m strip per panel [(label, x, y, values or None)], stacked."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(panels), 1, figsize=(10, 1.0 + 1.3 * len(panels)), sharex=True)
    for ax, (label, x, y, values) in zip(np.atleast_1d(axes), panels):
        if values is None:
            colours = {"c": "crimson"}
        else:    # a diverging map centred on zero: growth red, relief blue
            largest = float(np.max(np.abs(values))) or 1.0
            colours = {"c": values, "cmap": "coolwarm", "vmin": -largest, "vmax": largest}
        drawn = ax.scatter(x, y, s=2, **colours)
        ax.set_xlim(0, fault_b.LENGTH)
        ax.set_ylim(-3, fault_b.HEIGHT + 3)
        ax.set_ylabel("y (m)")
        ax.set_title(label, fontsize=8, loc="left")
        if values is not None:
            fig.colorbar(drawn, ax=ax, pad=0.01).set_label(colour_label, fontsize=7)
    np.atleast_1d(axes)[-1].set_xlabel("x (m)")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def crack_maps(path, case, stations):
    """The paper's Fig. 7: the cracks (failed springs) up to each time station."""
    t = np.asarray(case["times"])
    panels = [(f"t = {station:.2f} s: {(t <= station).sum()} cracks", case["x"][t <= station],
               case["y"][t <= station], None) for station in stations]
    strip_panels(path, panels, f"Model B, {barrier_name(case)}: cracks at time stations", "")


def force_panels(path, case, field):
    """The paper's Fig. 8 and 10: the growth of the springs' shear force at the field's times."""
    strip_panels(path, [(f"t = {t:.3f} s, front at {front_at(case, t):.0f} m, largest growth at {peak:.0f} m",
                         x, y, growth) for t, x, y, growth, peak in field],
                 f"Model B, {barrier_name(case)}: growth of each intact spring's shear force (Fig. 8 and 10)",
                 "growth of |Fs| (MN per m)")


def progressive_cracks(path, a, title):
    """Model A's cracks as the shear proceeds (the paper's Fig. 6): at the first slip (if any), at
    the largest friction force, at the row halfway from there to the end, and at the end, with the
    direction of the crack chains at each."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    log, history = a["log"], a["history"]
    displacement, last = history["shear_displacement"], len(history["step"]) - 1
    stations = [(" (first slip)", a["slip_row"])] if a["slip_row"] is not None else []
    stations += [(" (largest force)", a["peak_row"]), ("", (a["peak_row"] + last) // 2), ("", last)]
    fig, axes = plt.subplots(1, len(stations), figsize=(4 * len(stations), 2.8), sharey=True)
    for ax, (what, row) in zip(axes, stations):
        shown, found = fault_a.chains_up_to(a["scene"], history, log, row, a["candidates"])
        tension = log["cause"][shown] == cause_code("tension")
        ax.scatter(log["x"][shown], log["y"][shown], s=3, c=np.where(tension, "tab:blue", "tab:red"))
        ax.set_aspect("equal")
        ax.set_title(f"shear displacement {displacement[row]:.1f} m{what}: {shown.sum()} cracks\n"
                     f"chains {fault_a.chains_text(found)}", fontsize=8)
        ax.set_xlabel("x (m)")
    axes[0].set_ylabel("y (m)")
    fig.suptitle(title + ": cracks (blue tension, red shear) as the shear proceeds", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
