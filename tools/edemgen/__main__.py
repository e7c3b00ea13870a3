"""edemgen command line: `python3 -m edemgen SUBCOMMAND --help`. A subcommand per scene of the
registry (edemgen.scene), its options from the scene's declared parameters; the material
table, calibration, the verification report, the papers' results reports and the rupture
report of fault-b runs."""
import argparse
import dataclasses
import json
import pathlib
import sys
import tempfile

from . import checkpoints, lammps_run, materials, scene
from .analysis import pictures, viewer
from .checks import calibration, validation
from .errors import ParameterError
from .reports import faults, structures
from .scenes import fault_b

PAPER_REPORTS = {"faults": faults, "structures": structures}    # edemgen papers NAME: the module whose write_report runs it


def add_elastic_options(parser):
    parser.add_argument("--E", type=float, default=30e9, help="Young's modulus (Pa; concrete)")
    parser.add_argument("--nu", type=float, default=0.2, help="Poisson's ratio")
    parser.add_argument("--rho", type=float, default=2400.0, help="density (kg/m^3)")
    parser.add_argument("--radius", type=float, default=0.5, help="element radius (m)")


def add_material_options(parser):
    add_elastic_options(parser)
    parser.add_argument("--s-n", type=float, default=1.0, help="pore/element normal stiffness ratio s_n")
    parser.add_argument("--s-s", type=float, default=1.0, help="pore/element shear stiffness ratio s_s")
    parser.add_argument("--damping", type=float, default=0.0, help="damping ratio of the dashpots")
    parser.add_argument("--safety", type=float, default=0.1, help="time step = safety * Dmin / Vp")


def run_materials(args):
    material = materials.Material(args.E, args.nu, args.rho)
    springs = materials.springs_for(material, args.radius, args.dim, args.s_n, args.s_s,
                                    args.damping, args.safety)
    print(f"E = {args.E:g} Pa, nu = {args.nu:g}, rho = {args.rho:g} kg/m^3, r = {args.radius:g} m, {args.dim}d")
    print(materials.table(springs))


def run_calibrate(args):
    targets = calibration.Targets(lattice=args.lattice, radius=args.radius, E=args.E, nu=args.nu, rho=args.rho,
                                  tension=args.tension, shear=args.shear, mu=args.mu, compression=args.compression)
    with tempfile.TemporaryDirectory(prefix="edem-calibration-") as work:
        result = calibration.calibrate(targets, work, args.np)
    runs = result["runs"]
    print(f"{args.lattice} lattice, r = {args.radius:g} m: {sum(runs.values())} LAMMPS runs "
          f"({', '.join(f'{test} {count}' for test, count in runs.items())})")
    print(f"  stiffness scale {result['stiffness_scale']:.5f}: kn = {result['kn_pore']:.6g}, ks = {result['ks_pore']:.6g} "
          f"(pore and element springs); impulse-test wave speed {result['wave_speed']:.1f} m/s, Vp {result['vp']:.1f} m/s")
    print(f"  beta = {result['beta']:.8g}: direct tension strength {result['tensile_strength']:.4g} Pa "
          f"(target {args.tension:g})")
    print(f"  C = {result['cohesion']:.6g} N: direct shear strength {result['shear_strength']:.4g} Pa "
          f"(target {args.shear:g})")
    if args.compression is not None:
        print(f"  crush = {result['crush']:.6g} N: direct compression strength {result['compressive_strength']:.4g} Pa "
              f"(target {args.compression:g}; bond_coeff ... crush {result['crush']:.6g})")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(result, indent=2) + "\n")


def run_validate(args):
    with tempfile.TemporaryDirectory(prefix="edem-validation-") as work:
        report = validation.write_report(args.out, work, args.np)
    print(f"wrote {report} and its figures in {pathlib.Path(args.out) / 'validation'}")


def run_papers(args):
    with tempfile.TemporaryDirectory(prefix=f"edem-papers-{args.paper}-") as work:
        report = PAPER_REPORTS[args.paper].write_report(args.out, work, args.np)
    print(f"wrote {report} and its figures in {pathlib.Path(args.out) / args.paper}")


def run_rupture_report(args):
    cases, vp = {}, None
    for folder in args.scenes:
        summary = json.loads((pathlib.Path(folder) / "scene.json").read_text())
        times, x, _, _ = fault_b.failures(folder, summary["dt"])
        cases[fault_b.barrier_label(summary["scene"]["barrier"])] = (times, x)
        vp = summary["vp"]
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    print(fault_b.report_rupture(cases, vp, out))


