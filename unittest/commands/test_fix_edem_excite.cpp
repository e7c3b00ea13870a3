/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

// Tests of fix edem/excite and its ground-motion models through the LAMMPS C++ API.
#include "edem_accelerogram.h"
#include "edem_ground_motion.h"

#include "atom.h"
#include "domain.h"
#include "fix.h"
#include "modify.h"
#include "update.h"

#include "../testing/core.h"

#include <cmath>
#include <fstream>
#include <string>

using LAMMPS_NS::EDEM::Accelerogram;
using LAMMPS_NS::EDEM::AccelerogramError;
using LAMMPS_NS::EDEM::AccelerogramFormat;
using LAMMPS_NS::EDEM::GroundState;
using LAMMPS_NS::EDEM::RecordedGroundMotion;
using LAMMPS_NS::EDEM::SineGroundMotion;

namespace {

const double PI = 3.14159265358979323846;

void write_file(const std::string &path, const std::string &text)
{
    std::ofstream out(path);
    out << text;
}

// Relative closeness with an absolute floor, for values that pass through zero.
::testing::AssertionResult near(double expected, double actual, double tol, double floor = 1e-300)
{
    if (std::fabs(expected - actual) <= tol * std::max(std::fabs(expected), floor))
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "expected " << expected << ", got " << actual;
}

}    // namespace

// ---- ground-motion models ------------------------------------------------------------------

TEST(SineGroundMotion, PlainSineMatchesClosedForm)
{
    const double f = 3.0, A[3] = {1.5, -2.0, 0.25}, phi = 0.4;
    const SineGroundMotion sine(f, A, phi, 0.0);
    const double w = 2.0 * PI * f;
    for (double t : {0.0, 0.013, 0.2, 1.0 / 3.0, 2.71}) {
        const GroundState g = sine.at(t);
        for (int k = 0; k < 3; ++k) {
            EXPECT_TRUE(near(A[k] * std::sin(w * t + phi), g.accel[k], 1e-12, std::fabs(A[k])));
            EXPECT_TRUE(near(-A[k] / w * std::cos(w * t + phi), g.vel[k], 1e-12, std::fabs(A[k]) / w));
            EXPECT_TRUE(near(-A[k] / (w * w) * (std::sin(w * t + phi) - std::sin(phi)), g.disp[k],
                             1e-12, std::fabs(A[k]) / (w * w)));
        }
    }
}

TEST(SineGroundMotion, RampStartsAtRestIsConsistentAndBecomesSteady)
{
    const double f = 2.0, A[3] = {1.0, 0.0, -3.0}, phi = 1.0, ramp = 0.75;
    const SineGroundMotion sine(f, A, phi, ramp);
    const double w = 2.0 * PI * f;

    const GroundState g0 = sine.at(0.0);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(g0.accel[k], 0.0);
        EXPECT_EQ(g0.vel[k], 0.0);
        EXPECT_EQ(g0.disp[k], 0.0);
    }
    // inside the ramp, v = du/dt and a = dv/dt (central differences, error O(h^2))
    const double h = 1e-5;
    for (double t : {0.05, 0.3, 0.5, 0.7}) {
        const GroundState g = sine.at(t), gp = sine.at(t + h), gm = sine.at(t - h);
        for (int k : {0, 2}) {
            EXPECT_TRUE(near(g.vel[k], (gp.disp[k] - gm.disp[k]) / (2 * h), 1e-7, std::fabs(A[k]) / w));
            EXPECT_TRUE(near(g.accel[k], (gp.vel[k] - gm.vel[k]) / (2 * h), 1e-7, std::fabs(A[k])));
        }
    }
    // after the ramp: the steady harmonic, without drift or offset
    for (double t : {ramp, 1.3, 10.0}) {
        const GroundState g = sine.at(t);
        for (int k = 0; k < 3; ++k) {
            EXPECT_TRUE(near(A[k] * std::sin(w * t + phi), g.accel[k], 1e-12, 1.0));
            EXPECT_TRUE(near(-A[k] / (w * w) * std::sin(w * t + phi), g.disp[k], 1e-12, 1.0 / (w * w)));
        }
    }
}

