/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   EDEM for LAMMPS: pair_style edem, the element spring.

   Between touching elements (overlap delta = r_i + r_j - R > 0): a normal spring and
   dashpot, never attractive; a tangential spring on the displacement accumulated at the
   contact point and a tangential dashpot, capped by Coulomb friction |Fs| <= mu Fn; the
   moments of the tangential force on both elements; optionally a rolling resistance (a couple
   on the rolling displacement, capped by mu_r Fn). The kinematics are those of the pore
   spring (edem_kinematics.h). The per-contact tangential (and rolling) displacement lives in
   LAMMPS's neighbor history (fix EDEM_NEIGH_HISTORY, see fix_edem_neigh_history.cpp), so it
   survives reneighboring, migration and restarts.
------------------------------------------------------------------------- */

#include "pair_edem.h"

#include "atom.h"
#include "comm.h"
#include "edem_citation.h"
#include "edem_coefficients.h"
#include "edem_kinematics.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace EDEM;

namespace {
const char *const STYLE = "pair_style edem";
constexpr int NTANGENTIAL = 3;      // tangential displacement, history[0..2]
constexpr int NROLLING = 3;         // rolling displacement, history[3..5]
constexpr int NCOEFFICIENTS = 8;    // kn ks mu gamma_n gamma_s k_r gamma_r mu_r
// restart settings begin with this marker. Files without one hold five coefficients per pair;
// files with -2026 (15 to 17 Dec 2026) keep the contacts' history under fix NEIGH_HISTORY,
// which this version does not read (its fix EDEM_NEIGH_HISTORY holds it)
constexpr int RESTART_MARKER = -2027, NEIGH_HISTORY_MARKER = -2026;

// history value d of a contact seen from its other element, from the stored one (the pair in
// the other atom's list: sign -1): the tangential displacement changes sign with the normal;
// the rolling one does not, as v_r = R_eff (w_i - w_j) x n is the same seen from either element
double seen_from(int d, double sign, double value)
{
  return (d < NTANGENTIAL) ? sign * value : value;
}

// The ID of a new pair edem's history fix: a restart file finds the contacts' history by it,
// so it must be the same in every run of an input. LAMMPS's granular styles number it by
// Pair's count of every pair style made in the process, which clear does not reset (a second
// read_restart after clear then loses the contacts); here it is the first number no existing
// pair edem uses: 0 as before, 1 for a second sub-style of pair hybrid.
std::string unused_history_fix_id(Modify *modify)
{
  for (int n = 0;; n++) {
    const std::string id = "NEIGH_HISTORY_EDEM" + std::to_string(n);
    if (!modify->get_fix_by_id(id) && !modify->get_fix_by_id(id + "_DUMMY")) return id;
  }
}
}    // namespace

/* ---------------------------------------------------------------------- */

PairEDEM::PairEDEM(LAMMPS *lmp) :
    Pair(lmp), kn(nullptr), ks(nullptr), mu(nullptr), gamma_n(nullptr), gamma_s(nullptr),
    k_roll(nullptr), gamma_roll(nullptr), mu_roll(nullptr), maxrad(nullptr), packed_stride(0),
    nhistory(NTANGENTIAL), restart_nhistory(0), fix_history(nullptr)
{
  cite_method(lmp);
  single_enable = 1;
  no_virial_fdotr_compute = 1;
  centroidstressflag = CENTROID_NOTAVAIL;
  finitecutflag = 1;
  beyond_contact = 0;    // history only for touching pairs
  // the tangential displacement of j-i is -h of i-j; the rolling one is the same for both
  // (transfer_history), so the transfer is this style's once a pair of types rolls
  nondefault_history_transfer = 0;
  single_extra = 3;
  svector = new double[single_extra];

  // placeholder, replaced by the history fix in init_style, so that the fix order
  // follows the input script (as LAMMPS's granular pair styles do)
  id_fix_history = utils::strdup(unused_history_fix_id(modify));
  modify->add_fix(fmt::format("{}_DUMMY all DUMMY", id_fix_history));
}

PairEDEM::~PairEDEM()
{
  delete[] svector;
  if (!fix_history)
    modify->delete_fix(fmt::format("{}_DUMMY", id_fix_history));
  else
    modify->delete_fix(id_fix_history);
  delete[] id_fix_history;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(kn);
    memory->destroy(ks);
    memory->destroy(mu);
    memory->destroy(gamma_n);
    memory->destroy(gamma_s);
    memory->destroy(k_roll);
    memory->destroy(gamma_roll);
    memory->destroy(mu_roll);
    delete[] maxrad;
  }
}

