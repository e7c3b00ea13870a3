/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

// Tests of bond_style edem, create_pore_springs and compute edem/springs through the LAMMPS
// C++ API: closed-form failure thresholds, the cracked (two-stage) spring, objectivity,
// single(), and error messages for bad input.
#include "atom.h"
#include "bond.h"
#include "compute.h"
#include "fix.h"
#include "force.h"
#include "modify.h"
#include "update.h"

#include "../testing/core.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

// two spheres of diameter 1 on the x axis, centres `gap_distance` apart
const char *const TWO_SPHERES = R"(
units si
atom_style bpm/sphere
atom_modify map array
boundary f f f
newton on ${newton_bond}
comm_modify vel yes
region box block -5 5 -5 5 -5 5
create_box 1 box bond/types 2 extra/bond/per/atom 10 extra/special/per/atom 30
create_atoms 1 single 0 0 0
create_atoms 1 single ${distance} 0 0
set group all diameter 1.0
set group all density 1000
pair_style zero 2.0
pair_coeff * *
neighbor 0.5 bin
special_bonds lj 0 1 1 coul 1 1 1
group left id 1
group right id 2
timestep 1e-3
compute springs all edem/springs
)";

}    // namespace

class BondEDEMTest : public LAMMPSTest {
protected:
    void two_spheres(double distance, const std::string &bond_style, const std::string &coeff,
                     const std::string &newton_bond = "off", bool create = true)
    {
        HIDE_OUTPUT([&] {
            command("clear");
            command("variable distance delete");
            command("variable newton_bond delete");
            command("variable distance index " + std::to_string(distance));
            command("variable newton_bond index " + newton_bond);
            for (const auto &line : LAMMPS_NS::utils::split_lines(TWO_SPHERES)) command(line);
            command("bond_style " + bond_style);
            command("bond_coeff 1 " + coeff);
            command("bond_coeff 2 " + coeff);
            if (create) command("create_pore_springs all all 1 1.05");
        });
    }

    LAMMPS_NS::Fix *fix(const std::string &id) { return lmp->modify->get_fix_by_id(id); }

    // global vector of compute edem/springs: intact, cracked, failed by tension, by shear
    double springs(int k)
    {
        auto compute = lmp->modify->get_compute_by_id("springs");
        compute->compute_vector();
        return compute->vector[k];
    }

    double *force_on(int tag) { return lmp->atom->f[lmp->atom->map(tag)]; }

    // the spring force on atom 2 (its force less `applied`), split into the normal part along
    // the line of centres (pushing atom 2 away from atom 1 when positive) and the tangential
    void spring_force_on_2(const double applied[3], double &fn, double &ft)
    {
        const double *x1 = lmp->atom->x[lmp->atom->map(1)], *x2 = lmp->atom->x[lmp->atom->map(2)];
        double n[3], fs[3], r = 0.0;
        for (int k = 0; k < 3; ++k) r += (x2[k] - x1[k]) * (x2[k] - x1[k]);
        r = std::sqrt(r);
        fn = 0.0;
        for (int k = 0; k < 3; ++k) {
            n[k] = (x2[k] - x1[k]) / r;
            fn += (force_on(2)[k] - applied[k]) * n[k];
        }
        ft = 0.0;
        for (int k = 0; k < 3; ++k) {
            fs[k] = force_on(2)[k] - applied[k] - fn * n[k];
            ft += fs[k] * fs[k];
        }
        ft = std::sqrt(ft);
    }

    // atom 2 pressed onto atom 1 by 1000 and slid along y at 1e-3
    void press_and_slide()
    {
        HIDE_OUTPUT([&] {
            command("fix press right addforce -1000 0 0");
            command("fix slide right move linear NULL 1e-3 NULL");
        });
    }

    // Two spheres with one spring of these coefficients, pressed and slid for 3000 steps: the
    // spring fails in shear once, at t = (C + mu N) / (ks v) (C 500, mu 0.5, N 1000, ks 5e5, v 1e-3)
    void expect_shear_failure_at_the_strength(const std::string &coefficients)
    {
        const double ks = 5e5, C = 500.0, mu = 0.5, N = 1000.0, v = 1e-3;
        two_spheres(1.0, "edem store/local fail 3000 time cause", coefficients);
        press_and_slide();
        HIDE_OUTPUT([&] { command("run 3000 post no"); });
        auto log = fix("fail");
        ASSERT_EQ(log->size_local_rows, 1);
        EXPECT_EQ(log->array_local[0][1], 2);    // cause: shear
        const double t_fail = log->array_local[0][0] * 1e-3;
        EXPECT_NEAR(t_fail, (C + mu * N) / (ks * v), 0.005 * (C + mu * N) / (ks * v));
        EXPECT_EQ(springs(3), 1.0);
    }

    // (tangential force at the crack, normal and tangential force while sliding)
    struct ShearCrack {
        double ft_at_crack, fn_sliding, ft_sliding;
    };

    // Two spheres with one two-stage spring of these coefficients, atom 2 pressed onto atom 1 by
    // 1000 and slid along y until the spring cracks in shear, then 200 steps more.
    ShearCrack slide_until_cracked(const std::string &coefficients)
    {
        ShearCrack result{};
        two_spheres(1.0, "edem two-stage yes store/local fail 1 time cause", coefficients);
        press_and_slide();
        int crack_step = 0;    // advance to the crack one step at a time
        for (int step = 1; step <= 6000 && crack_step == 0; ++step) {
            HIDE_OUTPUT([&] { command("run 1 post no"); });
            if (fix("fail")->size_local_rows > 0) crack_step = step;
        }
        EXPECT_GT(crack_step, 0);
        const double applied[3] = {-1000.0, 0.0, 0.0};
        double fn;
        spring_force_on_2(applied, fn, result.ft_at_crack);
        EXPECT_EQ(springs(1), 1.0);    // cracked, not removed
        EXPECT_EQ(springs(3), 1.0);
        HIDE_OUTPUT([&] { command("run 200 post no"); });
        spring_force_on_2(applied, result.fn_sliding, result.ft_sliding);
        return result;
    }
    double *torque_on(int tag) { return lmp->atom->torque[lmp->atom->map(tag)]; }

    // atom 2 put at x, at rest, and one step run
    void place_and_step(double x)
    {
        HIDE_OUTPUT([&] {
            command("set atom 2 x " + std::to_string(x) + " vx 0 vy 0 vz 0");
            command("run 1 post no");
        });
    }

    // atom 2 pulled away from atom 1 until their two-stage spring cracks by tension (R = 1.012
    // > beta R0 = 1.01), then at rest
    void crack_by_tension()
    {
        HIDE_OUTPUT([&] {
            command("fix pull right move linear 0.02 0 0");
            command("run 600 post no");
            command("unfix pull");
        });
    }
};