# -- the scenes' subcommands, from the registry ------------------------------------------------

def option_help(field):
    """The option's help with its unit and default (argparse formats it: % doubled)."""
    unit, default = field.metadata["unit"].replace("%", "%%"), field.default
    if isinstance(default, bool):
        default = "on" if default else "off"
    elif isinstance(default, tuple):
        default = " ".join(map(str, default)) or "none"
    elif isinstance(default, float):
        default = f"{default:g}"
    elif default is None:
        default = field.metadata["none_means"]
    return f"{field.metadata['help']} ({unit + '; ' if unit else ''}default {default})"


def add_parameters(parser, parameters):
    """One option per parameter declared with scene.parameter()."""
    for field in scene.options(parameters):
        options = dict(field.metadata["argparse"])
        flag = field.metadata["flag"] or "--" + field.name.replace("_", "-")
        if isinstance(field.default, bool):     # --name and --no-name
            options.update(action=argparse.BooleanOptionalAction, default=field.default)
        else:
            options.setdefault("type", type(field.default))
            options.setdefault("metavar", flag[2:].upper().replace("-", "_"))
            options["default"] = field.default
        parser.add_argument(flag, dest=field.name, help=option_help(field), **options)


def parameters_from(args, parameters):
    """The scene's parameters dataclass from the parsed options."""
    values = {}
    for field in scene.options(parameters):
        value = getattr(args, field.name)
        value = tuple(value) if isinstance(field.default, tuple) else value
        values.update({name: value for name in (field.name, *field.metadata["also"])})
    return parameters(**values)


def saved_parameters(saved, parameters):
    """The scene's parameters dataclass from its fields as JSON saved them (dataclasses as
    dicts, tuples as lists)."""
    defaults = parameters()
    values = {}
    for name, value in saved.items():
        default = getattr(defaults, name)
        if dataclasses.is_dataclass(default) and isinstance(value, dict):
            value = type(default)(**value)
        values[name] = tuple(value) if isinstance(value, list) else value
    return parameters(**values)


THREADS_HELP = ("OpenMP threads per MPI rank for the run, default 1 (more: the edem/omp styles, -sf omp -pk omp N; "
                "needs a LAMMPS built with the OPENMP package)")


def add_scene(sub, a_scene):
    p = sub.add_parser(a_scene.name, help=a_scene.help, description=a_scene.help)
    add_parameters(p, a_scene.parameters)
    p.add_argument("--np", type=int, default=2, help="MPI ranks for the scene run (default 2)")
    p.add_argument("--threads", type=int, default=1, help=THREADS_HELP)
    p.add_argument("--run", action="store_true", help=a_scene.run_help)
    if a_scene.pictures_title(a_scene.parameters()) is not None:
        p.add_argument("--movie", action="store_true",
                       help="also write movie.gif, the snapshots as an animated picture with their times")
    p.add_argument("--out", required=True, help="output folder (new or empty)")
    p.set_defaults(handler=lambda args: run_scene(a_scene, args))


def run_scene(a_scene, args):
    """Generate the scene and, with --run, run it and report what it shows."""
    params = parameters_from(args, a_scene.parameters)
    if args.run:
        lammps_run.check_threads(args.threads, lammps_run.lmp_path())
    summary = a_scene.generate(params, args.out)
    (pathlib.Path(args.out) / checkpoints.RUN_RECORD).write_text(json.dumps(
        {"scene": a_scene.name, "parameters": dataclasses.asdict(params), "summary": summary,
         "input": a_scene.input_name, "log": a_scene.log_name}, indent=2) + "\n")
    print(a_scene.describe(params, summary, args.out))
    omp = f" -sf omp -pk omp {args.threads}" if args.threads > 1 else ""
    print(f"run: cd {args.out} && mpirun -np {args.np} <build>/lmp{omp} -in {a_scene.input_name}")
    if args.run:
        a_scene.run(args.out, args.np, args.threads)
        report_run(a_scene, params, summary, args)


def resume_scene(args):
    """Continue a killed scene run from its newest checkpoint, then report it as --run does."""
    record = checkpoints.run_record(args.out)
    a_scene = scene.registry()[record["scene"]]
    params = saved_parameters(record["parameters"], a_scene.parameters)
    step = checkpoints.resume(args.out, args.np, args.threads)
    print(f"resumed {args.out} from its checkpoint at step {step}")
    args.movie = False
    report_run(a_scene, params, record["summary"], args)


