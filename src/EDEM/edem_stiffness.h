/* -*- c++ -*- ------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------
   EDEM for LAMMPS: the springs and contacts linearised about the current state, for the
   stability limit of the time step (compute edem/stability).

   A link joins elements i and j along the unit normal n (from j to i). With the small
   displacements u and rotations theta of the two elements it stretches by
     normal      d_n = (u_i - u_j) . n
     tangential  s   = P (u_i - u_j) + n x (a_i theta_i + a_j theta_j),  P = 1 - n n^T
     rolling     s_r = R_eff (theta_i - theta_j) x n
   (the relative motion of the contact point of Fig. 5 of "Three dimensional extended distinct
   element method applied to bridge collapse analysis", with the rotation terms at the arms a),
   and stores the energy (k_n d_n^2 + k_t |s|^2 + k_r |s_r|^2) / 2. Its stiffness matrix K is the
   Hessian of that energy; the damping matrix G has the dashpots in place of the springs.
------------------------------------------------------------------------- */

#ifndef LMP_EDEM_STIFFNESS_H
#define LMP_EDEM_STIFFNESS_H

#include "math_extra.h"

#include <cmath>
#include <limits>

namespace LAMMPS_NS {
namespace EDEM {

  // generalised coordinates of an element: displacement (0-2) and rotation (3-5)
  constexpr int NDOF = 6;

  struct StiffnessLink {
    int i, j;               // atom indices (owned or ghost)
    bool to_i, to_j;        // whether this rank adds the link's terms to i, to j
    double n[3];            // unit normal from j to i
    double arm_i, arm_j;    // distances from the centres to the contact point
    double rolling_arm;     // R_eff of the rolling resistance
    double k_normal, k_tangential, k_rolling;
    double g_normal, g_tangential, g_rolling;    // the dashpots
  };

  // The matrix a link adds: weight_k K + weight_g G (the stiffness, the dashpots, or the
  // combination that decides the stability of a damped step).
  struct LinkWeights {
    double stiffness, damping;
  };
  constexpr LinkWeights STIFFNESS{1.0, 0.0}, DAMPING{0.0, 1.0};

  // y += (weight_k K + weight_g G) x for one link, x and y holding NDOF values per atom.
  inline void add_link_product(const StiffnessLink &link, const LinkWeights &weights,
                               const double *x, double *y)
  {
    const double k_n = weights.stiffness * link.k_normal + weights.damping * link.g_normal;
    const double k_t = weights.stiffness * link.k_tangential + weights.damping * link.g_tangential;
    const double k_r = weights.stiffness * link.k_rolling + weights.damping * link.g_rolling;
    const double *xi = x + NDOF * link.i, *xj = x + NDOF * link.j;
    const double *n = link.n;

    double du[3], arms[3], n_x_arms[3], s[3];
    MathExtra::sub3(xi, xj, du);
    const double d_n = MathExtra::dot3(du, n);
    MathExtra::scaleadd3(link.arm_i, xi + 3, link.arm_j, xj + 3, arms);
    MathExtra::cross3(n, arms, n_x_arms);
    MathExtra::scaleadd3(-d_n, n, du, s);
    MathExtra::add3(s, n_x_arms, s);

    // d(energy)/d(u_i) = k_n d_n n + k_t s = -d(energy)/d(u_j); d/d(theta) = k_t a s x n
    double force[3], s_x_n[3];
    MathExtra::scaleadd3(k_n * d_n, n, k_t, s, force);
    MathExtra::cross3(s, n, s_x_n);

    // rolling: d/d(theta_i) = k_r R_eff n x s_r = -d/d(theta_j)
    double couple[3] = {0.0, 0.0, 0.0};
    if (k_r > 0.0) {
      double spin[3], s_r[3];
      MathExtra::sub3(xi + 3, xj + 3, spin);
      MathExtra::cross3(spin, n, s_r);
      MathExtra::cross3(n, s_r, couple);
      MathExtra::scale3(k_r * link.rolling_arm * link.rolling_arm, couple);
    }

    double *yi = y + NDOF * link.i, *yj = y + NDOF * link.j;
    for (int d = 0; d < 3; d++) {
      if (link.to_i) {
        yi[d] += force[d];
        yi[3 + d] += k_t * link.arm_i * s_x_n[d] + couple[d];
      }
      if (link.to_j) {
        yj[d] -= force[d];
        yj[3 + d] += k_t * link.arm_j * s_x_n[d] - couple[d];
      }
    }
  }

  // The largest time step at which velocity Verlet integrates a mode of squared frequency
  // omega2 and damping rate `rate` (damping coefficient over mass) stably. LAMMPS computes the
  // dashpots with the half-step velocity u: x' = x + dt u, u' = u - dt (omega^2 x' + c u), whose
  // eigenvalues lie in the unit circle iff omega^2 dt^2 + 2 c dt < 4, i.e.
  //   dt < 4 / (c + sqrt(c^2 + 4 omega^2))            (2 / omega without dashpots)
  inline double stable_step(double omega2, double rate)
  {
    if (omega2 <= 0.0 && rate <= 0.0) return std::numeric_limits<double>::infinity();
    return 4.0 / (rate + sqrt(rate * rate + 4.0 * omega2));
  }

}    // namespace EDEM
}    // namespace LAMMPS_NS

#endif
