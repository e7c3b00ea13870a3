/* -*- c++ -*- ------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------
   EDEM for LAMMPS: internal fix of pair_style edem that keeps the contacts' history: LAMMPS's
   fix NEIGH_HISTORY, except that write_restart between runs writes the history the atoms
   carry instead of copying it again from a neighbor list that no longer matches them.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(EDEM_NEIGH_HISTORY,FixEDEMNeighHistory);
// clang-format on
#else

#ifndef LMP_FIX_EDEM_NEIGH_HISTORY_H
#define LMP_FIX_EDEM_NEIGH_HISTORY_H

#include "fix_neigh_history.h"

namespace LAMMPS_NS {

class FixEDEMNeighHistory : public FixNeighHistory {
 public:
  FixEDEMNeighHistory(class LAMMPS *, int, char **);
  void setup(int) override;
  void post_neighbor() override;
  void post_run() override;
  void write_restart(FILE *) override;

 private:
  // the atoms' copy of the history is the current one (post_run made it, or a restart file
  // gave it) and the neighbor list's may no longer match the atoms
  bool atoms_hold_history;
};

}    // namespace LAMMPS_NS

#endif
#endif
