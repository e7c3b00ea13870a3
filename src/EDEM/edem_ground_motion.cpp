/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   EDEM for LAMMPS: closed-form and recorded ground motion.
------------------------------------------------------------------------- */

#include "edem_ground_motion.h"

#include "math_const.h"
#include "utils.h"

#include <algorithm>
#include <cmath>

namespace LAMMPS_NS {
namespace EDEM {

  SineGroundMotion::SineGroundMotion(double frequency, const double amp[3], double phase_,
                                     double ramp_) :
      omega(MathConst::MY_2PI * frequency),
      phase(phase_), ramp(ramp_)
  {
    std::copy(amp, amp + 3, amplitude);
  }

  std::string SineGroundMotion::non_finite() const
  {
    if (!std::isfinite(phase)) return "phase: the angle is not a finite number of radians";
    if (ramp > 0.0 && !std::isfinite(1.0 / (ramp * ramp)))
      return fmt::format("ramp {}: too short, 1 / ramp^2 is not a finite number", ramp);
    for (double a : amplitude) {
      const double displacement = a / (omega * omega);
      if (!std::isfinite(displacement))
        return fmt::format("sine: frequency {:g} Hz and amplitude {:g}: the ground displacement "
                           "A / (2 pi f)^2 = {} is not a finite number",
                           omega / MathConst::MY_2PI, a, displacement);
    }
    return "";
  }

  // Quintic smoothstep e(tau) = tau^3 (10 - 15 tau + 6 tau^2), tau = t / ramp, and its time
  // derivatives; e = 1 once t >= ramp or when there is no ramp.
  void SineGroundMotion::envelope(double t, double &e, double &de, double &d2e) const
  {
    if (ramp <= 0.0 || t >= ramp) {
      e = 1.0;
      de = d2e = 0.0;
      return;
    }
    const double tau = std::max(t, 0.0) / ramp;
    e = tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
    de = 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau) / ramp;
    d2e = 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau) / (ramp * ramp);
  }

  GroundState SineGroundMotion::at(double t) const
  {
    double e, de, d2e, e0, unused1, unused2;
    envelope(t, e, de, d2e);
    envelope(0.0, e0, unused1, unused2);
    const double s = std::sin(omega * t + phase), c = std::cos(omega * t + phase);
    const double s0 = std::sin(phase);

    GroundState g;
    for (int k = 0; k < 3; ++k) {
      const double A = amplitude[k];
      const double us = -A / (omega * omega) * s, vs = -A / omega * c, as = A * s;
      g.disp[k] = e * us - e0 * (-A / (omega * omega) * s0);
      g.vel[k] = de * us + e * vs;
      g.accel[k] = d2e * us + 2.0 * de * vs + e * as;
    }
    return g;
  }

  RecordedGroundMotion::RecordedGroundMotion(const Accelerogram &record, const int axis_of[],
                                             double scale, bool baseline_correction) :
      time(record.time),
      accel(record.accel), axis(axis_of, axis_of + record.ncomponents())
  {
    const int ncomp = record.ncomponents();
    vel.resize(ncomp);
    disp.resize(ncomp);
    base0.assign(ncomp, 0.0);
    base1.assign(ncomp, 0.0);
    for (int c = 0; c < ncomp; ++c) {
      for (double &a : accel[c]) {
        a *= scale;
        scale_overflows = scale_overflows || !std::isfinite(a);
      }
      integrate(c);
      if (baseline_correction) {
        remove_baseline(c);
        integrate(c);
      }
    }
  }

  std::string RecordedGroundMotion::non_finite() const
  {
    auto all_finite = [](const std::vector<std::vector<double>> &series) {
      for (const auto &values : series)
        for (double v : values)
          if (!std::isfinite(v)) return false;
      return true;
    };
    if (scale_overflows) return "scale: the scaled acceleration is not a finite number";
    if (!all_finite(accel) || !all_finite(vel) || !all_finite(disp))
      return fmt::format("the ground velocity or displacement integrated over the record "
                         "(t = {} to {} s) is not a finite number: check the record's times and "
                         "the scale",
                         time.front(), time.back());
    return "";
  }

  // Exact integrals of the piecewise-linear acceleration over each sample interval h:
  //   v1 = v0 + h (a0 + a1) / 2,   u1 = u0 + h v0 + h^2 (2 a0 + a1) / 6.
  void RecordedGroundMotion::integrate(int c)
  {
    const int n = static_cast<int>(time.size());
    const auto &a = accel[c];
    auto &v = vel[c], &u = disp[c];
    v.assign(n, 0.0);
    u.assign(n, 0.0);
    for (int k = 0; k + 1 < n; ++k) {
      const double h = time[k + 1] - time[k];
      v[k + 1] = v[k] + 0.5 * h * (a[k] + a[k + 1]);
      u[k + 1] = u[k] + h * v[k] + h * h * (2.0 * a[k] + a[k + 1]) / 6.0;
    }
  }

  // Subtracting c0 + c1 s (s = t - t0, duration T) changes the final velocity by c0 T + c1 T^2/2
  // and the final displacement by c0 T^2/2 + c1 T^3/6; both are set to cancel V and U.
  void RecordedGroundMotion::remove_baseline(int c)
  {
    const double T = time.back() - time.front();
    const double V = vel[c].back(), U = disp[c].back();
    const double c1 = (6.0 * V * T - 12.0 * U) / (T * T * T);
    const double c0 = V / T - 0.5 * c1 * T;
    for (std::size_t k = 0; k < time.size(); ++k) accel[c][k] -= c0 + c1 * (time[k] - time.front());
    base0[c] = c0;
    base1[c] = c1;
  }

  GroundState RecordedGroundMotion::at(double t) const
  {
    GroundState g;
    const int n = static_cast<int>(time.size());
    if (t < time.front()) return g;
    if (t > time.back()) {    // after the record: no acceleration, constant velocity
      for (std::size_t c = 0; c < accel.size(); ++c) {
        g.vel[axis[c]] = vel[c][n - 1];
        g.disp[axis[c]] = disp[c][n - 1] + vel[c][n - 1] * (t - time.back());
      }
      return g;
    }
    // k: start of the sample interval [t_k, t_k+1] that holds t
    const int k = std::min(
        static_cast<int>(std::upper_bound(time.begin(), time.end(), t) - time.begin()) - 1, n - 2);
    const double h = time[k + 1] - time[k], s = t - time[k];
    for (std::size_t c = 0; c < accel.size(); ++c) {
      const double a0 = accel[c][k], v0 = vel[c][k], u0 = disp[c][k];
      const double slope = (accel[c][k + 1] - a0) / h;
      g.accel[axis[c]] = a0 + slope * s;
      g.vel[axis[c]] = v0 + a0 * s + 0.5 * slope * s * s;
      g.disp[axis[c]] = u0 + v0 * s + 0.5 * a0 * s * s + slope * s * s * s / 6.0;
    }
    return g;
  }

}    // namespace EDEM
}    // namespace LAMMPS_NS
