/* ----------------------------------------------------------------------
   EDEM for LAMMPS: bond_style edem, the pore spring.

   Normal spring and dashpot in tension and compression, tangential spring and dashpot on
   the accumulated tangential displacement at the contact point (edem_kinematics.h).
   Failure (seed 000 eq. 5-6): by tension when R > beta R0, by shear when the elastic
   tangential force exceeds C + mu Fn (Fn the elastic normal force, compression positive).
   A failed spring is removed (seed 000) or, with two-stage yes (seed 001), cracked: it then
   resists compression only, its tangential force capped at mu Fn, and is removed once its
   elements are farther apart than remove_ratio R0.
------------------------------------------------------------------------- */

#include "bond_edem.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "edem_coefficients.h"
#include "edem_kinematics.h"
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

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace EDEM;

namespace {

const char *const STYLE = "bond_style edem";
const char *const TENSION_COUNT = "edem_tension_failures";
const char *const SHEAR_COUNT = "edem_shear_failures";
const char *const FAILURE_COUNTS_FIX = "EDEM_FAILURE_COUNTS";
const char *const HISTORY_SYNC_FIX = "EDEM_HISTORY_SYNC";

// store/local values: the BPM ones (id1 id2 time x y z) and the cause of the failure
const char *const LOG_VALUE_NAMES[] = {"id1", "id2", "time", "x", "y", "z", "cause"};
constexpr int NLOG_VALUE_NAMES = 7;

int log_value_index(const char *name)
{
  for (int k = 0; k < NLOG_VALUE_NAMES; ++k)
    if (strcmp(name, LOG_VALUE_NAMES[k]) == 0) return k;
  return -1;
}

std::uint64_t pair_key(tagint a, tagint b)
{
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) ^ static_cast<std::uint64_t>(b);
}

}    // namespace

/* ---------------------------------------------------------------------- */

BondEDEM::BondEDEM(LAMMPS *_lmp) :
    BondBPM(_lmp), kn(nullptr), ks(nullptr), beta(nullptr), cohesion(nullptr), mu(nullptr),
    gamma_n(nullptr), gamma_s(nullptr), two_stage(0), remove_ratio(1.5), log_every(0),
    failure_log(nullptr), index_tension_count(-1), index_shear_count(-1), index_history(-1),
    index_built_at(-1), index_stale(true), element_springs(nullptr), warned_time_step(false)
{
  partial_flag = 1;
  // The element springs act between bonded elements too, as in the seeds. By default this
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
  single_extra = 7;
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
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(kn);
    memory->destroy(ks);
    memory->destroy(beta);
    memory->destroy(cohesion);
    memory->destroy(mu);
    memory->destroy(gamma_n);
    memory->destroy(gamma_s);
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
  // a spring created between touching elements carries on their contact's history
  if (element_springs) element_springs->contact_history(i, j, &history[EX]);
  else history[EX] = history[EY] = history[EZ] = 0.0;
}

/* ---------------------------------------------------------------------- */

void BondEDEM::compute(int eflag, int vflag)
{
  if (!fix_bond_history->stored_flag) fix_bond_history->stored_flag = true;
  if (hybrid_flag) fix_bond_history->compress_history();

  ev_init(eflag, vflag);
  // no history update and no failure while setup computes the forces of the current state
  const bool evolving = !update->setupflag;
  if (!evolving) check_time_step();

  const bool element = element_springs != nullptr;
  if (evolving) {
    if (element) dispatch_springs<true, true>(eflag);
    else dispatch_springs<true, false>(eflag);
  } else {
    if (element) dispatch_springs<false, true>(eflag);
    else dispatch_springs<false, false>(eflag);
  }

  if (hybrid_flag) fix_bond_history->uncompress_history();
}

template <bool EVOLVING, bool ELEMENT> void BondEDEM::dispatch_springs(int eflag)
{
  if (evflag) compute_springs<EVOLVING, true, ELEMENT>(eflag);
  else compute_springs<EVOLVING, false, ELEMENT>(eflag);
}

