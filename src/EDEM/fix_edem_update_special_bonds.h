/* -*- c++ -*- ------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------
   EDEM for LAMMPS: internal fix of bond_style edem, BPM's fix UPDATE_SPECIAL_BONDS (which
   takes the springs that broke out of the special bonds and the neighbour lists) without its
   update of occasional neighbour lists. Those (compute group/group's, built each time the
   compute runs) keep the atom indices and the size of their last build; after atoms have moved
   between processors a processor can own more atoms than such a list holds, and the update read
   past its end (a crash of the bridge at r = 0.25 m). They need no update: each is built
   again before it is used, from the special bonds, as any list built after a spring broke is
   (these drop the spring at the next reneighboring, the base class's pre_exchange).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(EDEM_UPDATE_SPECIAL_BONDS,FixEDEMUpdateSpecialBonds);
// clang-format on
#else

#ifndef LMP_FIX_EDEM_UPDATE_SPECIAL_BONDS_H
#define LMP_FIX_EDEM_UPDATE_SPECIAL_BONDS_H

#include "fix_update_special_bonds.h"

namespace LAMMPS_NS {

class FixEDEMUpdateSpecialBonds : public FixUpdateSpecialBonds {
 public:
  using FixUpdateSpecialBonds::FixUpdateSpecialBonds;
  void pre_force(int) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
