/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   EDEM for LAMMPS: fix edem/excite, base excitation of a structure.

   apply inertial (the m_i alpha term of eq. 3 of "Simulation of collapse of structures due
   to earthquakes using the extended distinct element method"): every element of the group
   feels -m a_g(t).
   apply base: the group's elements move with the ground, x = x0 + u_g(t), v = v_g(t).
------------------------------------------------------------------------- */

#include "fix_edem_excite.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "edem_accelerogram.h"
#include "edem_ground_motion.h"
#include "error.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "respa.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using EDEM::AccelerogramFormat;
using EDEM::GroundState;

namespace {

const char *const STYLE = "fix edem/excite";

// Keyword values; *_set records which keywords were given, so that a keyword of the other
// excitation kind is an error rather than silently ignored.
struct Options {
  double phase = 0.0, ramp = 0.0, scale = 1.0;
  bool baseline = true;
  int axis = 0;
  AccelerogramFormat format = AccelerogramFormat::AUTO;
  bool phase_set = false, ramp_set = false, scale_set = false, baseline_set = false,
       axis_set = false, format_set = false;
  bool apply_base = false;
};

Options parse_keywords(int iarg, int narg, char **arg, LAMMPS *lmp)
{
  Error *error = lmp->error;
  Options opt;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, fmt::format("{} {}", STYLE, key), error);
    const char *value = arg[iarg + 1];
    if (key == "phase") {
      opt.phase = utils::numeric(FLERR, value, false, lmp) * MathConst::MY_PI / 180.0;
      opt.phase_set = true;
    } else if (key == "ramp") {
      opt.ramp = utils::numeric(FLERR, value, false, lmp);
      if (opt.ramp < 0.0) error->all(FLERR, "{} ramp {} must be >= 0", STYLE, value);
      opt.ramp_set = true;
    } else if (key == "scale") {
      opt.scale = utils::numeric(FLERR, value, false, lmp);
      opt.scale_set = true;
    } else if (key == "baseline") {
      opt.baseline = utils::logical(FLERR, value, false, lmp) == 1;
      opt.baseline_set = true;
    } else if (key == "axis") {
      const std::string axis = value;
      if (axis != "x" && axis != "y" && axis != "z")
        error->all(FLERR, "{} axis {}: expected x, y or z", STYLE, value);
      opt.axis = axis[0] - 'x';
      opt.axis_set = true;
    } else if (key == "format") {
      const std::string format = value;
      if (format == "auto")
        opt.format = AccelerogramFormat::AUTO;
      else if (format == "table")
        opt.format = AccelerogramFormat::TABLE;
      else if (format == "at2")
        opt.format = AccelerogramFormat::AT2;
      else
        error->all(FLERR, "{} format {}: expected auto, table or at2", STYLE, value);
      opt.format_set = true;
    } else if (key == "apply") {
      const std::string apply = value;
      if (apply != "inertial" && apply != "base")
        error->all(FLERR, "{} apply {}: expected inertial or base", STYLE, value);
      opt.apply_base = (apply == "base");
    } else {
      error->all(FLERR, "{}: unknown keyword {}", STYLE, key);
    }
    iarg += 2;
  }
  return opt;
}

void reject_keyword(bool given, const char *keyword, const char *kind, Error *error)
{
  if (given)
    error->all(FLERR, "{}: keyword {} does not apply to {} excitation", STYLE, keyword, kind);
}

}    // namespace

/* ---------------------------------------------------------------------- */

FixEDEMExcite::FixEDEMExcite(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), apply(INERTIAL), step0(update->ntimestep), time_at_step0(0.0),
    dt_since_step0(update->dt), ilevel_respa(0), nlevels_respa(0), xbase(nullptr)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, STYLE, error);

  const std::string kind = arg[3];
  if (kind == "sine")
    parse_sine(narg, arg);
  else if (kind == "file")
    parse_file(narg, arg);
  else
    error->all(FLERR, "{}: unknown excitation {} (expected sine or file)", STYLE, kind);

  vector_flag = 1;
  size_vector = 9;
  global_freq = 1;
  extvector = 0;
  respa_level_support = 1;
  restart_global = 1;

  if (apply == BASE) {
    time_integrate = 1;
    restart_peratom = 1;
    FixEDEMExcite::grow_arrays(atom->nmax);
    atom->add_callback(Atom::GROW);
    atom->add_callback(Atom::RESTART);
    const GroundState at_rest;
    for (int i = 0; i < atom->nlocal; ++i) store_base_position(i, at_rest);
  }
}