/* ----------------------------------------------------------------------
   The springs go in batches: first the geometry of every spring of a batch (a short loop in
   which the processor overlaps one spring's square roots and divisions with the next one's;
   in one long loop each spring waited for them), then their forces. Per spring the arithmetic
   is that of one pass. EVOLVING: the history advances and springs may fail (not at setup).
   ELEMENT: this style computes the element springs between bonded elements (overlay/pair no).
------------------------------------------------------------------------- */

template <bool EVOLVING, bool EVFLAG, bool ELEMENT> void BondEDEM::compute_springs(int eflag)
{
  const int nbondlist = neighbor->nbondlist;
  SpringGeometry batch[SPRING_BATCH];
  for (int first = 0; first < nbondlist; first += SPRING_BATCH) {
    const int count = spring_geometry<EVOLVING>(first, MIN(first + SPRING_BATCH, nbondlist), batch);
    for (int b = 0; b < count; b++) spring_forces<EVOLVING, EVFLAG, ELEMENT>(batch[b], eflag);
  }
}

// Geometry of the intact or cracked springs among bond-list entries [first, last); returns how
// many. The natural length is stored when a spring is first seen, and (EVOLVING) the tangential
// displacement is turned into the tangent plane of the current normal.
template <bool EVOLVING>
int BondEDEM::spring_geometry(int first, int last, SpringGeometry *batch)
{
  double **x = atom->x;
  const double *radius = atom->radius;
  const tagint *tag = atom->tag;
  int **bondlist = neighbor->bondlist;
  double **bondstore = fix_bond_history->bondstore;
  int count = 0;
  for (int n = first; n < last; n++) {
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

    MathExtra::sub3(x[g.i], x[g.j], g.del);
    const double rsq = MathExtra::lensq3(g.del), r = sqrt(rsq);
    if (r == 0.0)
      error->one(FLERR, "{}: the elements of the spring between atoms {} and {} are at the same "
                        "place: a pore spring needs a direction", STYLE, tag[g.i], tag[g.j]);
    contact_normal(g.del, r, g.motion);
    const double radsum = radius[g.i] + radius[g.j];
    g.touching = rsq < radsum * radsum;    // the test of pair_style edem
    g.overlap = radsum - r;
    g.lever_i = radius[g.i] - 0.5 * g.overlap;
    g.lever_j = radius[g.j] - 0.5 * g.overlap;
    if (EVOLVING) keep_tangent(&g.history[HX], g.motion.n);
  }
  return count;
}

// The pore spring and (ELEMENT) the element spring of one bonded pair, added to the atoms. Both
// act at the same contact point along the same normal: their forces add before the moments.
template <bool EVOLVING, bool EVFLAG, bool ELEMENT>
void BondEDEM::spring_forces(SpringGeometry &g, int eflag)
{
  double **v = atom->v, **omega = atom->omega;
  relative_velocity(v[g.i], v[g.j], omega[g.i], omega[g.j], g.lever_i, g.lever_j, g.motion);
  // the element spring first: a pore spring that is removed now hands its history over
  SpringForce element, pore;
  const bool touching = ELEMENT && bonded_element_spring<EVOLVING, EVFLAG>(g, element, eflag);
  const bool pore_acts = pore_spring<EVOLVING, EVFLAG>(g, pore, eflag);
  if (!touching && !pore_acts) return;
  SpringForce &total = pore_acts ? pore : element;
  if (touching && pore_acts) {
    total.fn += element.fn;
    for (int d = 0; d < 3; d++) total.fs[d] += element.fs[d];
    total.energy += element.energy;
  }

  double force_i[3], torque_i[3], torque_j[3];
  contact_force_and_torques(g.motion.n, total.fn, total.fs, g.lever_i, g.lever_j, force_i,
                            torque_i, torque_j);
  const int nlocal = atom->nlocal, newton_bond = force->newton_bond, i = g.i, j = g.j;
  apply_force_and_torques(atom->f, atom->torque, i, j, newton_bond || i < nlocal,
                          newton_bond || j < nlocal, force_i, torque_i, torque_j);
  if (EVFLAG)
    ev_tally_xyz(i, j, nlocal, newton_bond, total.energy, force_i[0], force_i[1], force_i[2],
                 g.del[0], g.del[1], g.del[2]);
}

