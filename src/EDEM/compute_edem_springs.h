/* -*- c++ -*- ------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------
   EDEM for LAMMPS: counts of intact, cracked and failed pore springs.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(edem/springs,ComputeEDEMSprings);
// clang-format on
#else

#ifndef LMP_COMPUTE_EDEM_SPRINGS_H
#define LMP_COMPUTE_EDEM_SPRINGS_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeEDEMSprings : public Compute {
 public:
  ComputeEDEMSprings(class LAMMPS *, int, char **);
  ~ComputeEDEMSprings() override;
  void init() override;
  void compute_vector() override;
  void compute_peratom() override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 private:
  class BondEDEM *bond;
  int nmax;
  double **springs;    // per atom: intact, cracked
};

}    // namespace LAMMPS_NS

#endif
#endif
