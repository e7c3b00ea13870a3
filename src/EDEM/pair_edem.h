/* -*- c++ -*- ----------------------------------------------------------
   EDEM for LAMMPS: element springs (contacts, Cundall 1971; seed 000 Fig. 5).
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(edem,PairEDEM);
// clang-format on
#else

#ifndef LMP_PAIR_EDEM_H
#define LMP_PAIR_EDEM_H

#include "pair.h"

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
  void write_restart_settings(FILE *) override {}
  void read_restart_settings(FILE *) override {}
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;
  double atom2cut(int) override;
  double radii2cut(double, double) override;

 protected:
  double **kn, **ks, **mu, **gamma_n, **gamma_s;
  double *maxrad;    // largest radius of each atom type
  class FixNeighHistory *fix_history;
  char *id_fix_history;

  void allocate();
  void find_largest_radii();
  const double *history_of(int i, int j);
};

}    // namespace LAMMPS_NS

#endif
#endif
