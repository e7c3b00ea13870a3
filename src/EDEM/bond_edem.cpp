/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   EDEM for LAMMPS: bond_style edem, the pore spring.

   Normal spring and dashpot in tension and compression, tangential spring and dashpot on
   the accumulated tangential displacement at the contact point (edem_kinematics.h). The
   coefficients, the failure criteria (tension R > beta R0, Mohr-Coulomb shear, crushing) and
   the force law are in edem_pore_spring.h. A failed spring is removed ("Three dimensional
   extended distinct element method applied to bridge collapse analysis") or, with two-stage
   yes ("Simulation of concrete frame collapse due to dynamic loading"), cracked: it then
   resists compression only, its tangential force capped at crack_mu Fn (at most C + mu Fn),
   and is removed once its elements are farther apart than remove_ratio R0 or its crack is
   crushed (crush).
------------------------------------------------------------------------- */

#include "bond_edem.h"

#include "atom.h"
#include "comm.h"
#include "compute_edem_stability.h"
#include "domain.h"
#include "edem_citation.h"
#include "edem_coefficients.h"
#include "edem_kinematics.h"
#include "edem_styles.h"
#include "error.h"
#include "fix_bond_history.h"
#include "fix_property_atom.h"
#include "fix_store_local.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "pair.h"
#include "pair_edem.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace EDEM;

// bond_style edem/omp computes the springs in threads. A failing spring changes what they share
// (the atoms' bond lists, the failure log and counts, the pair style's contacts): one thread at
// a time does that.
#if defined(_OPENMP)
#define EDEM_ONE_THREAD_AT_A_TIME _Pragma("omp critical(edem_spring_failure)")
#else
#define EDEM_ONE_THREAD_AT_A_TIME
#endif

namespace {

const char *const STYLE = "bond_style edem";
const char *const FAILURE_COUNTS_FIX = "EDEM_FAILURE_COUNTS";
const char *const HISTORY_SYNC_FIX = "EDEM_HISTORY_SYNC";
// the time-step check's stability analysis: its compute and the Lanczos residual it asks for
// (on bench/stability.py's 100,000-sphere lattice omega_max then comes out 1.4e-4 below the
// converged value, far inside the warning's margin, in 40 to 64 steps' time)
const char *const STABILITY_COMPUTE = "EDEM_STABILITY";
constexpr double STABILITY_TOLERANCE = 1.0e-3;

// store/local values, in the order of BondEDEM::LogValue: the BPM ones (id1 id2 time x y z)
// and the cause of the failure
const char *const LOG_VALUE_NAMES[] = {"id1", "id2", "time", "x", "y", "z", "cause"};
constexpr int NLOG_VALUE_NAMES = sizeof(LOG_VALUE_NAMES) / sizeof(LOG_VALUE_NAMES[0]);

int log_value_index(const char *name)
{
  for (int k = 0; k < NLOG_VALUE_NAMES; ++k)
    if (strcmp(name, LOG_VALUE_NAMES[k]) == 0) return k;
  return -1;
}

// the per-atom vector counting the springs failed by a criterion: i_edem_<name>_failures
std::string failure_count_name(const FailureCriterion &criterion)
{
  return fmt::format("edem_{}_failures", criterion.name);
}

int criterion_index(Cause cause)
{
  for (int k = 0; k < NCRITERIA; ++k)
    if (FAILURE_CRITERIA[k].cause == cause) return k;
  return -1;
}

// a bond's atom IDs, the lower first: the key of single()'s bond index
std::pair<tagint, tagint> tag_pair(tagint a, tagint b)
{
  return (a < b) ? std::make_pair(a, b) : std::make_pair(b, a);
}

// Restart sections of bond_style edem begin with this marker and then the text of
// BondEDEM::restart_layout(). Earlier files began with -8 (12 Dec 2026 to 15 Dec 2026) or
// with the two-stage flag, 0 or 1 (before).
constexpr int RESTART_MARKER = -2026;
constexpr int MAX_RESTART_STRING = 4096;

}    // namespace

std::size_t BondEDEM::TagPairHash::operator()(const std::pair<tagint, tagint> &tags) const
{
  const std::size_t first = std::hash<tagint>()(tags.first);
  return first ^
      (std::hash<tagint>()(tags.second) + 0x9e3779b97f4a7c15ULL + (first << 6) + (first >> 2));
}

/* ---------------------------------------------------------------------- */

BondEDEM::BondEDEM(LAMMPS *_lmp) :
    BondBPM(_lmp), coefficient_values(nullptr), two_stage(0), remove_ratio(1.5), log_every(0),
    failure_log(nullptr), index_history(-1), index_built_at(-1), index_stale(true),
    element_springs(nullptr), stability(nullptr), warned_time_step(false)
{
  for (int &index : index_failure_count) index = -1;
  cite_method(lmp);
  partial_flag = 1;
  // The element springs act between bonded elements too, as in the papers. By default this
  // style computes them (overlay/pair no: pair styles skip bonded pairs), which saves the pair
  // style a second pass over the bonded pairs; with overlay/pair yes pair_style edem does.
  overlay_flag = 0;
  // as for BPM: the style needs the box to exist (it creates fixes), so coefficients cannot
  // come from a data file's Bond Coeffs section; write_data leaves them out
  writedata = 0;
  nhistory = NHISTORY;
  // The history evolves, but FixBondHistory's own copy-back to the atoms stays off: at a run's
  // setup it would use a stale bond list after write_restart has migrated atoms. Fix
  // EDEM_HISTORY_SYNC copies instead (see fix_edem_history_sync.cpp).
  update_flag = 0;
  id_fix_bond_history = utils::strdup("HISTORY_EDEM");
  single_extra = 10;
  svector = new double[single_extra];
  // created with the style, so that it stands where bond_style does among the fixes: before any
  // fix defined later that migrates atoms in pre_exchange (fix balance), as it must
  if (!modify->get_fix_by_id(HISTORY_SYNC_FIX))
    modify->add_fix(fmt::format("{} all EDEM_HISTORY_SYNC", HISTORY_SYNC_FIX));
}

BondEDEM::~BondEDEM()
{
  delete[] svector;
  if (modify->get_fix_by_id(HISTORY_SYNC_FIX)) modify->delete_fix(HISTORY_SYNC_FIX);
  if (stability && modify->get_compute_by_id(STABILITY_COMPUTE) == stability)
    modify->delete_compute(STABILITY_COMPUTE);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(coefficient_values);
  }
}

/* ----------------------------------------------------------------------
   the natural length R0 is the distance when the bond is first seen
------------------------------------------------------------------------- */