/* ---------------------------------------------------------------------- */

FixEDEMExcite::~FixEDEMExcite()
{
  if (xbase) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
    memory->destroy(xbase);
  }
}

/* ----------------------------------------------------------------------
   sine f Ax Ay Az [phase deg] [ramp T] [apply inertial|base]
------------------------------------------------------------------------- */

void FixEDEMExcite::parse_sine(int narg, char **arg)
{
  if (narg < 8) utils::missing_cmd_args(FLERR, fmt::format("{} sine", STYLE), error);
  const double frequency = utils::numeric(FLERR, arg[4], false, lmp);
  if (frequency <= 0.0) error->all(FLERR, "{} sine: frequency {} must be > 0", STYLE, arg[4]);
  double amplitude[3];
  for (int k = 0; k < 3; ++k)
    amplitude[k] =
        (strcmp(arg[5 + k], "NULL") == 0) ? 0.0 : utils::numeric(FLERR, arg[5 + k], false, lmp);
  check_z_motion_in_2d(amplitude[2] != 0.0);

  const Options opt = parse_keywords(8, narg, arg, lmp);
  reject_keyword(opt.scale_set, "scale", "sine", error);
  reject_keyword(opt.baseline_set, "baseline", "sine", error);
  reject_keyword(opt.axis_set, "axis", "sine", error);
  reject_keyword(opt.format_set, "format", "sine", error);
  apply = opt.apply_base ? BASE : INERTIAL;
  motion = std::make_unique<EDEM::SineGroundMotion>(frequency, amplitude, opt.phase, opt.ramp);
  require_finite(*motion);
}

// finite inputs whose ground motion is not (a frequency near 0, a huge scale): an error naming
// the keyword, before the run would turn every force into NaN
void FixEDEMExcite::require_finite(const EDEM::GroundMotion &ground)
{
  const std::string problem = ground.non_finite();
  if (!problem.empty()) error->all(FLERR, "{}: {}", STYLE, problem);
}

/* ----------------------------------------------------------------------
   file PATH [format auto|table|at2] [axis x|y|z] [scale s] [baseline yes|no] [apply ...]
------------------------------------------------------------------------- */

void FixEDEMExcite::parse_file(int narg, char **arg)
{
  if (narg < 5) utils::missing_cmd_args(FLERR, fmt::format("{} file", STYLE), error);
  const std::string path = arg[4];
  const Options opt = parse_keywords(5, narg, arg, lmp);
  reject_keyword(opt.phase_set, "phase", "file", error);
  reject_keyword(opt.ramp_set, "ramp", "file", error);
  apply = opt.apply_base ? BASE : INERTIAL;

  const EDEM::Accelerogram record = read_record_on_rank0(path, opt.format);
  int axis_of[3] = {opt.axis, 0, 0};
  if (record.ncomponents() == 3) {
    if (opt.axis_set)
      error->all(FLERR, "{}: keyword axis is for one-component records; {} has three", STYLE, path);
    axis_of[1] = 1;
    axis_of[2] = 2;
  }
  bool has_z_motion = false;
  for (int c = 0; c < record.ncomponents(); ++c)
    if (axis_of[c] == 2)
      for (double a : record.accel[c]) has_z_motion |= (a != 0.0);
  check_z_motion_in_2d(has_z_motion);

  auto recorded =
      std::make_unique<EDEM::RecordedGroundMotion>(record, axis_of, opt.scale, opt.baseline);
  require_finite(*recorded);
  if (comm->me == 0) {
    utils::logmesg(lmp, "{} {}: {} samples, {} component(s), t = {} to {}\n", STYLE, path,
                   record.nsamples(), record.ncomponents(), record.time.front(),
                   record.time.back());
    for (int c = 0; opt.baseline && c < recorded->ncomponents(); ++c)
      utils::logmesg(lmp, "  baseline removed from component {}: {} + {} (t - t0)\n", c + 1,
                     recorded->baseline_offset(c), recorded->baseline_slope(c));
  }
  motion = std::move(recorded);
}

