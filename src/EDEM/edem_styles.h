/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------
   EDEM for LAMMPS: the EDEM styles a run uses, found under any accelerator suffix.
------------------------------------------------------------------------- */

#ifndef LMP_EDEM_STYLES_H
#define LMP_EDEM_STYLES_H

#include "bond_edem.h"
#include "bond_hybrid.h"
#include "force.h"
#include "pair_edem.h"

namespace LAMMPS_NS {
namespace EDEM {

  // bond_style edem, alone or a sub-style of bond_style hybrid, as given or in an accelerated
  // variant (edem/omp, named so or by -sf omp); null if the run has none
  inline BondEDEM *bond_edem(Force *force)
  {
    if (auto *alone = dynamic_cast<BondEDEM *>(force->bond)) return alone;
    if (auto *hybrid = dynamic_cast<BondHybrid *>(force->bond))
      for (int k = 0; k < hybrid->nstyles; k++)
        if (auto *sub = dynamic_cast<BondEDEM *>(hybrid->styles[k])) return sub;
    return nullptr;
  }

  // pair_style edem (or edem/omp), alone or in pair_style hybrid: the instance nsub of it as
  // Force::pair_match counts them (0: the only one); null if there is none or, for 0, several
  inline PairEDEM *pair_edem(Force *force, int nsub = 0)
  {
    return dynamic_cast<PairEDEM *>(force->pair_match("^edem", 0, nsub));
  }

}    // namespace EDEM
}    // namespace LAMMPS_NS

#endif
