/* -*- c++ -*- ------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------
   EDEM for LAMMPS: reading the numeric coefficients of bond_coeff and pair_coeff.
------------------------------------------------------------------------- */

#ifndef LMP_EDEM_COEFFICIENTS_H
#define LMP_EDEM_COEFFICIENTS_H

#include "error.h"
#include "lammps.h"
#include "utils.h"

#include <string>

namespace LAMMPS_NS {
namespace EDEM {

  // Reads n coefficients from arg, each a number >= 0; an error names the command (e.g.
  // "bond_coeff 1 for bond style edem"), the coefficient and the value given.
  inline void read_nonnegative(LAMMPS *lmp, const std::string &command, int n, char **arg,
                               const char *const names[], double values[])
  {
    for (int k = 0; k < n; ++k) {
      values[k] = utils::numeric(FLERR, arg[k], false, lmp);
      if (values[k] < 0.0)
        lmp->error->all(FLERR, "{}: {} = {} must be >= 0", command, names[k], arg[k]);
    }
  }

}    // namespace EDEM
}    // namespace LAMMPS_NS

#endif
