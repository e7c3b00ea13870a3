/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   EDEM for LAMMPS: bond_style edem/omp, bond_style edem with its springs computed in OpenMP
   threads (LAMMPS's OPENMP package: package omp, -sf omp).
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(edem/omp,BondEDEMOMP);
// clang-format on
#else

#ifndef LMP_BOND_EDEM_OMP_H
#define LMP_BOND_EDEM_OMP_H

#include "bond_edem.h"
#include "edem_threads.h"

namespace LAMMPS_NS {

class BondEDEMOMP : public BondEDEM, public EDEMThreads {
 public:
  BondEDEMOMP(class LAMMPS *);
  void compute(int, int) override;

 protected:
  void tally_spring(int i, int j, double energy, const double *f_i, const double *del) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
