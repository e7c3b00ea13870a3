/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   EDEM for LAMMPS: bond_style edem/omp. Each thread computes a contiguous part of the bond list
   into its own force and torque arrays (FixOMP's, summed after the step's last threaded style);
   what a failing spring changes in shared state bond_style edem does one thread at a time.
   The springs' arithmetic is bond_style edem's: the results differ from it by the order in
   which the forces on an element are summed.
------------------------------------------------------------------------- */

#include "bond_edem_omp.h"

#include "atom.h"
#include "force.h"
#include "neighbor.h"
#include "suffix.h"

using namespace LAMMPS_NS;

BondEDEMOMP::BondEDEMOMP(LAMMPS *lmp) : BondEDEM(lmp), EDEMThreads(lmp, THR_BOND)
{
  suffix_flag |= Suffix::OMP;
}

/* ---------------------------------------------------------------------- */

void BondEDEMOMP::compute(int eflag, int vflag)
{
  begin_springs(eflag, vflag);
  in_threads(this, eflag, vflag, eatom, vatom, neighbor->nbondlist, Timer::BOND,
             [&](int first, int last, ThrData *thr) {
               compute_springs(eflag, first, last, thr->get_f(), thr->get_torque());
             });
  end_springs();
}

/* ----------------------------------------------------------------------
   Bond::ev_tally_xyz's tallies from a thread: each end the rank computes the spring for (both
   with newton bond on, the owned ones otherwise) gets half. The global sums are added
   atomically (only on the steps that tally); the per-atom ones go to the calling thread's part
   of eatom and vatom (ThrOMP::ev_setup_thr gives thread t the rows from t nall on), which
   ThrOMP::reduce_thr sums.
------------------------------------------------------------------------- */

namespace {
inline void add_atomically(double &sum, double value)
{
#if defined(_OPENMP)
#pragma omp atomic
#endif
  sum += value;
}
}    // namespace

void BondEDEMOMP::tally_spring(int i, int j, double e_spring, const double *f_i, const double *del)
{
  const int nlocal = atom->nlocal, newton_bond = force->newton_bond;
  const double half_i = (newton_bond || i < nlocal) ? 0.5 : 0.0;
  const double half_j = (newton_bond || j < nlocal) ? 0.5 : 0.0;
  const int rows = thread_number() * (nlocal + atom->nghost);
  if (eflag_global) add_atomically(energy, (half_i + half_j) * e_spring);
  if (eflag_atom) {
    eatom[rows + i] += half_i * e_spring;
    eatom[rows + j] += half_j * e_spring;
  }
  if (!vflag_either) return;
  const double v[6] = {del[0] * f_i[0], del[1] * f_i[1], del[2] * f_i[2],
                       del[0] * f_i[1], del[0] * f_i[2], del[1] * f_i[2]};
  for (int k = 0; k < 6; k++) {
    if (vflag_global) add_atomically(virial[k], (half_i + half_j) * v[k]);
    if (vflag_atom) {
      vatom[rows + i][k] += half_i * v[k];
      vatom[rows + j][k] += half_j * v[k];
    }
  }
}
