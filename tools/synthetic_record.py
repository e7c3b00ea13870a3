#!/usr/bin/env python3
"""Write the project's synthetic accelerogram (used by the tests and the excite example).

A deterministic, strong-motion-like record: a few damped harmonics between 0.7 and 6 Hz
under a Jennings-type envelope (rise, strong phase, exponential decay), peak about 0.4 g
horizontally and 0.25 g vertically, plus a small constant offset (0.002 g) of the kind that
makes an uncorrected record drift, so that baseline correction has something to remove.

    synthetic_record.py OUTDIR      writes OUTDIR/synthetic.AT2 (PEER NGA format, in g, one
                                    horizontal component) and OUTDIR/synthetic-xyz.txt
                                    (t ax ay az, in g)
"""
import math
import pathlib
import sys

DT = 0.01            # s
NPTS = 1001          # 10 s
OFFSET_G = 0.002     # the drift baseline correction should remove

# (frequency Hz, amplitude g, phase rad) per component
HARMONICS = {
    "x": [(0.7, 0.10, 0.3), (1.9, 0.22, 1.1), (3.0, 0.18, 2.0), (5.6, 0.07, 0.4)],
    "y": [(0.9, 0.12, 2.2), (2.4, 0.20, 0.1), (3.7, 0.12, 1.7), (6.0, 0.05, 2.9)],
    "z": [(1.3, 0.06, 0.5), (4.1, 0.12, 1.4), (5.1, 0.08, 0.9)],
}


def envelope(t):
    """Jennings et al. (1968) shape: t^2 rise to 2 s, flat to 5 s, exponential decay."""
    if t < 2.0:
        return (t / 2.0) ** 2
    if t < 5.0:
        return 1.0
    return math.exp(-0.6 * (t - 5.0))


def acceleration(axis, t):
    wave = sum(a * math.sin(2.0 * math.pi * f * t + p) for f, a, p in HARMONICS[axis])
    return envelope(t) * wave + OFFSET_G


def write_at2(path, axis="x"):
    values = [acceleration(axis, k * DT) for k in range(NPTS)]
    with open(path, "w") as out:
        out.write("PEER NGA STRONG MOTION DATABASE RECORD\n")
        out.write("EDEM synthetic record, project-made (not a recorded earthquake), component X\n")
        out.write("ACCELERATION TIME SERIES IN UNITS OF G\n")
        out.write(f"NPTS= {NPTS:6d}, DT= {DT:.4f} SEC\n")
        for k in range(0, NPTS, 5):
            out.write("".join(f"{v:15.7E}" for v in values[k:k + 5]) + "\n")


def write_table(path):
    with open(path, "w") as out:
        out.write("# EDEM synthetic record, project-made: t [s]  ax ay az [g]\n")
        for k in range(NPTS):
            t = k * DT
            out.write(f"{t:.4f} " + " ".join(f"{acceleration(a, t):.7e}" for a in "xyz") + "\n")


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    outdir = pathlib.Path(argv[1])
    outdir.mkdir(parents=True, exist_ok=True)
    write_at2(outdir / "synthetic.AT2")
    write_table(outdir / "synthetic-xyz.txt")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
