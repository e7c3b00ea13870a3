#!/usr/bin/env python3
"""Benchmark: a structure scene with the ghost cutoff the generator writes against a longer one.

The scene at its defaults (the SR-14 / I-5 bridge, the main job's input, or a frame of the
collapse paper by its kind), generated once; a copy of its folder with `comm_modify cutoff`
set to --against; both run whole on --nprocs ranks, alternating, --rounds rounds. Reports each
run's LAMMPS loop time (all runs of the input), the Comm section of its longest run, the ghosts
per rank, and whether the failure logs are identical (the cutoff must not change the collapse).

    /usr/bin/python3 bench/ghosts.py [--scene bridge|pancake|...] [--against CUTOFF] [--rounds 2]
                                     [--nprocs 2] [--json out.json]
"""
import argparse
import json
import pathlib
import re
import shutil
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
from edemgen import lammps_run    # noqa: E402
from edemgen.scenes import bridge, frames    # noqa: E402

CUTOFF_LINE = re.compile(r"^(comm_modify\s+vel yes cutoff )(\S+)$", re.MULTILINE)
# each scene: how it is generated at its defaults, its input's name, its element diameter
SCENES = {"bridge": (lambda folder: bridge.generate(bridge.Bridge(), folder), "in.bridge", 2.0 * bridge.Bridge().radius),
          **{kind: (lambda folder, kind=kind: frames.generate(frames.Frame(kind=kind), folder), "in.frame",
                    frames.Frame(kind=kind).element) for kind in frames.KINDS}}


def with_cutoff(folder, copy, script_name, cutoff):
    """A copy of a generated folder whose input has another ghost cutoff; returns the original's."""
    shutil.copytree(folder, copy)
    script = (copy / script_name).read_text()
    written = CUTOFF_LINE.search(script).group(2)
    (copy / script_name).write_text(CUTOFF_LINE.sub(rf"\g<1>{cutoff:g}", script))
    return float(written)


def timed(folder, script_name, nprocs, run_folder):
    """Run a copy of `folder`: loop time, the longest run's Comm section, ghosts per rank, the
    failure log's text."""
    shutil.copytree(folder, run_folder)
    out = lammps_run.run(script_name, run_folder, nprocs, log="none")
    runs = lammps_run.runs(out)
    longest = max(runs, key=lambda run: run["steps"])
    ghosts = [float(line.split()[1]) for line in out.splitlines() if line.startswith("Nghost:")]
    return {"loop_s": sum(run["loop_s"] for run in runs), "comm_s": longest["sections"].get("Comm", 0.0),
            "ghosts_per_rank": ghosts[-1], "failures": (run_folder / "failures.dump").read_text()}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", choices=sorted(SCENES), default="bridge")
    parser.add_argument("--against", type=float,
                        help="the other ghost cutoff (m; default 4 element diameters, what the scenes wrote before 2026-12-17)")
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--nprocs", type=int, default=2)
    parser.add_argument("--json", type=pathlib.Path)
    args = parser.parse_args(argv)

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        work = pathlib.Path(tmp)
        generate, script_name, element = SCENES[args.scene]
        if args.against is None:
            args.against = 4.0 * element
        generate(work / "written")
        written = with_cutoff(work / "written", work / "against", script_name, args.against)
        for k in range(args.rounds):
            order = ("against", "written") if k % 2 == 0 else ("written", "against")    # each first in turn
            runs = {name: timed(work / name, script_name, args.nprocs, work / f"{name}-{k}") for name in order}
            rows.append({"round": k + 1, "identical_failures": runs["against"]["failures"] == runs["written"]["failures"],
                         **{f"{name}_{key}": value for name, run in runs.items() for key, value in run.items()
                            if key != "failures"}})
    print(f"{args.scene}: ghost cutoff written {written:g} m, against {args.against:g} m; {args.nprocs} ranks")
    print(f"{'round':>5s} {'loop against':>13s} {'loop written':>13s} {'written/against':>16s} "
          f"{'Comm against':>13s} {'Comm written':>13s} {'ghosts':>11s} {'same failures':>14s}")
    for r in rows:
        print(f"{r['round']:5d} {r['against_loop_s']:13.1f} {r['written_loop_s']:13.1f} "
              f"{r['written_loop_s'] / r['against_loop_s']:16.3f} {r['against_comm_s']:13.1f} {r['written_comm_s']:13.1f} "
              f"{r['against_ghosts_per_rank']:5.0f}/{r['written_ghosts_per_rank']:<5.0f} {str(r['identical_failures']):>14s}")
    if args.json:
        args.json.write_text(json.dumps({"scene": args.scene, "written_cutoff": written, "against": args.against,
                                         "nprocs": args.nprocs, "rounds": rows}, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