// The pore spring; false when it fails and is removed now (it then makes no force).
template <bool EVOLVING, bool EVFLAG>
inline bool BondEDEM::pore_spring(SpringGeometry &g, SpringForce &out, int eflag)
{
  const int n = g.n, i = g.i, j = g.j, type = g.type;
  const RelativeMotion &m = g.motion;

  double *history = g.history;
  const double r = m.r, r0 = history[R0];
  int state = static_cast<int>(history[STATE]);
  const double fn_elastic = kn[type] * (r0 - r);
  double *h = &history[HX];
  const double shear_limit = cohesion[type] + mu[type] * fn_elastic;
  if (EVOLVING) accumulate_tangential(h, m.vtr, update->dt);

  // failure of an intact spring (seed 000 eq. 5 and 6)
  bool shear_cracked_now = false;
  if (EVOLVING && break_flag && state == INTACT) {
    Cause cause = TENSION;
    bool failed = r > beta[type] * r0;
    if (!failed) {
      failed = exceeds(ks[type], MathExtra::lensq3(h), shear_limit);
      cause = SHEAR;
    }
    if (failed) {
      record_failure(i, j, cause);
      if (!two_stage) {
        break_spring(g, cause);
        return false;
      }
      state = (cause == TENSION) ? CRACKED_TENSION : CRACKED_SHEAR;
      history[STATE] = state;
      shear_cracked_now = (cause == SHEAR);
    }
  }
  if (EVOLVING && state != INTACT && r > remove_ratio * r0) {
    break_spring(g, SEPARATION);
    return false;
  }

  // normal force, compression positive; a cracked spring carries no tension
  double &fn = out.fn, *fs = out.fs;
  fn = fn_elastic - gamma_n[type] * m.vn;
  if (state != INTACT) fn = (r < r0) ? MAX(fn, 0.0) : 0.0;

  tangential_force(h, m.vtr, ks[type], gamma_s[type], fs);
  // at a shear crack the tangential force becomes tau = C + mu N (seed 001); afterwards a
  // cracked spring slides at mu Fn
  if (shear_cracked_now) cap_tangential(fs, h, m.vtr, ks[type], gamma_s[type], MAX(shear_limit, 0.0));
  else if (state != INTACT) cap_tangential(fs, h, m.vtr, ks[type], gamma_s[type], mu[type] * fn);

  out.energy = 0.0;
  if (EVFLAG && eflag) {
    const double stretch = (state == INTACT) ? r - r0 : MIN(r - r0, 0.0);
    out.energy = 0.5 * kn[type] * stretch * stretch + 0.5 * ks[type] * MathExtra::lensq3(h);
  }
  return true;
}

