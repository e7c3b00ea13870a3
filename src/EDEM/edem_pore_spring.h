/* -*- c++ -*- ------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------
   EDEM for LAMMPS: the pore spring's coefficients, failure criteria and force law, each
   written once. bond_style edem's kernel, single(), bond_coeff, its restart section and
   extract(), and compute edem/springs all take what they need from the two tables below:
   a new coefficient is one member and one row of PORE_SPRING_COEFFICIENTS, a new failure
   criterion one function and one row of FAILURE_CRITERIA.

   Equations: "Three dimensional extended distinct element method applied to bridge collapse
   analysis" (eq. 2-6: the pore spring, its failure by tension and by shear); the cracked,
   two-stage pore spring: "Simulation of concrete frame collapse due to dynamic loading", and
   the reinforcement that a cracked spring of reinforced concrete keeps (its Fig. 2b: the
   reinforced specimen). The linear slip weakening of a sliding spring's cohesion: "Cohesive
   force across the tip of a longitudinal-shear crack and Griffith's specific surface energy"
   (Ida) and "Rupture velocity of plane strain shear cracks" (Andrews).
------------------------------------------------------------------------- */

#ifndef LMP_EDEM_PORE_SPRING_H
#define LMP_EDEM_PORE_SPRING_H

#include "edem_kinematics.h"

#include <algorithm>
#include <limits>

namespace LAMMPS_NS {
namespace EDEM {

  // The coefficients of the pore springs of one bond type.
  struct PoreSpringCoefficients {
    double kn, ks, beta, cohesion, mu, gamma_n, gamma_s, crush;
    double steel_k, steel_yield, steel_strain;    // the reinforcement of a cracked spring
    double crack_mu;          // the friction of a cracked spring's faces (default: mu)
    double slip_weakening;    // the slip over which a sliding spring loses its cohesion (0: none)
  };

  // What a coefficient must be (checked by bond_coeff).
  enum class Bound { NONNEGATIVE, POSITIVE, ABOVE_ONE };

  // A coefficient of bond_coeff: its name, where it lives, its bound and why. The positional ones
  // come first, in bond_coeff's order; a keyword coefficient is given as "name value" after them,
  // or takes its default: default_value, or the value of the coefficient default_from.
  struct CoefficientField {
    const char *name;
    double PoreSpringCoefficients::*member;
    Bound bound;
    const char *reason;    // appended to the error message of a value out of bounds
    bool keyword;
    double default_value;
    double PoreSpringCoefficients::*default_from = nullptr;
  };

  constexpr double UNLIMITED = std::numeric_limits<double>::infinity();

  constexpr CoefficientField PORE_SPRING_COEFFICIENTS[] = {
      {"kn", &PoreSpringCoefficients::kn, Bound::POSITIVE, "", false, 0.0},
      {"ks", &PoreSpringCoefficients::ks, Bound::NONNEGATIVE, "", false, 0.0},
      {"beta", &PoreSpringCoefficients::beta, Bound::ABOVE_ONE,
       " (the spring fails when R > beta R0)", false, 0.0},
      {"C", &PoreSpringCoefficients::cohesion, Bound::NONNEGATIVE, "", false, 0.0},
      {"mu", &PoreSpringCoefficients::mu, Bound::NONNEGATIVE, "", false, 0.0},
      {"gamma_n", &PoreSpringCoefficients::gamma_n, Bound::NONNEGATIVE, "", false, 0.0},
      {"gamma_s", &PoreSpringCoefficients::gamma_s, Bound::NONNEGATIVE, "", false, 0.0},
      {"crush", &PoreSpringCoefficients::crush, Bound::POSITIVE,
       " (the spring is crushed when its compressive force exceeds crush)", true, UNLIMITED},
      {"steel_k", &PoreSpringCoefficients::steel_k, Bound::NONNEGATIVE,
       " (the axial stiffness of the reinforcement across a cracked spring)", true, 0.0},
      {"steel_yield", &PoreSpringCoefficients::steel_yield, Bound::NONNEGATIVE,
       " (the reinforcement's yield force)", true, 0.0},
      {"steel_strain", &PoreSpringCoefficients::steel_strain, Bound::POSITIVE,
       " (the reinforcement ruptures when R > (1 + steel_strain) R0)", true, UNLIMITED},
      // the stage-2 spring "resists compressive and shearing deformation only while the
      // compressive force acts" (Simulation of concrete frame collapse due to dynamic loading):
      // its faces slide at crack_mu Fn, by default the intact spring's mu of eq. 6
      {"crack_mu", &PoreSpringCoefficients::crack_mu, Bound::NONNEGATIVE,
       " (the friction of a cracked spring's faces)", true, 0.0, &PoreSpringCoefficients::mu},
      // D_c of linear slip weakening (weaken_in_shear); 0: the brittle spring of eq. 6
      {"slip_weakening", &PoreSpringCoefficients::slip_weakening, Bound::NONNEGATIVE,
       " (the slip over which a sliding spring loses its cohesion)", true, 0.0},
  };
  constexpr int NCOEFFICIENTS = sizeof(PORE_SPRING_COEFFICIENTS) / sizeof(CoefficientField);

