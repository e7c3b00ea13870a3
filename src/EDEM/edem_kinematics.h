/* -*- c++ -*- ------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------
   EDEM for LAMMPS: the kinematics shared by the pore spring (bond_style edem)
   and the element spring (pair_style edem), written once.

   Cundall & Strack (1979) contact kinematics as in Fig. 5 of "Three dimensional extended
   distinct element method applied to bridge collapse analysis" and section 1 of "Study of
   fracture process of an earthquake fault": relative velocity at the contact point including
   the rotation terms, an accumulated tangential displacement kept in the current tangent
   plane, a Coulomb cap on the tangential force, and the moments it makes on both elements.
------------------------------------------------------------------------- */

#ifndef LMP_EDEM_KINEMATICS_H
#define LMP_EDEM_KINEMATICS_H

#include "math_extra.h"

#include <cmath>

namespace LAMMPS_NS {
namespace EDEM {

  // Relative motion of element i with respect to element j at their contact point.
  struct RelativeMotion {
    double n[3];      // unit normal, from j to i
    double r;         // centre distance
    double vn;        // normal relative velocity, > 0 when the elements separate
    double vtr[3];    // tangential relative velocity at the contact point
  };

  // The unit normal n = del / r from j to i, with del = x_i - x_j and r = |del|.
  inline void contact_normal(const double del[3], double r, RelativeMotion &m)
  {
    MathExtra::scale3(1.0 / r, del, m.n);
    m.r = r;
  }

  // The relative velocity along the normal m.n (set before) and at the contact point. arm_i,
  // arm_j: the distances from the centres at which the rotation terms r_i w_i + r_j w_j are taken
  // (the radii for a contact; for a bond with a gap the distances to the contact point, which
  // add up to r so that a rigid rotation of the pair gives vtr = 0).
  inline void relative_velocity(const double vi[3], const double vj[3], const double wi[3],
                                const double wj[3], double arm_i, double arm_j, RelativeMotion &m)
  {
    double vr[3], vt[3], wr[3], wxn[3];
    MathExtra::sub3(vi, vj, vr);
    m.vn = MathExtra::dot3(vr, m.n);
    MathExtra::scaleadd3(-m.vn, m.n, vr, vt);
    MathExtra::scaleadd3(arm_i, wi, arm_j, wj, wr);
    MathExtra::cross3(wr, m.n, wxn);
    MathExtra::sub3(vt, wxn, m.vtr);
  }

  inline void relative_motion(const double del[3], double r, const double vi[3], const double vj[3],
                              const double wi[3], const double wj[3], double arm_i, double arm_j,
                              RelativeMotion &m)
  {
    contact_normal(del, r, m);
    relative_velocity(vi, vj, wi, wj, arm_i, arm_j, m);
  }

  // Keeps the accumulated tangential displacement h in the tangent plane of the current normal
  // as the pair turns: remove the normal component and restore the length (Luding 2008, eq. 17).
  // Skipped while the normal component is negligible (k |h.n| <= 1e-10 fs_limit), as LAMMPS's
  // pair granular does, so that the element spring reproduces it to round-off.
  inline void rotate_into_tangent_plane(double h[3], const double n[3], double k, double fs_limit)
  {
    const double hn = MathExtra::dot3(h, n);
    if (std::fabs(hn) * k <= 1.0e-10 * fs_limit) return;
    const double length = MathExtra::len3(h);
    double projected[3];
    MathExtra::scaleadd3(-hn, n, h, projected);
    const double plen = MathExtra::len3(projected);
    MathExtra::scale3(plen > 0.0 ? length / plen : 0.0, projected, h);
  }