/* ---------------------------------------------------------------------- */

void PairEDEM::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  compute_contacts(eflag, 0, list->inum, atom->f, atom->torque);
}

// The contacts of the neighbor list's atoms [first, last), their forces and torques added to f
// and torque (pair_style edem/omp: a thread's part of the list, into its own arrays)
void PairEDEM::compute_contacts(int eflag, int first, int last, double **f, double **torque)
{
  if (nhistory > NTANGENTIAL)
    dispatch_contacts<true>(eflag, first, last, f, torque);
  else
    dispatch_contacts<false>(eflag, first, last, f, torque);
}

// ROLLING: the contacts keep the rolling displacement too (some pair of types rolls); without
// it the kernel is the element spring's alone, with its three history values
template <bool ROLLING>
void PairEDEM::dispatch_contacts(int eflag, int first, int last, double **f, double **torque)
{
  // no history update while setup computes the forces of the current state
  if (!update->setupflag) {
    if (evflag)
      contacts_of<true, true, ROLLING>(eflag, first, last, f, torque);
    else
      contacts_of<true, false, ROLLING>(eflag, first, last, f, torque);
  } else {
    if (evflag)
      contacts_of<false, true, ROLLING>(eflag, first, last, f, torque);
    else
      contacts_of<false, false, ROLLING>(eflag, first, last, f, torque);
  }
}

// the energy and virial of one contact (f_i: its force on atom i; del = x_i - x_j)
void PairEDEM::tally_contact(int i, int j, double energy, const double *f_i, const double *del)
{
  ev_tally_xyz(i, j, atom->nlocal, force->newton_pair, energy, 0.0, f_i[0], f_i[1], f_i[2], del[0],
               del[1], del[2]);
}

template <bool EVOLVING, bool EVFLAG, bool ROLLING>
void PairEDEM::contacts_of(int eflag, int first, int last, double **f, double **torque)
{
  constexpr int STRIDE = ROLLING ? NTANGENTIAL + NROLLING : NTANGENTIAL;
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double *special_lj = force->special_lj;
  const double dt = update->dt;

  int **firsttouch = fix_history->firstflag;
  double **firsthistory = fix_history->firstvalue;

  for (int ii = first; ii < last; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    int *touch = firsttouch[i];
    double *allhistory = firsthistory[i];

    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      // weight 0: a bonded pair whose element spring bond_style edem computes, or switched off
      if (special_lj[sbmask(jlist[jj])] == 0.0) continue;
      const int j = jlist[jj] & NEIGHMASK;
      double *h = &allhistory[STRIDE * jj];

      double del[3];
      MathExtra::sub3(x[i], x[j], del);
      const double rsq = MathExtra::lensq3(del);
      const double radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum) {    // apart: the contact and its history are gone
        if (touch[jj]) {
          touch[jj] = 0;
          for (int k = 0; k < STRIDE; k++) h[k] = 0.0;
        }
        continue;
      }
      touch[jj] = 1;
      if (rsq == 0.0)
        error->one(FLERR,
                   "pair_style edem: atoms {} and {} are at the same place: a contact needs "
                   "a direction",
                   atom->tag[i], atom->tag[j]);

      const double r = sqrt(rsq), overlap = radsum - r;
      RelativeMotion m;
      relative_motion(del, r, v[i], v[j], omega[i], omega[j], radius[i], radius[j], m);
      const ContactCoefficients &c = coefficients(type[i], type[j]);
      double fs[3], force_i[3], torque_i[3], torque_j[3];
      const double fn = element_spring<EVOLVING>(m, overlap, c, dt, h, fs);
      contact_force_and_torques(m.n, fn, fs, radius[i] - 0.5 * overlap, radius[j] - 0.5 * overlap,
                                force_i, torque_i, torque_j);
      if (ROLLING && c.rolls())
        rolling_resistance<EVOLVING>(m.n, omega[i], omega[j], radius[i] * radius[j] / radsum, fn, c,
                                     dt, h + NTANGENTIAL, torque_i, torque_j);
      apply_force_and_torques(f, torque, i, j, true, newton_pair || j < nlocal, force_i, torque_i,
                              torque_j);

      if (EVFLAG) tally_contact(i, j, eflag ? contact_energy(overlap, h, c) : 0.0, force_i, del);
    }
  }
}

