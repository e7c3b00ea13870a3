/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

// Tests of pair_style edem through the LAMMPS C++ API: the restitution of a head-on collision,
// sliding and sticking on a slope, the composite stiffness with a pore spring, single(), the
// rolling resistance's spring and slider, and error messages for bad input.
#include "atom.h"
#include "compute.h"
#include "force.h"
#include "pair.h"
#include "modify.h"

#include "../testing/core.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace {

constexpr double PI = 3.14159265358979323846;

// Restitution of the linear spring-dashpot whose contact ends when the (never attractive)
// force reaches zero: overlap d = A exp(-a t) sin(wd t); kn d + gamma d' = 0 at
// wd t* = pi - atan(2 z sqrt(1 - z^2) / (1 - 2 z^2)); e = |d'(t*)| / d'(0).
double restitution(double kn, double gamma, double meff)
{
    const double w0 = std::sqrt(kn / meff), z = gamma / (2.0 * std::sqrt(kn * meff));
    const double wd = w0 * std::sqrt(1.0 - z * z), a = z * w0;
    const double phase = PI - std::atan2(2.0 * z * std::sqrt(1.0 - z * z), 1.0 - 2.0 * z * z);
    const double t = phase / wd;
    return std::exp(-a * t) * std::fabs(wd * std::cos(phase) - a * std::sin(phase)) / wd;
}

}    // namespace

class PairEDEMTest : public LAMMPSTest {
protected:
    // two unit spheres (density 1000) approaching along x at speed v each; with disks = true
    // two disks in 2d (mass per unit thickness rho pi r^2)
    void collision(const std::string &coeff, double v, bool disks = false)
    {
        HIDE_OUTPUT([&] {
            if (disks) command("dimension 2");
            command("units si");
            command("atom_style sphere");
            command("atom_modify map array");
            command(disks ? "boundary f f p" : "boundary f f f");
            command("comm_modify vel yes");
            command(disks ? "region box block -5 5 -5 5 -0.5 0.5" : "region box block -5 5 -5 5 -5 5");
            command("create_box 1 box");
            command("create_atoms 1 single -0.6 0 0");
            command("create_atoms 1 single 0.6 0 0");
            command("set group all diameter 1.0");
            command(disks ? "set group all density/disc 1000" : "set group all density 1000");
            command("pair_style edem");
            command("pair_coeff 1 1 " + coeff);
            command("neighbor 0.5 bin");
            command("neigh_modify delay 0");
            command("group left id 1");
            command("group right id 2");
            command(fmt::format("velocity left set {} 0 0", v));
            command(fmt::format("velocity right set {} 0 0", -v));
            command(disks ? "fix move all nve/sphere disc" : "fix move all nve/sphere");
            if (disks) command("fix plane all enforce2d");
            command("timestep 1e-5");
        });
    }

    double *v_of(int tag) { return lmp->atom->v[lmp->atom->map(tag)]; }
};

TEST_F(PairEDEMTest, HeadOnCollisionGivesTheSpringDashpotRestitution)
{
    const double kn = 1e6, mass = 1000.0 * PI / 6.0, v = 1.0;
    for (double gamma : {0.0, 2000.0, 8000.0}) {
        HIDE_OUTPUT([&] { command("clear"); });
        collision(fmt::format("{} 5e5 0.5 {} 0", kn, gamma), v);
        HIDE_OUTPUT([&] { command("run 25000 post no"); });    // approach, contact, separate
        const double e = (v_of(2)[0] - v_of(1)[0]) / (2 * v);
        EXPECT_NEAR(e, restitution(kn, gamma, 0.5 * mass), 2e-3) << "gamma_n = " << gamma;
        EXPECT_NEAR(v_of(1)[1], 0.0, 1e-12);
    }
}

