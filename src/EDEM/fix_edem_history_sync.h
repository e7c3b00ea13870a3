/* -*- c++ -*- ------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------
   EDEM for LAMMPS: internal fix of bond_style edem that copies the pore springs' history
   (natural length, tangential displacement, state) from FixBondHistory's per-bond array to
   the atoms whenever the atoms' copy is about to be needed: before atoms migrate (reneighbor
   steps), before a restart file is written during a run, and at the end of every run.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(EDEM_HISTORY_SYNC,FixEDEMHistorySync);
// clang-format on
#else

#ifndef LMP_FIX_EDEM_HISTORY_SYNC_H
#define LMP_FIX_EDEM_HISTORY_SYNC_H

#include "fix.h"

namespace LAMMPS_NS {

class FixEDEMHistorySync : public Fix {
 public:
  FixEDEMHistorySync(class LAMMPS *, int, char **);
  void init() override;
  int setmask() override;
  void pre_exchange() override;
  void end_of_step() override;
  void post_run() override;
  void setup_post_neighbor() override;
  void min_pre_exchange() override;
  void min_post_neighbor() override;

 private:
  void sync();
};

}    // namespace LAMMPS_NS

#endif
#endif
