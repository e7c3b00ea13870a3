/* -*- c++ -*- ------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------
   EDEM for LAMMPS: the papers the package's styles implement, for LAMMPS's log.cite.
------------------------------------------------------------------------- */

#ifndef LMP_EDEM_CITATION_H
#define LMP_EDEM_CITATION_H

#include "citeme.h"
#include "lammps.h"

namespace LAMMPS_NS {
namespace EDEM {

  // The Extended (Modified) Distinct Element Method: the pore springs between circular or
  // spherical elements, their failure criteria and parameter estimation.
  inline void cite_method(LAMMPS *lmp)
  {
    static const char citation[] =
        "EDEM package (Extended Distinct Element Method): Meguro and Hakuno (1989), "
        "Iwashita and Hakuno (1990)\n\n"
        "@Article{Meguro1989,\n"
        " author = {K. Meguro and M. Hakuno},\n"
        " title = {Fracture Analyses of Concrete Structures by the Modified Distinct Element "
        "Method},\n"
        " journal = {Structural Engineering/Earthquake Engineering, JSCE},\n"
        " year = 1989,\n"
        " volume = 6,\n"
        " number = 2,\n"
        " pages = {283--294}\n"
        "}\n\n"
        "@Article{Iwashita1990,\n"
        " author = {K. Iwashita and M. Hakuno},\n"
        " title = {Modified Distinct Element Method Simulation of Dynamic Cliff Collapse},\n"
        " journal = {Structural Engineering/Earthquake Engineering, JSCE},\n"
        " year = 1990,\n"
        " volume = 7,\n"
        " number = 1,\n"
        " pages = {133--142}\n"
        "}\n\n";
    if (lmp->citeme) lmp->citeme->add(citation);
  }

}    // namespace EDEM
}    // namespace LAMMPS_NS

#endif