  // The index in PORE_SPRING_COEFFICIENTS of the coefficient stored in `member`.
  constexpr int coefficient_index(double PoreSpringCoefficients::*member)
  {
    int k = 0;
    while (PORE_SPRING_COEFFICIENTS[k].member != member) k++;
    return k;
  }

  // Why a spring failed, as the failure log records it; a cracked spring's state keeps the cause
  // of its crack (state INTACT: not failed). SEPARATION: a cracked spring removed because its
  // elements moved apart (two-stage, R > remove R0), no criterion of its own. CRUSHING also
  // ends a cracked spring (its second row in the log).
  enum Cause { INTACT = 0, TENSION = 1, SHEAR = 2, SEPARATION = 3, CRUSHING = 4 };

  // The load of an intact pore spring at this step, as the failure criteria see it.
  struct SpringLoad {
    double r, r0;         // centre distance and natural length
    double fn_elastic;    // the spring's elastic normal force kn (R0 - R), compression positive
    double h2;            // |h|^2, h the accumulated tangential displacement
    double slip;          // how far it has slid while intact (slip weakening)
  };

  // Mohr-Coulomb shear strength C + mu Fn (eq. 6, Fn the elastic normal force).
  inline double shear_strength(const PoreSpringCoefficients &c, double fn_elastic)
  {
    return c.cohesion + c.mu * fn_elastic;
  }

  // The sliding resistance of a cracked spring's faces under the compression fn: crack_mu fn,
  // never more than the intact spring's C + mu fn (a crack is not stronger than the concrete it
  // went through; with crack_mu > mu the cap binds under a large compression).
  inline double cracked_shear_strength(const PoreSpringCoefficients &c, double fn)
  {
    return std::min(c.crack_mu * fn, shear_strength(c, fn));
  }

  // The cohesion left to a spring that has slid `slip`: C (1 - slip / D_c), none past D_c; all
  // of it without slip weakening (D_c = 0).
  inline double cohesion_left(const PoreSpringCoefficients &c, double slip)
  {
    if (c.slip_weakening <= 0.0) return c.cohesion;
    return c.cohesion * std::max(1.0 - slip / c.slip_weakening, 0.0);
  }

  // The shear strength of a spring that has slid `slip`: C (1 - slip / D_c) + mu Fn.
  inline double weakened_shear_strength(const PoreSpringCoefficients &c, double fn_elastic,
                                        double slip)
  {
    return cohesion_left(c, slip) + c.mu * fn_elastic;
  }