TEST_F(BondEDEMTest, CreatePoreSpringsFollowsAlphaTimesRadiusSum)
{
    two_spheres(1.04, "edem", "1e6 5e5 1.01 100 0.5 0 0");    // 1.04 < 1.05 (r_i + r_j)
    EXPECT_EQ(lmp->atom->nbonds, 1);
    HIDE_OUTPUT([&] { command("run 0 post no"); });    // computes see the bonds from a run on
    EXPECT_EQ(springs(0), 1.0);
    two_spheres(1.06, "edem", "1e6 5e5 1.01 100 0.5 0 0");    // 1.06 > 1.05 (r_i + r_j)
    EXPECT_EQ(lmp->atom->nbonds, 0);
    HIDE_OUTPUT([&] { command("create_pore_springs all all 1 1.1"); });
    EXPECT_EQ(lmp->atom->nbonds, 1);
    HIDE_OUTPUT([&] { command("create_pore_springs all all 1 1.1"); });    // no second bond
    EXPECT_EQ(lmp->atom->nbonds, 1);
}

TEST_F(BondEDEMTest, TensionFailsAtTheFirstStepPastBetaR0)
{
    const double beta = 1.01, v = 0.01, dt = 1e-3;
    two_spheres(1.0, "edem store/local fail 800 id1 id2 time x y z cause",
                "1e6 5e5 1.01 1e9 0.5 0 0");
    HIDE_OUTPUT([&] {
        command("fix pull_left left move linear -0.01 0 0");
        command("fix pull_right right move linear 0.01 0 0");
        command("run 800 post no");
    });
    // the same arithmetic as fix move and the bond: first step n with R(n) > beta R0
    int expected = 0;
    for (int n = 1; n < 800 && expected == 0; ++n) {
        const double gap = (0.0 + -v * (n * dt)) - (1.0 + v * (n * dt));
        if (std::sqrt(gap * gap) > beta * 1.0) expected = n;
    }
    EXPECT_NEAR(expected * dt, (beta - 1.0) * 1.0 / (2 * v), dt);    // closed form, one step

    auto log = fix("fail");
    ASSERT_EQ(log->size_local_rows, 1);
    const double *row = log->array_local[0];
    EXPECT_EQ(row[0], 1);
    EXPECT_EQ(row[1], 2);
    EXPECT_EQ(row[2], expected);
    EXPECT_NEAR(row[3], 0.5, 1e-12);    // the spring's midpoint
    EXPECT_EQ(row[6], 1);               // cause: tension
    EXPECT_EQ(lmp->atom->nbonds, 1);    // BPM keeps the bond count; the spring is gone
    EXPECT_EQ(springs(0), 0.0);
    EXPECT_EQ(springs(2), 1.0);
    EXPECT_EQ(springs(3), 0.0);
}

TEST_F(BondEDEMTest, ShearFailsWhenTheTangentialForceExceedsCPlusMuN)
{
    // gamma_n damps the normal oscillation (the criterion uses the elastic forces)
    expect_shear_failure_at_the_strength("1e6 5e5 1.5 500 0.5 4e4 0");
}

TEST_F(BondEDEMTest, CrushingFailsAtTheFirstStepPastTheCompressiveStrength)
{
    // the elements pushed together at 2 v: kn (R0 - R) > crush first at the step computed with
    // fix move's arithmetic; the cause is crushing (4), counted in compute edem/springs' 5th value
    const double kn = 1e6, crush = 3000.0, v = 0.01, dt = 1e-3;
    two_spheres(1.0, "edem store/local fail 400 time cause", "1e6 5e5 1.01 1e9 0.5 0 0 crush 3000");
    HIDE_OUTPUT([&] {
        command("fix push_left left move linear 0.01 0 0");
        command("fix push_right right move linear -0.01 0 0");
        command("run 400 post no");
    });
    int expected = 0;
    for (int n = 1; n < 400 && expected == 0; ++n) {
        const double distance = (1.0 - v * (n * dt)) - v * (n * dt);
        if (kn * (1.0 - distance) > crush) expected = n;
    }
    EXPECT_NEAR(expected * dt, crush / kn / (2 * v), 1.001 * dt);    // closed form, one step
    auto log = fix("fail");
    ASSERT_EQ(log->size_local_rows, 1);
    EXPECT_EQ(log->array_local[0][0], expected);
    EXPECT_EQ(log->array_local[0][1], 4);    // cause: crushing
    EXPECT_EQ(springs(0), 0.0);
    EXPECT_EQ(springs(2), 0.0);
    EXPECT_EQ(springs(3), 0.0);
    EXPECT_EQ(springs(4), 1.0);
}

TEST_F(BondEDEMTest, WithoutACompressiveStrengthNoSpringIsCrushed)
{
    two_spheres(1.0, "edem store/local fail 400 time cause", "1e6 5e5 1.01 1e9 0.5 0 0");
    HIDE_OUTPUT([&] {
        command("fix push_left left move linear 0.01 0 0");
        command("fix push_right right move linear -0.01 0 0");
        command("run 400 post no");    // 0.8 % shorter: kn (R0 - R) = 8000
    });
    EXPECT_EQ(fix("fail")->size_local_rows, 0);
    EXPECT_EQ(springs(0), 1.0);
    int dim = 0;
    const auto *crush = static_cast<double *>(lmp->force->bond->extract("crush", dim));
    ASSERT_NE(crush, nullptr);
    EXPECT_EQ(dim, 1);
    EXPECT_TRUE(std::isinf(crush[1]));
}

TEST_F(BondEDEMTest, ACrushedSpringIsRemovedAlsoInTheTwoStageModel)
{
    // a cracked spring keeps resisting compression; a crushed one cannot: it goes, and only the
    // element spring (none here: pair_style zero) acts between the elements
    two_spheres(1.0, "edem two-stage yes store/local fail 1 time cause",
                "1e6 5e5 1.01 1e9 0.5 0 0 crush 3000");
    HIDE_OUTPUT([&] {
        command("fix push_left left move linear 0.01 0 0");
        command("fix push_right right move linear -0.01 0 0");
        command("run 200 post no");
    });
    EXPECT_EQ(springs(0), 0.0);
    EXPECT_EQ(springs(1), 0.0);    // not cracked: removed
    EXPECT_EQ(springs(4), 1.0);
    HIDE_OUTPUT([&] {
        command("unfix push_left");
        command("unfix push_right");
        command("fix integrate all nve/sphere");
        command("run 1 post no");
    });
    EXPECT_EQ(force_on(2)[0], 0.0);    // 0.4 % closer than R0, and no force
}

TEST_F(BondEDEMTest, ACrackedSpringIsCrushedByACompressionPastTheStrength)
{
    // cracked concrete still crushes: the crack's faces push back until kn (R0 - R) exceeds
    // crush, then the spring goes (logged and counted as crushing, its crack still counted)
    const double kn = 1e6, crush = 3000.0;
    two_spheres(1.0, "edem two-stage yes remove 1.3 store/local fail 1 time cause",
                "1e6 5e5 1.01 1e9 0.5 0 0 crush 3000");
    crack_by_tension();
    ASSERT_EQ(springs(1), 1.0);
    place_and_step(1.0 - 0.8 * crush / kn);    // below the strength: the crack pushes back
    EXPECT_NEAR(force_on(2)[0], 0.8 * crush, 1e-6 * crush);
    EXPECT_EQ(springs(1), 1.0);
    place_and_step(1.0 - 1.2 * crush / kn);    // past it: crushed
    EXPECT_EQ(springs(1), 0.0);
    EXPECT_EQ(force_on(2)[0], 0.0);
    auto log = fix("fail");
    ASSERT_EQ(log->size_local_rows, 1);
    EXPECT_EQ(log->array_local[0][1], 4);    // cause: crushing
    EXPECT_EQ(springs(2), 1.0);              // cracked by tension first
    EXPECT_EQ(springs(4), 1.0);              // then crushed
}

