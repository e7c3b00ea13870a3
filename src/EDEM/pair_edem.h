/* -*- c++ -*- ------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------
   EDEM for LAMMPS: element springs (contacts, Cundall 1971; Fig. 5 of "Three dimensional
   extended distinct element method applied to bridge collapse analysis").
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(edem,PairEDEM);
// clang-format on
#else

#ifndef LMP_PAIR_EDEM_H
#define LMP_PAIR_EDEM_H

#include "edem_kinematics.h"
#include "edem_stiffness.h"
#include "pair.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairEDEM : public Pair {
 public:
  PairEDEM(class LAMMPS *);
  ~PairEDEM() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;
  double atom2cut(int) override;
  void transfer_history(double *, double *, int, int) override;
  double radii2cut(double, double) override;

  // the element spring's coefficients of a pair of atom types (after init)
  const EDEM::ContactCoefficients &coefficients(int itype, int jtype) const
  {
    return packed[itype * packed_stride + jtype];
  }
  // for bond_style edem, which computes the element springs of bonded elements itself
  void contact_history(int i, int j, double h[3]);
  void adopt_contact(int i, int j, const double h[3], bool touching);
  // for compute edem/stability: the touching pairs of the neighbor list, linearised
  void add_stiffness_links(std::vector<EDEM::StiffnessLink> &links);

 protected:
  double **kn, **ks, **mu, **gamma_n, **gamma_s;
  double **k_roll, **gamma_roll, **mu_roll;         // rolling resistance (0: none)
  double *maxrad;                                   // largest radius of each atom type
  std::vector<EDEM::ContactCoefficients> packed;    // the coefficients by type pair, in one place
  int packed_stride;                                // ntypes + 1
  int nhistory;    // values per contact: the tangential displacement, and the rolling one if any
  int restart_nhistory;    // values per contact in the restart file read (0: none read)
  class FixNeighHistory *fix_history;
  char *id_fix_history;

  void allocate();
  void find_largest_radii();
  int history_size() const;
  std::string coefficient_text(int i, int j) const;
  double contact_energy(double overlap, const double *h, const EDEM::ContactCoefficients &c) const;
  bool find_contact(int i, int j, double *&history, int *&touch, double &sign);
  void compute_contacts(int eflag, int first, int last, double **f, double **torque);
  virtual void tally_contact(int i, int j, double energy, const double *f_i, const double *del);
  template <bool ROLLING>
  void dispatch_contacts(int eflag, int first, int last, double **f, double **torque);
  template <bool EVOLVING, bool EVFLAG, bool ROLLING>
  void contacts_of(int eflag, int first, int last, double **f, double **torque);
};

}    // namespace LAMMPS_NS

#endif
#endif