// The element spring of a bonded pair while its elements touch (seed 000 eq. 8: in compression
// K_N = k_e + k_p), as pair_style edem computes it: the spring's normal, the radii as arms, its
// own tangential displacement in the bond's history. false when apart (the history is cleared).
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
   time-step check at every run's setup. In mass-weighted coordinates a pore spring (with the
   element spring of pair edem, which acts between touching bonded elements) has two
   frequencies: normal omega_n^2 = K_N (1/m_i + 1/m_j), K_N = kn + kn_element, and tangential
   omega_s^2 = K_S (1/m_i + 1/m_j + r_i^2/I_i + r_j^2/I_j), K_S = ks + ks_element (the contact
   point turns with the elements; I = 2/5 m r^2, or 1/2 m r^2 for 2d disks). With omega_b the
   larger of the two for spring b, velocity Verlet is stable for dt < 2 / omega_max, and
     omega_b <= omega_max <= max over elements i of sqrt(sum of omega_b^2 over i's springs)
   (the left: the lattice's highest mode is at least a pair's; the right: x.Ax = sum_b x.A_b x
   <= sum_b omega_b^2 |x_b|^2). A dt above 2 / max omega_b is certainly unstable: an error.
   Between the two bounds it may be: a warning. Element springs between elements that are not
   bonded (granular contacts) are not counted.
------------------------------------------------------------------------- */

void BondEDEM::check_time_step()
{
  double **kn_element = element_spring_stiffness("kn"), **ks_element = element_spring_stiffness("ks");
  const double inertia = (domain->dimension == 2) ? 0.5 : 0.4;
  const double *rmass = atom->rmass;
  const int *atype = atom->type;
  const int nlocal = atom->nlocal;
  int **bondlist = neighbor->bondlist;
  std::vector<double> per_element(nlocal, 0.0);
  double highest_pair = 0.0;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    const int type = bondlist[n][2], i = bondlist[n][0], j = bondlist[n][1];
    if (type <= 0) continue;
    const double translation = 1.0 / rmass[i] + 1.0 / rmass[j];
    const double turning = 1.0 / (inertia * rmass[i]) + 1.0 / (inertia * rmass[j]);    // r^2 / I
    const int ti = atype[i], tj = atype[j];
    const double k_normal = kn[type] + (kn_element ? kn_element[ti][tj] : 0.0);
    const double k_shear = ks[type] + (ks_element ? ks_element[ti][tj] : 0.0);
    const double omega2 = MAX(k_normal * translation, k_shear * (translation + turning));
    highest_pair = MAX(highest_pair, omega2);
    if (i < nlocal) per_element[i] += omega2;
    if (j < nlocal) per_element[j] += omega2;
  }
  double local[2] = {highest_pair, 0.0}, global[2];
  for (double value : per_element) local[1] = MAX(local[1], value);
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MAX, world);
  if (global[0] <= 0.0) return;
  const double unstable = 2.0 / sqrt(global[0]), stable = 2.0 / sqrt(global[1]), dt = update->dt;
  if (dt > unstable)
    error->all(FLERR, "{}: timestep {} exceeds {}, above which the stiffest pore spring and the "
                      "two elements it joins are unstable on their own: reduce the timestep "
                      "(below {} is certainly stable)", STYLE, dt, unstable, stable);
  if (dt > stable && !warned_time_step && comm->me == 0) {
    error->warning(FLERR, "{}: timestep {} may be unstable: it is above {}, below which the "
                          "pore springs are certainly stable (unstable above {})",
                   STYLE, dt, stable, unstable);
    warned_time_step = true;
  }
}

double **BondEDEM::element_spring_stiffness(const char *name)
{
  int dim = 0;
  auto values = force->pair ? static_cast<double **>(force->pair->extract(name, dim)) : nullptr;
  return (dim == 2) ? values : nullptr;
}

/* ----------------------------------------------------------------------
   the spring is gone: BPM removes it from the atoms and the special lists
------------------------------------------------------------------------- */

void BondEDEM::break_spring(const SpringGeometry &g, Cause cause)
{
  if (cause == SEPARATION) record_failure(g.i, g.j, cause);
  neighbor->bondlist[g.n][2] = 0;
  process_broken(g.i, g.j);
  index_stale = true;
  // the pair style takes the element spring over, with its history, from the next step
  if (element_springs) element_springs->adopt_contact(g.i, g.j, &g.history[EX], g.touching);
}

/* ----------------------------------------------------------------------
   count the failure on the owned atoms and log it once, on the rank that owns the atom with
   the lower ID (with newton off every rank holding the bond computes it)
------------------------------------------------------------------------- */

