/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   EDEM for LAMMPS: reader for recorded ground-acceleration time series.
------------------------------------------------------------------------- */

#include "edem_accelerogram.h"

#include "tokenizer.h"
#include "utils.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <regex>

namespace LAMMPS_NS {
namespace EDEM {

  namespace {

    [[noreturn]] void fail(const std::string &path, int line, const std::string &what)
    {
      if (line > 0) throw AccelerogramError(fmt::format("{} line {}: {}", path, line, what));
      throw AccelerogramError(fmt::format("{}: {}", path, what));
    }

    // A number a double holds in full precision: an overflow (1e400) or a value below the
    // smallest normal double (1e-310, a sign of a damaged file) is an error, not an exception.
    double parse_number(const std::string &word, const std::string &path, int line)
    {
      if (!utils::is_double(word)) fail(path, line, fmt::format("'{}' is not a number", word));
      errno = 0;
      const double value = std::strtod(word.c_str(), nullptr);
      if (errno == ERANGE || !std::isfinite(value) ||
          (value != 0.0 && std::fabs(value) < std::numeric_limits<double>::min()))
        fail(path, line,
             fmt::format("'{}' is outside the range of a double ({:g} to {:g} in magnitude)", word,
                         std::numeric_limits<double>::min(), std::numeric_limits<double>::max()));
      return value;
    }

    // A count of samples that fits in an int.
    int parse_count(const std::string &word, const std::string &path, int line)
    {
      errno = 0;
      const long long value = std::strtoll(word.c_str(), nullptr, 10);
      if (errno == ERANGE || value > std::numeric_limits<int>::max())
        fail(path, line, fmt::format("NPTS = {} is more samples than a record can hold", word));
      return static_cast<int>(value);
    }

    std::string strip_comment(const std::string &line)
    {
      return utils::trim(utils::trim_comment(line));
    }

    bool ends_with_at2(const std::string &path)
    {
      return utils::strmatch(utils::lowercase(path), "\\.at2$");
    }

    void check_increasing(const Accelerogram &rec, const std::string &path, int line)
    {
      const int n = rec.nsamples();
      if (n > 1 && rec.time[n - 1] <= rec.time[n - 2])
        fail(path, line,
             fmt::format("time {} does not increase (previous time {})", rec.time[n - 1],
                         rec.time[n - 2]));
    }

    Accelerogram read_table(std::istream &in, const std::string &path)
    {
      Accelerogram rec;
      std::string text;
      int line = 0;
      while (std::getline(in, text)) {
        ++line;
        auto words = Tokenizer(strip_comment(text)).as_vector();
        if (words.empty()) continue;
        const int ncomp = static_cast<int>(words.size()) - 1;
        if (ncomp != 1 && ncomp != 3)
          fail(path, line,
               fmt::format("expected 2 columns (t a) or 4 columns (t ax ay az), found {}",
                           words.size()));
        if (rec.accel.empty()) rec.accel.resize(ncomp);
        if (ncomp != rec.ncomponents())
          fail(path, line,
               fmt::format("{} columns where earlier lines have {}", words.size(),
                           rec.ncomponents() + 1));
        const double t = parse_number(words[0], path, line);
        if (t < 0.0) fail(path, line, fmt::format("negative time {}", t));
        rec.time.push_back(t);
        for (int c = 0; c < ncomp; ++c)
          rec.accel[c].push_back(parse_number(words[c + 1], path, line));
        check_increasing(rec, path, line);
      }
      if (rec.nsamples() < 2) fail(path, 0, "a record needs at least two samples");
      return rec;
    }

    // The fourth line of an AT2 file: "NPTS=  5590, DT=   .0050 SEC" or "5590  .0050  NPTS, DT".
    void parse_at2_npts_dt(const std::string &text, const std::string &path, int &npts, double &dt)
    {
      static const std::regex keyed(R"(NPTS\s*=\s*(\d+)\s*,?\s*DT\s*=\s*([-+0-9.eE]+))",
                                    std::regex::icase);
      static const std::regex plain(R"(^\s*(\d+)\s+([-+0-9.eE]+)\s+NPTS)", std::regex::icase);
      std::smatch m;
      if (!std::regex_search(text, m, keyed) && !std::regex_search(text, m, plain))
        fail(path, 4, "expected 'NPTS= n, DT= dt' (PEER NGA .AT2 header)");
      npts = parse_count(m[1].str(), path, 4);
      dt = parse_number(m[2].str(), path, 4);
      if (npts < 2)
        fail(path, 4, fmt::format("NPTS = {}: a record needs at least two samples", npts));
      if (dt <= 0.0) fail(path, 4, fmt::format("DT = {} must be positive", dt));
    }

    // The values of an AT2 data line. The records are written in fixed-width E format, and a
    // negative value that fills its field runs into the one before ("1.234E-03-5.678E-03", as
    // in some PEER files): a sign that follows a digit or a point starts a new value.
    std::vector<std::string> at2_values(const std::string &text)
    {
      std::string spaced;
      for (std::size_t k = 0; k < text.size(); ++k) {
        const char c = text[k];
        const bool sign_inside_a_word = (c == '-' || c == '+') && k > 0 &&
            (std::isdigit(static_cast<unsigned char>(text[k - 1])) || text[k - 1] == '.');
        if (sign_inside_a_word) spaced += ' ';
        spaced += c;
      }
      return Tokenizer(spaced).as_vector();
    }

    Accelerogram read_at2(std::istream &in, const std::string &path)
    {
      std::string text;
      int line = 0;
      for (; line < 4; ++line)
        if (!std::getline(in, text)) fail(path, line + 1, "file ends inside the 4-line AT2 header");
      int npts = 0;
      double dt = 0.0;
      parse_at2_npts_dt(text, path, npts, dt);

      Accelerogram rec;
      rec.accel.resize(1);
      while (std::getline(in, text)) {
        ++line;
        for (const auto &word : at2_values(strip_comment(text))) {
          if (rec.nsamples() == npts)
            fail(path, line, fmt::format("more values than NPTS = {}", npts));
          rec.time.push_back(dt * rec.nsamples());
          rec.accel[0].push_back(parse_number(word, path, line));
        }
      }
      if (rec.nsamples() != npts)
        fail(path, 0,
             fmt::format("found {} values where the header says NPTS = {}", rec.nsamples(), npts));
      return rec;
    }

  }    // namespace

  Accelerogram read_accelerogram(const std::string &path, AccelerogramFormat format)
  {
    std::ifstream in(path);
    if (!in) fail(path, 0, "cannot open the file");
    if (format == AccelerogramFormat::AUTO)
      format = ends_with_at2(path) ? AccelerogramFormat::AT2 : AccelerogramFormat::TABLE;
    return (format == AccelerogramFormat::AT2) ? read_at2(in, path) : read_table(in, path);
  }

}    // namespace EDEM
}    // namespace LAMMPS_NS