TEST(RecordedGroundMotion, ConstantAccelerationIntegratesToHalfATSquared)
{
    Accelerogram rec;
    rec.time = {0.0, 0.5, 1.25, 2.0};
    rec.accel = {{3.0, 3.0, 3.0, 3.0}};
    const int axis[1] = {1};
    const RecordedGroundMotion motion(rec, axis, 2.0, false);
    for (double t : {0.1, 0.5, 0.9, 1.7, 2.0}) {
        const GroundState g = motion.at(t);
        EXPECT_TRUE(near(6.0, g.accel[1], 1e-14)) << "t = " << t;
        EXPECT_TRUE(near(6.0 * t, g.vel[1], 1e-14));
        EXPECT_TRUE(near(3.0 * t * t, g.disp[1], 1e-14));
        EXPECT_EQ(g.disp[0], 0.0);
        EXPECT_EQ(g.disp[2], 0.0);
    }
    // past the end: no acceleration, the final velocity carries on
    const GroundState g = motion.at(3.0);
    EXPECT_EQ(g.accel[1], 0.0);
    EXPECT_TRUE(near(12.0, g.vel[1], 1e-14));
    EXPECT_TRUE(near(12.0 + 12.0, g.disp[1], 1e-14));
}

TEST(RecordedGroundMotion, LinearAccelerationIsIntegratedExactly)
{
    // a = 1 + 2 t sampled at uneven times: v = t + t^2, u = t^2/2 + t^3/3
    Accelerogram rec;
    rec.time = {0.0, 0.3, 0.4, 1.0};
    rec.accel = {{1.0, 1.6, 1.8, 3.0}};
    const int axis[1] = {0};
    const RecordedGroundMotion motion(rec, axis, 1.0, false);
    for (double t : {0.2, 0.35, 0.8, 1.0}) {
        const GroundState g = motion.at(t);
        EXPECT_TRUE(near(t + t * t, g.vel[0], 1e-13));
        EXPECT_TRUE(near(t * t / 2 + t * t * t / 3, g.disp[0], 1e-13));
    }
}

TEST(RecordedGroundMotion, BaselineCorrectionBringsTheGroundToRest)
{
    Accelerogram rec;
    rec.accel.resize(1);
    for (int k = 0; k <= 400; ++k) {
        const double t = 0.01 * k;
        rec.time.push_back(t);
        rec.accel[0].push_back(std::sin(2 * PI * 2.0 * t) + 0.05 + 0.01 * t);    // drifts
    }
    const int axis[1] = {2};
    const RecordedGroundMotion raw(rec, axis, 1.0, false), corrected(rec, axis, 1.0, true);
    EXPECT_GT(std::fabs(raw.at(4.0).vel[2]), 0.2);
    EXPECT_LT(std::fabs(corrected.at(4.0).vel[2]), 1e-12);
    EXPECT_LT(std::fabs(corrected.at(4.0).disp[2]), 1e-12);
    EXPECT_LT(std::fabs(corrected.at(9.0).disp[2]), 1e-12);    // and stays there
    // what was removed is the straight line c0 + c1 t that the model reports
    for (double t : {0.0, 0.125, 1.7, 4.0}) {
        const double removed = raw.at(t).accel[2] - corrected.at(t).accel[2];
        EXPECT_NEAR(corrected.baseline_offset(0) + corrected.baseline_slope(0) * t, removed, 1e-12);
    }
    EXPECT_EQ(raw.baseline_offset(0), 0.0);
}

// ---- accelerogram files -------------------------------------------------------------------

TEST(Accelerogram, ReadsBothAt2HeaderLayouts)
{
    write_file("new.AT2", "PEER\nrecord\nUNITS OF G\nNPTS=     5, DT=   .0200 SEC\n"
                          "  .1E-01 -.2E-01  .3E-01\n  .4E-01 -.5E-01\n");
    write_file("old.at2", "PEER\nrecord\nUNITS OF G\n    5    .0200    NPTS, DT\n"
                          "  .1E-01 -.2E-01  .3E-01  .4E-01 -.5E-01\n");
    for (const char *name : {"new.AT2", "old.at2"}) {
        const Accelerogram rec = read_accelerogram(name, AccelerogramFormat::AUTO);
        ASSERT_EQ(rec.ncomponents(), 1);
        ASSERT_EQ(rec.nsamples(), 5);
        EXPECT_DOUBLE_EQ(rec.time[4], 0.08);
        EXPECT_DOUBLE_EQ(rec.accel[0][1], -0.02);
        EXPECT_DOUBLE_EQ(rec.accel[0][4], -0.05);
    }
}