/* ----------------------------------------------------------------------
   The touching pairs linearised about the current state (edem_stiffness.h), for compute
   edem/stability: the element spring's elastic stiffness (the Coulomb caps left out: it bounds
   the sliding one) and the rolling resistance. The velocity is taken at the radii and the moments
   at r - overlap/2; the arms sqrt(r (r - overlap/2)) make the stiffness symmetric with the same
   nonzero eigenvalues for a pair alone (see BondEDEM::add_stiffness_links).
------------------------------------------------------------------------- */

void PairEDEM::add_stiffness_links(std::vector<StiffnessLink> &links)
{
  if (!list) return;
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
  const double *special_lj = force->special_lj;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      if (special_lj[sbmask(jlist[jj])] == 0.0) continue;    // as compute() skips them
      const int j = jlist[jj] & NEIGHMASK;
      double del[3];
      MathExtra::sub3(x[i], x[j], del);
      const double rsq = MathExtra::lensq3(del), radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum || rsq == 0.0) continue;
      const double r = sqrt(rsq), half_overlap = 0.5 * (radsum - r);
      const ContactCoefficients &c = coefficients(type[i], type[j]);
      StiffnessLink link;
      link.i = i;
      link.j = j;
      link.to_i = true;
      link.to_j = newton_pair || j < nlocal;
      MathExtra::scale3(1.0 / r, del, link.n);
      link.arm_i = sqrt(radius[i] * (radius[i] - half_overlap));
      link.arm_j = sqrt(radius[j] * (radius[j] - half_overlap));
      link.rolling_arm = radius[i] * radius[j] / radsum;
      link.k_normal = c.kn;
      link.k_tangential = c.ks;
      link.k_rolling = c.k_roll;
      link.g_normal = c.gamma_n;
      link.g_tangential = c.gamma_s;
      link.g_rolling = c.gamma_roll;
      links.push_back(link);
    }
  }
}

/* ---------------------------------------------------------------------- */

void PairEDEM::allocate()
{
  allocated = 1;
  const int np1 = atom->ntypes + 1;
  memory->create(setflag, np1, np1, "pair:setflag");
  for (int i = 1; i < np1; i++)
    for (int j = i; j < np1; j++) setflag[i][j] = 0;
  memory->create(cutsq, np1, np1, "pair:cutsq");
  memory->create(kn, np1, np1, "pair:kn");
  memory->create(ks, np1, np1, "pair:ks");
  memory->create(mu, np1, np1, "pair:mu");
  memory->create(gamma_n, np1, np1, "pair:gamma_n");
  memory->create(gamma_s, np1, np1, "pair:gamma_s");
  memory->create(k_roll, np1, np1, "pair:k_roll");
  memory->create(gamma_roll, np1, np1, "pair:gamma_roll");
  memory->create(mu_roll, np1, np1, "pair:mu_roll");
  maxrad = new double[np1];
}

/* ---------------------------------------------------------------------- */

void PairEDEM::settings(int narg, char **arg)
{
  if (narg > 0)
    error->all(FLERR, "{} takes no arguments (the cutoff follows the radii), found {}", STYLE,
               arg[0]);
}

/* ----------------------------------------------------------------------
   pair_coeff I J kn ks mu gamma_n gamma_s [rolling k_r gamma_r mu_r]
------------------------------------------------------------------------- */

