/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   EDEM for LAMMPS: compute edem/springs.

   Per atom: the number of intact and of cracked pore springs it holds. Global: intact,
   cracked, then the springs failed by each criterion of EDEM::FAILURE_CRITERIA in its order
   (tension, shear, crushing), over the springs of the group (a spring with one end in the
   group counts half).
------------------------------------------------------------------------- */

#include "compute_edem_springs.h"

#include "atom.h"
#include "bond_edem.h"
#include "comm.h"
#include "edem_styles.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

#include <vector>

using namespace LAMMPS_NS;

namespace {
enum Column { INTACT_COLUMN, CRACKED_COLUMN, NCOLUMNS };
}

/* ---------------------------------------------------------------------- */

ComputeEDEMSprings::ComputeEDEMSprings(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), bond(nullptr), nmax(0), springs(nullptr)
{
  if (narg != 3) error->all(FLERR, "compute edem/springs takes no arguments, found {}", narg - 3);
  peratom_flag = 1;
  size_peratom_cols = 2;
  vector_flag = 1;
  size_vector = NCOLUMNS + EDEM::NCRITERIA;
  extvector = 1;
  comm_reverse = 2;
  vector = new double[size_vector];
}

ComputeEDEMSprings::~ComputeEDEMSprings()
{
  delete[] vector;
  memory->destroy(springs);
}

/* ---------------------------------------------------------------------- */

void ComputeEDEMSprings::init()
{
  bond = EDEM::bond_edem(force);
  if (!bond) error->all(FLERR, "compute edem/springs requires bond style edem");
}

/* ---------------------------------------------------------------------- */

void ComputeEDEMSprings::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(springs);
    memory->create(springs, nmax, 2, "edem/springs:springs");
    array_atom = springs;
  }
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) springs[i][INTACT_COLUMN] = springs[i][CRACKED_COLUMN] = 0.0;

  // with newton bond off every owned end of a spring is in this rank's bond list
  const int newton_bond = force->newton_bond;
  int **bondlist = neighbor->bondlist;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    if (bondlist[n][2] <= 0) continue;
    const int column = (bond->bond_state(n) == EDEM::INTACT) ? INTACT_COLUMN : CRACKED_COLUMN;
    for (int end = 0; end < 2; end++) {
      const int i = bondlist[n][end];
      if (newton_bond || i < nlocal) springs[i][column] += 1.0;
    }
  }
  if (newton_bond) comm->reverse_comm(this);

  const int *mask = atom->mask;
  for (int i = 0; i < nlocal; i++)
    if (!(mask[i] & groupbit)) springs[i][INTACT_COLUMN] = springs[i][CRACKED_COLUMN] = 0.0;
}

/* ---------------------------------------------------------------------- */

void ComputeEDEMSprings::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (invoked_peratom != update->ntimestep) compute_peratom();

  const int *mask = atom->mask;
  std::vector<double> ends(size_vector, 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    ends[INTACT_COLUMN] += springs[i][INTACT_COLUMN];
    ends[CRACKED_COLUMN] += springs[i][CRACKED_COLUMN];
  }
  for (int k = 0; k < EDEM::NCRITERIA; k++) {
    const int *failed = bond->failures_by(k);
    if (!failed) continue;
    for (int i = 0; i < atom->nlocal; i++)
      if (mask[i] & groupbit) ends[NCOLUMNS + k] += failed[i];
  }
  // each spring has two ends
  MPI_Allreduce(ends.data(), vector, size_vector, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < size_vector; k++) vector[k] *= 0.5;
}

/* ---------------------------------------------------------------------- */

int ComputeEDEMSprings::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    buf[m++] = springs[i][INTACT_COLUMN];
    buf[m++] = springs[i][CRACKED_COLUMN];
  }
  return m;
}

void ComputeEDEMSprings::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    springs[list[k]][INTACT_COLUMN] += buf[m++];
    springs[list[k]][CRACKED_COLUMN] += buf[m++];
  }
}

double ComputeEDEMSprings::memory_usage()
{
  return 2.0 * nmax * sizeof(double);
}
