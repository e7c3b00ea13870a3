"""Stick-slip in a friction-force record: the force builds up while the sides stick and falls
when they slip ("Study of fracture process of an earthquake fault", Fig. 5: "stick-slip type
of forces").

The record is reduced to its turning points at a scale `least`: a fall goes on until the
force has risen again by `least` above the lowest value of the fall, and a rise until it has
fallen by `least` below its highest value (a zigzag). A drop is one fall from a turning peak to
the next turning trough, sized by the whole fall: a slip that the record samples over several
rows, or with a small rebound or a repeated value within it, is one drop of its full size.
"""
import numpy as np


def drops(force, least):
    """The force drops of at least `least`: a list of (peak sample, trough sample, size)."""
    force = np.asarray(force, float)
    if len(force) == 0:
        return []
    found, falling = [], False
    peak = trough = 0    # the highest sample of the rise, the lowest of the fall
    for k in range(1, len(force)):
        if not falling:
            if force[k] > force[peak]:
                peak = k
            elif force[peak] - force[k] >= least:
                falling, trough = True, k
        elif force[k] < force[trough]:
            trough = k
        elif force[k] - force[trough] >= least:
            found.append((peak, trough, float(force[peak] - force[trough])))
            falling, peak = False, k
    if falling:
        found.append((peak, trough, float(force[peak] - force[trough])))
    return found


def drop_sizes(force, share):
    """The sizes of the drops of at least `share` of the record's peak |force|, as shares of
    that peak, in the order they happened."""
    peak = float(np.max(np.abs(force))) if len(force) else 0.0
    if peak == 0.0:
        return []
    return [size / peak for _, _, size in drops(force, share * peak)]