  // The same rotation for a pore spring, with one square root:
  // h <- (h - (h.n) n) |h| / |h - (h.n) n|, where |h - (h.n) n|^2 = |h|^2 - (h.n)^2. Skipped
  // while (h.n)^2 <= 1e-20 |h|^2 (the relative threshold above, squared). The element spring
  // keeps the form above, whose rounding is that of pair granular.
  inline void keep_tangent(double h[3], const double n[3])
  {
    const double hn = MathExtra::dot3(h, n);
    const double h2 = MathExtra::lensq3(h);
    if (hn * hn <= 1.0e-20 * h2) return;
    const double projected2 = h2 - hn * hn;
    const double scale = projected2 > 0.0 ? std::sqrt(h2 / projected2) : 0.0;
    for (int d = 0; d < 3; ++d) h[d] = (h[d] - hn * n[d]) * scale;
  }

  // k |h| > limit without a square root (a negative limit is always exceeded).
  inline bool exceeds(double k, double h2, double limit)
  {
    return limit < 0.0 || k * k * h2 > limit * limit;
  }

  // Advances h by the tangential relative displacement of one step.
  inline void accumulate_tangential(double h[3], const double vtr[3], double dt)
  {
    for (int k = 0; k < 3; ++k) h[k] += vtr[k] * dt;
  }

  // Tangential spring and dashpot: fs = -k h - gamma vtr.
  inline void tangential_force(const double h[3], const double vtr[3], double k, double gamma,
                               double fs[3])
  {
    for (int d = 0; d < 3; ++d) fs[d] = -k * h[d] - gamma * vtr[d];
  }

  // Coulomb cap |fs| <= limit. When it slides, fs is scaled onto the limit and h is set to the
  // displacement that spring and dashpot would need to make that force (with no displacement
  // to reset, as LAMMPS's pair granular, the force is dropped). Returns true if capped.
  inline bool cap_tangential(double fs[3], double h[3], const double vtr[3], double k, double gamma,
                             double limit)
  {
    const double magnitude = MathExtra::len3(fs);
    if (magnitude <= limit) return false;
    if (MathExtra::lensq3(h) == 0.0 || k == 0.0) {
      fs[0] = fs[1] = fs[2] = 0.0;
      return true;
    }
    const double scale = limit * (1.0 / magnitude);
    for (int d = 0; d < 3; ++d) h[d] = (fs[d] * scale + gamma * vtr[d]) * (-1.0 / k);
    MathExtra::scale3(scale, fs);
    return true;
  }

  // The force on i, fn n + fs (its opposite acts on j), and the moments of the tangential force
  // fs about the centres of i and j, with the contact point at the lever arms lever_i, lever_j
  // from the centres along -n and +n.
  inline void contact_force_and_torques(const double n[3], double fn, const double fs[3],
                                        double lever_i, double lever_j, double force_i[3],
                                        double torque_i[3], double torque_j[3])
  {
    MathExtra::scaleadd3(fn, n, fs, force_i);
    double nxf[3];
    MathExtra::cross3(n, fs, nxf);
    MathExtra::scale3(-lever_i, nxf, torque_i);
    MathExtra::scale3(-lever_j, nxf, torque_j);
  }

  // Adds the force on i, its opposite on j, and the moments to the atoms' arrays, to i and to j
  // only where asked (an owned atom, or a ghost whose forces go back to its owner).
  inline void apply_force_and_torques(double **f, double **torque, int i, int j, bool to_i,
                                      bool to_j, const double force_i[3], const double torque_i[3],
                                      const double torque_j[3])
  {
    if (to_i) {
      MathExtra::add3(f[i], force_i, f[i]);
      MathExtra::add3(torque[i], torque_i, torque[i]);
    }
    if (to_j) {
      MathExtra::sub3(f[j], force_i, f[j]);
      MathExtra::add3(torque[j], torque_j, torque[j]);
    }
  }

  // Coefficients of the element spring between two atom types (pair_coeff of pair_style edem):
  // the spring, its friction and dashpots, and the rolling resistance (k_r = gamma_r = 0: none).
  struct ContactCoefficients {
    double kn, ks, mu, gamma_n, gamma_s;
    double k_roll, gamma_roll, mu_roll;
    bool rolls() const { return k_roll > 0.0 || gamma_roll > 0.0; }
  };

