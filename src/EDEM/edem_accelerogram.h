/* -*- c++ -*- ------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------
   EDEM for LAMMPS: recorded ground-acceleration time series.
------------------------------------------------------------------------- */

#ifndef LMP_EDEM_ACCELEROGRAM_H
#define LMP_EDEM_ACCELEROGRAM_H

#include <stdexcept>
#include <string>
#include <vector>

namespace LAMMPS_NS {
namespace EDEM {

  // A recorded acceleration time series: strictly increasing sample times and one or three
  // acceleration components per sample, in the units of the file.
  struct Accelerogram {
    std::vector<double> time;
    std::vector<std::vector<double>> accel;    // accel[component][sample]
    int ncomponents() const { return static_cast<int>(accel.size()); }
    int nsamples() const { return static_cast<int>(time.size()); }
  };

  // Thrown for an unreadable or malformed record; the message names the file and line.
  class AccelerogramError : public std::runtime_error {
   public:
    using std::runtime_error::runtime_error;
  };

  enum class AccelerogramFormat { AUTO, TABLE, AT2 };

  // Reads a record. TABLE: lines "t a" or "t ax ay az", '#' starts a comment, blank lines
  // are skipped. AT2: the PEER NGA strong-motion format (three header lines, a fourth with
  // NPTS and DT in either the "NPTS= n, DT= dt SEC" or the older "n dt NPTS, DT" layout,
  // then NPTS values in any number of columns), sampled from t = 0. AUTO picks AT2 for a
  // file name ending in .at2 (any case), TABLE otherwise.
  Accelerogram read_accelerogram(const std::string &path, AccelerogramFormat format);

}    // namespace EDEM
}    // namespace LAMMPS_NS

#endif