void BondEDEM::store_natural_length(int n, int i, int j)
{
  double del[3];
  MathExtra::sub3(atom->x[i], atom->x[j], del);
  double *history = fix_bond_history->bondstore[n];
  history[R0] = MathExtra::len3(del);
  history[HX] = history[HY] = history[HZ] = 0.0;
  history[STATE] = INTACT;
  history[PLASTIC] = history[SLIP] = 0.0;
  // a spring created between touching elements carries on their contact's history
  if (element_springs)
    element_springs->contact_history(i, j, &history[EX]);
  else
    history[EX] = history[EY] = history[EZ] = 0.0;
}

/* ---------------------------------------------------------------------- */

void BondEDEM::compute(int eflag, int vflag)
{
  begin_springs(eflag, vflag);
  compute_springs(eflag, 0, neighbor->nbondlist, atom->f, atom->torque);
  end_springs();
}

// What a step does before and after the springs themselves (bond_style edem/omp computes them
// in threads in between): the history's state, the tallies, and the time-step check at a run's
// setup
void BondEDEM::begin_springs(int eflag, int vflag)
{
  if (!fix_bond_history->stored_flag) fix_bond_history->stored_flag = true;
  if (hybrid_flag) fix_bond_history->compress_history();
  ev_init(eflag, vflag);
  if (update->setupflag && update->whichflag == 1) check_time_step();
}

void BondEDEM::end_springs()
{
  if (hybrid_flag) fix_bond_history->uncompress_history();
}

// The springs of bond-list entries [first, last), their forces and torques added to f and torque
void BondEDEM::compute_springs(int eflag, int first, int last, double **f, double **torque)
{
  // no history update and no failure while setup computes the forces of the current state, nor
  // in a minimization, whose line search visits trial states that are no history of the springs
  const bool evolving = !update->setupflag && update->whichflag == 1;
  const bool element = element_springs != nullptr;
  if (evolving) {
    if (element)
      dispatch_springs<true, true>(eflag, first, last, f, torque);
    else
      dispatch_springs<true, false>(eflag, first, last, f, torque);
  } else {
    if (element)
      dispatch_springs<false, true>(eflag, first, last, f, torque);
    else
      dispatch_springs<false, false>(eflag, first, last, f, torque);
  }
}

template <bool EVOLVING, bool ELEMENT>
void BondEDEM::dispatch_springs(int eflag, int first, int last, double **f, double **torque)
{
  if (evflag)
    spring_batches<EVOLVING, true, ELEMENT>(eflag, first, last, f, torque);
  else
    spring_batches<EVOLVING, false, ELEMENT>(eflag, first, last, f, torque);
}

// the energy and virial of one spring (f_i: its force on atom i; del = x_i - x_j)
void BondEDEM::tally_spring(int i, int j, double energy, const double *f_i, const double *del)
{
  ev_tally_xyz(i, j, atom->nlocal, force->newton_bond, energy, f_i[0], f_i[1], f_i[2], del[0],
               del[1], del[2]);
}

/* ----------------------------------------------------------------------
   The springs go in batches, each step of their computation over the whole batch before the
   next: the geometry (spring_geometry), the relative velocities, the element springs, the
   pore springs, then the forces added to the atoms in the bond list's order. A step's loop is
   short, so that the processor overlaps one spring's square roots and divisions with the next
   ones' (in one long loop each spring waited for them). Per spring the arithmetic is that of
   one pass, and so are the results, to the bit. EVOLVING: the history advances and springs may
   fail (not at setup). ELEMENT: this style computes the element springs between bonded
   elements (overlay/pair no).
------------------------------------------------------------------------- */

template <bool EVOLVING, bool EVFLAG, bool ELEMENT>
void BondEDEM::spring_batches(int eflag, int first, int last, double **f, double **torque)
{
  SpringGeometry batch[SPRING_BATCH];
  SpringForces forces[SPRING_BATCH];
  double **v = atom->v, **omega = atom->omega;
  for (int start = first; start < last; start += SPRING_BATCH) {
    const int count = spring_geometry<EVOLVING>(start, MIN(start + SPRING_BATCH, last), batch);
    for (int b = 0; b < count; b++) {
      SpringGeometry &g = batch[b];
      relative_velocity(v[g.i], v[g.j], omega[g.i], omega[g.j], g.lever_i, g.lever_j, g.motion);
    }
    // the element spring first: a pore spring that is removed now hands its history over
    for (int b = 0; b < count; b++)
      forces[b].touching =
          ELEMENT && bonded_element_spring<EVOLVING, EVFLAG>(batch[b], forces[b].element, eflag);
    for (int b = 0; b < count; b++)
      forces[b].pore_acts = pore_spring<EVOLVING, EVFLAG>(batch[b], forces[b].pore, eflag);
    for (int b = 0; b < count; b++) add_spring_forces<EVFLAG>(batch[b], forces[b], f, torque);
  }
}

// The geometry of the pair g.i, g.j now: del = x_i - x_j, the normal, whether the elements touch,
// their overlap and the lever arms r - overlap/2; false where they are at the same place (no
// normal).
inline bool BondEDEM::pair_geometry(double **x, const double *radius, SpringGeometry &g)
{
  MathExtra::sub3(x[g.i], x[g.j], g.del);
  const double rsq = MathExtra::lensq3(g.del);
  if (rsq == 0.0) return false;
  contact_normal(g.del, sqrt(rsq), g.motion);
  const double radsum = radius[g.i] + radius[g.j];
  g.touching = rsq < radsum * radsum;    // the test of pair_style edem
  g.overlap = radsum - g.motion.r;
  g.lever_i = radius[g.i] - 0.5 * g.overlap;
  g.lever_j = radius[g.j] - 0.5 * g.overlap;
  return true;
}

// Asks the processor to fetch a spring's history (NHISTORY doubles, 80 bytes: two cache lines)
// ahead of its use: on a lattice larger than the caches the histories stream from memory, and
// each spring's wait for its own was the kernel's largest stall (bench/README.md).
static inline void prefetch_history(const double *history)
{
#if defined(__GNUC__)
  __builtin_prefetch(history, 1);
  __builtin_prefetch(history + BondEDEM::NHISTORY - 1, 1);
#else
  (void) history;
#endif
}

