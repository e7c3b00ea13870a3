/* -*- c++ -*- ------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------
   EDEM for LAMMPS: create the pore springs of eq. 3 of "Three dimensional extended distinct
   element method applied to bridge collapse analysis".
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(create_pore_springs,CreatePoreSprings);
// clang-format on
#else

#ifndef LMP_CREATE_PORE_SPRINGS_H
#define LMP_CREATE_PORE_SPRINGS_H

#include "command.h"

namespace LAMMPS_NS {

class CreatePoreSprings : public Command {
 public:
  CreatePoreSprings(class LAMMPS *);
  void command(int, char **) override;

 private:
  int group1bit, group2bit, btype;
  double alpha;
  double longest_added;    // the longest spring this rank added

  void check_cutoff();
  bool bonded_already(int i, tagint jtag) const;
  bigint add_springs();
  void extend_bond_length_estimate();
};

}    // namespace LAMMPS_NS

#endif
#endif
