/* -*- c++ -*- ------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------
   EDEM for LAMMPS: ground motion (acceleration, velocity, displacement) as a
   function of the time since the excitation started.
------------------------------------------------------------------------- */

#ifndef LMP_EDEM_GROUND_MOTION_H
#define LMP_EDEM_GROUND_MOTION_H

#include "edem_accelerogram.h"

#include <string>

namespace LAMMPS_NS {
namespace EDEM {

  // Ground acceleration, velocity and displacement at one time; each per axis x, y, z.
  struct GroundState {
    double accel[3] = {0.0, 0.0, 0.0};
    double vel[3] = {0.0, 0.0, 0.0};
    double disp[3] = {0.0, 0.0, 0.0};
  };

  class GroundMotion {
   public:
    virtual ~GroundMotion() = default;
    // The state at time t >= 0 since the start of the excitation. Displacement is zero at t = 0.
    virtual GroundState at(double t) const = 0;
    // Empty when every quantity of the motion is a finite number; else what is not, naming the
    // input (keyword) it comes from.
    virtual std::string non_finite() const = 0;
  };

  // Harmonic base acceleration of "Three dimensional extended distinct element method
  // applied to bridge collapse analysis" (3 Hz in x, y, z): per axis the steady motion
  //   u_s(t) = -A/w^2 sin(w t + phi),  v_s = -A/w cos(w t + phi),  a_s = A sin(w t + phi),
  // times a C2 envelope e(t) that rises from 0 to 1 over the ramp time (quintic smoothstep,
  // e = e' = e'' = 0 at t = 0), so that u = e u_s - e(0) u_s(0), v = u', a = u''. Without a
  // ramp (e = 1) the acceleration is the plain sine and the ground starts with velocity
  // -A/w cos(phi); with a ramp it starts at rest and never drifts.
  class SineGroundMotion : public GroundMotion {
   public:
    SineGroundMotion(double frequency, const double amplitude[3], double phase, double ramp);
    GroundState at(double t) const override;
    std::string non_finite() const override;

   private:
    double omega, phase, ramp;
    double amplitude[3];
    void envelope(double t, double &e, double &de, double &d2e) const;
  };

  // A recorded accelerogram, linearly interpolated in time; velocity and displacement are the
  // exact integrals of that piecewise-linear acceleration from rest at the first sample.
  // Outside the record the acceleration is zero. The optional baseline correction subtracts
  // c0 + c1 (t - t0) from the acceleration with c0, c1 chosen so that the corrected record ends
  // with zero velocity and zero displacement (the ground comes to rest where it started).
  class RecordedGroundMotion : public GroundMotion {
   public:
    // axis_of[c]: the axis (0, 1, 2) that component c of the record drives.
    RecordedGroundMotion(const Accelerogram &record, const int axis_of[], double scale,
                         bool baseline_correction);
    GroundState at(double t) const override;
    std::string non_finite() const override;

    // The baseline removed from component c: c0 (acceleration) and c1 (acceleration/time).
    double baseline_offset(int c) const { return base0[c]; }
    double baseline_slope(int c) const { return base1[c]; }
    int ncomponents() const { return static_cast<int>(accel.size()); }

   private:
    std::vector<double> time;
    std::vector<std::vector<double>> accel, vel, disp;    // [component][sample]
    std::vector<int> axis;
    std::vector<double> base0, base1;
    bool scale_overflows = false;

    void integrate(int c);
    void remove_baseline(int c);
  };

}    // namespace EDEM
}    // namespace LAMMPS_NS

#endif
