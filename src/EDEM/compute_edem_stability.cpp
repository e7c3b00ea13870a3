/* ----------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   compute ID group edem/stability [tol value] [maxiter N]

   Velocity Verlet integrates a linear system stably while dt < 2 / omega_max, omega_max^2 the
   largest eigenvalue of A = M^-1/2 K M^-1/2, K the stiffness of the springs and contacts now
   (edem_stiffness.h: pore springs and the element springs of bonded elements from bond_style
   edem, touching pairs from pair_style edem), M the masses and moments of inertia (those of the
   time integration: 2/5 m r^2, or 1/2 m r^2 for the disks of fix nve/sphere disc), six degrees
   of freedom per sphere and three (u_x, u_y, theta_z) per disk. The atoms outside the group are
   held: their degrees of freedom are removed, which can only lower omega_max (Cauchy's
   interlacing theorem).

   With dashpots G (C = M^-1/2 G M^-1/2), which LAMMPS's velocity Verlet applies with the
   half-step velocity u: u' = u - dt (A x + C u), x' = x + dt u'. An eigenvalue lambda of that
   map obeys (lambda - 1)^2 x + dt (lambda - 1) C x + dt^2 lambda A x = 0; on the unit circle
   the imaginary part of x*.(...) leaves either C x = 0 (an undamped mode, neutral) or
   lambda = -1, where (4 - 2 dt C - dt^2 A) x = 0. So the step loses stability exactly where the
   largest eigenvalue of dt^2 A + 2 dt C, which grows with dt, reaches 4: the growth
   dt^2 theta, theta the largest eigenvalue of A + (2 / dt) C, is below 4 exactly while the step
   is stable. For one mode that is omega^2 dt^2 + 2 c dt < 4 (EDEM::stable_step); the top
   eigenvector x at the current dt gives the mode's own limit stable_step(x.A x, x.C x), the
   limit itself where the springs and dashpots share their modes and an upper estimate of it
   otherwise.

   Lanczos builds the tridiagonal T_k of the operator on the Krylov space of a start vector (a
   hash of the atom IDs, so the same on any rank count) without storing its basis; Eigen's
   symmetric tridiagonal solver gives T_k's largest eigenpair (theta, s), and the recurrence
   stops once the residual |B y - theta y| = beta_k |s_k| of the Ritz vector y is below
   tol theta. A second pass of the recurrence rebuilds y, the mode's shape, and the element with
   the largest share of it locates the mode. A matrix-vector product is one loop over the links
   with LAMMPS's forward and reverse communication, so the analysis runs on the domain
   decomposition.

   Global vector: omega_max (1/time), 2 / omega_max, the mode's limit with the dashpots, the ID
   of the element that mode moves most, the Lanczos steps it took.
------------------------------------------------------------------------- */

#include "compute_edem_stability.h"

#include "atom.h"
#include "bond_edem.h"
#include "comm.h"
#include "domain.h"
#include "edem_styles.h"
#include "error.h"
#include "fix_nve_bpm_sphere.h"
#include "fix_nve_sphere.h"
#include "force.h"
#include "modify.h"
#include "pair_edem.h"
#include "update.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdint>
#include <limits>

using namespace LAMMPS_NS;
using namespace EDEM;

namespace {
const char *const STYLE = "compute edem/stability";
enum Output { OMEGA_MAX, UNDAMPED_LIMIT, DAMPED_LIMIT, MODE_ATOM, ITERATIONS, NOUTPUTS };

// a value in [-1, 1) from an integer (SplitMix64's finaliser)
double hashed_unit(std::uint64_t key)
{
  key += 0x9e3779b97f4a7c15ULL;
  key = (key ^ (key >> 30)) * 0xbf58476d1ce4e5b9ULL;
  key = (key ^ (key >> 27)) * 0x94d049bb133111ebULL;
  key ^= key >> 31;
  return static_cast<double>(key >> 11) * 0x1.0p-52 - 1.0;
}
}    // namespace

