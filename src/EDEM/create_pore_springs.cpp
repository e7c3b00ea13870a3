/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   EDEM for LAMMPS: create_pore_springs group1 group2 btype alpha

   A bond of type btype between every pair of atoms, one in each group, whose centre
   distance R0 satisfies R0 < alpha (r_i + r_j) (eq. 3-4 of "Three dimensional extended
   distinct element method applied to bridge collapse analysis"). Pairs already bonded
   (1-2 special neighbors) are skipped.
------------------------------------------------------------------------- */

#include "create_pore_springs.h"

#include "atom.h"
#include "bond_edem.h"
#include "comm.h"
#include "domain.h"
#include "edem_styles.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "special.h"

using namespace LAMMPS_NS;

namespace {
const char *const STYLE = "create_pore_springs";
// centre distances below this fraction of r_i + r_j are taken as coincident elements
constexpr double COINCIDENT = 1.0e-6;
}    // namespace

CreatePoreSprings::CreatePoreSprings(LAMMPS *lmp) :
    Command(lmp), group1bit(0), group2bit(0), btype(0), alpha(0.0), longest_added(0.0)
{
}

/* ---------------------------------------------------------------------- */

void CreatePoreSprings::command(int narg, char **arg)
{
  if (narg != 4)
    error->all(FLERR, "{}: expected group1 group2 btype alpha, found {} values", STYLE, narg);
  if (domain->box_exist == 0) error->all(FLERR, "{} before simulation box is defined", STYLE);
  if (!atom->molecular) error->all(FLERR, "{} requires an atom style with bonds", STYLE);
  if (!atom->radius_flag) error->all(FLERR, "{} requires atoms with a radius", STYLE);

  const int igroup1 = group->find(arg[0]), igroup2 = group->find(arg[1]);
  if (igroup1 < 0) error->all(FLERR, "{}: group {} does not exist", STYLE, arg[0]);
  if (igroup2 < 0) error->all(FLERR, "{}: group {} does not exist", STYLE, arg[1]);
  group1bit = group->bitmask[igroup1];
  group2bit = group->bitmask[igroup2];
  btype = utils::inumeric(FLERR, arg[2], false, lmp);
  if (btype <= 0 || btype > atom->nbondtypes)
    error->all(FLERR, "{}: bond type {} is out of range 1-{}", STYLE, btype, atom->nbondtypes);
  alpha = utils::numeric(FLERR, arg[3], false, lmp);
  if (alpha <= 0.0) error->all(FLERR, "{}: alpha {} must be > 0", STYLE, arg[3]);
  if (!force->pair) error->all(FLERR, "{} requires a pair style (for its neighbor list)", STYLE);

  const bigint before = atom->nbonds;
  neighbor->add_request(this, STYLE, NeighConst::REQ_FULL);
  lmp->init();
  check_cutoff();

  // ghosts and neighbor lists as at the start of a run
  domain->pbc();
  domain->reset_box();
  comm->setup();
  if (neighbor->style) neighbor->setup_bins();
  comm->exchange();
  comm->borders();
  neighbor->build(1);
  neighbor->build_one(neighbor->find_list(this));

  const bigint local_bonds = add_springs();
  MPI_Allreduce(&local_bonds, &atom->nbonds, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (!force->newton_bond) atom->nbonds /= 2;
  extend_bond_length_estimate();
  neighbor->init();

  Special special(lmp);
  special.build();

  if (comm->me == 0)
    utils::logmesg(lmp, "{}: added {} pore springs of type {}, new total = {}\n", STYLE,
                   atom->nbonds - before, btype, atom->nbonds);
}

/* ----------------------------------------------------------------------
   the largest bonding distance alpha (2 r_max) must be inside the neighbor cutoff
------------------------------------------------------------------------- */

void CreatePoreSprings::check_cutoff()
{
  double rmax_local = 0.0, rmax = 0.0;
  for (int i = 0; i < atom->nlocal; i++) rmax_local = MAX(rmax_local, atom->radius[i]);
  MPI_Allreduce(&rmax_local, &rmax, 1, MPI_DOUBLE, MPI_MAX, world);
  const double reach = 2.0 * alpha * rmax;
  if (reach > neighbor->cutneighmax)
    error->all(FLERR,
               "{}: alpha (2 r_max) = {} exceeds the neighbor cutoff {}: raise the "
               "neighbor skin to at least {}",
               STYLE, reach, neighbor->cutneighmax, neighbor->skin + reach - neighbor->cutneighmax);
  if ((domain->xperiodic && reach > 0.5 * domain->xprd) ||
      (domain->yperiodic && reach > 0.5 * domain->yprd) ||
      (domain->dimension == 3 && domain->zperiodic && reach > 0.5 * domain->zprd))
    error->all(FLERR, "{}: bonding distance {} exceeds half the periodic box", STYLE, reach);
}

/* ----------------------------------------------------------------------
   whether atom i already has a bond to the atom with ID jtag: its 1-2 special neighbors hold
   every bond partner, whichever atom stores the bond
------------------------------------------------------------------------- */

bool CreatePoreSprings::bonded_already(int i, tagint jtag) const
{
  const tagint *partners = atom->special[i];
  for (int k = 0; k < atom->nspecial[i][0]; k++)
    if (partners[k] == jtag) return true;
  return false;
}

/* ----------------------------------------------------------------------
   add a bond for every qualifying pair of the full neighbor list; with newton bond off
   both atoms store it, with newton bond on the one with the lower ID. Returns the number
   of bonds stored on this rank.
------------------------------------------------------------------------- */

bigint CreatePoreSprings::add_springs()
{
  NeighList *list = neighbor->find_list(this);
  double **x = atom->x;
  const double *radius = atom->radius;
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  const int newton_bond = force->newton_bond;

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      if (tag[i] == tag[j] || bonded_already(i, tag[j])) continue;
      const bool in_groups = ((mask[i] & group1bit) && (mask[j] & group2bit)) ||
          ((mask[i] & group2bit) && (mask[j] & group1bit));
      if (!in_groups) continue;
      // the same arithmetic from both ends, so that both ranks agree on borderline pairs
      const int lo = (tag[i] < tag[j]) ? i : j, hi = (lo == i) ? j : i;
      const double dx = x[lo][0] - x[hi][0], dy = x[lo][1] - x[hi][1], dz = x[lo][2] - x[hi][2];
      const double reach = alpha * (radius[lo] + radius[hi]);
      const double rsq = dx * dx + dy * dy + dz * dz;
      if (rsq >= reach * reach) continue;
      // a spring needs a direction: elements at (nearly) the same place have none
      const double touching = radius[lo] + radius[hi];
      if (rsq <= COINCIDENT * COINCIDENT * touching * touching)
        error->one(FLERR,
                   "{}: atoms {} and {} coincide (distance {}): a pore spring needs two "
                   "elements apart",
                   STYLE, tag[lo], tag[hi], sqrt(rsq));
      if (newton_bond && tag[i] > tag[j]) continue;
      if (atom->num_bond[i] == atom->bond_per_atom)
        error->one(FLERR, "{}: atom {} would exceed {} bonds per atom (raise extra/bond/per/atom)",
                   STYLE, tag[i], atom->bond_per_atom);
      longest_added = MAX(longest_added, sqrt(rsq));
      atom->bond_type[i][atom->num_bond[i]] = btype;
      atom->bond_atom[i][atom->num_bond[i]] = tag[j];
      atom->num_bond[i]++;
    }
  }

  bigint nbonds = 0;
  for (int i = 0; i < atom->nlocal; i++) nbonds += atom->num_bond[i];
  return nbonds;
}

/* ----------------------------------------------------------------------
   LAMMPS checks the ghost cutoff against the bonds' reach (Comm::get_comm_cutoff warns where
   it is shorter), and BondBPM estimates the longest bond for it once, from the bonds of the
   first run: bond_style edem (or its hybrid sub-style) is told of the longest spring added
   here, so that the check of the next run covers it
------------------------------------------------------------------------- */

void CreatePoreSprings::extend_bond_length_estimate()
{
  double longest = 0.0;
  MPI_Allreduce(&longest_added, &longest, 1, MPI_DOUBLE, MPI_MAX, world);
  auto *springs = EDEM::bond_edem(force);
  if (springs) springs->springs_added(longest);
}
