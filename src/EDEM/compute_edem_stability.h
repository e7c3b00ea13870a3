/* -*- c++ -*- ------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------
   EDEM for LAMMPS: the stability limit of the time step, from the largest frequency of the
   springs and contacts in their current state (Lanczos on the mass-weighted stiffness).
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(edem/stability,ComputeEDEMStability);
// clang-format on
#else

#ifndef LMP_COMPUTE_EDEM_STABILITY_H
#define LMP_COMPUTE_EDEM_STABILITY_H

#include "compute.h"
#include "edem_stiffness.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeEDEMStability : public Compute {
 public:
  ComputeEDEMStability(class LAMMPS *, int, char **);
  ~ComputeEDEMStability() override;
  void init() override;
  void compute_vector() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // the springs and contacts now, linearised: the largest frequency, and the mode closest to
  // instability at the current time step dt (the stiffest one when there are no dashpots)
  struct Result {
    double omega_max;       // the largest angular frequency (0: nothing is linked)
    double growth;          // dt^2 theta, theta the largest eigenvalue of A + (2 / dt) C: the
                            // step is stable while it is below 4
    double limit;           // that mode's own limit, stable_step(x.A x, x.C x): the limit of dt
                            // where the springs and dashpots share their modes, else an upper one
    double mode_omega;      // the mode's angular frequency, sqrt(x.A x)
    double damping_rate;    // and its damping rate x.C x (x: its mass-weighted unit shape)
    tagint atom;            // the element the mode moves most
    double position[3];     // where that element is
    int iterations;         // Lanczos steps taken for the mode
    bool probe_stable;      // whether the probe step of analyse() is stable (true without one)
  };
  // the analysis at the current time step; omega_max as well (an extra Lanczos run where there
  // are dashpots) if asked, and the stability of a time step `probe_step` if it is positive.
  // Callable where the neighbor lists are current.
  Result analyse(bool with_omega_max, double probe_step = 0.0);
  static constexpr double UNSTABLE_GROWTH = 4.0;

 private:
  double tolerance;    // Lanczos stops once the residual is below tolerance * omega_max^2
  int max_iterations;
  double inertia_factor;    // I / (m r^2) of the elements, as their time integration takes it
  class BondEDEM *bond;
  std::vector<class PairEDEM *> pairs;    // pair_style edem, or its instances in pair hybrid

  std::vector<EDEM::StiffnessLink> links;
  std::vector<double> scale;    // 1 / sqrt(mass or moment of inertia) per owned dof, 0: held
  std::vector<double> spread, gathered;    // per owned and ghost dof: M^-1/2 x, K M^-1/2 x
  double *communicated;                    // the array forward or reverse communication moves

  void find_styles();
  double integrators_inertia_factor();
  void collect_links();
  bool any_dashpot();
  void build_scale();
  void multiply(const std::vector<double> &x, std::vector<double> &y,
                const EDEM::LinkWeights &weights);
  double dot(const std::vector<double> &a, const std::vector<double> &b);
  void start_vector(std::vector<double> &q);
  struct Tridiagonal;
  int lanczos(const EDEM::LinkWeights &weights, Tridiagonal &t, double &theta);
  void ritz_vector(const EDEM::LinkWeights &weights, const Tridiagonal &t, int steps,
                   std::vector<double> &shape);
  double rayleigh_quotient(const std::vector<double> &shape, const EDEM::LinkWeights &weights);
  void locate(const std::vector<double> &shape, Result &result);
};

}    // namespace LAMMPS_NS

#endif
#endif