// Geometry of the intact or cracked springs among bond-list entries [first, last); returns how
// many. The natural length is stored when a spring is first seen, and (EVOLVING) the tangential
// displacement is turned into the tangent plane of the current normal.
template <bool EVOLVING> int BondEDEM::spring_geometry(int first, int last, SpringGeometry *batch)
{
  double **x = atom->x;
  const double *radius = atom->radius;
  const tagint *tag = atom->tag;
  int **bondlist = neighbor->bondlist;
  double **bondstore = fix_bond_history->bondstore;
  const int nbondlist = neighbor->nbondlist;
  int count = 0;
  for (int n = first; n < last; n++) {
    if (n + HISTORY_AHEAD < nbondlist) prefetch_history(bondstore[n + HISTORY_AHEAD]);
    const int type = bondlist[n][2];
    if (type <= 0) continue;
    SpringGeometry &g = batch[count++];
    g.n = n;
    g.type = type;
    // the atom with the lower ID first: both ranks holding the bond compute it identically
    g.i = bondlist[n][0];
    g.j = bondlist[n][1];
    if (tag[g.j] < tag[g.i]) std::swap(g.i, g.j);
    g.history = bondstore[n];
    if (g.history[R0] <= 0.0 || std::isnan(g.history[R0])) store_natural_length(n, g.i, g.j);

    if (!pair_geometry(x, radius, g))
      error->one(FLERR,
                 "{}: the elements of the spring between atoms {} and {} are at the same "
                 "place: a pore spring needs a direction",
                 STYLE, tag[g.i], tag[g.j]);
  }
  if (EVOLVING)
    for (int b = 0; b < count; b++) keep_tangent(&batch[b].history[HX], batch[b].motion.n);
  return count;
}

// The pore spring and the element spring of one bonded pair, added to the atoms. Both act at
// the same contact point along the same normal: their forces add before the moments.
template <bool EVFLAG>
void BondEDEM::add_spring_forces(const SpringGeometry &g, SpringForces &forces, double **f,
                                 double **torque)
{
  if (!forces.touching && !forces.pore_acts) return;
  const SpringForce &element = forces.element;
  SpringForce &total = forces.pore_acts ? forces.pore : forces.element;
  if (forces.touching && forces.pore_acts) {
    total.fn += element.fn;
    for (int d = 0; d < 3; d++) total.fs[d] += element.fs[d];
    total.energy += element.energy;
  }

  double force_i[3], torque_i[3], torque_j[3];
  contact_force_and_torques(g.motion.n, total.fn, total.fs, g.lever_i, g.lever_j, force_i, torque_i,
                            torque_j);
  const int nlocal = atom->nlocal, newton_bond = force->newton_bond, i = g.i, j = g.j;
  apply_force_and_torques(f, torque, i, j, newton_bond || i < nlocal, newton_bond || j < nlocal,
                          force_i, torque_i, torque_j);
  if (EVFLAG) tally_spring(i, j, total.energy, force_i, g.del);
}

// The pore spring; false when it fails and is removed now (it then makes no force).
template <bool EVOLVING, bool EVFLAG>
inline bool BondEDEM::pore_spring(SpringGeometry &g, SpringForce &out, int eflag)
{
  const PoreSpringCoefficients &c = coefficients[g.type];
  const RelativeMotion &m = g.motion;
  double *history = g.history;
  const double r = m.r, r0 = history[R0];
  int state = static_cast<int>(history[STATE]);
  const double fn_elastic = c.kn * (r0 - r);
  double *h = &history[HX];
  if (EVOLVING) accumulate_tangential(h, m.vtr, update->dt);

  Cause cracked_now = INTACT;
  if (EVOLVING && break_flag && state == INTACT) {
    if (c.slip_weakening > 0.0) weaken_in_shear(c, fn_elastic, h, history[SLIP]);
    const FailureCriterion *failed =
        failed_criterion({r, r0, fn_elastic, MathExtra::lensq3(h), history[SLIP]}, c);
    if (failed) {
      record_failure(g.i, g.j, failed->cause);
      if (!two_stage || failed->always_removed) {
        break_spring(g);
        return false;
      }
      cracked_now = failed->cause;
      state = cracked_now;
      history[STATE] = state;
    }
  }
  if (EVOLVING && state != INTACT) {
    const Cause removed = crack_removal(c, r, r0, fn_elastic, cracked_now);
    if (removed != INTACT) {
      record_failure(g.i, g.j, removed);
      break_spring(g);
      return false;
    }
  }

  double plastic = history[PLASTIC];
  out.fn = pore_spring_force(c, state, cracked_now, fn_elastic, r, r0, m, history[SLIP], h, out.fs,
                             plastic);
  if (EVOLVING) history[PLASTIC] = plastic;
  out.energy = (EVFLAG && eflag) ? pore_spring_energy(c, state, r, r0, h, plastic) : 0.0;
  return true;
}

// The element spring of a bonded pair while its elements touch (in compression K_N = k_e + k_p:
// eq. 9 of "Three dimensional extended distinct element method applied to bridge collapse
// analysis"), as pair_style edem computes it: the spring's normal, the radii as arms, its own
// tangential displacement in the bond's history. false when apart (the history is cleared).
template <bool EVOLVING, bool EVFLAG>
inline bool BondEDEM::bonded_element_spring(SpringGeometry &g, SpringForce &out, int eflag)
{
  double *h = &g.history[EX];
  if (!g.touching) {
    h[0] = h[1] = h[2] = 0.0;
    return false;
  }
  // the radii as arms, r = lever + overlap/2: the contact point's velocity loses
  // (overlap/2) (w_i + w_j) x n more than the pore spring's
  const int i = g.i, j = g.j;
  RelativeMotion contact = g.motion;
  double spin[3], spin_x_n[3];
  MathExtra::add3(atom->omega[i], atom->omega[j], spin);
  MathExtra::cross3(spin, contact.n, spin_x_n);
  MathExtra::scaleadd3(-0.5 * g.overlap, spin_x_n, contact.vtr, contact.vtr);
  const ContactCoefficients &c = element_springs->coefficients(atom->type[i], atom->type[j]);
  out.fn = element_spring<EVOLVING>(contact, g.overlap, c, update->dt, h, out.fs);
  out.energy = (EVFLAG && eflag) ? element_spring_energy(g.overlap, h, c) : 0.0;
  return true;
}

/* ----------------------------------------------------------------------
   The springs linearised about the current state (edem_stiffness.h), for compute
   edem/stability: one link per pore spring, another for the element spring of touching bonded
   elements when this style computes it. A pore spring's contact point is at the lever arms
   l = r - overlap/2 from the centres, for its velocity and its moments alike. A cracked spring
   resists compression only, with its reinforcement's elastic stiffness steel_k both ways; the
   Coulomb caps are left out (the elastic stiffness bounds the sliding one). The element spring
   takes its velocity at the radii and its moments at the lever arms, which makes its own
   stiffness unsymmetric; the arms sqrt(r l) give it the symmetric one with the same nonzero
   eigenvalue, ks (w_n + r_i l_i / I_i + r_j l_j / I_j), for a pair alone.
------------------------------------------------------------------------- */