TEST_F(PairEDEMTest, BlockSlidesOnASlopeOnlyWhenTanThetaExceedsMu)
{
    // a non-rotating sphere (fix nve) on top of a huge fixed sphere: a flat floor
    const double mu = 0.5, g = 9.81;
    for (double tan_theta : {0.8 * mu, 1.2 * mu}) {
        const double theta = std::atan(tan_theta);
        HIDE_OUTPUT([&] {
            command("clear");
            command("units si");
            command("atom_style sphere");
            command("atom_modify map array");
            command("boundary s s s");
            command("comm_modify vel yes");
            command("region box block -5 5 -5 5 -2001 2");
            command("create_box 2 box");
            command("create_atoms 1 single 0 0 0.4999");
            command("create_atoms 2 single 0 0 -1000.0");
            command("set type 1 diameter 1.0");
            command("set type 2 diameter 2000.0");
            command("set group all density 1000");
            command("pair_style edem");
            command("pair_coeff * * 1e6 5e5 0.5 2e4 1e4");
            command("neighbor 0.5 nsq");    // no bins: the floor's cutoff is huge
            command("group block type 1");
            command("fix move block nve");
            command(fmt::format("fix weight block gravity {} vector {} 0 {}", g, std::sin(theta),
                                -std::cos(theta)));
            command("timestep 1e-4");
            command("run 5000 post no");    // settle (0.5 s)
        });
        const double v_settled = v_of(1)[0];
        HIDE_OUTPUT([&] { command("run 5000 post no"); });    // another 0.5 s
        const double accel = (v_of(1)[0] - v_settled) / 0.5;
        if (tan_theta < mu) {
            EXPECT_NEAR(v_of(1)[0], 0.0, 1e-4);    // sticks
        } else {
            const double expected = g * (std::sin(theta) - mu * std::cos(theta));
            EXPECT_NEAR(accel, expected, 0.01 * expected);    // slides
        }
    }
}

TEST_F(PairEDEMTest, ElementAndPoreSpringAddUpInCompression)
{
    // eq. 9a of "Three dimensional extended distinct element method applied to bridge collapse
    // analysis": K_N = k_en + k_pn for bonded elements pressed together, whether the bond
    // style computes the element spring (overlay/pair no, the default) or the pair style does
    const std::pair<const char *, const char *> ways[] = {
        {"lj 0 1 1 coul 1 1 1", "edem"}, {"lj/coul 1 1 1", "edem overlay/pair yes"}};
    for (const auto &way : ways) {
        HIDE_OUTPUT([&] {
            command("clear");
            command("units si");
            command("atom_style bpm/sphere");
            command("atom_modify map array");
            command("boundary f f f");
            command("newton on off");
            command("comm_modify vel yes");
            command("region box block -5 5 -5 5 -5 5");
            command("create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 10");
            command("create_atoms 1 single 0 0 0");
            command("create_atoms 1 single 1.0 0 0");
            command("set group all diameter 1.0");
            command("set group all density 1000");
            command(std::string("special_bonds ") + way.first);
            command("pair_style edem");
            command("pair_coeff 1 1 3e5 1e5 0.5 0 0");
            command("neighbor 0.5 bin");
            command(std::string("bond_style ") + way.second);
            command("bond_coeff 1 7e5 2e5 1.5 1e9 0.5 0 0");
            command("create_pore_springs all all 1 1.01");
            command("run 0 post no");    // natural length 1.0
            command("set atom 2 x 0.99");
            command("run 0 post no");
        });
        EXPECT_NEAR(lmp->atom->f[lmp->atom->map(2)][0], (3e5 + 7e5) * 0.01, 1e-6) << way.second;
        HIDE_OUTPUT([&] {
            command("set atom 2 x 1.01");    // in tension only the pore spring acts
            command("run 0 post no");
        });
        EXPECT_NEAR(lmp->atom->f[lmp->atom->map(2)][0], -7e5 * 0.01, 1e-6) << way.second;
    }
}

