/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   EDEM for LAMMPS: the package as a plugin for LAMMPS's PLUGIN package.

     plugin load edemplugin.so

   registers every EDEM style in a LAMMPS that was built without EDEM but with the packages
   EDEM builds on (BPM, GRANULAR, PLUGIN). A plugin holds compiled C++ classes of one LAMMPS
   version and build: it loads only into the LAMMPS version whose headers it was compiled
   against (a different version is refused with an error, as its classes would not match) and
   needs the same integer sizes (-DLAMMPS_SMALLBIG etc.) and the same MPI library.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "bond_edem.h"
#include "compute_edem_springs.h"
#include "compute_edem_stability.h"
#include "create_pore_springs.h"
#include "error.h"
#include "fix_edem_excite.h"
#include "fix_edem_history_sync.h"
#include "fix_edem_neigh_history.h"
#include "fix_edem_update_special_bonds.h"
#include "lammps.h"
#include "pair_edem.h"
#include "version.h"

#include <cstring>

using namespace LAMMPS_NS;

namespace {

// the factories LAMMPS's style maps call: styles made from the LAMMPS instance alone (pair,
// bond, command) and those made from their command's arguments (fix, compute)
template <class Style, class Base> Base *make(LAMMPS *lmp)
{
  return new Style(lmp);
}

template <class Style, class Base> Base *make_with_arguments(LAMMPS *lmp, int narg, char **arg)
{
  return new Style(lmp, narg, arg);
}

struct EDEMStyle {
  const char *kind, *name, *info;
  lammpsplugin_factory1 *make;
  lammpsplugin_factory2 *make_with_arguments;
};

const EDEMStyle STYLES[] = {
    {"bond", "edem", "EDEM pore springs", (lammpsplugin_factory1 *) &make<BondEDEM, Bond>, nullptr},
    {"pair", "edem", "EDEM element springs", (lammpsplugin_factory1 *) &make<PairEDEM, Pair>,
     nullptr},
    {"command", "create_pore_springs", "EDEM pore-spring creation",
     (lammpsplugin_factory1 *) &make<CreatePoreSprings, Command>, nullptr},
    {"fix", "edem/excite", "EDEM base excitation", nullptr,
     (lammpsplugin_factory2 *) &make_with_arguments<FixEDEMExcite, Fix>},
    {"fix", "EDEM_HISTORY_SYNC", "EDEM pore-spring history (internal)", nullptr,
     (lammpsplugin_factory2 *) &make_with_arguments<FixEDEMHistorySync, Fix>},
    {"fix", "EDEM_NEIGH_HISTORY", "EDEM contact history (internal)", nullptr,
     (lammpsplugin_factory2 *) &make_with_arguments<FixEDEMNeighHistory, Fix>},
    {"fix", "EDEM_UPDATE_SPECIAL_BONDS", "EDEM special-bond updates (internal)", nullptr,
     (lammpsplugin_factory2 *) &make_with_arguments<FixEDEMUpdateSpecialBonds, Fix>},
    {"compute", "edem/springs", "EDEM spring counts", nullptr,
     (lammpsplugin_factory2 *) &make_with_arguments<ComputeEDEMSprings, Compute>},
    {"compute", "edem/stability", "EDEM time-step stability limit", nullptr,
     (lammpsplugin_factory2 *) &make_with_arguments<ComputeEDEMStability, Compute>},
};

}    // namespace

extern "C" void lammpsplugin_init(void *ptr, void *handle, void *regfunc)
{
  auto lmp = static_cast<LAMMPS *>(ptr);
  if (strcmp(lmp->version, LAMMPS_VERSION) != 0)
    lmp->error->all(FLERR,
                    "plugin load: the EDEM plugin was built for LAMMPS {}, this LAMMPS is "
                    "{}: build the plugin against this LAMMPS's source tree",
                    LAMMPS_VERSION, lmp->version);
  auto register_style = (lammpsplugin_regfunc) regfunc;
  for (const EDEMStyle &style : STYLES) {
    lammpsplugin_t plugin;
    plugin.version = LAMMPS_VERSION;
    plugin.style = style.kind;
    plugin.name = style.name;
    plugin.info = style.info;
    plugin.author = "EDEM for LAMMPS developers";
    if (style.make)
      plugin.creator.v1 = style.make;
    else
      plugin.creator.v2 = style.make_with_arguments;
    plugin.handle = handle;
    (*register_style)(&plugin, lmp);
  }
}
