/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   EDEM for LAMMPS: fix EDEM_HISTORY_SYNC (internal, created by bond_style edem).

   The pore springs' history evolves every step in FixBondHistory's per-bond array, which is
   rebuilt from the atoms' copy after every neighbor list build. FixBondHistory's own
   copy-back (its update flag) runs at pre_exchange, including the one of a run's setup, where
   the bond list may be stale (write_restart between runs migrates atoms): bond_style edem
   keeps it off and this fix copies instead, on the steps whose atoms' copy will be read:
     pre_exchange   a reneighbor step: atoms are about to migrate, the list is current
     end_of_step    a step at whose end a restart file is written
     post_run       the end of a run (write_restart, write_data, the next run's setup)
   FixBondHistory follows the neighbor list builds of runs only (it has no MIN_ masks): during
   a minimization this fix does its part as well, reading the atoms' copy into the per-bond
   array after each build (the first time it allocates it) and copying back before atoms
   migrate.
------------------------------------------------------------------------- */

#include "fix_edem_history_sync.h"

#include "bond_edem.h"
#include "edem_styles.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "output.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixEDEMHistorySync::FixEDEMHistorySync(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  if (narg != 3)
    error->all(FLERR, "Illegal fix EDEM_HISTORY_SYNC command: internal fix of bond_style edem");
  nevery = 1;
}

// the copy must reach the atoms before any fix migrates them in its pre_exchange
void FixEDEMHistorySync::init()
{
  for (const auto &ifix : modify->get_fix_list()) {
    if (ifix == this) break;
    if (ifix->pre_exchange_migrate)
      error->all(FLERR,
                 "bond_style edem must be defined before fix {} {}, which migrates atoms "
                 "before the springs' history reaches them",
                 ifix->id, ifix->style);
  }
}

int FixEDEMHistorySync::setmask()
{
  return PRE_EXCHANGE | END_OF_STEP | POST_RUN | MIN_PRE_EXCHANGE | MIN_POST_NEIGHBOR;
}

// a minimization's setup (this fix has MIN_POST_NEIGHBOR, not POST_NEIGHBOR: runs do not call it)
void FixEDEMHistorySync::setup_post_neighbor()
{
  min_post_neighbor();
}

void FixEDEMHistorySync::min_pre_exchange()
{
  sync();
}

void FixEDEMHistorySync::min_post_neighbor()
{
  auto bond = EDEM::bond_edem(force);
  if (bond) bond->read_history_from_atoms();
}

void FixEDEMHistorySync::pre_exchange()
{
  sync();
}

void FixEDEMHistorySync::end_of_step()
{
  if (output->restart_flag && update->ntimestep == output->next_restart) sync();
}

void FixEDEMHistorySync::post_run()
{
  sync();
}

void FixEDEMHistorySync::sync()
{
  auto bond = EDEM::bond_edem(force);
  if (bond) bond->write_history_to_atoms();
}