TEST_F(BondEDEMTest, TwoStageShearCrackCarriesTauThenSlidesAtMuFn)
{
    const double C = 500.0, mu = 0.5, N = 1000.0;
    const ShearCrack crack = slide_until_cracked("1e6 5e5 1.5 500 0.5 4e4 0");
    EXPECT_NEAR(crack.ft_at_crack, C + mu * N, 0.01 * (C + mu * N));    // = tau
    EXPECT_NEAR(crack.fn_sliding, N, 0.01 * N);
    EXPECT_NEAR(crack.ft_sliding, mu * crack.fn_sliding, 1e-9 * N);    // sliding at mu Fn
}

TEST_F(BondEDEMTest, ACrackSlidesAtItsOwnFrictionWhenCrackMuIsGiven)
{
    // the crack still comes at C + mu N (eq. 6); afterwards the faces slide at crack_mu Fn
    const double C = 500.0, mu = 0.5, N = 1000.0;
    const ShearCrack crack = slide_until_cracked("1e6 5e5 1.5 500 0.5 4e4 0 crack_mu 0.8");
    EXPECT_NEAR(crack.ft_at_crack, C + mu * N, 0.01 * (C + mu * N));
    EXPECT_NEAR(crack.ft_sliding, 0.8 * crack.fn_sliding, 1e-9 * N);
}

TEST_F(BondEDEMTest, ACrackNeverSlidesAboveTheIntactStrength)
{
    // crack_mu 2: 2 Fn = 2000 would exceed C + mu Fn = 1000, which caps it
    const double C = 500.0, mu = 0.5;
    const ShearCrack crack = slide_until_cracked("1e6 5e5 1.5 500 0.5 4e4 0 crack_mu 2.0");
    EXPECT_NEAR(crack.ft_sliding, C + mu * crack.fn_sliding, 1e-9 * (C + mu * crack.fn_sliding));
}

TEST_F(BondEDEMTest, WithSlipWeakeningTheCohesionFallsLinearlyWithTheSlipThenTheSpringFails)
{
    // atom 2 pressed onto atom 1 by N and slid along y at v: at C + mu N the spring slides, its
    // strength C (1 - s / D_c) + mu N with the slip s = u - F / ks (u the displacement, F the
    // tangential force), and it fails in shear when s = D_c, at u = D_c + mu N / ks
    const double ks = 5e5, C = 500.0, mu = 0.5, N = 1000.0, v = 1e-3, dc = 2e-3;
    two_spheres(1.0, "edem store/local fail 100 time cause",    // the records of each 100 steps
                "1e6 5e5 1.5 500 0.5 4e4 0 slip_weakening 2e-3");
    press_and_slide();
    const double applied[3] = {-1000.0, 0.0, 0.0};
    int sliding_samples = 0, fail_step = 0;
    for (int step = 100; step <= 4000 && fail_step == 0; step += 100) {
        HIDE_OUTPUT([&] { command("run 100 post no"); });
        if (fix("fail")->size_local_rows > 0) {
            fail_step = step;
            break;
        }
        double fn, ft;
        spring_force_on_2(applied, fn, ft);
        const double u = lmp->atom->x[lmp->atom->map(2)][1], slip = std::max(u - ft / ks, 0.0);
        // elastic up to the strength, then on the weakening strength
        EXPECT_NEAR(ft, std::min(ks * u, C * (1.0 - slip / dc) + mu * fn), 0.01 * (C + mu * N));
        if (slip > 1e-4) sliding_samples++;
    }
    EXPECT_GE(sliding_samples, 8);
    auto log = fix("fail");
    ASSERT_EQ(log->size_local_rows, 1);
    EXPECT_EQ(log->array_local[0][1], 2);    // cause: shear
    const double u_fail = v * log->array_local[0][0] * 1e-3;
    EXPECT_NEAR(u_fail, dc + mu * N / ks, 0.01 * (dc + mu * N / ks));
    EXPECT_EQ(springs(0), 0.0);    // removed
}

TEST_F(BondEDEMTest, ASpringTooStiffForItsSlipWeakeningFailsAtItsStrength)
{
    // C / D_c = 1e6 > ks = 5e5: the cohesion would fall faster than the spring unloads (a
    // snap-back), so the spring fails at C + mu N as a brittle one
    expect_shear_failure_at_the_strength("1e6 5e5 1.5 500 0.5 4e4 0 slip_weakening 5e-4");
}

TEST_F(BondEDEMTest, AnUnloadedSpringWithoutCohesionKeepsItsSlipWeakening)
{
    // C = 0 and no load: its strength is zero, and nothing exceeds it
    two_spheres(1.0, "edem", "1e6 5e5 1.5 0 0.5 0 0 slip_weakening 1e-3");
    HIDE_OUTPUT([&] { command("run 100 post no"); });
    EXPECT_EQ(springs(0), 1.0);
}

TEST_F(BondEDEMTest, ATwoStageSpringCracksAtTheEndOfItsSlipWeakeningAndSlidesAtMuFn)
{
    // the crack comes when the cohesion is gone: at mu N, not at C + mu N
    const double mu = 0.5, N = 1000.0;
    const ShearCrack crack = slide_until_cracked("1e6 5e5 1.5 500 0.5 4e4 0 slip_weakening 2e-3");
    EXPECT_NEAR(crack.ft_at_crack, mu * N, 0.01 * mu * N);
    EXPECT_NEAR(crack.ft_sliding, mu * crack.fn_sliding, 1e-9 * N);
}

TEST_F(BondEDEMTest, BarsWithoutTwoStageAreAnError)
{
    two_spheres(1.0, "edem", "1e6 5e5 1.01 100 0.5 0 0 steel_k 1e3 steel_yield 50", "off", false);
    TEST_FAILURE(".*bond_style edem: bond type 1 has steel_k = 1000, but the bars hold cracks, which "
                 "only two-stage yes keeps.*",
                 command("create_pore_springs all all 1 1.05"););
}

TEST_F(BondEDEMTest, CrackedSpringPushesBackAndCarriesNoTension)
{
    const double kn = 1e6;
    two_spheres(1.0, "edem two-stage yes remove 1.3 store/local fail 1 time cause",
                "1e6 5e5 1.01 1e9 0.5 0 0");
    crack_by_tension();
    EXPECT_EQ(springs(1), 1.0);
    EXPECT_EQ(springs(2), 1.0);

    place_and_step(0.99);    // compressed by 1 %: pushes back like the intact spring
    EXPECT_NEAR(force_on(2)[0], kn * 0.01, 1e-6 * kn * 0.01);
    EXPECT_NEAR(force_on(1)[0], -kn * 0.01, 1e-6 * kn * 0.01);
    place_and_step(1.005);    // stretched, below beta: no tension
    EXPECT_EQ(force_on(2)[0], 0.0);
    EXPECT_EQ(springs(1), 1.0);
    place_and_step(1.31);    // past remove R0: the cracked spring is removed
    EXPECT_EQ(springs(1), 0.0);
    EXPECT_EQ(springs(0), 0.0);
    auto log = fix("fail");
    ASSERT_EQ(log->size_local_rows, 1);
    EXPECT_EQ(log->array_local[0][1], 3);    // cause: separation of a cracked spring
    EXPECT_EQ(springs(2), 1.0);              // still counted as failed by tension
}