// the recurrence's coefficients: alpha on the diagonal, beta[k] between steps k and k + 1
struct ComputeEDEMStability::Tridiagonal {
  std::vector<double> alpha, beta;

  // the largest eigenvalue of the leading block of `steps` rows and its eigenvector
  double top_eigenpair(int steps, Eigen::VectorXd &vector) const
  {
    Eigen::VectorXd diagonal(steps), off(steps > 1 ? steps - 1 : 0);
    for (int k = 0; k < steps; k++) diagonal(k) = alpha[k];
    for (int k = 0; k + 1 < steps; k++) off(k) = beta[k];
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver;
    solver.computeFromTridiagonal(diagonal, off, Eigen::ComputeEigenvectors);
    vector = solver.eigenvectors().col(steps - 1);    // eigenvalues in increasing order
    return solver.eigenvalues()(steps - 1);
  }
};

/* ---------------------------------------------------------------------- */

ComputeEDEMStability::ComputeEDEMStability(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), tolerance(1.0e-4), max_iterations(1000), inertia_factor(0.4),
    bond(nullptr), communicated(nullptr)
{
  for (int iarg = 3; iarg < narg; iarg += 2) {
    const std::string keyword = arg[iarg];
    if (iarg + 1 >= narg) error->all(FLERR, "{}: {} needs a value", STYLE, keyword);
    if (keyword == "tol") {
      tolerance = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (tolerance <= 0.0 || tolerance >= 1.0)
        error->all(FLERR, "{}: tol {} must be between 0 and 1", STYLE, arg[iarg + 1]);
    } else if (keyword == "maxiter") {
      max_iterations = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (max_iterations < 1)
        error->all(FLERR, "{}: maxiter {} must be at least 1", STYLE, arg[iarg + 1]);
    } else {
      error->all(FLERR, "{}: unknown keyword {} (expected tol or maxiter)", STYLE, keyword);
    }
  }
  vector_flag = 1;
  size_vector = NOUTPUTS;
  extvector = 0;
  comm_forward = comm_reverse = NDOF;
  vector = new double[size_vector];
}

ComputeEDEMStability::~ComputeEDEMStability()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeEDEMStability::init()
{
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "{} requires atoms with radius and mass (atom style sphere or bpm/sphere)",
               STYLE);
  find_styles();
  if (!bond && pairs.empty())
    error->all(FLERR, "{} requires bond_style edem or pair_style edem", STYLE);
  inertia_factor = integrators_inertia_factor();
}

namespace {
// fix nve/sphere and fix nve/bpm/sphere keep their moment-of-inertia factor protected; a class
// derived from one may name it, and the member pointer it forms reads it from any instance
template <class Integrator> struct InertiaFactor : Integrator {
  static double of(const Integrator *fix) { return fix->*(&InertiaFactor::inertia); }
};
}    // namespace

// I / (m r^2) of the time integrators that turn the elements: 2/5, or 1/2 for the disks of
// fix nve/sphere disc; the smallest where they differ (the higher frequencies), 2/5 where none
// is defined yet
double ComputeEDEMStability::integrators_inertia_factor()
{
  double factor = std::numeric_limits<double>::infinity();
  for (Fix *fix : modify->get_fix_list()) {
    if (auto *sphere = dynamic_cast<FixNVESphere *>(fix))
      factor = MIN(factor, InertiaFactor<FixNVESphere>::of(sphere));
    else if (auto *bpm = dynamic_cast<FixNVEBPMSphere *>(fix))
      factor = MIN(factor, InertiaFactor<FixNVEBPMSphere>::of(bpm));
  }
  return std::isinf(factor) ? 0.4 : factor;
}

// bond_style edem (alone or in bond hybrid) and every instance of pair_style edem
void ComputeEDEMStability::find_styles()
{
  bond = bond_edem(force);
  pairs.clear();
  if (auto *single = pair_edem(force)) {
    pairs.push_back(single);
    return;
  }
  for (int instance = 1;; instance++) {
    auto *sub = pair_edem(force, instance);
    if (!sub) break;
    pairs.push_back(sub);
  }
}

