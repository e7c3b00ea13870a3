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
   when a restart file is written (write_restart). The write_restart command first moves atoms
   to their new ranks and only then lets the fixes write: the copy from the neighbor list then
   puts the history of one atom's contacts on another (LAMMPS 4 Feb 2025; pair granular is
   affected the same way). This fix copies at write_restart only while the list is the current
   history: from a neighbor list build or a run's setup to the end of the run (restart files
   written during a run). From the end of a run (also for the commands of run every) or a
   restart file read, until the next build, the atoms' copy is the current one, and the atoms
   carried it when they moved: it is written as it is.
------------------------------------------------------------------------- */

#include "fix_edem_neigh_history.h"

#include "comm.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

FixEDEMNeighHistory::FixEDEMNeighHistory(LAMMPS *lmp, int narg, char **arg) :
    FixNeighHistory(lmp, narg, arg), atoms_hold_history(true)
{
}

/* ---------------------------------------------------------------------- */

// a run's setup: the list is current (a run with pre no keeps the previous run's list, with its
// history, and moves no atoms)
void FixEDEMNeighHistory::setup(int)
{
  atoms_hold_history = false;
}

void FixEDEMNeighHistory::post_neighbor()
{
  FixNeighHistory::post_neighbor();
  atoms_hold_history = false;
}

void FixEDEMNeighHistory::post_run()
{
  FixNeighHistory::post_run();
  atoms_hold_history = true;
}

/* ---------------------------------------------------------------------- */

void FixEDEMNeighHistory::write_restart(FILE *fp)
{
  if (!atoms_hold_history) {
    FixNeighHistory::write_restart(fp);
    return;
  }
  // the global part FixNeighHistory writes: no values
  if (comm->me == 0) {
    const int size = 0;
    fwrite(&size, sizeof(int), 1, fp);
  }
}