void BondEDEM::record_failure(int i, int j, Cause cause)
{
  const int nlocal = atom->nlocal;
  if (cause != SEPARATION) {
    int *count = atom->ivector[(cause == TENSION) ? index_tension_count : index_shear_count];
    if (i < nlocal) count[i]++;
    if (j < nlocal) count[j]++;
  }
  if (!failure_log || i >= nlocal) return;

  double **x = atom->x;
  for (std::size_t k = 0; k < log_values.size(); ++k) {
    double &value = log_row[k];
    switch (log_values[k]) {
      case ID1: value = atom->tag[i]; break;
      case ID2: value = atom->tag[j]; break;
      case STEP: value = update->ntimestep; break;
      case X: value = 0.5 * (x[i][0] + x[j][0]); break;
      case Y: value = 0.5 * (x[i][1] + x[j][1]); break;
      case Z: value = 0.5 * (x[i][2] + x[j][2]); break;
      default: value = cause; break;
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
      bond_index[pair_key(atom->tag[neighbor->bondlist[n][0]], atom->tag[neighbor->bondlist[n][1]])] = n;
    index_built_at = neighbor->lastcall;
    index_stale = false;
  }
  auto found = bond_index.find(pair_key(atom->tag[i], atom->tag[j]));
  return (found == bond_index.end()) ? -1 : found->second;
}

/* ---------------------------------------------------------------------- */

void BondEDEM::allocate()
{
  allocated = 1;
  const int np1 = atom->nbondtypes + 1;
  memory->create(kn, np1, "bond:kn");
  memory->create(ks, np1, "bond:ks");
  memory->create(beta, np1, "bond:beta");
  memory->create(cohesion, np1, "bond:cohesion");
  memory->create(mu, np1, "bond:mu");
  memory->create(gamma_n, np1, "bond:gamma_n");
  memory->create(gamma_s, np1, "bond:gamma_s");
  memory->create(setflag, np1, "bond:setflag");
  for (int i = 1; i < np1; i++) setflag[i] = 0;
}

/* ----------------------------------------------------------------------
   bond_coeff T kn ks beta C mu gamma_n gamma_s
------------------------------------------------------------------------- */

void BondEDEM::coeff(int narg, char **arg)
{
  if (narg != 8)
    error->all(FLERR, "bond_coeff for bond style edem: expected 8 values (T kn ks beta C mu "
                      "gamma_n gamma_s), found {}", narg);
  if (!allocated) allocate();

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);

  const char *const names[7] = {"kn", "ks", "beta", "C", "mu", "gamma_n", "gamma_s"};
  double value[7];
  read_nonnegative(lmp, fmt::format("bond_coeff {} for bond style edem", arg[0]), 7, &arg[1],
                   names, value);
  if (value[0] <= 0.0)
    error->all(FLERR, "bond_coeff {} for bond style edem: kn = {} must be > 0", arg[0], arg[1]);
  if (value[2] <= 1.0)
    error->all(FLERR, "bond_coeff {} for bond style edem: beta = {} must be > 1 (the spring "
                      "fails when R > beta R0)", arg[0], arg[3]);

  for (int t = ilo; t <= ihi; t++) {
    kn[t] = value[0];
    ks[t] = value[1];
    beta[t] = value[2];
    cohesion[t] = value[3];
    mu[t] = value[4];
    gamma_n[t] = value[5];
    gamma_s[t] = value[6];
    setflag[t] = 1;
    max_stretch = MAX(max_stretch, beta[t]);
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
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, fmt::format("{} {}", STYLE, key), error);
    if (key == "two-stage") {
      two_stage = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    } else if (key == "remove") {
      remove_ratio = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      remove_set = true;
    } else if (key == "overlay/pair" || key == "break") {
      bpm_args.push_back(arg[iarg]);
      bpm_args.push_back(arg[iarg + 1]);
    } else {
      error->all(FLERR, "{}: unknown keyword {}", STYLE, key);
    }
    iarg += 2;
  }
  if (remove_set && !two_stage) error->all(FLERR, "{}: keyword remove needs two-stage yes", STYLE);
  if (remove_ratio <= 1.0)
    error->all(FLERR, "{}: remove {} must be > 1 (a cracked spring is removed at R > remove R0)",
               STYLE, remove_ratio);

  BondBPM::settings(static_cast<int>(bpm_args.size()), bpm_args.data());
  if (!leftover_iarg.empty())
    error->all(FLERR, "{}: unknown keyword {}", STYLE, bpm_args[leftover_iarg.front()]);
  setup_failure_log();
}

