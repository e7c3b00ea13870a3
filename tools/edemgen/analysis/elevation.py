"""Elevations of a structure scene's run: the elements seen from the side, at the scale of the
structure, drawn from view.dump (analysis/viewer.py). Each element is a disc of its radius,
light grey while it keeps its pore springs and red as it loses them (its intact springs
against those it had at the first dumped step); the held elements (abutments, footings) are
dark grey, the ground is drawn below z = 0, the members are named under it, and every panel
carries its time. A panel may also show a close-up of a part (a pier) beside the whole."""
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..lammps_run import read_dump_by_step
from .viewer import ELEMENTS_DUMP

INTACT, BROKEN, HELD, GROUND = "0.78", "tab:red", "0.3", "#cdb891"


@dataclass
class View:
    """What a panel shows: the horizontal range (m), the vertical range (m) and its title."""
    x: tuple
    z: tuple
    title: str = ""


def nearest_steps(steps, dt, times):
    """The dumped steps nearest to each of `times` (s), each once, in order."""
    steps = np.asarray(steps)
    chosen = [int(steps[np.argmin(np.abs(steps * dt - t))]) for t in times]
    return sorted(set(chosen))


def damage(elements, springs_at_start):
    """Fraction of its pore springs each element has lost (0 for one that had none)."""
    had = np.array([springs_at_start.get(int(i), 0.0) for i in elements["id"]])
    intact = elements["intact_springs"]
    return np.where(had > 0, 1.0 - intact / np.maximum(had, 1.0), 0.0)


def draw_elements(ax, elements, lost, horizontal, held_types):
    """The elements as discs in the data's units, the most damaged drawn last (on top)."""
    from matplotlib.collections import EllipseCollection
    from matplotlib.colors import LinearSegmentedColormap, to_rgba

    colours = LinearSegmentedColormap.from_list("damage", [INTACT, BROKEN])(lost)
    held = np.isin(elements["type"], held_types)
    colours[held] = to_rgba(HELD)
    order = np.argsort(np.where(held, -1.0, lost), kind="stable")
    diameter = 2.0 * elements["radius"][order]
    ax.add_collection(EllipseCollection(diameter, diameter, np.zeros_like(diameter), units="xy",
                                        offsets=np.c_[elements[horizontal][order], elements["z"][order]],
                                        offset_transform=ax.transData, facecolors=colours[order],
                                        edgecolors="none"))


def draw_ground(ax, view, labels):
    """The ground below z = 0 and the members' names in it, at their places."""
    ax.axhspan(view.z[0], 0.0, color=GROUND, zorder=0)
    ax.axhline(0.0, color="0.35", lw=0.8, zorder=0)
    depth = max(0.0, -view.z[0])
    for text, x in labels:
        if view.x[0] <= x <= view.x[1]:
            ax.text(x, -0.5 * depth, text, ha="center", va="center", fontsize=8)


def elevation_sheet(outdir, dt, out, title, times, views, labels=(), horizontal="x", held_types=()):
    """One PNG: a row per time (s, the nearest dumped step) and a column per View; labels:
    [(member name, its horizontal position)] written in the ground."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    by_step = dict(read_dump_by_step(outdir / ELEMENTS_DUMP))
    if not by_step:
        raise ParameterError(f"{outdir / ELEMENTS_DUMP} has no steps")
    first = by_step[min(by_step)]
    springs_at_start = dict(zip(first["id"].astype(int).tolist(), first["intact_springs"].tolist()))
    steps = nearest_steps(list(by_step), dt, times)
    aspects = [(view.x[1] - view.x[0]) / (view.z[1] - view.z[0]) for view in views]
    across = 13.0    # inches for the row; its panels share the height, each at its own scale
    row_height = across / sum(aspects) + 0.55
    fig, axes = plt.subplots(len(steps), len(views), squeeze=False, figsize=(across, row_height * len(steps) + 0.6),
                             gridspec_kw={"width_ratios": aspects})
    for row, step in zip(axes, steps):
        elements = by_step[step]
        lost = damage(elements, springs_at_start)
        for ax, view in zip(row, views):
            draw_ground(ax, view, labels)
            draw_elements(ax, elements, lost, horizontal, held_types)
            ax.set_xlim(*view.x)
            ax.set_ylim(*view.z)
            ax.set_aspect("equal")
            ax.tick_params(labelsize=7)
            ax.set_title(f"{view.title}  t = {step * dt:.2f} s".strip(), fontsize=9, loc="left")
    fig.suptitle(f"{title}\nlight grey: pore springs intact; red: springs lost; dark grey: held elements", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)