void PairEDEM::coeff(int narg, char **arg)
{
  if (narg == 12 && strcmp(arg[7], "rolling") == 0 && strcmp(arg[8], "sds") == 0)
    error->all(FLERR,
               "pair_coeff for pair style edem: rolling takes k_r gamma_r mu_r, no model name "
               "(it is pair granular's rolling sds); remove sds");
  const bool rolling = narg == 11 && strcmp(arg[7], "rolling") == 0;
  if (narg != 7 && !rolling)
    error->all(FLERR,
               "pair_coeff for pair style edem: expected I J kn ks mu gamma_n gamma_s "
               "(7 values), optionally followed by rolling k_r gamma_r mu_r; found {} values{}",
               narg, narg > 7 ? fmt::format(" ({} after gamma_s)", arg[7]) : "");
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const char *const names[NCOEFFICIENTS] = {"kn",      "ks",  "mu",      "gamma_n",
                                            "gamma_s", "k_r", "gamma_r", "mu_r"};
  double value[NCOEFFICIENTS] = {0.0};
  const std::string command = fmt::format("pair_coeff {} {} for pair style edem", arg[0], arg[1]);
  read_nonnegative(lmp, command, 5, &arg[2], names, value);
  if (rolling) read_nonnegative(lmp, command, 3, &arg[8], names + 5, value + 5);
  if (value[0] <= 0.0) error->all(FLERR, "{}: kn = {} must be > 0", command, arg[2]);

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      kn[i][j] = value[0];
      ks[i][j] = value[1];
      mu[i][j] = value[2];
      gamma_n[i][j] = value[3];
      gamma_s[i][j] = value[4];
      k_roll[i][j] = value[5];
      gamma_roll[i][j] = value[6];
      mu_roll[i][j] = value[7];
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0)
    error->all(FLERR, "pair_coeff for pair style edem: no type pair in {} {}", arg[0], arg[1]);
}

/* ---------------------------------------------------------------------- */

void PairEDEM::init_style()
{
  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "{} requires atoms with radius, omega and torque (atom style sphere or "
               "bpm/sphere)",
               STYLE);
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "{} requires ghost atoms to store velocity: use comm_modify vel yes", STYLE);

  neighbor->add_request(this, NeighConst::REQ_SIZE | NeighConst::REQ_HISTORY);

  // the rolling displacement is kept only where some pair of types rolls; the history's size
  // is fixed when the first run creates it
  const int needed = history_size();
  if (!fix_history && restart_nhistory > 0 && needed != restart_nhistory)
    error->all(
        FLERR,
        "{}: the restart file's contacts hold {} history values, these coefficients need {}: "
        "rolling resistance was {} after the restart file was written",
        STYLE, restart_nhistory, needed,
        needed > restart_nhistory ? "switched on" : "switched off");
  if (!fix_history) {
    nhistory = needed;
    fix_history = dynamic_cast<FixNeighHistory *>(modify->replace_fix(
        fmt::format("{}_DUMMY", id_fix_history),
        fmt::format("{} all EDEM_NEIGH_HISTORY {}", id_fix_history, nhistory), 1));
    fix_history->pair = this;
    nondefault_history_transfer = (nhistory > NTANGENTIAL) ? 1 : 0;
  } else if (needed != nhistory)
    error->all(FLERR,
               "{}: rolling resistance was {} after the first run; give every pair_coeff's "
               "rolling keyword before it (the contacts' history has {} values per contact)",
               STYLE, needed > nhistory ? "switched on" : "switched off", nhistory);
  find_largest_radii();
}

// history values per contact these coefficients need: the rolling displacement only where
// some pair of types rolls
int PairEDEM::history_size() const
{
  if (allocated)
    for (int i = 1; i <= atom->ntypes; i++)
      for (int j = i; j <= atom->ntypes; j++)
        if (setflag[i][j] && (k_roll[i][j] > 0.0 || gamma_roll[i][j] > 0.0))
          return NTANGENTIAL + NROLLING;
  return NTANGENTIAL;
}

void PairEDEM::find_largest_radii()
{
  const int ntypes = atom->ntypes;
  std::vector<double> local(ntypes + 1, 0.0);
  for (int i = 0; i < atom->nlocal; i++)
    local[atom->type[i]] = MAX(local[atom->type[i]], atom->radius[i]);
  MPI_Allreduce(&local[1], &maxrad[1], ntypes, MPI_DOUBLE, MPI_MAX, world);
}

/* ----------------------------------------------------------------------
   no mixing rule: contact stiffness, friction and damping of unlike materials are physics the
   user must choose. The cutoff is the largest contact distance of the two types.
------------------------------------------------------------------------- */

double PairEDEM::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR,
               "{}: no coefficients for atom types {} {} (there is no mixing rule: "
               "give pair_coeff {} {} ...)",
               STYLE, i, j, i, j);
  kn[j][i] = kn[i][j];
  ks[j][i] = ks[i][j];
  mu[j][i] = mu[i][j];
  gamma_n[j][i] = gamma_n[i][j];
  gamma_s[j][i] = gamma_s[i][j];
  k_roll[j][i] = k_roll[i][j];
  gamma_roll[j][i] = gamma_roll[i][j];
  mu_roll[j][i] = mu_roll[i][j];
  const int np1 = atom->ntypes + 1;
  packed.resize(np1 * np1);
  packed_stride = np1;
  packed[i * np1 + j] =
      packed[j * np1 + i] = {kn[i][j],      ks[i][j],     mu[i][j],         gamma_n[i][j],
                             gamma_s[i][j], k_roll[i][j], gamma_roll[i][j], mu_roll[i][j]};
  return maxrad[i] + maxrad[j];
}

