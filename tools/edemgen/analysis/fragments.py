"""The pieces a collapse leaves: elements held together by intact pore springs.

A fragment is a connected set of elements joined by intact springs (state 0 in the springs
dump of viewer.py; a cracked two-stage spring no longer holds its elements together in
tension and does not count). A loose element is a fragment of one. Fixed elements (the
footing, the ground) are left out: they are not debris.
"""
import pathlib

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from ..lammps_run import read_dump_by_step
from .viewer import SPRINGS_DUMP

SIZE_CLASSES = ((1, 1), (2, 9), (10, 99), (100, None))    # elements per fragment


def fragment_sizes(pairs, n_elements, movable):
    """Elements per fragment, largest first: pairs (K, 2) of 0-based element indices joined
    by intact springs, movable (n_elements,) bool: the elements that count."""
    pairs = np.asarray(pairs, dtype=int).reshape(-1, 2)
    keep = movable[pairs[:, 0]] & movable[pairs[:, 1]]
    pairs = pairs[keep]
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n_elements, n_elements))
    _, label = connected_components(graph, directed=False)
    sizes = np.bincount(label[movable])
    return np.sort(sizes[sizes > 0])[::-1]


def final_fragments(outdir, n_elements, movable, cracked_hold=False):
    """Fragment sizes at the last snapshot of the springs dump (atom IDs 1..n_elements).
    cracked_hold: cracked springs still in place hold their elements too (the reinforcement of
    a cracked spring of reinforced concrete does)."""
    _, springs = read_dump_by_step(pathlib.Path(outdir) / SPRINGS_DUMP)[-1]
    holding = np.ones(len(springs["state"]), dtype=bool) if cracked_hold else springs["state"] == 0
    pairs = np.c_[springs["atom1"][holding], springs["atom2"][holding]].astype(int) - 1
    return fragment_sizes(pairs, n_elements, movable)


def size_distribution(sizes):
    """{class label: (fragments, share of the elements)} over SIZE_CLASSES, and the largest."""
    total = sizes.sum()
    table = {}
    for low, high in SIZE_CLASSES:
        chosen = (sizes >= low) & (sizes <= high) if high is not None else sizes >= low
        label = f"{low}" if low == high else f"{low}-{high}" if high else f"{low}+"
        table[label] = (int(chosen.sum()), float(sizes[chosen].sum() / total) if total else 0.0)
    return {"classes": table, "largest": int(sizes[0]) if len(sizes) else 0, "fragments": int(len(sizes)),
            "elements": int(total)}


def summary_text(distribution, held_by="intact springs"):
    """One line per size class: fragments and the share of the elements they hold."""
    lines = [f"fragments held by {held_by} at the end: {distribution['fragments']} from "
             f"{distribution['elements']} elements, the largest {distribution['largest']} elements"]
    for label, (count, share) in distribution["classes"].items():
        lines.append(f"  {label:>7s} elements: {count:5d} fragments, {100 * share:5.1f} % of the elements")
    return "\n".join(lines)
