#!/usr/bin/env python3
"""Benchmark: wall time of the scenes of the papers, measured on a stretch and projected to the whole.

  bridge   the SR-14 / I-5 frame at its default resolution ("Three dimensional extended distinct
           element method applied to bridge collapse analysis" ran 5578 spheres for "several
           days" on a workstation): settling and shaking, each timed on a fraction of its steps
  fault-b  Model B of "Study of fracture process of an earthquake fault" (1500 disks): the
           rupture run, timed on a fraction of its steps

Each stretch runs at every rank count asked for, alternating, several repetitions; the median
loop time less its output (snapshots, dumps: a fixed count per run) is scaled to the scene's
full step count and the output added once. Reports steps per second, the projected wall time
of the whole scene and the speed-up from 1 rank, as a table and a JSON file.

    /usr/bin/python3 bench/scenes.py [--nprocs 1 2] [--repeats 2] [--fraction 0.1] [--json out.json]
"""
import argparse
import json
import pathlib
import statistics
import sys
import tempfile
from dataclasses import replace

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
from edemgen import lammps_run    # noqa: E402
from edemgen.scenes import bridge, fault_b    # noqa: E402


def timed_runs(out):
    """(loop time, output time, steps) of every run of more than 0 steps."""
    return [(run["loop_s"], run["sections"].get("Output", 0.0), run["steps"])
            for run in lammps_run.runs(out) if run["steps"] > 0]


def bridge_case(fraction):
    full = bridge.Bridge()
    short = replace(full, duration=full.duration * fraction, settle_time=full.settle_time * fraction)
    return "bridge", short, {"settle": full.settle_time / short.settle_time, "shake": full.duration / short.duration}


def run_bridge(scene, folder, nprocs):
    bridge.generate(scene, folder)
    runs = timed_runs(lammps_run.run("in.bridge", folder, nprocs, log="none"))
    return {"settle": runs[0], "shake": runs[1]}


def run_fault_b(scene, folder, nprocs):
    fault_b.generate(scene, folder)
    return {"rupture": timed_runs(lammps_run.run("in.rupture", folder, nprocs, log="none"))[-1]}


def projected(stages, scale):
    """Whole-scene wall time: each stage's loop time less output, scaled, plus its output."""
    return sum((loop - output) * scale[name] + output for name, (loop, output, _) in stages.items())


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--nprocs", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--fraction", type=float, default=0.1, help="fraction of each stage's steps to time")
    parser.add_argument("--json", type=pathlib.Path)
    args = parser.parse_args(argv)

    full_b = fault_b.FaultB()
    cases = [bridge_case(args.fraction) + (run_bridge,),
             ("fault-b", replace(full_b, rupture_time=full_b.rupture_time * args.fraction),
              {"rupture": 1.0 / args.fraction}, run_fault_b)]
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, scene, scale, runner in cases:
            samples = {n: [] for n in args.nprocs}
            for k in range(args.repeats):
                for n in args.nprocs:
                    samples[n].append(runner(scene, pathlib.Path(tmp) / f"{name}-{n}-{k}", n))
            for n, runs in samples.items():
                stages = {stage: tuple(statistics.median(r[stage][i] for r in runs) for i in range(3))
                          for stage in runs[0]}
                steps = int(sum(s[2] for s in stages.values()))
                loop = sum(s[0] for s in stages.values())
                results.append({"scene": name, "nprocs": n, "repeats": args.repeats, "timed_steps": steps,
                                "steps_per_s": steps / loop, "stages": stages,
                                "projected_wall_s": projected(stages, scale)})
    print(f"{'scene':8s} {'ranks':>5s} {'timed steps':>11s} {'steps/s':>9s} {'projected whole (s)':>20s} {'speed-up':>9s}")
    for r in results:
        one = next(x for x in results if x["scene"] == r["scene"] and x["nprocs"] == min(args.nprocs))
        print(f"{r['scene']:8s} {r['nprocs']:5d} {r['timed_steps']:11d} {r['steps_per_s']:9.0f} "
              f"{r['projected_wall_s']:20.1f} {one['projected_wall_s'] / r['projected_wall_s']:9.2f}")
    if args.json:
        args.json.write_text(json.dumps(results, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