  // The element spring between touching elements (overlap > 0; Fig. 5 of the bridge collapse
  // paper named above): a normal spring and dashpot, never attractive, and a tangential spring
  // and dashpot on the contact's displacement h, capped by Coulomb friction mu Fn. m: the normal
  // and the relative velocity taken with the radii as arms. EVOLVING: h advances by this step.
  // Returns the normal force (compression positive) and sets the tangential force fs on i; the
  // moments follow from contact_force_and_torques with the contact point at r - overlap/2 from
  // each centre.
  template <bool EVOLVING>
  inline double element_spring(const RelativeMotion &m, double overlap,
                               const ContactCoefficients &c, double dt, double h[3], double fs[3])
  {
    const double elastic_and_damping = c.kn * overlap - c.gamma_n * m.vn;
    const double fn = elastic_and_damping > 0.0 ? elastic_and_damping : 0.0;
    const double friction_limit = c.mu * fn;
    if (EVOLVING) {
      rotate_into_tangent_plane(h, m.n, c.ks, friction_limit);
      accumulate_tangential(h, m.vtr, dt);
    }
    tangential_force(h, m.vtr, c.ks, c.gamma_s, fs);
    cap_tangential(fs, h, m.vtr, c.ks, c.gamma_s, friction_limit);
    return fn;
  }

  inline double element_spring_energy(double overlap, const double h[3],
                                      const ContactCoefficients &c)
  {
    return 0.5 * c.kn * overlap * overlap + 0.5 * c.ks * MathExtra::lensq3(h);
  }

  // Rolling resistance of touching elements: a spring k_r and dashpot gamma_r on the rolling
  // displacement h_r, capped by mu_r Fn (the spring-dashpot-slider of Iwashita and Oda 1998,
  // "Rolling resistance at contacts in simulation of shear band development by DEM"). The
  // rolling velocity is v_r = R_eff (w_i - w_j) x n with R_eff = r_i r_j / (r_i + r_j) (Wang
  // et al. 2015, eq. 31, as LAMMPS's pair granular rolling sds); h_r is kept in the tangent
  // plane, advanced and capped as the tangential displacement. It makes a couple only: the
  // moment R_eff n x F_r on i and its opposite on j, no force. Adds those moments.
  template <bool EVOLVING>
  inline void rolling_resistance(const double n[3], const double wi[3], const double wj[3],
                                 double r_eff, double fn, const ContactCoefficients &c, double dt,
                                 double h_roll[3], double torque_i[3], double torque_j[3])
  {
    double relative_spin[3], v_roll[3], f_roll[3], moment[3];
    MathExtra::sub3(wi, wj, relative_spin);
    MathExtra::cross3(relative_spin, n, v_roll);
    MathExtra::scale3(r_eff, v_roll);
    const double limit = c.mu_roll * fn;
    if (EVOLVING) {
      rotate_into_tangent_plane(h_roll, n, c.k_roll, limit);
      accumulate_tangential(h_roll, v_roll, dt);
    }
    tangential_force(h_roll, v_roll, c.k_roll, c.gamma_roll, f_roll);
    cap_tangential(f_roll, h_roll, v_roll, c.k_roll, c.gamma_roll, limit);
    MathExtra::cross3(n, f_roll, moment);
    MathExtra::scaleadd3(r_eff, moment, torque_i, torque_i);
    MathExtra::scaleadd3(-r_eff, moment, torque_j, torque_j);
  }

  inline double rolling_energy(const double h_roll[3], const ContactCoefficients &c)
  {
    return 0.5 * c.k_roll * MathExtra::lensq3(h_roll);
  }

}    // namespace EDEM
}    // namespace LAMMPS_NS

#endif