void BondEDEM::add_stiffness_links(std::vector<StiffnessLink> &links)
{
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *atype = atom->type;
  const int nlocal = atom->nlocal, newton_bond = force->newton_bond;
  int **bondlist = neighbor->bondlist;
  double **bondstore = fix_bond_history->bondstore;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    const int type = bondlist[n][2];
    if (type <= 0 || !setflag[type]) continue;    // removed, or another style's (bond hybrid)
    SpringGeometry g;
    g.i = bondlist[n][0];
    g.j = bondlist[n][1];
    // no direction: the force computation stops on it with its error
    if (!pair_geometry(x, radius, g)) continue;
    const int i = g.i, j = g.j;
    const PoreSpringCoefficients &c = coefficients[type];
    StiffnessLink link;
    link.i = i;
    link.j = j;
    link.to_i = newton_bond || i < nlocal;
    link.to_j = newton_bond || j < nlocal;
    MathExtra::copy3(g.motion.n, link.n);
    link.arm_i = g.lever_i;
    link.arm_j = g.lever_j;
    link.rolling_arm = link.k_rolling = link.g_rolling = 0.0;

    // a spring whose natural length is not stored yet (it is when the spring first computes its
    // force) is intact at its current length
    const double *history = bondstore[n];
    const bool stored = history[R0] > 0.0;
    const double r = g.motion.r, r0 = stored ? history[R0] : r;
    const int state = stored ? static_cast<int>(history[STATE]) : INTACT;
    const bool resists = state == INTACT || r < r0;
    link.k_normal = (resists ? c.kn : 0.0) + (reinforced_crack(c, state) ? c.steel_k : 0.0);
    link.g_normal = resists ? c.gamma_n : 0.0;
    link.k_tangential = c.ks;
    link.g_tangential = c.gamma_s;
    links.push_back(link);

    if (element_springs && g.touching) {
      const ContactCoefficients &e = element_springs->coefficients(atype[i], atype[j]);
      link.arm_i = sqrt(radius[i] * link.arm_i);
      link.arm_j = sqrt(radius[j] * link.arm_j);
      link.k_normal = e.kn;
      link.g_normal = e.gamma_n;
      link.k_tangential = e.ks;
      link.g_tangential = e.gamma_s;
      links.push_back(link);
    }
  }
}

/* ----------------------------------------------------------------------
   time-step check at every run's setup: the stability analysis of the springs and contacts
   (compute edem/stability, every element free to move). The step is unstable when
   the growth dt^2 theta reaches 4: an error. When the step 1 / WARNING_MARGIN longer would be,
   contacts that form or springs that stiffen during the run can cross the limit: a warning. The
   mode closest to instability, its own limit and where it is largest go to the log.
------------------------------------------------------------------------- */

void BondEDEM::check_time_step()
{
  if (!stability || modify->get_compute_by_id(STABILITY_COMPUTE) != stability)
    error->all(FLERR,
               "{}: compute {} (the time-step check's) was deleted or replaced: the ID is "
               "reserved for this style",
               STYLE, STABILITY_COMPUTE);
  const double dt = update->dt;
  const ComputeEDEMStability::Result mode = stability->analyse(false, dt / WARNING_MARGIN);
  if (std::isinf(mode.limit)) return;    // nothing is linked
  const double limit = mode.limit;
  const std::string where = fmt::format("atom {} at ({:.6g}, {:.6g}, {:.6g})", mode.atom,
                                        mode.position[0], mode.position[1], mode.position[2]);
  const std::string which = fmt::format("omega {:.6g} rad/s, damping rate {:.6g} 1/s",
                                        mode.mode_omega, mode.damping_rate);
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "{}: stability limit of the time step {:.6g} ({}, the mode largest at {}); "
                   "timestep {:.6g} is {:.3g} of it\n",
                   STYLE, limit, which, where, dt, dt / limit);
  if (mode.growth >= ComputeEDEMStability::UNSTABLE_GROWTH)
    error->all(FLERR,
               "{}: timestep {} exceeds the stability limit {} of the springs and contacts "
               "(their stiffness and dashpots: {}): the mode, largest at {}, would grow "
               "without bound; reduce the timestep",
               STYLE, dt, limit, which, where);
  if (!mode.probe_stable && !warned_time_step && comm->me == 0) {
    error->warning(FLERR,
                   "{}: timestep {} is within {:.0f} % of the stability limit {} (the mode is "
                   "largest at {}): contacts that form may cross it",
                   STYLE, dt, 100.0 * (1.0 - WARNING_MARGIN), limit, where);
    warned_time_step = true;
  }
}

// Why a cracked spring goes now, INTACT where it stays: its elements apart (past remove R0, or
// its bars ruptured), or its crack's faces crushed (crush, with break yes). A crack of this step
// is crushed from the next one: one failure a step.
Cause BondEDEM::crack_removal(const PoreSpringCoefficients &c, double r, double r0,
                              double fn_elastic, Cause cracked_now) const
{
  if (r > remove_ratio * r0 || reinforcement_ruptured(c, r, r0)) return SEPARATION;
  if (break_flag && cracked_now == INTACT && crushed(c, fn_elastic)) return CRUSHING;
  return INTACT;
}

/* ----------------------------------------------------------------------
   the spring is gone (its failure recorded by the caller): BPM removes it from the atoms and
   the special lists
------------------------------------------------------------------------- */

void BondEDEM::break_spring(const SpringGeometry &g)
{
  neighbor->bondlist[g.n][2] = 0;
  EDEM_ONE_THREAD_AT_A_TIME
  {
    process_broken(g.i, g.j);
    index_stale = true;
    // the pair style takes the element spring over, with its history, from the next step
    if (element_springs) element_springs->adopt_contact(g.i, g.j, &g.history[EX], g.touching);
  }
}

/* ----------------------------------------------------------------------
   count the failure on the owned atoms and log it once, on the rank that owns the atom with
   the lower ID (with newton off every rank holding the bond computes it)
------------------------------------------------------------------------- */

void BondEDEM::record_failure(int i, int j, Cause cause)
{
  EDEM_ONE_THREAD_AT_A_TIME
  {
    const int nlocal = atom->nlocal;
    const int criterion = criterion_index(cause);
    if (criterion >= 0) {
      int *count = atom->ivector[index_failure_count[criterion]];
      if (i < nlocal) count[i]++;
      if (j < nlocal) count[j]++;
    }
    if (failure_log && i < nlocal) log_failure(i, j, cause);
  }
}

