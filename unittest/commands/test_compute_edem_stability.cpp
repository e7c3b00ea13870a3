/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

// Tests of compute edem/stability through the LAMMPS C++ API against closed forms: the normal
// and tangential-rotational modes of two elements (a pore spring, a contact, the rolling
// resistance), the normal modes of a free chain and of one held at an end, the highest mode of
// a periodic chain of disks and of a periodic simple cubic lattice, and the limit with dashpots.
#include "atom.h"
#include "compute.h"
#include "modify.h"

#include "../testing/core.h"

#include <cmath>
#include <string>
#include <utility>

namespace {

constexpr double PI = 3.14159265358979323846;

// the settings every case shares: before the box
const char *const PREAMBLE = R"(units si
atom_style bpm/sphere
atom_modify map array
newton on off
comm_modify vel yes cutoff 3.0
special_bonds lj 0 1 1 coul 1 1 1
neighbor 0.5 bin
timestep 1e-4
)";

// spheres (or disks) of diameter `diameter` on the x axis, `spacing` apart, in a box that is
// periodic along x (and holds exactly `count` of them) when `periodic`
std::string row_of_elements(int count, double spacing, double diameter, bool periodic, bool disks)
{
    const double length = count * spacing;
    std::string text = disks ? "dimension 2\n" : "";
    text += PREAMBLE;
    const std::string x_boundary = periodic ? "p" : "f";
    text += "boundary " + x_boundary + " f " + (disks ? "p" : "f") + "\n";
    const double low = periodic ? -0.5 * spacing : -2.0, high = periodic ? length - 0.5 * spacing : length + 2.0;
    text += "region box block " + std::to_string(low) + " " + std::to_string(high) + " -3 3 " +
        (disks ? "-0.5 0.5" : "-3 3") + "\n";
    text += "create_box 1 box bond/types 1 extra/bond/per/atom 10 extra/special/per/atom 30\n";
    for (int k = 0; k < count; k++)
        text += "create_atoms 1 single " + std::to_string(k * spacing) + " 0 0\n";
    text += "set group all diameter " + std::to_string(diameter) + "\n";
    text += disks ? "set group all density/disc 1000\n" : "set group all density 1000\n";
    return text;
}

// pore springs of bond_coeff `coefficients` between the elements within 1.05 of each other, and
// no contacts
std::string pore_springs(const std::string &coefficients)
{
    return "pair_style zero 2.0\npair_coeff * *\nbond_style edem\nbond_coeff 1 " + coefficients +
        "\ncreate_pore_springs all all 1 1.05\n";
}

}    // namespace

class ComputeEDEMStabilityTest : public LAMMPSTest {
protected:
    void build(const std::string &structure, const std::string &styles,
               const std::string &compute = "all edem/stability tol 1e-10")
    {
        HIDE_OUTPUT([&] {
            command("clear");
            for (const auto &line : LAMMPS_NS::utils::split_lines(structure + styles)) command(line);
            command("compute stability " + compute);
            command("thermo_style custom step c_stability[1]");
            command("run 0 post no");
        });
    }

    // the compute's global vector: omega_max, 2 / omega_max, the damped limit, the mode's atom,
    // the Lanczos steps
    double stability(int k)
    {
        auto *compute = lmp->modify->get_compute_by_id("stability");
        compute->compute_vector();
        return compute->vector[k];
    }

    double mass() const { return lmp->atom->rmass[0]; }
    double inertia(double factor) const
    {
        const double r = lmp->atom->radius[0];
        return factor * lmp->atom->rmass[0] * r * r;
    }
};

// Two spheres 1.02 apart with one pore spring: the contact point at l = 0.51 from each centre.
// Normal mode omega^2 = kn (2 / m); tangential with rotation omega^2 = ks (2 / m + 2 l^2 / I).
TEST_F(ComputeEDEMStabilityTest, TwoElementsNormalAndTangentialRotationalModes)
{
    const std::string pair = row_of_elements(2, 1.02, 1.0, false, false);
    build(pair, pore_springs("1e6 5e5 1.5 1e9 0.5 0 0"));
    const double l = 0.51, m = mass(), inertia_ = inertia(0.4);
    const double tangential = 5e5 * (2.0 / m + 2.0 * l * l / inertia_);
    ASSERT_GT(tangential, 1e6 * 2.0 / m);
    EXPECT_NEAR(stability(0), std::sqrt(tangential), 1e-10 * std::sqrt(tangential));
    EXPECT_NEAR(stability(1), 2.0 / std::sqrt(tangential), 1e-10 / std::sqrt(tangential));
    EXPECT_DOUBLE_EQ(stability(2), stability(1));    // no dashpots
    EXPECT_LE(stability(4), 12.0);                    // an invariant space of a few vectors

    build(pair, pore_springs("1e8 5e5 1.5 1e9 0.5 0 0"));
    EXPECT_NEAR(stability(0), std::sqrt(2e8 / m), 1e-10 * std::sqrt(2e8 / m));
}

