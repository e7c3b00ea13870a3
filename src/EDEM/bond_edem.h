/* -*- c++ -*- ----------------------------------------------------------
   EDEM for LAMMPS: pore springs (seed 000 eq. 2-6; seed 001 two-stage fracture).
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(edem,BondEDEM);
// clang-format on
#else

#ifndef LMP_BOND_EDEM_H
#define LMP_BOND_EDEM_H

#include "bond_bpm.h"
#include "edem_kinematics.h"

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace LAMMPS_NS {

class BondEDEM : public BondBPM {
 public:
  // per-bond history layout (FixBondHistory): natural length, tangential displacement, state,
  // and the tangential displacement of the element spring between the two elements (used when
  // this style computes it, overlay/pair no)
  enum History { R0, HX, HY, HZ, STATE, EX, EY, EZ, NHISTORY };
  // state of a spring; a failure is recorded with its cause
  enum State { INTACT = 0, CRACKED_TENSION = 1, CRACKED_SHEAR = 2 };
  enum Cause { TENSION = 1, SHEAR = 2, SEPARATION = 3 };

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

  // for compute edem/springs: state of bond-list entry n, and per-atom failure counts
  int bond_state(int n) const;
  const int *failures_by(Cause cause) const;
  // copies the evolving history into FixBondHistory's per-atom arrays (fix EDEM_HISTORY_SYNC
  // calls it before atoms migrate, before restarts and at the end of runs)
  void write_history_to_atoms();

 protected:
  double *kn, *ks, *beta, *cohesion, *mu, *gamma_n, *gamma_s;
  int two_stage;          // 0: a failed spring is removed (seed 000); 1: it cracks (seed 001)
  double remove_ratio;    // two-stage: a cracked spring is removed when R > remove_ratio R0

  // failure log: a fix STORE/LOCAL with one row per failure; its ID, frequency and the
  // values of a row (LogValue) are restart settings, so the log carries on after a restart
  enum LogValue { ID1, ID2, STEP, X, Y, Z, CAUSE };
  std::string id_failure_log;
  int log_every;
  std::vector<int> log_values;
  class FixStoreLocal *failure_log;
  std::vector<double> log_row;

  // per-atom counts of failed springs by cause (fix property/atom, kept in restarts)
  int index_tension_count, index_shear_count;

  int index_history;    // atom->darray index of FixBondHistory's per-atom copies
  // single(): bond-list entry of a pair of atom IDs, rebuilt after reneighboring or breaks
  std::unordered_map<std::uint64_t, int> bond_index;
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
  static constexpr int SPRING_BATCH = 64;
  template <bool EVOLVING, bool ELEMENT> void dispatch_springs(int eflag);
  template <bool EVOLVING, bool EVFLAG, bool ELEMENT> void compute_springs(int eflag);
  template <bool EVOLVING> int spring_geometry(int first, int last, SpringGeometry *batch);
  template <bool EVOLVING, bool EVFLAG, bool ELEMENT> void spring_forces(SpringGeometry &g, int eflag);
  template <bool EVOLVING, bool EVFLAG> bool pore_spring(SpringGeometry &g, SpringForce &out, int eflag);
  template <bool EVOLVING, bool EVFLAG>
  bool bonded_element_spring(SpringGeometry &g, SpringForce &out, int eflag);

  void allocate();
  void parse_failure_log(int narg, char **arg, int &iarg);
  void setup_failure_log();
  void setup_failure_counts();
  void store_natural_length(int n, int i, int j);
  void record_failure(int i, int j, Cause cause);
  void break_spring(const SpringGeometry &g, Cause cause);
  void copy_history_to_atom(int n, int atom_index, int partner);
  void check_time_step();
  void check_special_weights();
  void find_element_springs();
  double **element_spring_stiffness(const char *name);
  bool warned_time_step;
  int find_bond(int i, int j);
};

}    // namespace LAMMPS_NS

#endif
#endif