/* ---------------------------------------------------------------------- */

void ComputeEDEMStability::compute_vector()
{
  invoked_vector = update->ntimestep;
  const Result mode = analyse(true);
  vector[OMEGA_MAX] = mode.omega_max;
  vector[UNDAMPED_LIMIT] = mode.omega_max > 0.0 ? 2.0 / mode.omega_max
                                                : std::numeric_limits<double>::infinity();
  vector[DAMPED_LIMIT] = mode.limit;
  vector[MODE_ATOM] = static_cast<double>(mode.atom);
  vector[ITERATIONS] = mode.iterations;
}

/* ---------------------------------------------------------------------- */

ComputeEDEMStability::Result ComputeEDEMStability::analyse(bool with_omega_max, double probe_step)
{
  if (!bond && pairs.empty())
    error->all(FLERR, "{} used before a run set it up: invoke it during or after a run", STYLE);
  collect_links();
  build_scale();
  const double infinity = std::numeric_limits<double>::infinity();
  Result result{0.0, 0.0, infinity, 0.0, 0.0, 0, {0.0, 0.0, 0.0}, 0, true};
  const bool damped = any_dashpot();
  const double dt = update->dt;
  auto closest_to_instability = [damped](double step) {
    return damped ? LinkWeights{1.0, 2.0 / step} : STIFFNESS;
  };
  Tridiagonal t;
  double theta = 0.0;
  result.iterations = lanczos(closest_to_instability(dt), t, theta);
  if (theta <= 0.0) return result;
  result.growth = dt * dt * theta;

  std::vector<double> shape;
  ritz_vector(closest_to_instability(dt), t, result.iterations, shape);
  // a mode of dashpots alone has x.A x = 0 up to rounding
  const double omega2 = damped ? MAX(rayleigh_quotient(shape, STIFFNESS), 0.0) : theta;
  result.mode_omega = sqrt(omega2);
  result.damping_rate = damped ? MAX(rayleigh_quotient(shape, DAMPING), 0.0) : 0.0;
  result.limit = stable_step(omega2, result.damping_rate);
  result.omega_max = result.mode_omega;
  if (damped && with_omega_max) {
    Tridiagonal undamped;
    double omega_max2 = 0.0;
    lanczos(STIFFNESS, undamped, omega_max2);
    result.omega_max = sqrt(omega_max2);
  }
  if (probe_step > 0.0) {
    double probe_theta = theta;
    if (damped) {
      Tridiagonal probe;
      lanczos(closest_to_instability(probe_step), probe, probe_theta);
    }
    result.probe_stable = probe_step * probe_step * probe_theta < UNSTABLE_GROWTH;
  }
  locate(shape, result);
  return result;
}

/* ---------------------------------------------------------------------- */

void ComputeEDEMStability::collect_links()
{
  links.clear();
  if (bond) bond->add_stiffness_links(links);
  for (PairEDEM *pair : pairs) pair->add_stiffness_links(links);
}

bool ComputeEDEMStability::any_dashpot()
{
  int local = 0, global = 0;
  for (const StiffnessLink &link : links)
    if (link.g_normal > 0.0 || link.g_tangential > 0.0 || link.g_rolling > 0.0) {
      local = 1;
      break;
    }
  MPI_Allreduce(&local, &global, 1, MPI_INT, MPI_MAX, world);
  return global != 0;
}

// 1 / sqrt(m) and 1 / sqrt(I) on the free degrees of freedom of the group's owned atoms
void ComputeEDEMStability::build_scale()
{
  const int nlocal = atom->nlocal;
  const bool disks = domain->dimension == 2;
  const double *rmass = atom->rmass, *radius = atom->radius;
  const int *mask = atom->mask;
  scale.assign(NDOF * nlocal, 0.0);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double *s = &scale[NDOF * i];
    const double translation = 1.0 / sqrt(rmass[i]);
    const double rotation = 1.0 / sqrt(inertia_factor * rmass[i] * radius[i] * radius[i]);
    s[0] = s[1] = translation;
    s[5] = rotation;
    if (!disks) {
      s[2] = translation;
      s[3] = s[4] = rotation;
    }
  }
}