/* ---------------------------------------------------------------------- */

// the marker and the number of history values per contact (the neighbor history's per-atom data
// in the same file is laid out by it)
void PairEDEM::write_restart_settings(FILE *fp)
{
  const int settings[2] = {RESTART_MARKER, fix_history ? nhistory : history_size()};
  fwrite(settings, sizeof(int), 2, fp);
}

void PairEDEM::read_restart_settings(FILE *fp)
{
  int settings[2] = {0, 0};
  if (comm->me == 0) utils::sfread(FLERR, settings, sizeof(int), 2, fp, nullptr, error);
  MPI_Bcast(settings, 2, MPI_INT, 0, world);
  if (settings[0] == NEIGH_HISTORY_MARKER)
    error->all(FLERR,
               "{}: the restart file was written by an earlier version (its contacts' history "
               "kept by fix NEIGH_HISTORY): it cannot be read; run the input script again with "
               "this version",
               STYLE);
  if (settings[0] != RESTART_MARKER)
    error->all(FLERR,
               "{}: the restart file was written by an earlier version (no rolling resistance "
               "in its coefficients): it cannot be read; run the input script again with this "
               "version",
               STYLE);
  restart_nhistory = settings[1];
}

void PairEDEM::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j])
        for (double **coeff : {kn, ks, mu, gamma_n, gamma_s, k_roll, gamma_roll, mu_roll})
          fwrite(&coeff[i][j], sizeof(double), 1, fp);
    }
}

void PairEDEM::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (comm->me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (!setflag[i][j]) continue;
      for (double **coeff : {kn, ks, mu, gamma_n, gamma_s, k_roll, gamma_roll, mu_roll}) {
        if (comm->me == 0)
          utils::sfread(FLERR, &coeff[i][j], sizeof(double), 1, fp, nullptr, error);
        MPI_Bcast(&coeff[i][j], 1, MPI_DOUBLE, 0, world);
      }
    }
}

// the coefficients of types i j as pair_coeff reads them after the types
std::string PairEDEM::coefficient_text(int i, int j) const
{
  std::string text =
      fmt::format("{} {} {} {} {}", kn[i][j], ks[i][j], mu[i][j], gamma_n[i][j], gamma_s[i][j]);
  if (k_roll[i][j] > 0.0 || gamma_roll[i][j] > 0.0 || mu_roll[i][j] > 0.0)
    text += fmt::format(" rolling {} {} {}", k_roll[i][j], gamma_roll[i][j], mu_roll[i][j]);
  return text;
}

void PairEDEM::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) fmt::print(fp, "{} {}\n", i, coefficient_text(i, i));
}

void PairEDEM::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      fmt::print(fp, "{} {} {}\n", i, j, coefficient_text(i, j));
}

/* ----------------------------------------------------------------------
   the neighbor-list slot of pair i-j: in i's list (sign +1) or in j's (sign -1: its history is
   that of j-i, the opposite); only owned atoms have lists. false if neither holds the pair.
------------------------------------------------------------------------- */

bool PairEDEM::find_contact(int i, int j, double *&history, int *&touch, double &sign)
{
  for (int pass = 0; pass < 2; ++pass) {
    const int a = pass ? j : i, b = pass ? i : j;
    if (a >= atom->nlocal) continue;
    const int *jlist = list->firstneigh[a];
    for (int jj = 0; jj < list->numneigh[a]; jj++)
      if ((jlist[jj] & NEIGHMASK) == b) {
        history = &fix_history->firstvalue[a][nhistory * jj];
        touch = &fix_history->firstflag[a][jj];
        sign = pass ? -1.0 : 1.0;
        return true;
      }
  }
  return false;
}

// the stored tangential displacement of contact i-j (zero if no list holds the pair)
void PairEDEM::contact_history(int i, int j, double h[3])
{
  double *history, sign;
  int *touch;
  if (!find_contact(i, j, history, touch, sign)) {
    h[0] = h[1] = h[2] = 0.0;
    return;
  }
  for (int d = 0; d < NTANGENTIAL; d++) h[d] = sign * history[d];
}

