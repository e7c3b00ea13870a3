"""Rupture-front post-processing: crack location against time and the rupture velocity
(Fig. 9 and 11 of "Study of fracture process of an earthquake fault"), from the failure log
of bond_style edem (dump local of its store/local fix)."""
import numpy as np

from ..errors import ParameterError


def front(times, positions, bin_width):
    """The rupture front: for each bin of position, the first failure time in it.
    Returns (bin centres, first times) of the bins that saw a failure."""
    times, positions = np.asarray(times, float), np.asarray(positions, float)
    if len(times) == 0:
        return np.empty(0), np.empty(0)
    edges = np.arange(positions.min(), positions.max() + bin_width, bin_width)
    index = np.digitize(positions, edges) - 1
    centres, first = [], []
    for k in np.unique(index):
        centres.append(edges[k] + 0.5 * bin_width)
        first.append(times[index == k].min())
    return np.array(centres), np.array(first)


def rupture_velocity(times, positions, bin_width=25.0, skip=0.1, x_range=None):
    """Least-squares slope of the front position against its time, leaving out the first
    `skip` fraction of the front's extent (the incitement); with x_range = (lo, hi) only the
    front within it. Returns (velocity, (x, t) of the fitted front)."""
    x, t = front(times, positions, bin_width)
    keep = x >= x.min() + skip * (x.max() - x.min()) if len(x) else np.zeros(0, bool)
    if x_range is not None:
        keep = (x >= x_range[0]) & (x < x_range[1])
    if keep.sum() < 3:
        raise ParameterError(f"the rupture front covers only {int(keep.sum())} bin(s) of "
                             f"{bin_width} m there: no velocity")
    slope, _ = np.polyfit(t[keep], x[keep], 1)
    return float(slope), (x[keep], t[keep])


def plot_front(path, cases, vp, title):
    """PNG of crack location against time; cases: {label: (times, positions)}."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for label, (times, positions) in cases.items():
        ax.plot(times, positions, ".", ms=2, label=label)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("crack location x (m)")
    ax.set_title(f"{title} (assumed Vp = {vp:.0f} m/s)")
    ax.legend(markerscale=5)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