void BondEDEM::log_failure(int i, int j, Cause cause)
{
  double **x = atom->x;
  for (std::size_t k = 0; k < log_values.size(); ++k) {
    double &value = log_row[k];
    switch (log_values[k]) {
      case ID1:
        value = atom->tag[i];
        break;
      case ID2:
        value = atom->tag[j];
        break;
      case STEP:
        value = update->ntimestep;
        break;
      case X:
        value = 0.5 * (x[i][0] + x[j][0]);
        break;
      case Y:
        value = 0.5 * (x[i][1] + x[j][1]);
        break;
      case Z:
        value = 0.5 * (x[i][2] + x[j][2]);
        break;
      default:
        value = cause;
        break;
    }
  }
  failure_log->add_data(log_row.data(), i, j);
}

/* ----------------------------------------------------------------------
   per-atom copies of the history (FixBondHistory's arrays), found by the partner's ID in the
   owned atom's bond list (the slots shift as springs break)
------------------------------------------------------------------------- */

void BondEDEM::write_history_to_atoms()
{
  if (!fix_bond_history || !fix_bond_history->stored_flag) return;
  int **bondlist = neighbor->bondlist;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    if (bondlist[n][2] <= 0) continue;
    copy_history_to_atom(n, bondlist[n][0], bondlist[n][1]);
    copy_history_to_atom(n, bondlist[n][1], bondlist[n][0]);
  }
}

void BondEDEM::read_history_from_atoms()
{
  // FixBondHistory's own setup: allocates the per-bond array the first time, then fills it
  // from the atoms' copy in the current bond list's order
  fix_bond_history->setup_post_neighbor();
}

void BondEDEM::copy_history_to_atom(int n, int a, int partner)
{
  if (a >= atom->nlocal) return;
  const tagint partner_tag = atom->tag[partner];
  for (int m = 0; m < atom->num_bond[a]; m++)
    if (atom->bond_atom[a][m] == partner_tag && setflag[atom->bond_type[a][m]]) {
      double *stored = &atom->darray[index_history][a][m * NHISTORY];
      for (int d = 0; d < NHISTORY; d++) stored[d] = fix_bond_history->bondstore[n][d];
      return;
    }
}

int BondEDEM::find_bond(int i, int j)
{
  if (index_stale || index_built_at != neighbor->lastcall) {
    bond_index.clear();
    for (int n = 0; n < neighbor->nbondlist; n++)
      bond_index[tag_pair(atom->tag[neighbor->bondlist[n][0]],
                          atom->tag[neighbor->bondlist[n][1]])] = n;
    index_built_at = neighbor->lastcall;
    index_stale = false;
  }
  auto found = bond_index.find(tag_pair(atom->tag[i], atom->tag[j]));
  return (found == bond_index.end()) ? -1 : found->second;
}

/* ---------------------------------------------------------------------- */

void BondEDEM::allocate()
{
  allocated = 1;
  const int np1 = atom->nbondtypes + 1;
  memory->create(coefficient_values, NCOEFFICIENTS, np1, "bond:coefficient_values");
  memory->create(setflag, np1, "bond:setflag");
  for (int i = 1; i < np1; i++) setflag[i] = 0;
}

/* ----------------------------------------------------------------------
   bond_coeff T kn ks beta C mu gamma_n gamma_s [keyword value ...]: the positional coefficients of
   PORE_SPRING_COEFFICIENTS in their order, then its keyword ones as "name value"
------------------------------------------------------------------------- */

void BondEDEM::coeff(int narg, char **arg)
{
  std::string positional, keywords;
  int npositional = 0;
  for (const CoefficientField &field : PORE_SPRING_COEFFICIENTS) {
    std::string &names = field.keyword ? keywords : positional;
    names += (names.empty() ? "" : " ") + std::string(field.name);
    if (!field.keyword) npositional++;
  }
  if (narg < 1 + npositional)
    error->all(FLERR,
               "bond_coeff for bond style edem: expected {} values (T {}) and optional "
               "keywords ({}), found {}",
               1 + npositional, positional, keywords, narg);
  if (!allocated) allocate();

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);
  const std::string command = fmt::format("bond_coeff {} for bond style edem", arg[0]);

  // each value and the text it was given as (null: a keyword's default)
  double values[NCOEFFICIENTS];
  const char *given[NCOEFFICIENTS];
  int iarg = 1;
  for (int k = 0; k < NCOEFFICIENTS; k++) {
    const CoefficientField &field = PORE_SPRING_COEFFICIENTS[k];
    given[k] = field.keyword ? nullptr : arg[iarg++];
    values[k] = given[k] ? utils::numeric(FLERR, given[k], false, lmp) : field.default_value;
  }
  read_keyword_coefficients(narg - iarg, &arg[iarg], command, values, given);
  for (int k = 0; k < NCOEFFICIENTS; k++) {
    const CoefficientField &field = PORE_SPRING_COEFFICIENTS[k];
    if (given[k])
      check_bound(command, field, values[k], given[k]);
    else if (field.default_from)
      values[k] = values[coefficient_index(field.default_from)];
  }
  check_reinforcement(command, values);

  for (int t = ilo; t <= ihi; t++) {
    for (int k = 0; k < NCOEFFICIENTS; k++) coefficient_values[k][t] = values[k];
    setflag[t] = 1;
  }
  pack_coefficients();
}

// the reinforcement's keywords go together: bars need a stiffness and a yield force, and a
// rupture strain without bars would remove cracked springs early with no bars to rupture
void BondEDEM::check_reinforcement(const std::string &command, const double *values)
{
  PoreSpringCoefficients c{};
  for (int k = 0; k < NCOEFFICIENTS; k++) c.*(PORE_SPRING_COEFFICIENTS[k].member) = values[k];
  const bool bars = c.steel_k > 0.0, yields = c.steel_yield > 0.0;
  if (bars != yields)
    error->all(FLERR, "{}: {} = {} needs {} > 0 (the bars' stiffness and yield force go together)",
               command, bars ? "steel_k" : "steel_yield", bars ? c.steel_k : c.steel_yield,
               bars ? "steel_yield" : "steel_k");
  if (c.steel_strain != UNLIMITED && !bars)
    error->all(FLERR, "{}: steel_strain = {} needs steel_k and steel_yield (no bars to rupture)",
               command, c.steel_strain);
}