/* ----------------------------------------------------------------------
   rank 0 reads the record; its samples, or the reason it failed, go to every rank
------------------------------------------------------------------------- */

EDEM::Accelerogram FixEDEMExcite::read_record_on_rank0(const std::string &path,
                                                       AccelerogramFormat format)
{
  EDEM::Accelerogram record;
  std::string failure;
  if (comm->me == 0) {
    try {
      record = EDEM::read_accelerogram(path, format);
    } catch (EDEM::AccelerogramError &e) {
      failure = e.what();
    }
  }
  int nfailure = static_cast<int>(failure.size());
  MPI_Bcast(&nfailure, 1, MPI_INT, 0, world);
  if (nfailure > 0) {
    failure.resize(nfailure);
    MPI_Bcast(&failure[0], nfailure, MPI_CHAR, 0, world);
    error->all(FLERR, "{}: {}", STYLE, failure);
  }

  int shape[2] = {record.nsamples(), record.ncomponents()};
  MPI_Bcast(shape, 2, MPI_INT, 0, world);
  record.time.resize(shape[0]);
  record.accel.resize(shape[1]);
  MPI_Bcast(record.time.data(), shape[0], MPI_DOUBLE, 0, world);
  for (auto &component : record.accel) {
    component.resize(shape[0]);
    MPI_Bcast(component.data(), shape[0], MPI_DOUBLE, 0, world);
  }
  return record;
}

void FixEDEMExcite::check_z_motion_in_2d(bool has_z_motion)
{
  if (has_z_motion && domain->dimension == 2)
    error->all(FLERR, "{}: z ground motion in a 2d simulation", STYLE);
}

/* ---------------------------------------------------------------------- */

int FixEDEMExcite::setmask()
{
  // apply inertial: a force on the group; apply base: the group's time integration
  if (apply == BASE) return INITIAL_INTEGRATE | INITIAL_INTEGRATE_RESPA;
  return POST_FORCE | POST_FORCE_RESPA;
}

/* ---------------------------------------------------------------------- */

void FixEDEMExcite::init()
{
  rebase_time_origin();    // the timestep command may have changed dt before this run
  if (utils::strmatch(update->integrate_style, "^respa")) {
    nlevels_respa = (dynamic_cast<Respa *>(update->integrate))->nlevels;
    ilevel_respa = nlevels_respa - 1;
    if (respa_level >= 0) ilevel_respa = MIN(respa_level, ilevel_respa);
  }
}

void FixEDEMExcite::reset_dt()
{
  rebase_time_origin();
}

/* ---------------------------------------------------------------------- */

void FixEDEMExcite::setup(int vflag)
{
  if (apply == BASE) return;
  if (utils::strmatch(update->integrate_style, "^verlet")) {
    post_force(vflag);
  } else {
    auto respa = dynamic_cast<Respa *>(update->integrate);
    respa->copy_flevel_f(ilevel_respa);
    post_force_respa(vflag, ilevel_respa, 0);
    respa->copy_f_flevel(ilevel_respa);
  }
}

/* ----------------------------------------------------------------------
   time since the excitation started; the step being integrated is update->ntimestep
------------------------------------------------------------------------- */

double FixEDEMExcite::elapsed_time() const
{
  return MAX(time_at_step0 + (update->ntimestep - step0) * dt_since_step0, 0.0);
}

void FixEDEMExcite::rebase_time_origin()
{
  if (update->dt == dt_since_step0) return;
  time_at_step0 += (update->ntimestep - step0) * dt_since_step0;
  step0 = update->ntimestep;
  dt_since_step0 = update->dt;
}

/* ----------------------------------------------------------------------
   apply base: the group moves rigidly with the ground and does not rotate
------------------------------------------------------------------------- */