// The history of contact j-i from that of i-j, when the neighbor lists store the pair the other
// way round (LAMMPS's default negates every value, which is wrong for the rolling part)
void PairEDEM::transfer_history(double *source, double *target, int, int)
{
  for (int d = 0; d < nhistory; d++) target[d] = seen_from(d, -1.0, source[d]);
}

// bond_style edem hands over the element spring of a pair whose pore spring is gone: from the
// next step (the special bits cleared) this style computes it, with the same tangential
// history; its rolling displacement starts from zero (the pore spring held the rotation)
void PairEDEM::adopt_contact(int i, int j, const double h[3], bool touching)
{
  double *history, sign;
  int *touch;
  if (!find_contact(i, j, history, touch, sign)) return;
  *touch = touching ? 1 : 0;
  for (int d = 0; d < nhistory; d++)
    history[d] = (touching && d < NTANGENTIAL) ? seen_from(d, sign, h[d]) : 0.0;
}

/* ----------------------------------------------------------------------
   for compute pair/local: the energy; fforce = normal force / R; svector: normal force,
   magnitude of the tangential force, overlap
------------------------------------------------------------------------- */

void *PairEDEM::extract(const char *name, int &dim)
{
  dim = 2;
  if (strcmp(name, "kn") == 0) return (void *) kn;
  if (strcmp(name, "ks") == 0) return (void *) ks;
  if (strcmp(name, "gamma_n") == 0) return (void *) gamma_n;
  if (strcmp(name, "gamma_s") == 0) return (void *) gamma_s;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

double PairEDEM::single(int i, int j, int itype, int jtype, double rsq, double /*factor_coul*/,
                        double factor_lj, double &fforce)
{
  fforce = 0.0;
  for (int k = 0; k < single_extra; k++) svector[k] = 0.0;
  const double radsum = atom->radius[i] + atom->radius[j];
  if (factor_lj == 0.0 || rsq >= radsum * radsum) return 0.0;

  double del[3];
  MathExtra::sub3(atom->x[i], atom->x[j], del);
  const double r = sqrt(rsq), overlap = radsum - r;
  RelativeMotion m;
  relative_motion(del, r, atom->v[i], atom->v[j], atom->omega[i], atom->omega[j], atom->radius[i],
                  atom->radius[j], m);
  const ContactCoefficients &c = coefficients(itype, jtype);
  double h[NTANGENTIAL + NROLLING] = {0.0}, fs[3];
  double *history, sign;
  int *touch;
  if (find_contact(i, j, history, touch, sign))
    for (int d = 0; d < nhistory; d++) h[d] = seen_from(d, sign, history[d]);
  const double fn = element_spring<false>(m, overlap, c, 0.0, h, fs);

  fforce = fn / r;
  svector[0] = fn;
  svector[1] = MathExtra::len3(fs);
  svector[2] = overlap;
  return contact_energy(overlap, h, c);
}

// the elastic energy of a contact: its element spring and, where it rolls, the rolling spring
// (h: the tangential then the rolling displacement)
double PairEDEM::contact_energy(double overlap, const double *h, const ContactCoefficients &c) const
{
  const double energy = element_spring_energy(overlap, h, c);
  return c.rolls() ? energy + rolling_energy(h + NTANGENTIAL, c) : energy;
}

/* ---------------------------------------------------------------------- */

// the per-type-pair arrays (setflag, cutsq and the coefficients), the largest radii and the
// packed coefficients; the contacts' history is counted by fix EDEM_NEIGH_HISTORY
double PairEDEM::memory_usage()
{
  if (!allocated) return 0.0;
  const double npairs = (atom->ntypes + 1.0) * (atom->ntypes + 1.0);
  return npairs * (sizeof(int) + (1.0 + NCOEFFICIENTS) * sizeof(double)) +
      (atom->ntypes + 1.0) * sizeof(double) +
      static_cast<double>(packed.capacity()) * sizeof(EDEM::ContactCoefficients);
}

// the largest distance at which an atom of this radius can touch another of the same size
double PairEDEM::atom2cut(int i)
{
  return 2.0 * atom->radius[i];
}

double PairEDEM::radii2cut(double r1, double r2)
{
  return r1 + r2;
}