// the bars act on cracked springs only: without two-stage a failed spring is removed with them
void BondEDEM::check_bars_need_cracks()
{
  if (two_stage) return;
  for (int t = 1; t <= atom->nbondtypes; t++)
    if (setflag[t] && coefficients[t].steel_k > 0.0)
      error->all(FLERR,
                 "{}: bond type {} has steel_k = {}, but the bars hold cracks, which only "
                 "two-stage yes keeps (without it a failed spring is removed with its bars)",
                 STYLE, t, coefficients[t].steel_k);
}

// an error naming the coefficient and the value given when it is out of its bound
void BondEDEM::check_bound(const std::string &command, const CoefficientField &field, double value,
                           const char *given)
{
  const bool positive = field.bound == Bound::POSITIVE, above_one = field.bound == Bound::ABOVE_ONE;
  const bool within = above_one ? value > 1.0 : positive ? value > 0.0 : value >= 0.0;
  if (!within)
    error->all(FLERR, "{}: {} = {} must be {}{}", command, field.name, given,
               above_one      ? "> 1"
                   : positive ? "> 0"
                              : ">= 0",
               field.reason);
}

// "name value" pairs of the keyword coefficients
void BondEDEM::read_keyword_coefficients(int narg, char **arg, const std::string &command,
                                         double *values, const char **given)
{
  for (int iarg = 0; iarg < narg; iarg += 2) {
    int k = 0;
    while (k < NCOEFFICIENTS &&
           !(PORE_SPRING_COEFFICIENTS[k].keyword &&
             strcmp(arg[iarg], PORE_SPRING_COEFFICIENTS[k].name) == 0))
      k++;
    if (k == NCOEFFICIENTS) error->all(FLERR, "{}: unknown keyword {}", command, arg[iarg]);
    if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword {} needs a value", command, arg[iarg]);
    given[k] = arg[iarg + 1];
    values[k] = utils::numeric(FLERR, given[k], false, lmp);
  }
}

// The coefficients per type as the kernel, single() and the time-step check read them (after
// bond_coeff, a restart, or fix adapt's changes at init), and BondBPM's largest stretch a spring
// reaches before it goes (its estimate of the ghost cutoff)
void BondEDEM::pack_coefficients()
{
  if (!allocated) return;
  coefficients.assign(atom->nbondtypes + 1, PoreSpringCoefficients());
  for (int t = 1; t <= atom->nbondtypes; t++) {
    if (!setflag[t]) continue;
    for (int k = 0; k < NCOEFFICIENTS; k++)
      coefficients[t].*(PORE_SPRING_COEFFICIENTS[k].member) = coefficient_values[k][t];
    max_stretch = MAX(max_stretch, coefficients[t].beta);
  }
  if (two_stage) max_stretch = MAX(max_stretch, remove_ratio);
}

/* ----------------------------------------------------------------------
   bond_style edem [two-stage yes/no] [remove ratio] [store/local ID N values...]
                   [overlay/pair yes/no] [break yes/no]
   the store/local log is EDEM's own (it also records cracks, which BPM does not know);
   overlay/pair and break are BPM's
------------------------------------------------------------------------- */

void BondEDEM::settings(int narg, char **arg)
{
  std::vector<char *> bpm_args;
  bool remove_set = false;
  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "store/local") {
      parse_failure_log(narg, arg, iarg);
      continue;
    }
    if (key != "two-stage" && key != "remove" && key != "overlay/pair" && key != "break")
      error->all(FLERR, "{}: unknown keyword {}", STYLE, key);
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, fmt::format("{} {}", STYLE, key), error);
    if (key == "two-stage") {
      two_stage = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    } else if (key == "remove") {
      remove_ratio = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      remove_set = true;
    } else {    // overlay/pair, break: BPM's
      bpm_args.push_back(arg[iarg]);
      bpm_args.push_back(arg[iarg + 1]);
    }
    iarg += 2;
  }
  if (remove_set && !two_stage) error->all(FLERR, "{}: keyword remove needs two-stage yes", STYLE);
  if (remove_ratio <= 1.0)
    error->all(FLERR, "{}: remove {} must be > 1 (a cracked spring is removed at R > remove R0)",
               STYLE, remove_ratio);

  BondBPM::settings(static_cast<int>(bpm_args.size()), bpm_args.data());
  setup_failure_log();
}

// store/local ID N value ...: values until the first word that is not one
void BondEDEM::parse_failure_log(int narg, char **arg, int &iarg)
{
  static_assert(NLOG_VALUE_NAMES == NLOG_VALUES, "a name for every failure-log value");
  if (iarg + 3 >= narg) utils::missing_cmd_args(FLERR, fmt::format("{} store/local", STYLE), error);
  id_failure_log = arg[iarg + 1];
  log_every = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
  if (log_every <= 0)
    error->all(FLERR, "{} store/local: frequency {} must be > 0", STYLE, arg[iarg + 2]);
  log_values.clear();
  iarg += 3;
  while (iarg < narg && log_value_index(arg[iarg]) >= 0)
    log_values.push_back(log_value_index(arg[iarg++]));
  if (log_values.empty())
    error->all(FLERR, "{} store/local: no values to record (choose from id1 id2 time x y z cause)",
               STYLE);
}

void BondEDEM::setup_failure_log()
{
  if (id_failure_log.empty()) return;
  auto ifix = modify->get_fix_by_id(id_failure_log);
  if (!ifix)
    ifix = modify->add_fix(
        fmt::format("{} all STORE/LOCAL {} {}", id_failure_log, log_every, log_values.size()));
  failure_log = dynamic_cast<FixStoreLocal *>(ifix);
  if (!failure_log)
    error->all(FLERR, "{}: fix {} exists and is not a store/local fix", STYLE, id_failure_log);
  log_row.assign(log_values.size(), 0.0);
}

// integer per-atom vectors, one per failure criterion, created once and carried by restart files
void BondEDEM::setup_failure_counts()
{
  int flag, cols;
  if (atom->find_custom(failure_count_name(FAILURE_CRITERIA[0]).c_str(), flag, cols) < 0) {
    std::string vectors;
    for (const FailureCriterion &criterion : FAILURE_CRITERIA)
      vectors += " i_" + failure_count_name(criterion);
    modify->add_fix(
        fmt::format("{} all property/atom{} ghost no writedata no", FAILURE_COUNTS_FIX, vectors));
  }
  for (int k = 0; k < NCRITERIA; k++) {
    const std::string name = failure_count_name(FAILURE_CRITERIA[k]);
    index_failure_count[k] = atom->find_custom(name.c_str(), flag, cols);
    if (index_failure_count[k] < 0 || flag != 0 || cols != 0)
      error->all(FLERR,
                 "{}: the per-atom integer vector i_{} is missing or of another kind: another fix "
                 "property/atom holds i_{}; let bond_style edem create them all",
                 STYLE, name, failure_count_name(FAILURE_CRITERIA[0]));
  }
}