void FixEDEMExcite::initial_integrate(int /*vflag*/)
{
  const GroundState ground = motion->at(elapsed_time());
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  double xold[3];
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < 3; ++k) {
      xold[k] = x[i][k];
      x[i][k] = xbase[i][k] + ground.disp[k];
      v[i][k] = ground.vel[k];
      if (omega) omega[i][k] = 0.0;
    }
    domain->remap_near(x[i], xold);
  }
}

void FixEDEMExcite::initial_integrate_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == nlevels_respa - 1) initial_integrate(vflag);
}

/* ----------------------------------------------------------------------
   apply inertial: f = -m a_g (a_g in distance/time^2, hence the 1/ftm2v)
------------------------------------------------------------------------- */

void FixEDEMExcite::post_force(int /*vflag*/)
{
  const GroundState ground = motion->at(elapsed_time());
  double **f = atom->f;
  const double *rmass = atom->rmass, *mass = atom->mass;
  const int *mask = atom->mask, *type = atom->type;
  const int nlocal = atom->nlocal;
  const double inv_ftm2v = 1.0 / force->ftm2v;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass ? rmass[i] : mass[type[i]];
    for (int k = 0; k < 3; ++k) f[i][k] -= m * ground.accel[k] * inv_ftm2v;
  }
}

void FixEDEMExcite::post_force_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == ilevel_respa) post_force(vflag);
}

/* ----------------------------------------------------------------------
   ground acceleration (0-2), velocity (3-5) and displacement (6-8) in x, y, z
------------------------------------------------------------------------- */

double FixEDEMExcite::compute_vector(int n)
{
  const GroundState ground = motion->at(elapsed_time());
  if (n < 3) return ground.accel[n];
  if (n < 6) return ground.vel[n - 3];
  return ground.disp[n - 6];
}

/* ----------------------------------------------------------------------
   the time origin goes into the restart file, so the motion continues without a jump
   (a step number is exact in a double up to 2^53)
------------------------------------------------------------------------- */

void FixEDEMExcite::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    const double origin[3] = {static_cast<double>(step0), time_at_step0, dt_since_step0};
    int size = sizeof(origin);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(origin, sizeof(double), 3, fp);
  }
}

void FixEDEMExcite::restart(char *buf)
{
  double origin[3];
  memcpy(origin, buf, sizeof(origin));
  step0 = static_cast<bigint>(origin[0]);
  time_at_step0 = origin[1];
  dt_since_step0 = origin[2];
}

/* ----------------------------------------------------------------------
   per-atom base positions (apply base only)
------------------------------------------------------------------------- */

void FixEDEMExcite::store_base_position(int i, const GroundState &ground)
{
  domain->unmap(atom->x[i], atom->image[i], xbase[i]);
  for (int k = 0; k < 3; ++k) xbase[i][k] -= ground.disp[k];
}

double FixEDEMExcite::memory_usage()
{
  return xbase ? 3.0 * atom->nmax * sizeof(double) : 0.0;
}

void FixEDEMExcite::grow_arrays(int nmax)
{
  memory->grow(xbase, nmax, 3, "edem/excite:xbase");
}

void FixEDEMExcite::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < 3; ++k) xbase[j][k] = xbase[i][k];
}

// an atom created during the run joins the ground where it is now
void FixEDEMExcite::set_arrays(int i)
{
  store_base_position(i, motion->at(elapsed_time()));
}

int FixEDEMExcite::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < 3; ++k) buf[k] = xbase[i][k];
  return 3;
}

int FixEDEMExcite::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < 3; ++k) xbase[nlocal][k] = buf[k];
  return 3;
}

int FixEDEMExcite::pack_restart(int i, double *buf)
{
  buf[0] = 4;    // LAMMPS convention: the count includes this first value
  for (int k = 0; k < 3; ++k) buf[k + 1] = xbase[i][k];
  return 4;
}

void FixEDEMExcite::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; ++i) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < 3; ++k) xbase[nlocal][k] = extra[nlocal][m++];
}

int FixEDEMExcite::maxsize_restart()
{
  return 4;
}

int FixEDEMExcite::size_restart(int /*nlocal*/)
{
  return 4;
}