TEST_F(PairEDEMTest, SingleMatchesTheForceOnTheAtoms)
{
    // no dashpots: the force of a step is computed with half-step velocities, single() after
    // the step with full-step ones
    collision("1e6 5e5 0.5 0 0", 1.0);
    HIDE_OUTPUT([&] {
        command("velocity right set -1.0 0.5 0");
        command("compute pl all pair/local dist eng force p1 p2 p3");
        command("run 11000 post no");    // in contact
    });
    auto pl = lmp->modify->get_compute_by_id("pl");
    pl->compute_local();
    ASSERT_EQ(pl->size_local_rows, 1);
    const double *row = pl->array_local[0];
    const double *f = lmp->atom->f[lmp->atom->map(2)];
    EXPECT_GT(row[5], 0.0);                          // overlap
    EXPECT_NEAR(row[5], 1.0 - row[0], 1e-12);
    EXPECT_NEAR(row[3], row[2], 1e-9);               // normal force, both ways
    EXPECT_NEAR(std::hypot(f[0], f[1]), std::hypot(row[3], row[4]), 1e-6 * row[3]);
}

// Two unit spheres (density 1000) held in place with an overlap of 0.01 (normal force
// 1e6 x 0.01), the first spinning at w0 about z, no tangential spring: only the rolling couple
// acts between their spins.
class RollingTest : public PairEDEMTest {
protected:
    void spinning_pair(double k_roll, double mu_roll, double w0)
    {
        HIDE_OUTPUT([&] {
            command("units si");
            command("atom_style sphere");
            command("atom_modify map array");
            command("boundary f f f");
            command("comm_modify vel yes");
            command("region box block -5 5 -5 5 -5 5");
            command("create_box 1 box");
            command("create_atoms 1 single 0 0 0");
            command("create_atoms 1 single 0.99 0 0");
            command("set group all diameter 1.0");
            command("set group all density 1000");
            command("pair_style edem");
            command(fmt::format("pair_coeff 1 1 1e6 0 0.5 0 0 rolling {} 0 {}", k_roll, mu_roll));
            command("neighbor 0.5 bin");
            command("fix move all nve/sphere");
            command("fix hold all setforce 0 0 0");    // the centres stay; the torques act
            command(fmt::format("set atom 1 omega 0 0 {}", w0));
            command("timestep 1e-5");
        });
    }
    double spin(int tag) { return lmp->atom->omega[lmp->atom->map(tag)][2]; }
    static constexpr double INERTIA = 0.4 * (1000.0 * PI / 6.0) * 0.25;    // 2/5 m r^2
    static constexpr double R_EFF = 0.25;                                  // r r / (r + r)
};

TEST_F(RollingTest, RollingSpringExchangesTheSpinsAtItsFrequency)
{
    // I w_i' = -K (th_i - th_j), I w_j' = +K (th_i - th_j), K = k_r R_eff^2: the relative
    // angle oscillates at w = sqrt(2 K / I) and w_i = w0 (1 + cos w t) / 2; at t = pi / w the
    // first sphere has handed all its spin to the second
    const double k_roll = 1e6, w0 = 0.1;
    const double w = std::sqrt(2.0 * k_roll * R_EFF * R_EFF / INERTIA);
    spinning_pair(k_roll, 1e3, w0);
    const int steps = static_cast<int>(std::lround(PI / w / 1e-5));
    HIDE_OUTPUT([&] { command(fmt::format("run {} post no", steps)); });
    EXPECT_NEAR(spin(1), 0.0, 2e-3 * w0);
    EXPECT_NEAR(spin(2), w0, 2e-3 * w0);
    EXPECT_NEAR(spin(1) + spin(2), w0, 1e-12);    // a couple: angular momentum is kept
}

TEST_F(RollingTest, RollingSliderCapsTheCoupleAtMuRTimesTheNormalForce)
{
    // sliding: the couple is R_eff mu_r Fn, so the relative spin falls at 2 R_eff mu_r Fn / I
    const double mu_roll = 0.01, fn = 1e6 * 0.01, w0 = 1.0, t = 0.5;
    spinning_pair(1e6, mu_roll, w0);
    HIDE_OUTPUT([&] { command("run 50000 post no"); });
    const double expected = w0 - 2.0 * R_EFF * mu_roll * fn / INERTIA * t;
    EXPECT_NEAR(spin(1) - spin(2), expected, 2e-3 * w0);
    EXPECT_NEAR(spin(1) + spin(2), w0, 1e-12);
}