// Two touching spheres (overlap 0.02) with a contact of pair edem and no spring: the velocity
// taken at the radii r, the moments at l = r - overlap / 2, so the tangential mode has
// omega^2 = ks (2 / m + 2 r l / I). The rolling resistance (theta_1 = -theta_2) adds the mode
// omega^2 = 2 k_r R^2 / I, R = r / 2.
TEST_F(ComputeEDEMStabilityTest, ContactAndRollingModesOfTwoTouchingSpheres)
{
    const std::string pair = row_of_elements(2, 0.98, 1.0, false, false);
    build(pair, "pair_style edem\npair_coeff * * 1e6 5e5 0.5 0 0\n");
    const double r = 0.5, l = 0.49, m = mass(), inertia_ = inertia(0.4);
    const double tangential = 5e5 * (2.0 / m + 2.0 * r * l / inertia_);
    EXPECT_NEAR(stability(0), std::sqrt(tangential), 1e-10 * std::sqrt(tangential));

    build(pair, "pair_style edem\npair_coeff * * 1e6 5e5 0.5 0 0 rolling 1e8 0 0.3\n");
    const double rolling = 2.0 * 1e8 * 0.25 * 0.25 / inertia_;
    ASSERT_GT(rolling, tangential);
    EXPECT_NEAR(stability(0), std::sqrt(rolling), 1e-10 * std::sqrt(rolling));
}

// A free chain of N spheres (ks small: its modes stay far below): omega_k^2 = (4 kn / m)
// sin^2(k pi / 2N), the highest k = N - 1. With its first sphere held (outside the compute's
// group), N - 1 free spheres hang on a fixed one: the highest is (4 kn / m) sin^2((2N - 3) pi /
// (2 (2N - 1))).
TEST_F(ComputeEDEMStabilityTest, NormalModesOfFreeAndHeldChains)
{
    const int n = 10;
    const std::string chain = row_of_elements(n, 1.02, 1.0, false, false);
    const std::string springs = pore_springs("1e6 1e3 1.5 1e9 0.5 0 0");
    build(chain, springs);
    const double m = mass();
    const double free_chain = 4e6 / m * std::pow(std::sin((n - 1) * PI / (2.0 * n)), 2);
    EXPECT_NEAR(stability(0), std::sqrt(free_chain), 1e-9 * std::sqrt(free_chain));

    build(chain, springs + "group held id 1\ngroup free subtract all held\n",
          "free edem/stability tol 1e-10");
    const double held = 4e6 / m * std::pow(std::sin((2 * n - 3) * PI / (2.0 * (2 * n - 1))), 2);
    EXPECT_NEAR(stability(0), std::sqrt(held), 1e-9 * std::sqrt(held));
}

// A periodic chain of 8 disks (3 degrees of freedom each), spacing 1, diameter 0.98, so l = 0.5:
// u_x has the band (4 kn / m) sin^2(q / 2), (u_y, theta) the band 4 ks (sin^2(q / 2) / m +
// l^2 cos^2(q / 2) / I). The highest mode is the larger of 4 kn / m (q = pi)
// and 4 ks l^2 / I (q = 0: every disk turning the same way) here, I = m r^2 / 2 where fix
// nve/sphere disc integrates the disks and 2/5 m r^2 otherwise (as fix nve/sphere does).
TEST_F(ComputeEDEMStabilityTest, HighestModeOfAPeriodicChainOfDisks)
{
    const std::string chain = row_of_elements(8, 1.0, 0.98, true, true);
    // as fix nve/sphere disc turns them, as fix nve/sphere does, and with no integrator yet
    const std::pair<std::string, double> integrators[] = {
        {"fix integrate all nve/sphere disc\n", 0.5}, {"fix integrate all nve/sphere\n", 0.4},
        {"", 0.4}};
    for (const auto &[integrator, factor] : integrators) {
        build(chain, pore_springs("1e6 5e5 1.5 1e9 0.5 0 0") + integrator);
        const double l = 0.5, m = mass(), inertia_ = inertia(factor);
        const double rotation = 4.0 * 5e5 * l * l / inertia_;
        ASSERT_GT(rotation, 4e6 / m);
        ASSERT_GT(l * l / inertia_, 1.0 / m);
        EXPECT_EQ(lmp->atom->nbonds, 8);
        EXPECT_NEAR(stability(0), std::sqrt(rotation), 1e-9 * std::sqrt(rotation));
    }
}