TEST(Accelerogram, At2ValuesThatRunTogetherAreSeparated)
{
    // a negative value that fills its E-format field runs into the one before
    write_file("joined.AT2", "PEER\nrecord\nUNITS OF G\nNPTS=     4, DT=   .0050 SEC\n"
                             "  1.234E-03-5.678E-03  2.000E-03+1.000E-03\n");
    const Accelerogram rec = read_accelerogram("joined.AT2", AccelerogramFormat::AUTO);
    ASSERT_EQ(rec.nsamples(), 4);
    EXPECT_DOUBLE_EQ(rec.accel[0][0], 1.234e-3);
    EXPECT_DOUBLE_EQ(rec.accel[0][1], -5.678e-3);
    EXPECT_DOUBLE_EQ(rec.accel[0][2], 2.0e-3);
    EXPECT_DOUBLE_EQ(rec.accel[0][3], 1.0e-3);
}

TEST(Accelerogram, ShippedSyntheticRecordsAgree)
{
    const std::string dir = EDEM_SOURCE_DIR "/examples/edem/excite/";
    const Accelerogram at2 = read_accelerogram(dir + "synthetic.AT2", AccelerogramFormat::AUTO);
    const Accelerogram xyz = read_accelerogram(dir + "synthetic-xyz.txt", AccelerogramFormat::AUTO);
    ASSERT_EQ(at2.nsamples(), 1001);
    ASSERT_EQ(xyz.nsamples(), 1001);
    ASSERT_EQ(xyz.ncomponents(), 3);
    for (int k = 0; k < 1001; k += 50) {
        EXPECT_NEAR(at2.time[k], xyz.time[k], 1e-12);
        EXPECT_NEAR(at2.accel[0][k], xyz.accel[0][k], 1e-7);
    }
}

TEST(Accelerogram, MalformedFilesNameFileAndLine)
{
    auto message = [](const std::string &path, AccelerogramFormat format) -> std::string {
        try {
            read_accelerogram(path, format);
        } catch (AccelerogramError &e) {
            return e.what();
        }
        return "no error";
    };
    write_file("bad_number.txt", "# t a\n0 0\n0.1 abc\n");
    EXPECT_EQ(message("bad_number.txt", AccelerogramFormat::TABLE),
              "bad_number.txt line 3: 'abc' is not a number");
    write_file("bad_time.txt", "0 0\n0.1 1\n0.1 2\n");
    EXPECT_EQ(message("bad_time.txt", AccelerogramFormat::TABLE),
              "bad_time.txt line 3: time 0.1 does not increase (previous time 0.1)");
    write_file("bad_columns.txt", "0 0 0 0\n0.1 1\n");
    EXPECT_EQ(message("bad_columns.txt", AccelerogramFormat::TABLE),
              "bad_columns.txt line 2: 2 columns where earlier lines have 4");
    write_file("three.txt", "0 1 2\n");
    EXPECT_THAT(message("three.txt", AccelerogramFormat::TABLE), ::testing::HasSubstr("line 1: expected 2 columns"));
    write_file("short.AT2", "PEER\nrecord\nG\nNPTS= 4, DT= 0.01 SEC\n 1 2 3\n");
    EXPECT_EQ(message("short.AT2", AccelerogramFormat::AUTO),
              "short.AT2: found 3 values where the header says NPTS = 4");
    write_file("noheader.AT2", "PEER\nrecord\nG\n1 2 3 4\n");
    EXPECT_THAT(message("noheader.AT2", AccelerogramFormat::AUTO), ::testing::HasSubstr("noheader.AT2 line 4"));
    EXPECT_EQ(message("no_such_file.txt", AccelerogramFormat::AUTO), "no_such_file.txt: cannot open the file");
    // numbers a double cannot hold: errors naming file, line and value (they were uncaught
    // std::stod / std::stoi exceptions)
    write_file("huge.txt", "0 0\n0.1 1e400\n");
    EXPECT_THAT(message("huge.txt", AccelerogramFormat::TABLE),
                ::testing::StartsWith("huge.txt line 2: '1e400' is outside the range of a double"));
    write_file("tiny.txt", "0 0\n0.1 1e-310\n");
    EXPECT_THAT(message("tiny.txt", AccelerogramFormat::TABLE),
                ::testing::StartsWith("tiny.txt line 2: '1e-310' is outside the range of a double"));
    write_file("huge_dt.AT2", "PEER\nrecord\nG\nNPTS= 4, DT= 1e400 SEC\n 1 2 3 4\n");
    EXPECT_THAT(message("huge_dt.AT2", AccelerogramFormat::AUTO),
                ::testing::StartsWith("huge_dt.AT2 line 4: '1e400' is outside the range of a double"));
    write_file("huge_npts.AT2", "PEER\nrecord\nG\nNPTS= 99999999999, DT= 0.01 SEC\n 1 2 3 4\n");
    EXPECT_EQ(message("huge_npts.AT2", AccelerogramFormat::AUTO),
              "huge_npts.AT2 line 4: NPTS = 99999999999 is more samples than a record can hold");
}