TEST_F(RollingTest, RollingHistoryKeepsItsSignWhenThePairIsSeenFromItsOtherElement)
{
    // the neighbor lists may store a contact as j-i after a rebuild: the tangential displacement
    // turns with the normal, the rolling one (R_eff (w_i - w_j) x n, the same from both sides)
    // must not, or the rolling spring would push the spins it resists
    spinning_pair(1e6, 1e3, 0.1);
    HIDE_OUTPUT([&] { command("run 0 post no"); });
    auto *pair = lmp->force->pair;
    EXPECT_EQ(pair->nondefault_history_transfer, 1);
    double source[6] = {1.0, 2.0, 3.0, 4.0, 5.0, 6.0}, target[6] = {0.0};
    pair->transfer_history(source, target, 1, 1);
    const double expected[6] = {-1.0, -2.0, -3.0, 4.0, 5.0, 6.0};
    for (int d = 0; d < 6; d++) EXPECT_EQ(target[d], expected[d]) << "history value " << d;
}

TEST_F(PairEDEMTest, WithoutRollingTheHistoryIsTheTangentialDisplacementAlone)
{
    collision("1e6 5e5 0.5 0 0", 0.1);
    HIDE_OUTPUT([&] { command("run 0 post no"); });
    EXPECT_EQ(lmp->force->pair->nondefault_history_transfer, 0);    // LAMMPS negates all three
}

TEST_F(PairEDEMTest, RollingSwitchedOnAfterARestartIsAnError)
{
    // the restart file's contact histories hold three values each: six cannot be read from them
    collision("1e6 5e5 0.5 0 0", 0.1);
    HIDE_OUTPUT([&] {
        command("run 0 post no");
        command("write_restart pair-edem-rolling.restart");
        command("clear");
        command("read_restart pair-edem-rolling.restart");
        command("pair_coeff 1 1 1e6 5e5 0.5 0 0 rolling 1e5 0 0.1");
        command("comm_modify vel yes");
        command("fix move all nve/sphere");
    });
    TEST_FAILURE(".*pair_style edem: the restart file's contacts hold 3 history values, these "
                 "coefficients need 6: rolling resistance was switched on after the restart file "
                 "was written.*",
                 command("run 0 post no"););
    std::remove("pair-edem-rolling.restart");
}

TEST_F(PairEDEMTest, RestartSettingsOfAnEarlierVersionAreAnError)
{
    // files of 15 to 17 Dec 2026 began with -2026 and kept the contacts' history under fix
    // NEIGH_HISTORY, which this version does not read
    collision("1e6 5e5 0.5 0 0", 0.1);
    FILE *fp = tmpfile();
    const int settings[2] = {-2026, 3};
    fwrite(settings, sizeof(int), 2, fp);
    rewind(fp);
    TEST_FAILURE(".*pair_style edem: the restart file was written by an earlier version \\(its "
                 "contacts' history kept by fix NEIGH_HISTORY\\).*",
                 lmp->force->pair->read_restart_settings(fp););
    fclose(fp);
}

TEST_F(PairEDEMTest, RollingSwitchedOnAfterTheFirstRunIsAnError)
{
    collision("1e6 5e5 0.5 0 0", 0.1);
    HIDE_OUTPUT([&] { command("run 0 post no"); });
    HIDE_OUTPUT([&] { command("pair_coeff 1 1 1e6 5e5 0.5 0 0 rolling 1e5 0 0.1"); });
    TEST_FAILURE(".*pair_style edem: rolling resistance was switched on after the first run.*",
                 command("run 0 post no"););
}