TEST_F(BondEDEMTest, CrackedSpringKeepsItsReinforcementElasticPlasticUntilRupture)
{
    // a tension crack at R = 1.01 R0, then the bars: f = k_s (R - R0 - p), |f| <= F_y, the
    // plastic elongation p left by yielding, and rupture (removal) past (1 + strain) R0
    const double ks = 2e5, fy = 3e3, strain = 0.1;
    two_spheres(1.0, "edem two-stage yes remove 1.5 store/local fail 1 time cause",
                fmt::format("1e6 5e5 1.01 1e9 0.5 0 0 steel_k {} steel_yield {} steel_strain {}", ks,
                            fy, strain));
    crack_by_tension();
    ASSERT_EQ(springs(1), 1.0);
    auto force_at = [&](double x) {
        place_and_step(x);
        return force_on(2)[0];
    };
    EXPECT_NEAR(force_at(1.01), -ks * 0.01, 1e-9 * ks);     // elastic: 2e3 < F_y
    EXPECT_NEAR(force_at(1.05), -fy, 1e-9 * fy);            // yields: p = 0.05 - 0.015
    const double plastic = 0.05 - fy / ks;
    EXPECT_NEAR(force_at(1.04), -ks * (0.04 - plastic), 1e-9 * ks);    // unloads elastically
    // pushed back to R0 the bars are in compression by their set, with the concrete
    EXPECT_NEAR(force_at(0.99), 1e6 * 0.01 + fy, 1e-6 * fy);
    EXPECT_EQ(springs(1), 1.0);
    place_and_step(1.0 + strain + 0.001);    // the bars rupture: the spring is removed
    EXPECT_EQ(springs(1), 0.0);
    EXPECT_EQ(springs(0), 0.0);
    auto log = fix("fail");
    ASSERT_EQ(log->size_local_rows, 1);
    EXPECT_EQ(log->array_local[0][1], 3);    // separation
}

TEST_F(BondEDEMTest, RigidBodyMotionMakesNoSpringForce)
{
    // a gap between the spheres, so the lever arms differ from the radii
    two_spheres(1.03, "edem", "1e6 5e5 1.2 1e9 0.5 300 200");
    const double V[3] = {0.3, -0.2, 0.1}, W[3] = {0.5, 1.0, -2.0}, centre[3] = {0.515, 0.0, 0.0};
    auto *atom = lmp->atom;
    for (int i = 0; i < atom->nlocal; ++i) {
        double arm[3], wxr[3];
        for (int k = 0; k < 3; ++k) arm[k] = atom->x[i][k] - centre[k];
        wxr[0] = W[1] * arm[2] - W[2] * arm[1];
        wxr[1] = W[2] * arm[0] - W[0] * arm[2];
        wxr[2] = W[0] * arm[1] - W[1] * arm[0];
        for (int k = 0; k < 3; ++k) {
            atom->v[i][k] = V[k] + wxr[k];
            atom->omega[i][k] = W[k];
        }
    }
    HIDE_OUTPUT([&] { command("run 0 post no"); });
    for (int tag = 1; tag <= 2; ++tag)
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(force_on(tag)[k], 0.0, 1e-10) << "atom " << tag;
            EXPECT_NEAR(torque_on(tag)[k], 0.0, 1e-10) << "atom " << tag;
        }

    // pure translation: no force at any step
    HIDE_OUTPUT([&] {
        command("velocity all set 0.3 -0.2 0.1");
        command("set group all omega 0 0 0");
        command("fix move all nve/sphere");
        command("run 100 post no");
    });
    for (int tag = 1; tag <= 2; ++tag)
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(force_on(tag)[k], 0.0, 1e-8);
}

TEST_F(BondEDEMTest, SingleReportsStrainForcesAndState)
{
    two_spheres(1.0, "edem", "1e6 5e5 1.5 1e9 0.5 0 0");
    HIDE_OUTPUT([&] {
        command("fix pull right move linear 0.01 0.002 0");
        command("compute bl all bond/local dist engpot force b1 b2 b3 b4");
        command("run 100 post no");
    });
    auto bl = lmp->modify->get_compute_by_id("bl");
    bl->compute_local();
    ASSERT_EQ(bl->size_local_rows, 1);
    const double *row = bl->array_local[0];
    const double r = row[0];
    EXPECT_NEAR(row[3], r / 1.0 - 1.0, 1e-12);     // strain
    EXPECT_NEAR(row[4], 1e6 * (1.0 - r), 1e-6);    // normal force, compression positive
    // the atom feels the same normal and tangential force
    const double *f2 = force_on(2);
    EXPECT_NEAR(std::hypot(f2[0], f2[1]), std::hypot(row[4], row[5]), 1e-6 * std::fabs(row[4]));
    EXPECT_EQ(row[6], 0.0);                        // intact
    EXPECT_NEAR(row[1], 0.5 * 1e6 * (r - 1) * (r - 1) + 0.5 * row[5] * row[5] / 5e5, 1e-9);
}

// normal (fx fy fz) plus tangential (b5 b6 b7) force of the pore spring on compute bond/local's
// first atom, plus (b8 b9 b10) the element spring's between touching bonded spheres (computed by
// the bond style, overlay/pair no), is the whole force on that atom, also when the bond is
// stored with the higher ID (newton bond on, created as 2 1), where the history's order and the
// caller's differ; apart, b8 b9 b10 are zero
class BondEDEMSingleTest : public BondEDEMTest {
protected:
    // two spheres `distance` apart, bonded in `order`, the element spring sliding (friction
    // 0.001) as the right one is dragged sideways; `free_left`: the left one moves too, pressed
    // against it, and the element spring's strong dashpots make the velocities at the end of a
    // step, which single() sees, give another force than the step's
    void run(double distance, const char *order, bool free_left, const std::string &extra = "")
    {
        two_spheres(distance, "edem break no", "1e6 5e5 1.5 1e9 0.5 0 0", "on", false);
        HIDE_OUTPUT([&] {
            command(std::string("create_bonds single/bond 1 ") + order + " special yes");
            command("pair_style edem");
            command("pair_coeff * * 1e8 4e7 0.001 1e5 1e5");
            command(std::string("fix pull right move linear ") + (free_left ? "0 1.0" : "0.01 0.002") + " 0");
            if (free_left) {    // pressed against the right one, so that they keep touching
                command("fix free left nve/sphere");
                command("fix press left addforce 1e5 0 0");
            }
            command("compute bl all bond/local force fx fy fz b5 b6 b7 b8 b9 b10");
            command("compute ids all property/local batom1");
            if (!extra.empty()) command(extra);
            command("run 100 post no");
        });
    }
};

