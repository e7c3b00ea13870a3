"""Stick-slip in a friction-force record: the force builds up while the sides stick and falls
when they slip ("Study of fracture process of an earthquake fault", Fig. 5: "stick-slip type
of forces").

A drop is one fall of the force from a local maximum to the next local minimum of the record
(the samples between them falling), sized by the whole fall: a slip that the record samples
over several rows is one drop of its full size, not several small ones, and a drop counts
where its size is at least `least`.
"""
import numpy as np


def drops(force, least):
    """The force drops of at least `least`: a list of (first sample, last sample, size), the
    first sample a local maximum, the last the local minimum the fall ends at."""
    force = np.asarray(force, float)
    found, start = [], None
    for k in range(1, len(force)):
        falling = force[k] < force[k - 1]
        if falling and start is None:
            start = k - 1
        if start is not None and (not falling or k == len(force) - 1):
            end = k - 1 if not falling else k
            if force[start] - force[end] >= least:
                found.append((start, end, float(force[start] - force[end])))
            start = None
    return found


def drop_sizes(force, share):
    """The sizes of the drops of at least `share` of the record's peak |force|, as shares of
    that peak, in the order they happened."""
    peak = float(np.max(np.abs(force))) if len(force) else 0.0
    if peak == 0.0:
        return []
    return [size / peak for _, _, size in drops(force, share * peak)]