TEST_F(PairEDEMTest, BadInputGivesErrorsNamingTheProblem)
{
    collision("1e6 5e5 0.5 2000 1000", 0.1);
    TEST_FAILURE(".*pair_coeff for pair style edem: expected I J kn ks mu gamma_n gamma_s \\(7 "
                 "values\\), optionally followed by rolling k_r gamma_r mu_r; found 6 values.*",
                 command("pair_coeff 1 1 1e6 5e5 0.5 2000"););
    TEST_FAILURE(".*found 10 values \\(rolling after gamma_s\\).*",
                 command("pair_coeff 1 1 1e6 5e5 0.5 0 0 rolling 1e5 0"););
    TEST_FAILURE(".*found 11 values \\(twisting after gamma_s\\).*",
                 command("pair_coeff 1 1 1e6 5e5 0.5 0 0 twisting 1e5 0 0.1"););
    TEST_FAILURE(".*rolling takes k_r gamma_r mu_r, no model name \\(it is pair granular's rolling "
                 "sds\\); remove sds.*",
                 command("pair_coeff 1 1 1e6 5e5 0.5 0 0 rolling sds 1e5 0 0.1"););
    TEST_FAILURE(".*pair_coeff 1 1 for pair style edem: k_r = -1 must be >= 0.*",
                 command("pair_coeff 1 1 1e6 5e5 0.5 0 0 rolling -1 0 0.1"););
    TEST_FAILURE(".*pair_coeff 1 1 for pair style edem: mu_r = -0.1 must be >= 0.*",
                 command("pair_coeff 1 1 1e6 5e5 0.5 0 0 rolling 1e5 0 -0.1"););
    TEST_FAILURE(".*pair_coeff 1 1 for pair style edem: kn = -1 must be >= 0.*",
                 command("pair_coeff 1 1 -1 5e5 0.5 0 0"););
    TEST_FAILURE(".*pair_coeff 1 1 for pair style edem: kn = 0 must be > 0.*",
                 command("pair_coeff 1 1 0 5e5 0.5 0 0"););
    TEST_FAILURE(".*pair_coeff 1 1 for pair style edem: mu = -0.5 must be >= 0.*",
                 command("pair_coeff 1 1 1e6 5e5 -0.5 0 0"););
    TEST_FAILURE(".*pair_coeff 1 1 for pair style edem: gamma_s = -1 must be >= 0.*",
                 command("pair_coeff 1 1 1e6 5e5 0.5 0 -1"););
    TEST_FAILURE(".*Numeric index 2 is out of bounds \\(1-1\\).*",
                 command("pair_coeff 1 2 1e6 5e5 0.5 0 0"););
    TEST_FAILURE(".*pair_style edem takes no arguments.*found 2.5.*", command("pair_style edem 2.5"););
    HIDE_OUTPUT([&] { command("comm_modify vel no"); });
    TEST_FAILURE(".*pair_style edem requires ghost atoms to store velocity: use comm_modify vel yes.*",
                 command("run 0 post no"););

    HIDE_OUTPUT([&] {
        command("clear");
        command("atom_style sphere");
        command("region box block -5 5 -5 5 -5 5");
        command("create_box 2 box");
        command("create_atoms 1 single 0 0 0");
        command("create_atoms 2 single 2 0 0");
        command("comm_modify vel yes");
        command("pair_style edem");
        command("pair_coeff 1 1 1e6 5e5 0.5 0 0");
        command("pair_coeff 2 2 1e6 5e5 0.5 0 0");
    });
    TEST_FAILURE(".*pair_style edem: no coefficients for atom types 1 2 \\(there is no mixing rule.*",
                 command("run 0 post no"););

    HIDE_OUTPUT([&] {
        command("clear");
        command("atom_style atomic");
        command("region box block -5 5 -5 5 -5 5");
        command("create_box 1 box");
        command("create_atoms 1 single 0 0 0");
        command("mass 1 1.0");
        command("comm_modify vel yes");
        command("pair_style edem");
        command("pair_coeff 1 1 1e6 5e5 0.5 0 0");
    });
    TEST_FAILURE(".*pair_style edem requires atoms with radius, omega and torque.*",
                 command("run 0 post no"););
}

TEST_F(PairEDEMTest, DisksIn2dCollideWithTheSameRestitution)
{
    const double kn = 1e6, gamma = 2000.0, v = 1.0;
    collision(fmt::format("{} 5e5 0.5 {} 0", kn, gamma), v, true);
    HIDE_OUTPUT([&] { command("run 25000 post no"); });
    const double mass = 1000.0 * PI * 0.25;
    const double e = (v_of(2)[0] - v_of(1)[0]) / (2 * v);
    EXPECT_NEAR(e, restitution(kn, gamma, 0.5 * mass), 2e-3);
    EXPECT_EQ(v_of(1)[2], 0.0);
}