/* ---------------------------------------------------------------------- */

void BondEDEM::init_style()
{
  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "{} requires atoms with radius, omega and torque (atom style sphere or "
               "bpm/sphere)",
               STYLE);
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "{} requires ghost atoms to store velocity: use comm_modify vel yes", STYLE);
  if (force->newton_bond && break_flag)
    error->all(FLERR, "{} with break yes requires newton bond off (newton on off)", STYLE);
  check_special_weights();
  use_edem_special_bonds_update();
  BondBPM::init_style();
  pack_coefficients();
  check_bars_need_cracks();
  find_element_springs();
  find_stability_analysis();

  setup_failure_log();
  setup_failure_counts();
  // FixBondHistory's per-atom array ("d2_" + its ID), which exists once BondBPM's init has run
  int flag, cols;
  index_history = atom->find_custom(id_fix_bond_history, flag, cols);
  if (index_history < 0)
    error->all(FLERR, "{}: bond history array {} missing", STYLE, id_fix_bond_history);
  index_stale = true;
}

// the stability analysis of the time-step check; created here, once, with the styles it reads
// in place
void BondEDEM::find_stability_analysis()
{
  auto *compute = modify->get_compute_by_id(STABILITY_COMPUTE);
  if (compute && compute != stability)
    error->all(FLERR, "{}: compute ID {} is reserved for this style's time-step check", STYLE,
               STABILITY_COMPUTE);
  if (!compute)
    stability = dynamic_cast<ComputeEDEMStability *>(modify->add_compute(
        fmt::format("{} all edem/stability tol {}", STABILITY_COMPUTE, STABILITY_TOLERANCE)));
}

// the special_bonds weights each overlay/pair choice needs, with EDEM's reasons
void BondEDEM::check_special_weights()
{
  const double *lj = force->special_lj, *coul = force->special_coul;
  const bool all_one = lj[1] == 1.0 && lj[2] == 1.0 && lj[3] == 1.0 && coul[1] == 1.0 &&
      coul[2] == 1.0 && coul[3] == 1.0;
  const bool bonded_skipped = lj[1] == 0.0 && lj[2] == 1.0 && lj[3] == 1.0 && coul[1] == 1.0 &&
      coul[2] == 1.0 && coul[3] == 1.0;
  if (!overlay_flag && !bonded_skipped)
    error->all(FLERR,
               "{}: with overlay/pair no (the default) the bond style computes the element "
               "springs between bonded elements and the pair style must skip bonded pairs: "
               "use special_bonds lj 0 1 1 coul 1 1 1 (or overlay/pair yes with "
               "special_bonds lj/coul 1 1 1)",
               STYLE);
  if (overlay_flag && !all_one)
    error->all(FLERR,
               "{}: with overlay/pair yes the pair style computes the element springs "
               "between bonded elements: use special_bonds lj/coul 1 1 1",
               STYLE);
}

// BondBPM's init replaces its placeholder fix with BPM's fix UPDATE_SPECIAL_BONDS unless a fix of
// that style exists: EDEM's (fix_edem_update_special_bonds.h) takes the placeholder's place first,
// and BondBPM then uses it, and deletes it with this style.
void BondEDEM::use_edem_special_bonds_update()
{
  if (ignore_special_flag || !break_flag || overlay_flag || !id_fix_dummy_special) return;
  if (!modify->get_fix_by_style("UPDATE_SPECIAL_BONDS").empty()) return;
  id_fix_update_special_bonds = utils::strdup(std::string(id_fix_dummy_special) + "_EDEM");
  modify->replace_fix(id_fix_dummy_special,
                      fmt::format("{} all EDEM_UPDATE_SPECIAL_BONDS", id_fix_update_special_bonds),
                      0);
}

// with overlay/pair no and pair_style edem, this style computes the element springs of the
// bonded elements with the pair style's coefficients and hands them to it when a spring goes
void BondEDEM::find_element_springs()
{
  element_springs = nullptr;
  if (overlay_flag || !force->pair) return;
  auto edem = pair_edem(force);
  if (edem && edem != force->pair)
    error->all(FLERR,
               "{}: pair_style edem inside pair_style {} needs overlay/pair yes (and "
               "special_bonds lj/coul 1 1 1)",
               STYLE, force->pair_style);
  element_springs = edem;
}

/* ----------------------------------------------------------------------
   the state and the failure counts for compute edem/springs
------------------------------------------------------------------------- */

int BondEDEM::bond_state(int n) const
{
  return static_cast<int>(fix_bond_history->bondstore[n][STATE]);
}

const int *BondEDEM::failures_by(int criterion) const
{
  const int index = index_failure_count[criterion];
  return (index < 0) ? nullptr : atom->ivector[index];
}

/* ----------------------------------------------------------------------
   restart: coefficients, settings and the failure log's definition
------------------------------------------------------------------------- */

void BondEDEM::write_restart(FILE *fp)
{
  BondBPM::write_restart(fp);
  write_restart_settings(fp);
  for (int k = 0; k < NCOEFFICIENTS; k++)
    fwrite(&coefficient_values[k][1], sizeof(double), atom->nbondtypes, fp);
}

void BondEDEM::read_restart(FILE *fp)
{
  BondBPM::read_restart(fp);
  read_restart_settings(fp);
  allocate();
  for (int k = 0; k < NCOEFFICIENTS; k++) {
    if (comm->me == 0)
      utils::sfread(FLERR, &coefficient_values[k][1], sizeof(double), atom->nbondtypes, fp, nullptr,
                    error);
    MPI_Bcast(&coefficient_values[k][1], atom->nbondtypes, MPI_DOUBLE, 0, world);
  }
  for (int t = 1; t <= atom->nbondtypes; t++) setflag[t] = 1;
  pack_coefficients();
}

// What a restart section holds, in words: read back, it must match this version's exactly.
std::string BondEDEM::restart_layout() const
{
  std::string coefficient_names, criterion_names;
  for (const CoefficientField &field : PORE_SPRING_COEFFICIENTS)
    coefficient_names += std::string(" ") + field.name;
  for (const FailureCriterion &criterion : FAILURE_CRITERIA)
    criterion_names += std::string(" ") + criterion.name;
  return fmt::format("bond_style edem restart version 2: {} history values per spring; "
                     "coefficients{}; failure criteria{}",
                     static_cast<int>(NHISTORY), coefficient_names, criterion_names);
}