  // Linear slip weakening (Ida; Andrews, named above): an intact spring whose elastic tangential
  // force ks |h| exceeds its strength S(s) = C (1 - s / D_c) + mu Fn slides instead of failing:
  // the slip grows by ds and h shrinks by as much, so that ks |h| = S(s + ds) (an implicit
  // step: ds = (ks |h| - S(s)) / (ks - C / D_c)). The spring fails in shear once the slip reaches
  // D_c (fails_in_shear), or at once where no strength is left (S < 0, in tension) or where the
  // cohesion falls faster with the slip than the spring unloads, C / D_c >= ks: no slip then
  // keeps the force on the strength (a snap-back; with D_c < C / ks the spring cannot be
  // softened stably, its element is too large for D_c). The cohesion's work over the slip is
  // C D_c / 2 per spring: with C a strength times the spring's area and D_c a length of the
  // fault, a fracture energy per unit area that does not depend on the element size. Only with
  // D_c > 0.
  inline void weaken_in_shear(const PoreSpringCoefficients &c, double fn_elastic, double h[3],
                              double &slip)
  {
    const double strength = weakened_shear_strength(c, fn_elastic, slip);
    const double length = MathExtra::len3(h), excess = c.ks * length - strength;
    if (strength < 0.0) {
      slip = c.slip_weakening;
      return;
    }
    if (excess <= 0.0) return;
    const double softening = (slip < c.slip_weakening) ? c.cohesion / c.slip_weakening : 0.0;
    if (softening >= c.ks) {
      slip = c.slip_weakening;
      return;
    }
    slip += excess / (c.ks - softening);
    const double held = std::max(weakened_shear_strength(c, fn_elastic, slip), 0.0) / c.ks;
    MathExtra::scale3(held / length, h);
  }

  // eq. 5: R > beta R0.
  inline bool fails_in_tension(const SpringLoad &s, const PoreSpringCoefficients &c)
  {
    return s.r > c.beta * s.r0;
  }

  // eq. 6: ks |h| > C + mu Fn; with slip weakening the spring has slid D_c (weaken_in_shear).
  inline bool fails_in_shear(const SpringLoad &s, const PoreSpringCoefficients &c)
  {
    if (c.slip_weakening > 0.0) return s.slip >= c.slip_weakening;
    return exceeds(c.ks, s.h2, shear_strength(c, s.fn_elastic));
  }

  // Compressive strength: the elastic compressive force kn (R0 - R) exceeds crush (concrete's
  // compressive strength on the spring's area; off unless bond_coeff gives it). It ends an
  // intact spring and, with two-stage yes, a cracked one (the compression on its crack's faces:
  // cracked concrete crushes too; our addition, the frame paper's stage-2 spring has no limit).
  inline bool crushed(const PoreSpringCoefficients &c, double fn_elastic)
  {
    return fn_elastic > c.crush;
  }

  inline bool fails_by_crushing(const SpringLoad &s, const PoreSpringCoefficients &c)
  {
    return crushed(c, s.fn_elastic);
  }

  // A failure criterion: the cause it records, its name (per-atom failure counts
  // i_edem_<name>_failures, compute edem/springs' columns), its test.
  struct FailureCriterion {
    Cause cause;
    const char *name;
    bool (*fails)(const SpringLoad &, const PoreSpringCoefficients &);
    // true: the spring is removed even in the two-stage model (a cracked spring keeps resisting
    // compression, which a crushed one cannot: the element spring alone acts then)
    bool always_removed;
  };

  // In the order they are tested: the first that holds is the cause.
  constexpr FailureCriterion FAILURE_CRITERIA[] = {
      {TENSION, "tension", fails_in_tension, false},
      {SHEAR, "shear", fails_in_shear, false},
      {CRUSHING, "crushing", fails_by_crushing, true},
  };
  constexpr int NCRITERIA = sizeof(FAILURE_CRITERIA) / sizeof(FailureCriterion);

