/* -*- c++ -*- ------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------
   EDEM for LAMMPS: pore springs ("Three dimensional extended distinct element method applied
   to bridge collapse analysis", eq. 2-6; the two-stage spring of "Simulation of concrete frame
   collapse due to dynamic loading").
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(edem,BondEDEM);
// clang-format on
#else

#ifndef LMP_BOND_EDEM_H
#define LMP_BOND_EDEM_H

#include "bond_bpm.h"
#include "edem_pore_spring.h"
#include "edem_stiffness.h"

#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class BondEDEM : public BondBPM {
 public:
  // per-bond history layout (FixBondHistory): natural length, tangential displacement, state,
  // the tangential displacement of the element spring between the two elements (used when
  // this style computes it, overlay/pair no), the plastic elongation of a cracked spring's
  // reinforcement, and the slip of an intact spring with slip weakening
  // STATE: EDEM::INTACT or the cause of the spring's crack (edem_pore_spring.h)
  enum History { R0, HX, HY, HZ, STATE, EX, EY, EZ, PLASTIC, SLIP, NHISTORY };

  BondEDEM(class LAMMPS *);
  ~BondEDEM() override;
  void compute(int, int) override;
  void coeff(int, char **) override;
  void init_style() override;
  void settings(int, char **) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  double single(int, double, int, int, double &) override;
  void *extract(const char *, int &) override;

  // for compute edem/springs: state of bond-list entry n, and the per-atom counts of the
  // springs failed by criterion k of EDEM::FAILURE_CRITERIA
  int bond_state(int n) const;
  const int *failures_by(int criterion) const;
  // copies the evolving history into FixBondHistory's per-atom arrays (fix EDEM_HISTORY_SYNC
  // calls it before atoms migrate, before restarts and at the end of runs)
  void write_history_to_atoms();
  // the other way, after a neighbor list build of a minimization (fix EDEM_HISTORY_SYNC calls
  // it; in runs FixBondHistory does it itself)
  void read_history_from_atoms();
  // create_pore_springs added springs up to `length` long: BondBPM's estimate of the longest
  // bond, made once for LAMMPS's ghost cutoff check, must cover them
  void springs_added(double length) { r0_max_estimate = MAX(r0_max_estimate, length); }
  // for compute edem/stability: the springs of this rank's bond list, linearised
  void add_stiffness_links(std::vector<EDEM::StiffnessLink> &links);

 protected:
  // bond_coeff's values, coefficient k of EDEM::PORE_SPRING_COEFFICIENTS for type t at
  // [k][t] (what extract() and fix adapt see), and the same per type as the kernel reads them
  double **coefficient_values;
  std::vector<EDEM::PoreSpringCoefficients> coefficients;
  int two_stage;          // 0: a failed spring is removed (the bridge paper named above, eq. 5-6);
                          // 1: it cracks (the frame paper named above, its two stages)
  double remove_ratio;    // two-stage: a cracked spring is removed when R > remove_ratio R0

  // failure log: a fix STORE/LOCAL with one row per failure; its ID, frequency and the
  // values of a row (LogValue) are restart settings, so the log carries on after a restart
  enum LogValue { ID1, ID2, STEP, X, Y, Z, CAUSE, NLOG_VALUES };
  std::string id_failure_log;
  int log_every;
  std::vector<int> log_values;
  class FixStoreLocal *failure_log;
  std::vector<double> log_row;

  // per-atom counts of failed springs by criterion (fix property/atom, kept in restarts)
  int index_failure_count[EDEM::NCRITERIA];

  int index_history;    // atom->darray index of FixBondHistory's per-atom copies
  // single(): bond-list entry of a pair of atom IDs, rebuilt after reneighboring or breaks
  struct TagPairHash {
    std::size_t operator()(const std::pair<tagint, tagint> &tags) const;
  };
  std::unordered_map<std::pair<tagint, tagint>, int, TagPairHash> bond_index;
  bigint index_built_at;
  bool index_stale;

  // the element springs' pair style when this style computes them between bonded elements
  // (overlay/pair no with pair_style edem), else null
  class PairEDEM *element_springs;

  // one spring of a batch: its bond-list entry, atoms (lower ID first), history, geometry
  struct SpringGeometry {
    int n, i, j, type;
    double *history;
    double del[3];
    EDEM::RelativeMotion motion;
    double overlap, lever_i, lever_j;
    bool touching;
  };
  // the force of a spring on its first atom: normal (compression positive) and tangential
  // parts; its energy
  struct SpringForce {
    double fn, fs[3], energy;
  };
  // both springs of a bonded pair: whether the elements touch (the element spring acts) and
  // whether the pore spring acts (it was not removed now)
  struct SpringForces {
    SpringForce element, pore;
    bool touching, pore_acts;
  };
  static constexpr int SPRING_BATCH = 64;
  // how far ahead in the bond list the springs' histories are fetched: the next batch's, while
  // this one computes (bench/README.md measures 8 to 256 entries)
  static constexpr int HISTORY_AHEAD = SPRING_BATCH;
  // a step: begin_springs, the springs of the bond list (in threads in bond_style edem/omp),
  // end_springs; compute_springs: the springs of entries [first, last), their forces and torques
  // added to f and torque, the tallies by tally_spring
  void begin_springs(int eflag, int vflag);
  void end_springs();
  void compute_springs(int eflag, int first, int last, double **f, double **torque);
  virtual void tally_spring(int i, int j, double energy, const double *f_i, const double *del);
  template <bool EVOLVING, bool ELEMENT>
  void dispatch_springs(int eflag, int first, int last, double **f, double **torque);
  template <bool EVOLVING, bool EVFLAG, bool ELEMENT>
  void spring_batches(int eflag, int first, int last, double **f, double **torque);
  static bool pair_geometry(double **x, const double *radius, SpringGeometry &g);
  template <bool EVOLVING> int spring_geometry(int first, int last, SpringGeometry *batch);
  template <bool EVFLAG>
  void add_spring_forces(const SpringGeometry &g, SpringForces &forces, double **f,
                         double **torque);
  template <bool EVOLVING, bool EVFLAG>
  bool pore_spring(SpringGeometry &g, SpringForce &out, int eflag);
  template <bool EVOLVING, bool EVFLAG>
  bool bonded_element_spring(SpringGeometry &g, SpringForce &out, int eflag);

  void allocate();
  void read_keyword_coefficients(int narg, char **arg, const std::string &command, double *values,
                                 const char **given);
  void check_bound(const std::string &command, const EDEM::CoefficientField &field, double value,
                   const char *given);
  void check_bars_need_cracks();
  void check_reinforcement(const std::string &command, const double *values);
  void pack_coefficients();
  void parse_failure_log(int narg, char **arg, int &iarg);
  void setup_failure_log();
  void setup_failure_counts();
  void store_natural_length(int n, int i, int j);
  void record_failure(int i, int j, EDEM::Cause cause);
  void log_failure(int i, int j, EDEM::Cause cause);
  void break_spring(const SpringGeometry &g);
  EDEM::Cause crack_removal(const EDEM::PoreSpringCoefficients &c, double r, double r0,
                            double fn_elastic, EDEM::Cause cracked_now) const;
  void copy_history_to_atom(int n, int atom_index, int partner);
  std::string restart_layout() const;
  void write_string(FILE *fp, const std::string &text);
  std::string read_string(FILE *fp);
  // the time-step check of every run's setup, with the stability analysis of the springs and
  // contacts (a compute edem/stability of this style's, on all atoms)
  void check_time_step();
  void find_stability_analysis();
  class ComputeEDEMStability *stability;
  static constexpr double WARNING_MARGIN = 0.9;
  bool warned_time_step;
  void check_special_weights();
  void use_edem_special_bonds_update();
  void find_element_springs();
  int find_bond(int i, int j);
};

}    // namespace LAMMPS_NS

#endif
#endif