TEST_F(BondEDEMSingleTest, AddsTheElementSpringOfTouchingElements)
{
    for (const char *order : {"1 2", "2 1"}) {
        for (double distance : {0.98, 1.0}) {
            run(distance, order, false);
            auto bl = lmp->modify->get_compute_by_id("bl");
            auto ids = lmp->modify->get_compute_by_id("ids");
            bl->compute_local();
            ids->compute_local();
            ASSERT_EQ(bl->size_local_rows, 1);
            const double *row = bl->array_local[0];
            const int first = static_cast<int>(ids->vector_local[0]);
            EXPECT_EQ(first, order[0] - '0');
            const double element = std::hypot(row[7], row[8], row[9]);
            for (int k = 0; k < 3; ++k)
                EXPECT_NEAR(row[1 + k] + row[4 + k] + row[7 + k], force_on(first)[k],
                            1e-9 * std::hypot(row[0], element))
                    << "order " << order << ", distance " << distance << ", component " << k;
            EXPECT_GT(std::hypot(row[4], row[5]), 1e-3 * std::fabs(row[0]));    // a real shear part
            if (distance < 1.0)
                EXPECT_GT(element, 10.0 * std::fabs(row[0]));    // the stiffer element spring
            else
                EXPECT_EQ(element, 0.0);
        }
    }
}

// the sliding element spring's force law caps its stored displacement; single() sees the
// velocities at the end of the step, not those of the step's forces, and must leave the history
// to the step: the same trajectory with and without the values computed at every step
TEST_F(BondEDEMSingleTest, LeavesTheHistoryAlone)
{
    for (const char *order : {"1 2", "2 1"}) {
        run(0.98, order, true);
        const std::vector<double> unread(lmp->atom->x[lmp->atom->map(1)],
                                         lmp->atom->x[lmp->atom->map(1)] + 3);
        run(0.98, order, true, "dump every all local 1 /dev/null c_bl[*]");
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(lmp->atom->x[lmp->atom->map(1)][k], unread[k])
                << "order " << order << ", component " << k;
        EXPECT_GT(std::fabs(unread[1]), 0.0);    // dragged along by the sliding contact
    }
}

// Three spheres in a row, 1 apart (diameter 1, mass m = 1000 pi / 6), joined by kn = 1e6,
// ks = 5e5 with their contact points at l = 1/2, I = m / 10: the tangential-rotational modes of
// the two springs b_a (u, theta) have the Gram matrix ks [b_a . M^-1 b_b] = (ks / m) [[7, 1.5],
// [1.5, 7]] (u of the middle sphere enters the two with opposite signs, its rotation with the
// same), so omega_max^2 = 8.5 ks / m, above the normal 3 kn / m. The check errs above 2 /
// omega_max, warns within 10 % of it and is silent below. Between touching bonded spheres the
// element springs count: with kn_e = 1e8 two spheres 0.98 apart have omega^2 = (kn + kn_e) 2 / m.
// the first `decimals` decimals of a positive value as the log prints it (truncated, not
// rounded: the printed value has more)
std::string leading_decimals(double value, int decimals)
{
    const double unit = std::pow(10.0, decimals);
    return fmt::format("{:.{}f}", std::floor(value * unit) / unit, decimals);
}

TEST_F(BondEDEMTest, TimeStepAboveTheStabilityLimitIsCaught)
{
    const double m = 1000.0 * M_PI / 6.0;
    const double limit = 2.0 / std::sqrt(8.5 * 5e5 / m);
    ASSERT_GT(8.5 * 5e5, 3.0 * 1e6);
    auto three_spheres = [&]() {
        two_spheres(1.0, "edem", "1e6 5e5 1.5 1e9 0.5 0 0", "off", false);
        HIDE_OUTPUT([&] {
            command("create_atoms 1 single 2.0 0 0");
            command("set group all diameter 1.0");
            command("set group all density 1000");
            command("create_pore_springs all all 1 1.05");
        });
    };
    auto setup_output = [&](double dt) {
        HIDE_OUTPUT([&] { command("timestep " + std::to_string(dt)); });
        ::testing::internal::CaptureStdout();
        command("run 1 post no");
        return ::testing::internal::GetCapturedStdout();
    };

    three_spheres();
    HIDE_OUTPUT([&] { command("timestep " + std::to_string(1.01 * limit)); });
    TEST_FAILURE(fmt::format(".*bond_style edem: timestep {}.* exceeds the stability limit "
                             "{}.* of the springs and contacts.*reduce the timestep.*",
                             leading_decimals(1.01 * limit, 5), leading_decimals(limit, 7)),
                 command("run 1 post no"););
    three_spheres();
    EXPECT_THAT(setup_output(0.95 * limit),
                ::testing::ContainsRegex("WARNING: bond_style edem: timestep .* is within 10 % of "
                                         "the stability limit"));
    three_spheres();
    const std::string quiet = setup_output(0.85 * limit);
    EXPECT_THAT(quiet, ::testing::Not(::testing::HasSubstr("is within")));
    EXPECT_THAT(quiet, ::testing::ContainsRegex(fmt::format(
                           "stability limit of the time step {}.*timestep .* is 0.85 of it",
                           leading_decimals(limit, 5))));

    two_spheres(0.98, "edem", "1e6 5e5 1.5 1e9 0.5 0 0");
    HIDE_OUTPUT([&] {
        command("pair_style edem");
        command("pair_coeff * * 1e8 1e3 0.5 0 0");
        command("timestep " + std::to_string(1.01 * 2.0 / std::sqrt((1e6 + 1e8) * 2.0 / m)));
    });
    TEST_FAILURE(fmt::format(".*exceeds the stability limit {}.*",
                             leading_decimals(2.0 / std::sqrt((1e6 + 1e8) * 2.0 / m), 8)),
                 command("run 1 post no"););
}