// ---- the fix in LAMMPS --------------------------------------------------------------------

class FixEDEMExciteTest : public LAMMPSTest {
protected:
    void InitSystem() override
    {
        HIDE_OUTPUT([&] {
            command("units si");
            command("atom_style atomic");
            command("atom_modify map array");
            command("boundary p p p");
            command("region box block 0 10 0 10 0 10");
            command("create_box 2 box");
            command("create_atoms 1 single 1.0 1.0 1.0");
            command("create_atoms 1 single 9.99 5.0 5.0");
            command("create_atoms 2 single 8.0 8.0 8.0");
            command("mass 1 2.0");
            command("mass 2 3.0");
            command("pair_style zero 1.0");
            command("pair_coeff * *");
            command("neighbor 0.5 bin");
            command("neigh_modify every 1 delay 0 check no");
            command("group shaken type 1");
            command("timestep 1e-3");
        });
    }

    double vector(const std::string &fix_id, int i)
    {
        return lmp->modify->get_fix_by_id(fix_id)->compute_vector(i);
    }

    // unwrapped position of the atom with this ID
    void unwrapped(int tag, double xu[3])
    {
        const int i = lmp->atom->map(tag);
        lmp->domain->unmap(lmp->atom->x[i], lmp->atom->image[i], xu);
    }
};

TEST_F(FixEDEMExciteTest, VectorIsTheSineClosedForm)
{
    HIDE_OUTPUT([&] { command("fix ex shaken edem/excite sine 3.0 1.0 2.0 NULL phase 30"); });
    const double w = 2 * PI * 3.0, phi = PI / 6, A[3] = {1.0, 2.0, 0.0};
    int step = 0;
    for (int nrun : {0, 7, 40, 123}) {
        HIDE_OUTPUT([&] { command("run " + std::to_string(nrun) + " post no"); });
        step += nrun;
        const double t = step * 1e-3;
        for (int k = 0; k < 3; ++k) {
            EXPECT_TRUE(near(A[k] * std::sin(w * t + phi), vector("ex", k), 1e-12, 1.0));
            EXPECT_TRUE(near(-A[k] / w * std::cos(w * t + phi), vector("ex", 3 + k), 1e-12, 1.0 / w));
            EXPECT_TRUE(near(-A[k] / (w * w) * (std::sin(w * t + phi) - std::sin(phi)),
                             vector("ex", 6 + k), 1e-12, 1.0 / (w * w)));
        }
    }
}

TEST_F(FixEDEMExciteTest, GroundTimeFollowsTimestepChanges)
{
    HIDE_OUTPUT([&] {
        command("fix ex shaken edem/excite sine 3.0 1.0 NULL NULL");
        command("timestep 2e-3");    // before the first run
        command("run 25 post no");
        command("timestep 5e-4");    // between runs
        command("run 40 post no");
    });
    const double t = 25 * 2e-3 + 40 * 5e-4;
    EXPECT_TRUE(near(std::sin(2 * PI * 3.0 * t), vector("ex", 0), 1e-12));
}

TEST_F(FixEDEMExciteTest, InertialForceActsOnTheGroupOnly)
{
    HIDE_OUTPUT([&] {
        command("fix ex shaken edem/excite sine 2.0 1.0 -2.0 0.5 phase 90");
        command("run 0 post no");
    });
    auto check_forces = [&](double t) {
        const double s = std::sin(2 * PI * 2.0 * t + PI / 2), A[3] = {1.0, -2.0, 0.5};
        for (int tag = 1; tag <= 3; ++tag) {
            const int i = lmp->atom->map(tag);
            const double m = (tag < 3) ? 2.0 : 0.0;    // atom 3 is not in the group
            for (int k = 0; k < 3; ++k)
                EXPECT_TRUE(near(-m * A[k] * s, lmp->atom->f[i][k], 1e-12, 1e-300)) << "atom " << tag;
        }
    };
    check_forces(0.0);
    HIDE_OUTPUT([&] { command("run 10 post no"); });
    check_forces(0.01);
}

