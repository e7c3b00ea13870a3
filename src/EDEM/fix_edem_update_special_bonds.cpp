/* ----------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

#include "fix_edem_update_special_bonds.h"

#include "neigh_list.h"
#include "neighbor.h"

#include <vector>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   The base class updates every neighbour list that is not a copy of another: the occasional
   ones are marked as copies while it runs (see the header), and unmarked after.
------------------------------------------------------------------------- */

void FixEDEMUpdateSpecialBonds::pre_force(int vflag)
{
  std::vector<NeighList *> occasional;
  for (int n = 0; n < neighbor->nlist; n++) {
    NeighList *list = neighbor->lists[n];
    if (list->occasional && !list->copy) occasional.push_back(list);
  }
  for (NeighList *list : occasional) list->copy = 1;
  FixUpdateSpecialBonds::pre_force(vflag);
  for (NeighList *list : occasional) list->copy = 0;
}