TEST_F(BondEDEMTest, TimeStepAboveTheDashpotsStabilityLimitIsCaught)
{
    // velocity Verlet with the dashpot on the half-step velocity is stable for
    // dt < 4 / (c + sqrt(c^2 + 4 omega^2)), c = gamma w, omega^2 = k w: normal w = 2/m, tangential
    // w = 2/m + 2 l^2/I = 7/m (l = r)
    const double m = 1000.0 * M_PI / 6.0, gamma_n = 2e5, gamma_s = 1e3;
    auto limit = [](double omega2, double rate) {
        return 4.0 / (rate + std::sqrt(rate * rate + 4.0 * omega2));
    };
    const double normal = limit(1e6 * 2.0 / m, gamma_n * 2.0 / m),
                 tangential = limit(5e5 * 7.0 / m, gamma_s * 7.0 / m);
    ASSERT_LT(normal, tangential);    // the normal dashpot decides
    ASSERT_LT(normal, 0.5 * 2.0 / std::sqrt(5e5 * 7.0 / m));    // far below the springs' own limit
    for (double factor : {1.01, 0.98}) {
        two_spheres(1.0, "edem", "1e6 5e5 1.5 1e9 0.5 2e5 1e3");
        HIDE_OUTPUT([&] { command("timestep " + std::to_string(factor * normal)); });
        if (factor > 1.0) {
            TEST_FAILURE(fmt::format(".*bond_style edem: timestep .* exceeds the stability limit "
                                     "{}.*damping rate {:.5g}.*",
                                     leading_decimals(normal, 8), gamma_n * 2.0 / m),
                         command("run 1 post no"););
        } else {
            // two elements alone, set moving against each other and sideways: stable up to the
            // limit itself, so the dashpots only take energy out
            HIDE_OUTPUT([&] {
                command("fix integrate all nve/sphere");
                command("velocity right set 1e-3 5e-4 0");
            });
            ::testing::internal::CaptureStdout();
            command("run 100 post no");
            const std::string output = ::testing::internal::GetCapturedStdout();
            EXPECT_THAT(output, ::testing::Not(::testing::HasSubstr("ERROR")));
            EXPECT_THAT(output, ::testing::HasSubstr("is within 10 % of the stability limit"));
            const double *v1 = lmp->atom->v[lmp->atom->map(1)], *v2 = lmp->atom->v[lmp->atom->map(2)];
            EXPECT_LT(std::hypot(v2[0] - v1[0], v2[1] - v1[1], v2[2] - v1[2]), std::hypot(1e-3, 5e-4));
        }
    }
    // dashpots of 1e9 at dt 1e-4: the damping rate times the step is 380, far beyond 2
    two_spheres(1.0, "edem", "1e6 5e5 1.01 1e3 0.4 1e9 1e9");
    HIDE_OUTPUT([&] { command("timestep 1e-4"); });
    TEST_FAILURE(".*bond_style edem: timestep 0.0001 exceeds the stability limit.*dashpots.*",
                 command("run 1 post no"););
}

// Elements at the same place have no direction for a spring or a contact: an error naming the
// atoms, never NaN forces.
TEST_F(BondEDEMTest, CoincidentElementsAreAnError)
{
    two_spheres(0.0, "edem", "1e6 5e5 1.5 1e9 0.5 0 0", "off", false);
    TEST_FAILURE(".*create_pore_springs: atoms 1 and 2 coincide \\(distance 0\\).*",
                 command("create_pore_springs all all 1 1.05"););
    HIDE_OUTPUT([&] {
        command("pair_style edem");
        command("pair_coeff * * 1e6 5e5 0.5 0 0");
    });
    TEST_FAILURE(".*pair_style edem: atoms 1 and 2 are at the same place.*", command("run 1 post no"););
    two_spheres(0.0, "edem", "1e6 5e5 1.5 1e9 0.5 0 0", "off", false);
    HIDE_OUTPUT([&] { command("create_bonds single/bond 1 1 2"); });
    TEST_FAILURE(".*bond_style edem: the elements of the spring between atoms 1 and 2 are at the same place.*",
                 command("run 1 post no"););
}

TEST_F(BondEDEMTest, BadInputGivesErrorsNamingTheProblem)
{
    two_spheres(1.0, "edem", "1e6 5e5 1.01 100 0.5 0 0");
    TEST_FAILURE(".*bond_coeff 1 for bond style edem: crush = -1 must be > 0 \\(the spring is "
                 "crushed when its compressive force exceeds crush\\).*",
                 command("bond_coeff 1 1e6 5e5 1.01 100 0.5 0 0 crush -1"););
    TEST_FAILURE(".*bond_coeff 1 for bond style edem: steel_k = 1000 needs steel_yield > 0.*",
                 command("bond_coeff 1 1e6 5e5 1.01 100 0.5 0 0 steel_k 1e3"););
    TEST_FAILURE(".*bond_coeff 1 for bond style edem: steel_yield = 50 needs steel_k > 0.*",
                 command("bond_coeff 1 1e6 5e5 1.01 100 0.5 0 0 steel_yield 50"););
    TEST_FAILURE(".*bond_coeff 1 for bond style edem: steel_strain = 0.1 needs steel_k and "
                 "steel_yield \\(no bars to rupture\\).*",
                 command("bond_coeff 1 1e6 5e5 1.01 100 0.5 0 0 steel_strain 0.1"););
    TEST_FAILURE(".*bond_coeff 1 for bond style edem: unknown keyword bogus.*",
                 command("bond_coeff 1 1e6 5e5 1.01 100 0.5 0 0 bogus 1"););
    TEST_FAILURE(".*bond_coeff 1 for bond style edem: keyword crush needs a value.*",
                 command("bond_coeff 1 1e6 5e5 1.01 100 0.5 0 0 crush"););
    TEST_FAILURE(".*bond_coeff for bond style edem: expected 8 values.*optional keywords \\(crush steel_k "
                 "steel_yield steel_strain crack_mu slip_weakening\\).*found 7.*",
                 command("bond_coeff 1 1e6 5e5 1.01 100 0.5 0"););
    TEST_FAILURE(".*bond_coeff 1 for bond style edem: kn = -1 must be > 0.*",
                 command("bond_coeff 1 -1 5e5 1.01 100 0.5 0 0"););
    TEST_FAILURE(".*bond_coeff 1 for bond style edem: ks = -5 must be >= 0.*",
                 command("bond_coeff 1 1e6 -5 1.01 100 0.5 0 0"););
    TEST_FAILURE(".*bond_coeff 1 for bond style edem: beta = 1.0 must be > 1.*",
                 command("bond_coeff 1 1e6 5e5 1.0 100 0.5 0 0"););
    TEST_FAILURE(".*bond_coeff 1 for bond style edem: beta = 0.5 must be > 1.*",
                 command("bond_coeff 1 1e6 5e5 0.5 100 0.5 0 0"););
    TEST_FAILURE(".*bond_coeff 1 for bond style edem: crack_mu = -0.2 must be >= 0 \\(the friction "
                 "of a cracked spring's faces\\).*",
                 command("bond_coeff 1 1e6 5e5 1.01 100 0.5 0 0 crack_mu -0.2"););
    TEST_FAILURE(".*bond_coeff 1 for bond style edem: slip_weakening = -1e-3 must be >= 0 \\(the "
                 "slip over which a sliding spring loses its cohesion\\).*",
                 command("bond_coeff 1 1e6 5e5 1.01 100 0.5 0 0 slip_weakening -1e-3"););
    TEST_FAILURE(".*bond_coeff 1 for bond style edem: mu = -0.1 must be >= 0.*",
                 command("bond_coeff 1 1e6 5e5 1.01 100 -0.1 0 0"););
    TEST_FAILURE(".*Numeric index 3 is out of bounds \\(1-2\\).*",
                 command("bond_coeff 3 1e6 5e5 1.01 100 0.5 0 0"););
    TEST_FAILURE(".*Expected floating point parameter instead of 'abc'.*",
                 command("bond_coeff 1 abc 5e5 1.01 100 0.5 0 0"););
    TEST_FAILURE(".*create_pore_springs: bond type 3 is out of range 1-2.*",
                 command("create_pore_springs all all 3 1.05"););
    TEST_FAILURE(".*create_pore_springs: alpha -1 must be > 0.*",
                 command("create_pore_springs all all 1 -1"););
    TEST_FAILURE(".*create_pore_springs: group nowhere does not exist.*",
                 command("create_pore_springs all nowhere 1 1.05"););
    TEST_FAILURE(".*create_pore_springs: alpha \\(2 r_max\\) = 3 exceeds the neighbor cutoff 2.5.*",
                 command("create_pore_springs all all 1 3.0"););
    TEST_FAILURE(".*bond_style edem: unknown keyword bogus.*", command("bond_style edem bogus yes"););
    TEST_FAILURE(".*bond_style edem: keyword remove needs two-stage yes.*",
                 command("bond_style edem remove 2.0"););
    TEST_FAILURE(".*bond_style edem: remove 0.9 must be > 1.*",
                 command("bond_style edem two-stage yes remove 0.9"););
    TEST_FAILURE(".*bond_style edem store/local: no values to record.*",
                 command("bond_style edem store/local fail 10 bogus"););
    TEST_FAILURE(".*Illegal bond_style edem two-stage command: missing argument.*",
                 command("bond_style edem two-stage"););
}

