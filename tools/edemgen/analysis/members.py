"""Members of a structure scene and how they lose their pore springs.

A scene saves members.npz: `pairs` (atom IDs of each pore spring), `members` (index of the
member each spring belongs to) and `names` (the members' names, in index order). With the
failure log of bond_style edem (dump local of edem_outputs.FAILURE_VALUES, its columns named;
time in steps), these functions give the fraction of each member's springs still intact over
time, the failure sequence and a one-screen summary."""
import math
import pathlib

import numpy as np

from .. import lammps_run
from . import pictures


def save(path, pairs, members, names, **extra):
    np.savez(path, pairs=np.asarray(pairs), members=np.asarray(members), names=np.asarray(names), **extra)


def first_failure_log(outdir, log="failures.dump"):
    """(springs as (lower ID, higher ID), the failure log's columns of each one's first record:
    a crack, or a removal without one), each spring once, in the order they first failed in
    the log."""
    columns = lammps_run.read_local_dump(pathlib.Path(outdir) / log)
    id1, id2 = columns["id1"].astype(int), columns["id2"].astype(int)
    first = {}
    for k, key in enumerate(zip(np.minimum(id1, id2).tolist(), np.maximum(id1, id2).tolist())):
        if key not in first or columns["time"][k] < columns["time"][first[key]]:
            first[key] = k
    chosen = np.array(list(first.values()), dtype=int)
    return list(first), lammps_run.Columns(columns.source, {name: values[chosen] for name, values in columns.items()})


def spring_members(saved):
    """{(atom ID, atom ID) as members.npz lists them: the member index} of a loaded members.npz."""
    return {(int(i), int(j)): int(m) for (i, j), m in zip(saved["pairs"], saved["members"])}


def first_failures(outdir, log="failures.dump"):
    """(member index, step) of each spring's first failure, each spring once."""
    saved = np.load(pathlib.Path(outdir) / "members.npz")
    member_of = spring_members(saved)
    springs, first = first_failure_log(outdir, log)
    known = [k for k, key in enumerate(springs) if key in member_of]
    return (np.array([member_of[springs[k]] for k in known], dtype=int),
            np.array(first["time"][known], dtype=float))


def failure_times(outdir, dt):
    """[(member name, its number of springs, the sorted times its springs failed)]."""
    saved = np.load(pathlib.Path(outdir) / "members.npz")
    failed_member, steps = first_failures(outdir)
    return [(str(name), int((saved["members"] == m).sum()), np.sort(steps[failed_member == m] * dt))
            for m, name in enumerate(saved["names"])]


def intact_fraction(outdir, dt, times):
    """{member name: fraction of its springs intact at each of `times`}."""
    history = {}
    for name, total, failed_at in failure_times(outdir, dt):
        lost = np.searchsorted(failed_at, times, side="right")
        history[name] = 1.0 - lost / total if total else np.ones_like(times)
    return history


def failure_sequence(outdir, dt):
    """Per member: springs, springs failed over the run, and the times at which it had lost
    its first spring, 10 % and 50 % of them (None if it never did)."""
    report = {}
    for name, total, t in failure_times(outdir, dt):
        entry = {"springs": total, "failed": len(t), "first_failure_s": float(t[0]) if len(t) else None}
        for fraction in (0.1, 0.5):
            k = int(math.ceil(fraction * total)) - 1
            entry[f"lost_{int(fraction * 100)}pc_s"] = float(t[k]) if len(t) > k >= 0 else None
        report[name] = entry
    return report


def sequence_order(report):
    """The members of a failure_sequence in the order they lost 10 % of their springs (those
    that never did last)."""
    return sorted(report, key=lambda name: (report[name]["lost_10pc_s"] is None, report[name]["lost_10pc_s"] or 0.0))


def failed_in_order(report):
    """The members that lost 10 % of their springs, in that order: the failure sequence."""
    return [name for name in sequence_order(report) if report[name]["lost_10pc_s"] is not None]


def compare_sequences(first, second, tolerance):
    """Two runs' failure_sequence of one scene (at two resolutions, say): each run's failure
    sequence, whether they are the same, and for every member that lost 10 % of its springs in
    either run the two times and whether the second is within `tolerance` (relative) of the
    first (a member that failed in one run only is not)."""
    def close(a, b):
        return a is not None and b is not None and abs(b - a) <= tolerance * a

    def at_10(report, name):
        return report.get(name, {}).get("lost_10pc_s")

    names = [*first, *(name for name in second if name not in first)]
    times = {name: (at_10(first, name), at_10(second, name)) for name in names
             if at_10(first, name) is not None or at_10(second, name) is not None}
    within = {name: close(*pair) for name, pair in times.items()}
    sequences = (failed_in_order(first), failed_in_order(second))
    return {"sequences": sequences, "same_sequence": sequences[0] == sequences[1], "times_s": times,
            "within": within, "all_within": all(within.values())}


def summary_text(report):
    """One screen: the members in the order they lost 10 % of their springs."""
    order = sequence_order(report)
    lines = [f"{'member':14s} {'springs':>8s} {'failed':>8s} {'first (s)':>10s} {'10 % (s)':>9s} {'50 % (s)':>9s}"]
    for name in order:
        e = report[name]
        fmt = lambda v: f"{v:9.2f}" if v is not None else f"{'-':>9s}"    # noqa: E731
        lines.append(f"{name:14s} {e['springs']:8d} {e['failed']:8d} {fmt(e['first_failure_s']):>10s} "
                     f"{fmt(e['lost_10pc_s'])} {fmt(e['lost_50pc_s'])}")
    lines.append("failure sequence (10 % of springs lost): " + (" -> ".join(failed_in_order(report)) or "none"))
    return "\n".join(lines)


def plot_intact(path, times, history, title):
    """Fraction of springs intact against time, one curve per member."""
    def draw(ax):
        for name, fraction in history.items():
            ax.plot(times, fraction, label=name)
        ax.set_ylim(-0.02, 1.02)

    pictures.plot(path, draw, "time (s)", "pore springs intact (fraction)", title)