def report_run(a_scene, params, summary, args):
    """What a finished scene run shows: the report's text, the VTK files, the pictures."""
    print(a_scene.report(args.out, params, summary))
    print(f"wrote {len(viewer.write_vtk(args.out))} VTK files in {args.out}/view for ParaView "
          f"(OVITO opens {viewer.ELEMENTS_DUMP} and {viewer.SPRINGS_DUMP} directly)")
    title = a_scene.pictures_title(params)
    if title is not None:
        write_pictures(args, summary["dt"], title)
    if a_scene.written:
        print(f"wrote {args.out}: {a_scene.written}")


def write_pictures(args, dt, title):
    """snapshots.png (every snapshot, with its time) and, with --movie, movie.gif."""
    pictures.contact_sheet(args.out, dt, pathlib.Path(args.out) / "snapshots.png", title)
    if args.movie:
        pictures.movie(args.out, pathlib.Path(args.out) / "movie.gif", dt)
        print(f"wrote {args.out}/movie.gif")


def parser():
    top = argparse.ArgumentParser(prog="edemgen", description="EDEM scene generator for LAMMPS")
    sub = top.add_subparsers(dest="command", required=True)
    defaults = argparse.ArgumentDefaultsHelpFormatter

    p = sub.add_parser("materials", help="spring constants, dashpots and time step from E, nu, rho",
                       formatter_class=defaults)
    add_material_options(p)
    p.add_argument("--dim", type=int, default=3, choices=(2, 3), help="dimension")
    p.set_defaults(handler=run_materials)

    for a_scene in scene.registry().values():
        add_scene(sub, a_scene)

    p = sub.add_parser("calibrate", help="fit the stiffness scale, beta and C to Vp and target strengths by virtual tests",
                       formatter_class=defaults)
    p.add_argument("--lattice", default="hex", choices=sorted(calibration.TEST_BLOCK), help="lattice of the tests")
    add_elastic_options(p)
    p.add_argument("--tension", type=float, default=3.0e6, help="target tensile strength (Pa)")
    p.add_argument("--shear", type=float, default=6.0e6, help="target shear strength (Pa)")
    p.add_argument("--compression", type=float, default=None,
                   help="target compressive strength (Pa): also fit the springs' crush (none: never crushed)")
    p.add_argument("--mu", type=float, default=0.5, help="friction coefficient")
    p.add_argument("--np", type=int, default=2, help="MPI ranks for the runs")
    p.add_argument("--json", help="also write the result to this file")
    p.set_defaults(handler=run_calibrate)

    p = sub.add_parser("validate", help="verification against closed forms: writes validation.md and its figures",
                       formatter_class=defaults)
    p.add_argument("--out", required=True, help="folder for validation.md (the project keeps it in doc/)")
    p.add_argument("--np", type=int, default=2, help="MPI ranks for the runs")
    p.set_defaults(handler=run_validate)

    p = sub.add_parser("papers", help="reproduce a paper's results: runs every case, writes NAME.md and its figures",
                       formatter_class=defaults)
    p.add_argument("paper", choices=sorted(PAPER_REPORTS),
                   help="faults: Model A and B of the fault paper; structures: the bridge, the frames' "
                   "collapse modes and the debris of the structure papers")
    p.add_argument("--out", required=True, help="folder for the report (the project keeps it in doc/)")
    p.add_argument("--np", type=int, default=2, help="MPI ranks for the runs")
    p.set_defaults(handler=run_papers)

    p = sub.add_parser("resume", help="continue a scene run that was killed, from its newest checkpoint "
                       "(a scene generated with --restart-every), and report it as --run does")
    p.add_argument("out", help="the scene's folder")
    p.add_argument("--np", type=int, default=2, help="MPI ranks for the run, default 2 (those it was started "
                   "on give the same run bit for bit)")
    p.add_argument("--threads", type=int, default=1, help=THREADS_HELP)
    p.set_defaults(handler=resume_scene)

    p = sub.add_parser("rupture", help="rupture velocity and crack-location plot of fault-b runs")
    p.add_argument("scenes", nargs="+", help="folders of fault-b scenes that have been run")
    p.add_argument("--out", required=True, help="folder for rupture.json and rupture-front.png")
    p.set_defaults(handler=run_rupture_report)
    return top


def main(argv=None):
    cli = parser()
    args = cli.parse_args(argv)
    try:
        args.handler(args)
    except ParameterError as error:
        cli.exit(2, f"edemgen {args.command}: error: {error}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