TEST_F(BondEDEMTest, RestartSettingsOfAnEarlierHistoryLayoutAreAnError)
{
    two_spheres(1.0, "edem two-stage yes", "1e6 5e5 1.01 100 0.5 0 0");
    auto *bond = lmp->force->bond;
    // this version's settings read back
    FILE *fp = tmpfile();
    bond->write_restart_settings(fp);
    rewind(fp);
    bond->read_restart_settings(fp);
    fclose(fp);
    // the settings as files before 2026-12-12 began: two-stage, break, log frequency, values
    fp = tmpfile();
    const int flags[4] = {1, 1, 0, 0}, nid = 0;
    const double remove = 1.5;
    fwrite(flags, sizeof(int), 4, fp);
    fwrite(&remove, sizeof(double), 1, fp);
    fwrite(&nid, sizeof(int), 1, fp);
    rewind(fp);
    TEST_FAILURE(".*bond_style edem: the restart file was written by an earlier version \\(5 "
                 "values per spring, no list of coefficients\\): it cannot be read or converted.*",
                 bond->read_restart_settings(fp););
    fclose(fp);
    // the settings of 12 Dec 2026 began with -8, the history layout
    fp = tmpfile();
    const int layout = -8;
    fwrite(&layout, sizeof(int), 1, fp);
    fwrite(flags, sizeof(int), 4, fp);
    rewind(fp);
    TEST_FAILURE(".*bond_style edem: the restart file was written by an earlier version \\(8 "
                 "values per spring.*", bond->read_restart_settings(fp););
    fclose(fp);
}

TEST_F(BondEDEMTest, FailureCountsHeldByAnotherFixAreAnError)
{
    two_spheres(1.0, "edem", "1e6 5e5 1.01 100 0.5 0 0", "off", false);
    HIDE_OUTPUT([&] { command("fix mine all property/atom i_edem_tension_failures"); });
    TEST_FAILURE(".*bond_style edem: the per-atom integer vector i_edem_shear_failures is missing or "
                 "of another kind.*",
                 command("run 0 post no"););
}

TEST_F(BondEDEMTest, RestartSettingsWithOtherCoefficientsOrCriteriaAreAnError)
{
    two_spheres(1.0, "edem", "1e6 5e5 1.01 100 0.5 0 0");
    auto *bond = lmp->force->bond;
    // a file whose coefficient list lacks crush (as if written by a version without it)
    const std::string other = "bond_style edem restart version 2: 8 history values per spring; "
                              "coefficients kn ks beta C mu gamma_n gamma_s; failure criteria "
                              "tension shear";
    FILE *fp = tmpfile();
    const int marker = -2026, length = static_cast<int>(other.size());
    fwrite(&marker, sizeof(int), 1, fp);
    fwrite(&length, sizeof(int), 1, fp);
    fwrite(other.data(), sizeof(char), other.size(), fp);
    rewind(fp);
    TEST_FAILURE(".*bond_style edem: the restart file holds \"bond_style edem restart version 2: 8 "
                 "history values per spring; coefficients kn ks beta C mu gamma_n gamma_s; failure "
                 "criteria tension shear\", this version reads \".*coefficients kn ks beta C mu "
                 "gamma_n gamma_s crush steel_k steel_yield steel_strain crack_mu slip_weakening; failure "
                 "criteria tension shear "
                 "crushing\".*",
                 bond->read_restart_settings(fp););
    fclose(fp);
}

TEST_F(BondEDEMTest, SettingsTheStyleCannotUseAreErrors)
{
    two_spheres(1.0, "edem", "1e6 5e5 1.01 100 0.5 0 0");
    HIDE_OUTPUT([&] { command("comm_modify vel no"); });
    TEST_FAILURE(".*bond_style edem requires ghost atoms to store velocity: use comm_modify vel yes.*",
                 command("run 0 post no"););
    HIDE_OUTPUT([&] { command("comm_modify vel yes"); });
    HIDE_OUTPUT([&] { command("special_bonds lj/coul 1 1 1"); });
    TEST_FAILURE(".*bond_style edem: with overlay/pair no \\(the default\\) the bond style computes "
                 "the element springs between bonded elements and the pair style must skip "
                 "bonded pairs: use special_bonds lj 0 1 1 coul 1 1 1.*",
                 command("run 0 post no"););
    HIDE_OUTPUT([&] { command("bond_style edem overlay/pair yes"); });
    HIDE_OUTPUT([&] { command("bond_coeff * 1e6 5e5 1.01 100 0.5 0 0"); });
    HIDE_OUTPUT([&] { command("special_bonds lj 0 1 1 coul 1 1 1"); });
    TEST_FAILURE(".*bond_style edem: with overlay/pair yes the pair style computes the element "
                 "springs between bonded elements: use special_bonds lj/coul 1 1 1.*",
                 command("run 0 post no"););

    two_spheres(1.0, "edem", "1e6 5e5 1.01 100 0.5 0 0");
    HIDE_OUTPUT([&] {
        command("pair_style hybrid/overlay edem zero 2.0");
        command("pair_coeff * * edem 1e6 5e5 0.5 0 0");
        command("pair_coeff * * zero");
    });
    TEST_FAILURE(".*bond_style edem: pair_style edem inside pair_style hybrid/overlay needs overlay/pair "
                 "yes \\(and special_bonds lj/coul 1 1 1\\).*",
                 command("run 0 post no"););

    two_spheres(1.0, "edem", "1e6 5e5 1.01 100 0.5 0 0", "on", false);
    TEST_FAILURE(".*bond_style edem with break yes requires newton bond off.*",
                 command("create_pore_springs all all 1 1.05"););

    HIDE_OUTPUT([&] {
        command("clear");
        command("atom_style bond");
        command("newton on off");
        command("region box block -5 5 -5 5 -5 5");
        command("create_box 1 box bond/types 1 extra/bond/per/atom 2");
        command("create_atoms 1 single 0 0 0");
        command("mass 1 1.0");
        command("pair_style zero 2.0");
        command("pair_coeff * *");
        command("special_bonds lj 0 1 1 coul 1 1 1");
        command("comm_modify vel yes");
        command("bond_style edem");
        command("bond_coeff 1 1e6 5e5 1.01 100 0.5 0 0");
    });
    TEST_FAILURE(".*bond_style edem requires atoms with radius, omega and torque.*",
                 command("run 0 post no"););
    TEST_FAILURE(".*create_pore_springs requires atoms with a radius.*",
                 command("create_pore_springs all all 1 1.05"););

    HIDE_OUTPUT([&] {
        command("clear");
        command("atom_style sphere");
        command("region box block -5 5 -5 5 -5 5");
        command("create_box 1 box");
    });
    TEST_FAILURE(".*Bond_style command when no bonds allowed.*", command("bond_style edem"););
    TEST_FAILURE(".*create_pore_springs requires an atom style with bonds.*",
                 command("create_pore_springs all all 1 1.05"););
}