  // The criterion an intact spring under this load fails by, or null. Unrolled at compile time,
  // so that each test is a direct, inlined call (the kernel runs it for every intact spring at
  // every step).
  template <int K = 0>
  inline const FailureCriterion *failed_criterion(const SpringLoad &s,
                                                  const PoreSpringCoefficients &c)
  {
    if constexpr (K == NCRITERIA) {
      return nullptr;
    } else {
      constexpr auto fails = FAILURE_CRITERIA[K].fails;
      if (fails(s, c)) return &FAILURE_CRITERIA[K];
      return failed_criterion<K + 1>(s, c);
    }
  }

  // The reinforcement of a cracked spring of reinforced concrete: the bars across the crack,
  // elastic-perfectly plastic in tension and compression on the spring's stretch R - R0 with
  // the plastic elongation `plastic` (the permanent set of the bars): f = k_s (R - R0 - p),
  // |f| <= F_y; yielding moves p. Returns the bars' tension (positive when they pull the
  // elements together). Only for springs with bars (steel_k > 0).
  inline double reinforcement_tension(const PoreSpringCoefficients &c, double stretch,
                                      double &plastic)
  {
    const double trial = c.steel_k * (stretch - plastic);
    const double tension = std::min(std::max(trial, -c.steel_yield), c.steel_yield);
    if (tension != trial) plastic = stretch - tension / c.steel_k;
    return tension;
  }

  // The reinforcement has ruptured: the cracked spring's elements are apart by more than the
  // bars' rupture strain.
  inline bool reinforcement_ruptured(const PoreSpringCoefficients &c, double r, double r0)
  {
    return r > (1.0 + c.steel_strain) * r0;
  }

  // A cracked spring whose bars hold it (steel_k > 0): the bars act.
  inline bool reinforced_crack(const PoreSpringCoefficients &c, int state)
  {
    return state != INTACT && c.steel_k > 0.0;
  }

  // The force of a pore spring on its first element: returns the normal force (compression
  // positive, with its dashpot) and sets the tangential force fs on the displacement h (with its
  // dashpot). A cracked spring (state != INTACT; the two-stage spring) carries no tension and
  // slides at cracked_shear_strength of its concrete's Fn; its bars, if any, add their tension
  // (and may yield, moving `plastic`; a caller that must not advance the history passes a copy).
  // cracked_now: the cause of a crack at this step; at a shear crack the tangential force
  // becomes the strength C + mu Fn (with slip weakening, the cohesion left after `slip`), and h
  // the displacement that makes it.
  inline double pore_spring_force(const PoreSpringCoefficients &c, int state, Cause cracked_now,
                                  double fn_elastic, double r, double r0, const RelativeMotion &m,
                                  double slip, double h[3], double fs[3], double &plastic)
  {
    double fn = fn_elastic - c.gamma_n * m.vn;
    if (state != INTACT) fn = (r < r0) ? std::max(fn, 0.0) : 0.0;
    tangential_force(h, m.vtr, c.ks, c.gamma_s, fs);
    if (cracked_now == SHEAR)
      cap_tangential(fs, h, m.vtr, c.ks, c.gamma_s,
                     std::max(weakened_shear_strength(c, fn_elastic, slip), 0.0));
    else if (state != INTACT)
      cap_tangential(fs, h, m.vtr, c.ks, c.gamma_s, cracked_shear_strength(c, fn));
    if (reinforced_crack(c, state)) fn -= reinforcement_tension(c, r - r0, plastic);
    return fn;
  }

  // The elastic energy of a pore spring (a cracked one stores none in tension; its bars store
  // theirs).
  inline double pore_spring_energy(const PoreSpringCoefficients &c, int state, double r, double r0,
                                   const double h[3], double plastic)
  {
    const double stretch = (state == INTACT) ? r - r0 : std::min(r - r0, 0.0);
    const double bars = reinforced_crack(c, state) ? r - r0 - plastic : 0.0;
    return 0.5 * c.kn * stretch * stretch + 0.5 * c.ks * MathExtra::lensq3(h) +
        0.5 * c.steel_k * bars * bars;
  }

}    // namespace EDEM
}    // namespace LAMMPS_NS

#endif
