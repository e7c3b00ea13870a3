/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   EDEM for LAMMPS: pair_style edem/omp. Each thread computes the contacts of a contiguous part
   of the neighbor list's atoms into its own force and torque arrays (FixOMP's, summed after the
   step's last threaded style); a contact's history belongs to the atom whose list holds it, so
   no two threads write the same one. The arithmetic is pair_style edem's: the results differ
   from it by the order in which the forces on an element are summed.
------------------------------------------------------------------------- */

#include "pair_edem_omp.h"

#include "atom.h"
#include "force.h"
#include "neigh_list.h"
#include "suffix.h"

using namespace LAMMPS_NS;

PairEDEMOMP::PairEDEMOMP(LAMMPS *lmp) : PairEDEM(lmp), EDEMThreads(lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
}

/* ---------------------------------------------------------------------- */

void PairEDEMOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  in_threads(this, eflag, vflag, eatom, vatom, list->inum, Timer::PAIR,
             [&](int first, int last, ThrData *thr) {
               compute_contacts(eflag, first, last, thr->get_f(), thr->get_torque());
             });
}

/* ---------------------------------------------------------------------- */

void PairEDEMOMP::tally_contact(int i, int j, double energy, const double *f_i, const double *del)
{
  ev_tally_xyz_thr(this, i, j, atom->nlocal, force->newton_pair, energy, 0.0, f_i[0], f_i[1],
                   f_i[2], del[0], del[1], del[2], fix->get_thr(thread_number()));
}
