/* -*- c++ -*- ------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------
   EDEM for LAMMPS: base excitation (the 3 Hz sine in x, y, z of "Three dimensional extended
   distinct element method applied to bridge collapse analysis"; recorded accelerograms),
   as inertial load on free elements or as prescribed base motion.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(edem/excite,FixEDEMExcite);
// clang-format on
#else

#ifndef LMP_FIX_EDEM_EXCITE_H
#define LMP_FIX_EDEM_EXCITE_H

#include "fix.h"

#include <memory>
#include <string>

namespace LAMMPS_NS {
namespace EDEM {
  struct Accelerogram;
  enum class AccelerogramFormat;
  struct GroundState;
  class GroundMotion;
}    // namespace EDEM

class FixEDEMExcite : public Fix {
 public:
  FixEDEMExcite(class LAMMPS *, int, char **);
  ~FixEDEMExcite() override;
  int setmask() override;
  void init() override;
  void reset_dt() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void initial_integrate_respa(int, int, int) override;
  void post_force(int) override;
  void post_force_respa(int, int, int) override;
  double compute_vector(int) override;

  void write_restart(FILE *) override;
  void restart(char *) override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int maxsize_restart() override;
  int size_restart(int) override;

 private:
  enum Apply { INERTIAL, BASE };
  Apply apply;
  std::unique_ptr<EDEM::GroundMotion> motion;
  // Time since the excitation started: time_at_step0 + (ntimestep - step0) * dt_since_step0.
  // Counting steps from an integer origin keeps a restarted run bit-identical to an
  // uninterrupted one; the origin moves only when the time step size changes.
  bigint step0;
  double time_at_step0, dt_since_step0;
  int ilevel_respa, nlevels_respa;
  double **xbase;    // BASE: unwrapped position of each atom at zero ground displacement

  void parse_sine(int narg, char **arg);
  void parse_file(int narg, char **arg);
  EDEM::Accelerogram read_record_on_rank0(const std::string &path, EDEM::AccelerogramFormat);
  void check_z_motion_in_2d(bool has_z_motion);
  void require_finite(const EDEM::GroundMotion &ground);
  double elapsed_time() const;
  void rebase_time_origin();
  void store_base_position(int i, const EDEM::GroundState &ground);
};

}    // namespace LAMMPS_NS

#endif
#endif
