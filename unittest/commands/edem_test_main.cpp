/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

// Entry point for the EDEM GoogleTest programs: MPI, GoogleMock, and `-v` (or TEST_ARGS=-v)
// to show LAMMPS's screen output instead of capturing it.
#include "gmock/gmock.h"
#include "mpi.h"

#include <cstdlib>
#include <cstring>
#include <string>

bool verbose = false;

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    ::testing::InitGoogleMock(&argc, argv);
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "-v") == 0) verbose = true;
    if (const char *env = std::getenv("TEST_ARGS"))
        if (std::string(env).find("-v") != std::string::npos) verbose = true;
    const int status = RUN_ALL_TESTS();
    MPI_Finalize();
    return status;
}
