/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   EDEM for LAMMPS: pair_style edem/omp, pair_style edem with its contacts computed in OpenMP
   threads (LAMMPS's OPENMP package: package omp, -sf omp).
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(edem/omp,PairEDEMOMP);
// clang-format on
#else

#ifndef LMP_PAIR_EDEM_OMP_H
#define LMP_PAIR_EDEM_OMP_H

#include "edem_threads.h"
#include "pair_edem.h"

namespace LAMMPS_NS {

class PairEDEMOMP : public PairEDEM, public EDEMThreads {
 public:
  PairEDEMOMP(class LAMMPS *);
  void compute(int, int) override;

 protected:
  void tally_contact(int i, int j, double energy, const double *f_i, const double *del) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