// A periodic simple cubic lattice (4 x 4 x 4, spacing 1, diameter 0.98): the checkerboard mode
// u_x = (-1)^(i+j+k) u stretches the x springs by 2u and shears the y and z springs by 2u, so
// omega^2 = (4 kn + 8 ks) / m; the rotational modes (at most 8 ks l^2 / I per axis) stay below.
TEST_F(ComputeEDEMStabilityTest, HighestModeOfAPeriodicSimpleCubicLattice)
{
    HIDE_OUTPUT([&] { command("clear"); });
    const std::string lattice = std::string(PREAMBLE) + R"(boundary p p p
lattice sc 1.0
region box block 0 4 0 4 0 4
create_box 1 box bond/types 1 extra/bond/per/atom 10 extra/special/per/atom 30
create_atoms 1 box
set group all diameter 0.98
set group all density 1000
)";
    build(lattice, pore_springs("1e6 1e4 1.5 1e9 0.5 0 0"));
    const double m = mass(), expected = (4e6 + 8e4) / m;
    ASSERT_LT(8e4 * 0.25 / inertia(0.4), expected);
    EXPECT_EQ(lmp->atom->nbonds, 3 * 64);
    EXPECT_NEAR(stability(0), std::sqrt(expected), 1e-9 * std::sqrt(expected));
}

// Dashpots: two spheres whose normal dashpot is heavy. Normal and tangential modes share their
// shapes between K and G, so each is stable while omega^2 dt^2 + 2 c dt < 4, and the limit is
// the smaller of 4 / (c + sqrt(c^2 + 4 omega^2)) over the two: here the normal mode's, though
// the tangential mode is the stiffer.
TEST_F(ComputeEDEMStabilityTest, TheDashpotsLowerTheLimit)
{
    const std::string pair = row_of_elements(2, 1.02, 1.0, false, false);
    build(pair, pore_springs("1e6 5e5 1.5 1e9 0.5 2e5 1e3"));
    const double l = 0.51, m = mass(), inertia_ = inertia(0.4);
    const double w_n = 2.0 / m, w_s = 2.0 / m + 2.0 * l * l / inertia_;
    auto limit = [](double omega2, double rate) {
        return 4.0 / (rate + std::sqrt(rate * rate + 4.0 * omega2));
    };
    const double normal = limit(1e6 * w_n, 2e5 * w_n), tangential = limit(5e5 * w_s, 1e3 * w_s);
    ASSERT_LT(normal, 0.5 * tangential);
    EXPECT_NEAR(stability(0), std::sqrt(5e5 * w_s), 1e-10 * std::sqrt(5e5 * w_s));
    EXPECT_NEAR(stability(2), normal, 1e-10 * normal);
}

// Stopped before convergence, the analysis warns and gives the largest Ritz value, a lower bound
// of omega_max^2.
TEST_F(ComputeEDEMStabilityTest, TooFewLanczosStepsWarnAndGiveALowerBound)
{
    const int n = 10;
    const std::string chain = row_of_elements(n, 1.02, 1.0, false, false);
    build(chain, pore_springs("1e6 1e3 1.5 1e9 0.5 0 0"), "all edem/stability tol 1e-12 maxiter 3");
    const double exact = std::sqrt(4e6 / mass()) * std::sin((n - 1) * PI / (2.0 * n));
    auto *compute = lmp->modify->get_compute_by_id("stability");
    ::testing::internal::CaptureStdout();
    compute->compute_vector();
    const std::string output = ::testing::internal::GetCapturedStdout();
    EXPECT_THAT(output, ::testing::ContainsRegex("WARNING: compute edem/stability: no convergence in "
                                                 "3 Lanczos steps .*lower bound"));
    EXPECT_LT(compute->vector[0], exact * (1.0 - 1e-3));
    EXPECT_GT(compute->vector[0], 0.0);
    EXPECT_EQ(compute->vector[4], 3.0);
}
