/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   EDEM for LAMMPS: fix EDEM_NEIGH_HISTORY (internal, created by pair_style edem).

   FixNeighHistory keeps the contacts' history in pages indexed by the neighbor list and copies
   it to the atoms (pre_exchange) before they migrate, at the end of every run (post_run) and
   when a restart file is written (write_restart). The write_restart command, between runs,
   first moves atoms to their new ranks and only then lets the fixes write: the copy from the
   neighbor list then puts the history of one atom's contacts on another (LAMMPS 4 Feb 2025;
   pair granular is affected the same way). Between runs this fix writes the atoms' copy as
   it is: post_run made it from the list, and the atoms carried it when they moved. During a
   run (the restart command) the list is current and the copy is made as FixNeighHistory
   makes it.
------------------------------------------------------------------------- */

#include "fix_edem_neigh_history.h"

#include "comm.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

FixEDEMNeighHistory::FixEDEMNeighHistory(LAMMPS *lmp, int narg, char **arg) :
    FixNeighHistory(lmp, narg, arg)
{
}

/* ---------------------------------------------------------------------- */

void FixEDEMNeighHistory::write_restart(FILE *fp)
{
  const bool during_a_run = update->whichflag != 0;
  if (during_a_run) {
    FixNeighHistory::write_restart(fp);
    return;
  }
  // the global part FixNeighHistory writes: no values
  if (comm->me == 0) {
    const int size = 0;
    fwrite(&size, sizeof(int), 1, fp);
  }
}
