"""The scene interface and the registry of scenes.

A scene is one module of edemgen/scenes holding a parameters dataclass and a subclass of Scene;
defining the subclass registers it. Its parameters are declared once, with parameter(): the
default, the unit and the help of the command-line option built from them. The command line
(one subcommand per registered scene), the verification report and the tests take the scenes
from registry(), so that a new scene is its module and its test.
"""
import dataclasses
import importlib
import pkgutil

from . import lammps_run

_SCENES = {}


def parameter(default, unit, help, flag=None, also=(), none_means="the kind's own", **argparse_options):
    """A dataclass field that is a command-line option of its scene: `unit` ("" for a pure
    number), `help`, the option's name (default --the-field-name), other fields the option
    sets too (`also`), what a default of None means in the help, argparse's type, nargs,
    choices or metavar where the default does not say them."""
    return dataclasses.field(default=default, metadata={"unit": unit, "help": help, "flag": flag, "also": also,
                                                        "none_means": none_means, "argparse": argparse_options})


def restart_every_option():
    """The --restart-every option every scene with a long run has (checkpoints.py)."""
    return parameter(None, "s", "write restart files every this much simulated time of the production run, "
                     "so that edemgen resume DIR continues the run if it is killed", none_means="none", type=float)


def options(parameters):
    """The fields of a parameters dataclass declared with parameter(), in order."""
    return [field for field in dataclasses.fields(parameters) if "unit" in field.metadata]


@dataclasses.dataclass
class SpringNetwork:
    """A scene's pore springs as the checks see them: element centres (N, 3), pairs (0-based),
    kn and ks per spring, the material's springs (materials.Springs: element springs, radius,
    Vp, the time step used), mass per element, the held elements, the dimension."""
    points: object
    pairs: object
    kn: object
    ks: object
    springs: object
    mass: object
    fixed: object
    dim: int


class Scene:
    """What every scene provides. Subclasses set the class attributes and define generate,
    describe and report; run streams LAMMPS's progress of the scene's input by default."""
    name = None              # subcommand
    help = ""
    parameters = None        # the parameters dataclass
    input_name = None        # the input the scene runs ("in.bridge"; its log: log.bridge)
    run_help = ""            # --run's help: what the report says
    written = None           # what the report writes besides the text, listed after it

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        _SCENES[cls.name] = cls()

    @property
    def log_name(self):
        return "log." + self.input_name.removeprefix("in.")

    def generate(self, params, outdir):
        """Write the scene into outdir, all or nothing; returns its summary (scene.json)."""
        raise NotImplementedError

    def describe(self, params, summary, outdir):
        """What generate wrote, one or two lines."""
        raise NotImplementedError

    def run(self, outdir, nprocs, threads=1):
        """Run the generated input on nprocs MPI ranks of `threads` OpenMP threads each."""
        lammps_run.run_streaming(self.input_name, outdir, nprocs, log=self.log_name, threads=threads)

    def report(self, outdir, params, summary):
        """What the run shows: writes the report's files, returns its text."""
        raise NotImplementedError

    def pictures_title(self, params):
        """Title of the contact sheet of the snapshots (and --movie) for scenes that take them."""
        return None

    def checked(self):
        """{label: parameters} of the cases the verification report lists (default: the defaults)."""
        return {self.name: self.parameters()}

    def network(self, params):
        """The SpringNetwork of the scene for the time-step table, or None where a LAMMPS run
        makes it."""
        return None


def registry():
    """{name: Scene} of every module in edemgen/scenes, in name order."""
    package = importlib.import_module(f"{__package__}.scenes")
    for module in pkgutil.iter_modules(package.__path__):
        importlib.import_module(f"{package.__name__}.{module.name}")
    return dict(sorted(_SCENES.items()))