TEST_F(FixEDEMExciteTest, BaseGroupFollowsConstantAccelerationAcrossPeriodicBoundary)
{
    write_file("const_accel.txt", "0 10.0\n0.5 10.0\n");
    double x0[3][3];
    for (int tag = 1; tag <= 3; ++tag) unwrapped(tag, x0[tag - 1]);
    HIDE_OUTPUT([&] {
        command("fix ex shaken edem/excite file const_accel.txt baseline no apply base");
        command("run 100 post no");
    });
    const double t = 0.1;    // u = 10 t^2 / 2 = 0.05 in x: atom 2 crosses x = 10
    for (int tag = 1; tag <= 3; ++tag) {
        double xu[3];
        unwrapped(tag, xu);
        const double du = (tag < 3) ? 0.5 * 10.0 * t * t : 0.0;
        EXPECT_TRUE(near(x0[tag - 1][0] + du, xu[0], 1e-13)) << "atom " << tag;
        EXPECT_DOUBLE_EQ(x0[tag - 1][1], xu[1]);
        if (tag < 3) {
            EXPECT_TRUE(near(10.0 * t, lmp->atom->v[lmp->atom->map(tag)][0], 1e-13));
        }
    }
    const int i2 = lmp->atom->map(2);
    EXPECT_LT(lmp->atom->x[i2][0], 10.0);    // wrapped back into the box ...
    EXPECT_EQ((lmp->atom->image[i2] & IMGMASK) - IMGMAX, 1);    // ... one image over
}

TEST_F(FixEDEMExciteTest, RestartContinuesTheMotionWithoutAJump)
{
    const std::string fix = "fix ex shaken edem/excite sine 3.0 0.5 0.2 -0.4 ramp 0.05 apply base";
    HIDE_OUTPUT([&] {
        command(fix);
        command("run 60 post no");
        command("write_restart excite.restart");
        command("run 60 post no");
    });
    double expected[3][3];
    for (int tag = 1; tag <= 3; ++tag) unwrapped(tag, expected[tag - 1]);
    const double expected_disp = vector("ex", 6);

    HIDE_OUTPUT([&] {
        command("clear");
        command("read_restart excite.restart");
        command("pair_coeff * *");
        command(fix);
        command("run 60 post no");
    });
    EXPECT_DOUBLE_EQ(expected_disp, vector("ex", 6));
    for (int tag = 1; tag <= 3; ++tag) {
        double xu[3];
        unwrapped(tag, xu);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(expected[tag - 1][k], xu[k]) << "atom " << tag;
    }
}

TEST_F(FixEDEMExciteTest, RecordVectorEndsAtRestAfterBaselineCorrection)
{
    std::string text;
    for (int k = 0; k <= 200; ++k) {
        const double t = 0.001 * k;
        text += std::to_string(t) + " " + std::to_string(std::sin(2 * PI * 10 * t) + 0.3) + "\n";
    }
    write_file("drift.txt", text);
    HIDE_OUTPUT([&] {
        command("fix raw shaken edem/excite file drift.txt baseline no axis y");
        command("fix corrected shaken edem/excite file drift.txt axis y");
        command("run 250 post no");
    });
    EXPECT_GT(std::fabs(vector("raw", 4)), 0.05);
    EXPECT_LT(std::fabs(vector("corrected", 4)), 1e-12);
    EXPECT_LT(std::fabs(vector("corrected", 7)), 1e-12);
    EXPECT_EQ(vector("corrected", 3), 0.0);    // axis y only
}