// y = M^-1/2 (weight_k K + weight_g G) M^-1/2 x, over the owned atoms' degrees of freedom
void ComputeEDEMStability::multiply(const std::vector<double> &x, std::vector<double> &y,
                                    const LinkWeights &weights)
{
  const int owned = NDOF * atom->nlocal, all = NDOF * (atom->nlocal + atom->nghost);
  spread.assign(all, 0.0);
  for (int k = 0; k < owned; k++) spread[k] = scale[k] * x[k];
  communicated = spread.data();
  comm->forward_comm(this);

  gathered.assign(all, 0.0);
  for (const StiffnessLink &link : links)
    add_link_product(link, weights, spread.data(), gathered.data());
  communicated = gathered.data();
  if (force->newton) comm->reverse_comm(this);    // without newton no link adds to a ghost

  y.resize(owned);
  for (int k = 0; k < owned; k++) y[k] = scale[k] * gathered[k];
}

double ComputeEDEMStability::dot(const std::vector<double> &a, const std::vector<double> &b)
{
  double local = 0.0, total = 0.0;
  for (std::size_t k = 0; k < a.size(); k++) local += a[k] * b[k];
  MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  return total;
}

// a unit vector on the free degrees of freedom that depends on the atom IDs only
void ComputeEDEMStability::start_vector(std::vector<double> &q)
{
  const tagint *tag = atom->tag;
  q.assign(scale.size(), 0.0);
  for (std::size_t k = 0; k < q.size(); k++)
    if (scale[k] > 0.0)
      q[k] = hashed_unit(static_cast<std::uint64_t>(tag[k / NDOF]) * NDOF + k % NDOF);
  const double norm = sqrt(dot(q, q));
  if (norm > 0.0)
    for (double &value : q) value /= norm;
}

/* ----------------------------------------------------------------------
   Lanczos: the tridiagonal in t and its largest eigenvalue theta; returns the steps taken. The
   basis is not kept (nor reorthogonalised beyond the last vector): orthogonality is lost only
   as a Ritz value converges (Paige), and the recurrence stops there.
------------------------------------------------------------------------- */

int ComputeEDEMStability::lanczos(const LinkWeights &weights, Tridiagonal &t, double &theta)
{
  std::vector<double> previous(scale.size(), 0.0), q, w;
  start_vector(q);
  double beta_previous = 0.0, size_scale = 0.0, residual = 0.0;
  int next_check = 8;
  Eigen::VectorXd s;
  for (int k = 0; k < max_iterations; k++) {
    multiply(q, w, weights);
    for (std::size_t d = 0; d < w.size(); d++) w[d] -= beta_previous * previous[d];
    double alpha = dot(q, w);
    for (std::size_t d = 0; d < w.size(); d++) w[d] -= alpha * q[d];
    const double correction = dot(q, w);    // what round-off left along q
    for (std::size_t d = 0; d < w.size(); d++) w[d] -= correction * q[d];
    alpha += correction;
    t.alpha.push_back(alpha);
    const double beta = sqrt(dot(w, w));
    const int steps = k + 1;
    size_scale = MAX(size_scale, fabs(alpha) + beta + beta_previous);
    // beta = 0: the Krylov space is invariant, and T holds its eigenvalues exactly
    const bool exhausted = beta <= 1.0e-12 * size_scale;
    if (steps == next_check || exhausted || steps == max_iterations) {
      theta = t.top_eigenpair(steps, s);
      residual = beta * fabs(s(steps - 1));
      if (exhausted || residual <= tolerance * theta) return steps;
      next_check = steps + MAX(8, steps / 4);
    }
    t.beta.push_back(beta);
    previous.swap(q);
    for (std::size_t d = 0; d < w.size(); d++) q[d] = w[d] / beta;
    beta_previous = beta;
  }
  if (comm->me == 0)
    error->warning(FLERR,
                   "{}: no convergence in {} Lanczos steps (residual {:.3g} of the largest "
                   "eigenvalue {:.6g}, which is a lower bound); raise maxiter or tol",
                   STYLE, max_iterations, theta > 0.0 ? residual / theta : residual, theta);
  return max_iterations;
}