// store/local ID N value ...: values until the first word that is not one
void BondEDEM::parse_failure_log(int narg, char **arg, int &iarg)
{
  if (iarg + 3 >= narg) utils::missing_cmd_args(FLERR, fmt::format("{} store/local", STYLE), error);
  id_failure_log = arg[iarg + 1];
  log_every = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
  if (log_every <= 0)
    error->all(FLERR, "{} store/local: frequency {} must be > 0", STYLE, arg[iarg + 2]);
  log_values.clear();
  iarg += 3;
  while (iarg < narg && log_value_index(arg[iarg]) >= 0) log_values.push_back(log_value_index(arg[iarg++]));
  if (log_values.empty())
    error->all(FLERR, "{} store/local: no values to record (choose from id1 id2 time x y z cause)",
               STYLE);
}

void BondEDEM::setup_failure_log()
{
  if (id_failure_log.empty()) return;
  auto ifix = modify->get_fix_by_id(id_failure_log);
  if (!ifix)
    ifix = modify->add_fix(fmt::format("{} all STORE/LOCAL {} {}", id_failure_log, log_every,
                                       log_values.size()));
  failure_log = dynamic_cast<FixStoreLocal *>(ifix);
  if (!failure_log)
    error->all(FLERR, "{}: fix {} exists and is not a store/local fix", STYLE, id_failure_log);
  log_row.assign(log_values.size(), 0.0);
}

// integer per-atom vectors, created once and carried by restart files
void BondEDEM::setup_failure_counts()
{
  int flag, cols;
  if (atom->find_custom(TENSION_COUNT, flag, cols) < 0)
    modify->add_fix(fmt::format("{} all property/atom i_{} i_{} ghost no", FAILURE_COUNTS_FIX,
                                TENSION_COUNT, SHEAR_COUNT));
  index_tension_count = atom->find_custom(TENSION_COUNT, flag, cols);
  index_shear_count = atom->find_custom(SHEAR_COUNT, flag, cols);
}

/* ---------------------------------------------------------------------- */

void BondEDEM::init_style()
{
  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "{} requires atoms with radius, omega and torque (atom style sphere or "
                      "bpm/sphere)", STYLE);
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "{} requires ghost atoms to store velocity: use comm_modify vel yes", STYLE);
  if (force->newton_bond && break_flag)
    error->all(FLERR, "{} with break yes requires newton bond off (newton on off)", STYLE);
  check_special_weights();
  BondBPM::init_style();
  find_element_springs();

  setup_failure_log();
  setup_failure_counts();
  // FixBondHistory's per-atom array ("d2_" + its ID), which exists once BondBPM's init has run
  int flag, cols;
  index_history = atom->find_custom(id_fix_bond_history, flag, cols);
  if (index_history < 0) error->all(FLERR, "{}: bond history array {} missing", STYLE, id_fix_bond_history);
  index_stale = true;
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
    error->all(FLERR, "{}: with overlay/pair no (the default) the bond style computes the element "
                      "springs between bonded elements and the pair style must skip bonded pairs: "
                      "use special_bonds lj 0 1 1 coul 1 1 1 (or overlay/pair yes with "
                      "special_bonds lj/coul 1 1 1)", STYLE);
  if (overlay_flag && !all_one)
    error->all(FLERR, "{}: with overlay/pair yes the pair style computes the element springs "
                      "between bonded elements: use special_bonds lj/coul 1 1 1", STYLE);
}