void BondEDEM::write_restart_settings(FILE *fp)
{
  const int marker = RESTART_MARKER;
  fwrite(&marker, sizeof(int), 1, fp);
  write_string(fp, restart_layout());
  const int flags[4] = {two_stage, break_flag, log_every, static_cast<int>(log_values.size())};
  fwrite(flags, sizeof(int), 4, fp);
  fwrite(&remove_ratio, sizeof(double), 1, fp);
  if (!log_values.empty()) fwrite(log_values.data(), sizeof(int), log_values.size(), fp);
  write_string(fp, id_failure_log);
}

void BondEDEM::read_restart_settings(FILE *fp)
{
  int marker = 0;
  if (comm->me == 0) utils::sfread(FLERR, &marker, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&marker, 1, MPI_INT, 0, world);
  if (marker != RESTART_MARKER)
    error->all(FLERR,
               "{}: the restart file was written by an earlier version ({} values per "
               "spring, no list of coefficients): it cannot be read or converted; run the "
               "input script again with this version",
               STYLE, marker < 0 ? -marker : 5);
  const std::string layout = read_string(fp), expected = restart_layout();
  if (layout != expected)
    error->all(FLERR,
               "{}: the restart file holds \"{}\", this version reads \"{}\": it cannot "
               "be read or converted; run the input script again with this version",
               STYLE, layout, expected);
  int flags[4];
  if (comm->me == 0) {
    utils::sfread(FLERR, flags, sizeof(int), 4, fp, nullptr, error);
    utils::sfread(FLERR, &remove_ratio, sizeof(double), 1, fp, nullptr, error);
  }
  MPI_Bcast(flags, 4, MPI_INT, 0, world);
  MPI_Bcast(&remove_ratio, 1, MPI_DOUBLE, 0, world);
  two_stage = flags[0];
  break_flag = flags[1];
  log_every = flags[2];
  log_values.resize(flags[3]);
  if (flags[3] > 0) {
    if (comm->me == 0)
      utils::sfread(FLERR, log_values.data(), sizeof(int), flags[3], fp, nullptr, error);
    MPI_Bcast(log_values.data(), flags[3], MPI_INT, 0, world);
  }
  id_failure_log = read_string(fp);
}

// a string in a restart file: its length, then its characters
void BondEDEM::write_string(FILE *fp, const std::string &text)
{
  const int length = static_cast<int>(text.size());
  fwrite(&length, sizeof(int), 1, fp);
  if (length > 0) fwrite(text.data(), sizeof(char), length, fp);
}

std::string BondEDEM::read_string(FILE *fp)
{
  int length = 0;
  if (comm->me == 0) utils::sfread(FLERR, &length, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&length, 1, MPI_INT, 0, world);
  if (length < 0 || length > MAX_RESTART_STRING)
    error->all(FLERR, "{}: the restart file is damaged (a text of length {})", STYLE, length);
  std::string text(length, ' ');
  if (length > 0) {
    if (comm->me == 0) utils::sfread(FLERR, &text[0], sizeof(char), length, fp, nullptr, error);
    MPI_Bcast(&text[0], length, MPI_CHAR, 0, world);
  }
  return text;
}

/* ----------------------------------------------------------------------
   for compute bond/local: returns the energy, sets fforce (the normal force / R, so that
   fforce * del is the normal force on i); svector: strain R/R0 - 1, normal force
   (compression positive), magnitude of the tangential force, state (0 intact, else the cause
   of its crack: 1 tension, 2 shear, 4 crushing), and the tangential force on i (x, y, z), so that
   fforce * del + (svector[4..6]) is the whole spring force on i (section forces)
------------------------------------------------------------------------- */

double BondEDEM::single(int type, double /*rsq*/, int i, int j, double &fforce)
{
  fforce = 0.0;
  for (int k = 0; k < single_extra; k++) svector[k] = 0.0;
  if (type <= 0) return 0.0;
  const int n = find_bond(i, j);
  if (n < 0) return 0.0;

  // the bond list's atoms (the closest images, across periodic boundaries too), the lower ID
  // first as the force loop takes them; the forces are reported on the caller's i
  SpringGeometry g;
  g.n = n;
  g.type = type;
  g.i = neighbor->bondlist[n][0];
  g.j = neighbor->bondlist[n][1];
  if (atom->tag[g.j] < atom->tag[g.i]) std::swap(g.i, g.j);
  const double sign = (atom->tag[g.i] == atom->tag[i]) ? 1.0 : -1.0;
  // a copy: the force laws cap a sliding spring's stored displacement, which only a step may do
  double history[NHISTORY];
  std::copy_n(fix_bond_history->bondstore[n], static_cast<int>(NHISTORY), history);
  g.history = history;
  const double r0 = history[R0];
  if (!(r0 > 0.0) || !pair_geometry(atom->x, atom->radius, g)) return 0.0;
  relative_velocity(atom->v[g.i], atom->v[g.j], atom->omega[g.i], atom->omega[g.j], g.lever_i,
                    g.lever_j, g.motion);
  const int state = static_cast<int>(history[STATE]);
  const PoreSpringCoefficients &c = coefficients[type];
  const double r = g.motion.r;
  double fs[3], plastic = history[PLASTIC];
  const double fn = pore_spring_force(c, state, INTACT, c.kn * (r0 - r), r, r0, g.motion,
                                      history[SLIP], &history[HX], fs, plastic);

  fforce = fn / r;
  svector[0] = r / r0 - 1.0;
  svector[1] = fn;
  svector[2] = MathExtra::len3(fs);
  svector[3] = state;
  for (int d = 0; d < 3; ++d) svector[4 + d] = sign * fs[d];
  // the element spring of the two elements while they touch, where this style computes it
  // (overlay/pair no): its whole force, so that fx fy fz + b5 b6 b7 + b8 b9 b10 is all the bond
  // puts on the caller's i
  SpringForce element;
  if (element_springs && bonded_element_spring<false, false>(g, element, 0)) {
    double force_i[3], torque_i[3], torque_j[3];
    contact_force_and_torques(g.motion.n, element.fn, element.fs, g.lever_i, g.lever_j, force_i,
                              torque_i, torque_j);
    for (int d = 0; d < 3; ++d) svector[7 + d] = sign * force_i[d];
  }
  return pore_spring_energy(c, state, r, r0, &history[HX], plastic);
}

/* ---------------------------------------------------------------------- */

void *BondEDEM::extract(const char *name, int &dim)
{
  dim = 1;
  for (int k = 0; k < NCOEFFICIENTS; k++)
    if (strcmp(name, PORE_SPRING_COEFFICIENTS[k].name) == 0) return (void *) coefficient_values[k];
  return nullptr;
}