TEST_F(FixEDEMExciteTest, BadInputGivesErrorsNamingTheProblem)
{
    write_file("bad_line.txt", "0 0\n0.1 1\nabc 2\n");
    write_file("bad_order.txt", "0 0\n0.2 1\n0.1 2\n");
    write_file("xyz.txt", "0 0 0 1\n0.1 0 0 1\n");
    TEST_FAILURE(".*fix edem/excite: no_such.AT2: cannot open the file.*",
                 command("fix ex all edem/excite file no_such.AT2"););
    TEST_FAILURE(".*fix edem/excite: bad_line.txt line 3: 'abc' is not a number.*",
                 command("fix ex all edem/excite file bad_line.txt"););
    TEST_FAILURE(".*bad_order.txt line 3: time 0.1 does not increase.*",
                 command("fix ex all edem/excite file bad_order.txt"););
    TEST_FAILURE(".*fix edem/excite: unknown keyword bogus.*",
                 command("fix ex all edem/excite sine 3.0 1 1 1 bogus 2"););
    TEST_FAILURE(".*fix edem/excite sine: frequency 0 must be > 0.*",
                 command("fix ex all edem/excite sine 0 1 1 1"););
    TEST_FAILURE(".*fix edem/excite sine: frequency -3 must be > 0.*",
                 command("fix ex all edem/excite sine -3 1 1 1"););
    TEST_FAILURE(".*Expected floating point.*abc.*",
                 command("fix ex all edem/excite sine 3 abc 1 1"););
    TEST_FAILURE(".*Illegal fix edem/excite sine command: missing argument.*",
                 command("fix ex all edem/excite sine 3 1 1"););
    TEST_FAILURE(".*fix edem/excite: unknown excitation wave.*",
                 command("fix ex all edem/excite wave 3"););
    TEST_FAILURE(".*fix edem/excite: keyword phase does not apply to file excitation.*",
                 command("fix ex all edem/excite file xyz.txt phase 10"););
    TEST_FAILURE(".*fix edem/excite: keyword scale does not apply to sine excitation.*",
                 command("fix ex all edem/excite sine 3 1 1 1 scale 9.81"););
    TEST_FAILURE(".*keyword axis is for one-component records; xyz.txt has three.*",
                 command("fix ex all edem/excite file xyz.txt axis x"););
    TEST_FAILURE(".*fix edem/excite apply shake: expected inertial or base.*",
                 command("fix ex all edem/excite sine 3 1 1 1 apply shake"););
    TEST_FAILURE(".*fix edem/excite ramp -1 must be >= 0.*",
                 command("fix ex all edem/excite sine 3 1 1 1 ramp -1"););
    // finite inputs whose ground motion is not: errors naming the keyword (thermo turned -nan)
    write_file("unit.txt", "0 10\n0.1 10\n");
    write_file("long.txt", "0 1\n1e300 1\n");
    TEST_FAILURE(".*fix edem/excite: sine: frequency 1e-300 Hz and amplitude 1: the ground "
                 "displacement A / \\(2 pi f\\)\\^2 = inf is not a finite number.*",
                 command("fix bad shaken edem/excite sine 1e-300 1 0 0"););
    TEST_FAILURE(".*fix edem/excite: phase: the angle is not a finite number of radians.*",
                 command("fix bad shaken edem/excite sine 3 1 0 0 phase 1e308"););
    TEST_FAILURE(".*fix edem/excite: scale: the scaled acceleration is not a finite number.*",
                 command("fix bad shaken edem/excite file unit.txt scale 1e308 axis x"););
    TEST_FAILURE(".*fix edem/excite: the ground velocity or displacement integrated over the "
                 "record \\(t = 0 to 1e\\+300 s\\) is not a finite number: check the record's "
                 "times and the scale.*",
                 command("fix bad shaken edem/excite file long.txt axis x"););
    TEST_FAILURE(".*Illegal fix edem/excite ramp command: missing argument.*",
                 command("fix ex all edem/excite sine 3 1 1 1 ramp"););
}

TEST_F(FixEDEMExciteTest, ZMotionIn2dIsAnError)
{
    write_file("xyz2d.txt", "0 0 0 1\n0.1 0 0 1\n");
    HIDE_OUTPUT([&] {
        command("clear");
        command("dimension 2");
        command("region box block 0 10 0 10 -0.5 0.5");
        command("create_box 1 box");
    });
    TEST_FAILURE(".*fix edem/excite: z ground motion in a 2d simulation.*",
                 command("fix ex all edem/excite sine 3 1 1 1"););
    TEST_FAILURE(".*fix edem/excite: z ground motion in a 2d simulation.*",
                 command("fix ex all edem/excite file xyz2d.txt"););
}