TEST_F(BondEDEMTest, RestartKeepsNaturalLengthHistoryAndSettings)
{
    two_spheres(1.0, "edem two-stage yes remove 1.4 store/local fail 1 time cause",
                "1e6 5e5 1.5 300 0.4 10 20");
    HIDE_OUTPUT([&] {
        command("bond_coeff 2 1e6 5e5 1.5 300 0.4 10 20 crush 2.5e4");
        command("fix slide right move linear 0.001 0.002 -0.001");
        command("run 50 post no");
        command("write_restart bond.restart");
        command("run 50 post no");
    });
    const double f_ref[3] = {force_on(2)[0], force_on(2)[1], force_on(2)[2]};
    ASSERT_GT(std::fabs(f_ref[1]), 0.0);    // tangential history is in play

    HIDE_OUTPUT([&] {
        command("clear");
        command("read_restart bond.restart");
        command("pair_coeff * *");
        command("fix slide right move linear 0.001 0.002 -0.001");
        command("run 50 post no");
    });
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(f_ref[k], force_on(2)[k]);
    EXPECT_NE(fix("fail"), nullptr);    // the failure log is defined again from the restart
    int dim = 0;
    const auto *crush = static_cast<double *>(lmp->force->bond->extract("crush", dim));
    EXPECT_TRUE(std::isinf(crush[1]));
    EXPECT_EQ(crush[2], 2.5e4);
}

TEST_F(BondEDEMTest, MinimizeRelaxesTheSpringAsFirstRunAndAfterARestart)
{
    // minimize used to find no per-bond history (FixBondHistory follows only runs' neighbor
    // lists) and crashed; the spring pulls a displaced element back to its natural length
    two_spheres(1.0, "edem", "1e6 5e5 1.01 100 0.5 0 0");
    auto distance = [&]() {
        return lmp->atom->x[lmp->atom->map(2)][0] - lmp->atom->x[lmp->atom->map(1)][0];
    };
    HIDE_OUTPUT([&] { command("minimize 0 1e-10 100 1000"); });
    EXPECT_NEAR(distance(), 1.0, 1e-12);
    HIDE_OUTPUT([&] {
        command("displace_atoms right move 0.004 0 0");
        command("minimize 0 1e-10 1000 10000");
    });
    EXPECT_NEAR(distance(), 1.0, 1e-6);
    EXPECT_EQ(springs(0), 1.0);
    HIDE_OUTPUT([&] {
        command("write_restart minimize.restart");
        command("clear");
        command("read_restart minimize.restart");
        command("pair_coeff * *");
        command("compute springs all edem/springs");
        command("set atom 2 x 0.997");    // displace_atoms waits for a run after read_restart
        command("minimize 0 1e-10 1000 10000");
    });
    // after a restart too; and the line search's trial states (some far past beta R0) break no
    // spring: springs fail in runs only
    EXPECT_NEAR(distance(), 1.0, 1e-6);
    EXPECT_EQ(springs(0), 1.0);
    EXPECT_EQ(springs(2) + springs(3), 0.0);
}

TEST_F(BondEDEMTest, ADataFileCarriesTheRemainingSpringsAsANewUnloadedStructure)
{
    // write_data after failures, read_data in a new system: the springs that are left come
    // back as intact, unloaded springs; the failure counts and the history stay behind (the
    // data file used to hold a section that read_data could not read)
    two_spheres(1.0, "edem", "1e6 5e5 1.01 100 0.5 0 0", "off", false);
    HIDE_OUTPUT([&] {
        command("create_atoms 1 single 2.0 0 0");
        command("set group all diameter 1.0");
        command("set group all density 1000");
        command("create_pore_springs all all 1 1.05");    // 1-2 and 2-3
        command("group end id 3");
        command("fix pull end move linear 0.02 0 0");
        command("fix hold left move linear 0 0 0");
        command("fix integrate right nve/sphere");
        command("run 1500 post no");    // one of the two springs fails (the tension cut-off)
        command("write_data edem.data");
    });
    EXPECT_EQ(springs(0), 1.0);
    EXPECT_EQ(springs(2) + springs(3), 1.0);
    HIDE_OUTPUT([&] {
        command("clear");
        command("units si");
        command("atom_style bpm/sphere");
        command("atom_modify map array");
        command("newton on off");
        command("comm_modify vel yes");
        command("special_bonds lj 0 1 1 coul 1 1 1");
        command("pair_style zero 2.0");
        command("read_data edem.data extra/bond/per/atom 4 extra/special/per/atom 10");
        command("pair_coeff * *");
        command("neighbor 0.5 bin");
        command("bond_style edem");
        command("bond_coeff * 1e6 5e5 1.01 100 0.5 0 0");
        command("compute springs all edem/springs");
        command("run 0 post no");
    });
    EXPECT_EQ(springs(0), 1.0);    // the spring that was left, intact
    EXPECT_EQ(springs(2) + springs(3), 0.0);    // no failure counted
    EXPECT_NEAR(lmp->force->bond->energy, 0.0, 1e-12);    // at its natural length
}

TEST_F(BondEDEMTest, DisksIn2dFailByTensionAtBetaR0)
{
    HIDE_OUTPUT([&] {
        command("clear");
        command("dimension 2");
        command("units si");
        command("atom_style bpm/sphere");
        command("atom_modify map array");
        command("boundary f f p");
        command("newton on off");
        command("comm_modify vel yes");
        command("region box block -5 5 -5 5 -0.5 0.5");
        command("create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 10");
        command("create_atoms 1 single 0 0 0");
        command("create_atoms 1 single 1.0 0 0");
        command("set group all diameter 1.0");
        command("set group all density 1000");
        command("pair_style zero 2.0");
        command("pair_coeff * *");
        command("neighbor 0.5 bin");
        command("special_bonds lj 0 1 1 coul 1 1 1");
        command("bond_style edem store/local fail 600 time cause");
        command("bond_coeff 1 1e6 5e5 1.01 1e9 0.5 0 0");
        command("create_pore_springs all all 1 1.05");
        command("group right id 2");
        command("fix pull right move linear 0.02 0.001 0");
        command("compute springs all edem/springs");
        command("timestep 1e-3");
        command("run 600 post no");
    });
    auto log = fix("fail");
    ASSERT_EQ(log->size_local_rows, 1);
    // R = |(0.02, 0.001) t + (1, 0)| first exceeds 1.01 near t = 0.4988 s
    EXPECT_NEAR(log->array_local[0][0] * 1e-3, 0.4988, 2e-3);
    EXPECT_EQ(log->array_local[0][1], 1);
    EXPECT_EQ(springs(2), 1.0);
}