// with overlay/pair no and pair_style edem, this style computes the element springs of the
// bonded elements with the pair style's coefficients and hands them to it when a spring goes
void BondEDEM::find_element_springs()
{
  element_springs = nullptr;
  if (overlay_flag || !force->pair) return;
  auto edem = dynamic_cast<PairEDEM *>(force->pair_match("edem", 1));
  if (edem && edem != force->pair)
    error->all(FLERR, "{}: pair_style edem inside pair_style {} needs overlay/pair yes (and "
                      "special_bonds lj/coul 1 1 1)", STYLE, force->pair_style);
  element_springs = edem;
}

/* ----------------------------------------------------------------------
   the state and the failure counts for compute edem/springs
------------------------------------------------------------------------- */

int BondEDEM::bond_state(int n) const
{
  return static_cast<int>(fix_bond_history->bondstore[n][STATE]);
}

const int *BondEDEM::failures_by(Cause cause) const
{
  const int index = (cause == TENSION) ? index_tension_count : index_shear_count;
  return (index < 0) ? nullptr : atom->ivector[index];
}

/* ----------------------------------------------------------------------
   restart: coefficients, settings and the failure log's definition
------------------------------------------------------------------------- */

void BondEDEM::write_restart(FILE *fp)
{
  BondBPM::write_restart(fp);
  write_restart_settings(fp);
  for (double *coeff : {kn, ks, beta, cohesion, mu, gamma_n, gamma_s})
    fwrite(&coeff[1], sizeof(double), atom->nbondtypes, fp);
}

void BondEDEM::read_restart(FILE *fp)
{
  BondBPM::read_restart(fp);
  read_restart_settings(fp);
  allocate();
  for (double *coeff : {kn, ks, beta, cohesion, mu, gamma_n, gamma_s}) {
    if (comm->me == 0)
      utils::sfread(FLERR, &coeff[1], sizeof(double), atom->nbondtypes, fp, nullptr, error);
    MPI_Bcast(&coeff[1], atom->nbondtypes, MPI_DOUBLE, 0, world);
  }
  for (int t = 1; t <= atom->nbondtypes; t++) {
    setflag[t] = 1;
    max_stretch = MAX(max_stretch, beta[t]);
  }
  if (two_stage) max_stretch = MAX(max_stretch, remove_ratio);
}

// The settings begin with -NHISTORY, the history layout of the springs in the file: files
// written before that marker (2026-12-12) begin with the two-stage flag, 0 or 1.
void BondEDEM::write_restart_settings(FILE *fp)
{
  const int layout = -NHISTORY;
  fwrite(&layout, sizeof(int), 1, fp);
  const int flags[4] = {two_stage, break_flag, log_every, static_cast<int>(log_values.size())};
  fwrite(flags, sizeof(int), 4, fp);
  fwrite(&remove_ratio, sizeof(double), 1, fp);
  if (!log_values.empty()) fwrite(log_values.data(), sizeof(int), log_values.size(), fp);
  const int nid = static_cast<int>(id_failure_log.size());
  fwrite(&nid, sizeof(int), 1, fp);
  if (nid > 0) fwrite(id_failure_log.data(), sizeof(char), nid, fp);
}

