"""Writing a scene folder all or nothing."""
import contextlib
import os
import pathlib
import shutil
import tempfile

from .errors import ParameterError


@contextlib.contextmanager
def staged_folder(outdir):
    """Yields a staging folder beside `outdir` that becomes `outdir` only if the block completes;
    on any error it is removed, so that nothing half-written is left behind."""
    outdir = pathlib.Path(outdir)
    if outdir.exists() and any(outdir.iterdir()):
        raise ParameterError(f"output folder {outdir} exists and is not empty")
    outdir.parent.mkdir(parents=True, exist_ok=True)
    staging = pathlib.Path(tempfile.mkdtemp(prefix=".edemgen-", dir=outdir.parent))
    try:
        yield staging
        if outdir.exists():
            outdir.rmdir()
        os.replace(staging, outdir)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise


def write_run_line(folder, input_name, note):
    """run.sh: the mpirun line of the scene (LMP: the EDEM build's lmp, NP: ranks, THREADS:
    OpenMP threads per rank, bond_style edem/omp and pair_style edem/omp, where LAMMPS has the
    OPENMP package; with Open MPI and NP of 1 or 2, MPIRUN="mpirun --bind-to none" gives the
    threads their cores)."""
    (pathlib.Path(folder) / "run.sh").write_text(
        f"#!/bin/sh\n# {note}\n"
        f"${{MPIRUN:-mpirun}} -np ${{NP:-2}} ${{LMP:-lmp}} ${{THREADS:+-sf omp -pk omp $THREADS}} -in {input_name}\n")