// the Ritz vector sum_k s_k q_k of T's largest eigenvalue, the recurrence run again with t's
// coefficients; normalised
void ComputeEDEMStability::ritz_vector(const LinkWeights &weights, const Tridiagonal &t, int steps,
                                       std::vector<double> &shape)
{
  Eigen::VectorXd s;
  t.top_eigenpair(steps, s);
  std::vector<double> previous(scale.size(), 0.0), q, w;
  start_vector(q);
  shape.assign(scale.size(), 0.0);
  for (int k = 0; k < steps; k++) {
    for (std::size_t d = 0; d < q.size(); d++) shape[d] += s(k) * q[d];
    if (k + 1 == steps) break;
    multiply(q, w, weights);
    const double beta_previous = k > 0 ? t.beta[k - 1] : 0.0;
    for (std::size_t d = 0; d < w.size(); d++)
      w[d] = (w[d] - beta_previous * previous[d] - t.alpha[k] * q[d]) / t.beta[k];
    previous.swap(q);
    q.swap(w);
  }
  const double norm = sqrt(dot(shape, shape));
  for (double &value : shape) value /= norm;
}

// x.B x for the unit vector x
double ComputeEDEMStability::rayleigh_quotient(const std::vector<double> &shape,
                                               const LinkWeights &weights)
{
  std::vector<double> product;
  multiply(shape, product, weights);
  return dot(shape, product);
}

// the element with the largest share of the mode (the lowest ID among equal ones) and where it is
void ComputeEDEMStability::locate(const std::vector<double> &shape, Result &result)
{
  const int nlocal = atom->nlocal;
  std::vector<double> share(nlocal, 0.0);
  double largest = -1.0;
  for (int i = 0; i < nlocal; i++) {
    for (int d = 0; d < NDOF; d++) share[i] += shape[NDOF * i + d] * shape[NDOF * i + d];
    largest = MAX(largest, share[i]);
  }
  double global_largest;
  MPI_Allreduce(&largest, &global_largest, 1, MPI_DOUBLE, MPI_MAX, world);
  tagint candidate = std::numeric_limits<tagint>::max();
  int owned = -1;
  for (int i = 0; i < nlocal; i++)
    if (share[i] == global_largest && atom->tag[i] < candidate) {
      candidate = atom->tag[i];
      owned = i;
    }
  MPI_Allreduce(&candidate, &result.atom, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  double position[3] = {0.0, 0.0, 0.0};
  if (owned >= 0 && candidate == result.atom)
    for (int d = 0; d < 3; d++) position[d] = atom->x[owned][d];
  MPI_Allreduce(position, result.position, 3, MPI_DOUBLE, MPI_SUM, world);
}

/* ---------------------------------------------------------------------- */

int ComputeEDEMStability::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                            int * /*pbc*/)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int d = 0; d < NDOF; d++) buf[m++] = communicated[NDOF * list[k] + d];
  return m;
}

void ComputeEDEMStability::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int d = 0; d < NDOF; d++) communicated[NDOF * i + d] = buf[m++];
}

int ComputeEDEMStability::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int d = 0; d < NDOF; d++) buf[m++] = communicated[NDOF * i + d];
  return m;
}

void ComputeEDEMStability::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int d = 0; d < NDOF; d++) communicated[NDOF * list[k] + d] += buf[m++];
}

double ComputeEDEMStability::memory_usage()
{
  return static_cast<double>(links.capacity() * sizeof(StiffnessLink)) +
      sizeof(double) *
      static_cast<double>(scale.capacity() + spread.capacity() + gathered.capacity());
}