void BondEDEM::read_restart_settings(FILE *fp)
{
  int layout = 0;
  if (comm->me == 0) utils::sfread(FLERR, &layout, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&layout, 1, MPI_INT, 0, world);
  if (layout != -NHISTORY)
    error->all(FLERR, "{}: the restart file keeps {} values per spring, this version {} (files "
                      "written before 2026-12-12 keep 5): it cannot be continued, write it again "
                      "with this version", STYLE, layout < 0 ? -layout : 5, static_cast<int>(NHISTORY));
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
  int nid = 0;
  if (comm->me == 0) utils::sfread(FLERR, &nid, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&nid, 1, MPI_INT, 0, world);
  id_failure_log.assign(nid, ' ');
  if (nid > 0) {
    if (comm->me == 0) utils::sfread(FLERR, &id_failure_log[0], sizeof(char), nid, fp, nullptr, error);
    MPI_Bcast(&id_failure_log[0], nid, MPI_CHAR, 0, world);
  }
}

/* ----------------------------------------------------------------------
   for compute bond/local: returns the energy, sets fforce (the normal force / R, so that
   fforce * del is the normal force on i); svector: strain R/R0 - 1, normal force
   (compression positive), magnitude of the tangential force, state (0 intact, 1 cracked in
   tension, 2 cracked in shear), and the tangential force on i (x, y, z), so that
   fforce * del + (svector[4..6]) is the whole spring force on i (section forces)
------------------------------------------------------------------------- */

double BondEDEM::single(int type, double rsq, int i, int j, double &fforce)
{
  fforce = 0.0;
  for (int k = 0; k < single_extra; k++) svector[k] = 0.0;
  if (type <= 0) return 0.0;
  // the history is kept for the lower ID first; the tangential force is reported on the
  // caller's i either way
  const bool swapped = atom->tag[j] < atom->tag[i];
  if (swapped) std::swap(i, j);
  const int n = find_bond(i, j);
  if (n < 0) return 0.0;

  const double *history = fix_bond_history->bondstore[n];
  const double r = sqrt(rsq), r0 = history[R0];
  const int state = static_cast<int>(history[STATE]);
  if (r0 <= 0.0) return 0.0;

  double del[3];
  MathExtra::sub3(atom->x[i], atom->x[j], del);
  const double overlap = atom->radius[i] + atom->radius[j] - r;
  RelativeMotion m;
  relative_motion(del, r, atom->v[i], atom->v[j], atom->omega[i], atom->omega[j],
                  atom->radius[i] - 0.5 * overlap, atom->radius[j] - 0.5 * overlap, m);
  double fn = kn[type] * (r0 - r) - gamma_n[type] * m.vn;
  if (state != INTACT) fn = (r < r0) ? MAX(fn, 0.0) : 0.0;
  double h[3] = {history[HX], history[HY], history[HZ]}, fs[3];
  tangential_force(h, m.vtr, ks[type], gamma_s[type], fs);
  if (state != INTACT) cap_tangential(fs, h, m.vtr, ks[type], gamma_s[type], mu[type] * fn);

  fforce = fn / r;
  svector[0] = r / r0 - 1.0;
  svector[1] = fn;
  svector[2] = MathExtra::len3(fs);
  svector[3] = state;
  for (int d = 0; d < 3; ++d) svector[4 + d] = swapped ? -fs[d] : fs[d];
  const double stretch = (state == INTACT) ? r - r0 : MIN(r - r0, 0.0);
  return 0.5 * kn[type] * stretch * stretch + 0.5 * ks[type] * MathExtra::lensq3(h);
}

/* ---------------------------------------------------------------------- */

void *BondEDEM::extract(const char *name, int &dim)
{
  dim = 1;
  if (strcmp(name, "kn") == 0) return (void *) kn;
  if (strcmp(name, "ks") == 0) return (void *) ks;
  if (strcmp(name, "beta") == 0) return (void *) beta;
  if (strcmp(name, "C") == 0) return (void *) cohesion;
  if (strcmp(name, "mu") == 0) return (void *) mu;
  if (strcmp(name, "gamma_n") == 0) return (void *) gamma_n;
  if (strcmp(name, "gamma_s") == 0) return (void *) gamma_s;
  return nullptr;
}
