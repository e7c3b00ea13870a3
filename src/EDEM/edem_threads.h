/* ------------------------------------------------------------------------
   EDEM for LAMMPS: the Extended Distinct Element Method as a LAMMPS package
   Copyright (2026) the EDEM for LAMMPS developers

   This program is free software; you can redistribute it and/or modify it under the terms of
   the GNU General Public License, version 2, as published by the Free Software Foundation
   (the license of LAMMPS). It is distributed in the hope that it will be useful, but WITHOUT
   ANY WARRANTY. See the LICENSE file in the top-level directory of the project.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   EDEM for LAMMPS: what bond_style edem/omp and pair_style edem/omp (src/OPENMP) share, the
   threads of LAMMPS's OPENMP package over a style's list. Included by them only: it needs the
   OPENMP package's classes.
------------------------------------------------------------------------- */

#ifndef LMP_EDEM_THREADS_H
#define LMP_EDEM_THREADS_H

#include "atom.h"
#include "comm.h"
#include "fix_omp.h"
#include "thr_data.h"
#include "thr_omp.h"
#include "timer.h"

#include "omp_compat.h"
#if defined(_OPENMP)
#include <omp.h>
#endif

namespace LAMMPS_NS {

class EDEMThreads : public ThrOMP {
 protected:
  EDEMThreads(LAMMPS *lmp, int thr_style) : ThrOMP(lmp, thr_style) {}

  // work(first, last, thr) for each thread's contiguous part [first, last) of `count` items
  // (the bond list's entries, the neighbor list's atoms), its forces and torques into thr's
  // arrays; the parts' tallies summed by reduce_thr, timed as `section`
  template <class Work>
  void in_threads(void *style, int eflag, int vflag, double *eatom, double **vatom, int count,
                  Timer::ttype section, Work &&work)
  {
    const int nall = lmp->atom->nlocal + lmp->atom->nghost;
    const int nthreads = lmp->comm->nthreads;
#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(style, eflag, vflag, eatom, vatom, count, \
                                                 section, work)
#endif
    {
      int first, last, tid;
      loop_setup_thr(first, last, tid, count, nthreads);
      ThrData *thr = fix->get_thr(tid);
      thr->timer(Timer::START);
      ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
      work(first, last, thr);
      thr->timer(section);
      reduce_thr(style, eflag, vflag, thr);
    }
  }

  // the number of the calling thread (0 outside a parallel region)
  static int thread_number()
  {
#if defined(_OPENMP)
    return omp_get_thread_num();
#else
    return 0;
#endif
  }
};

}    // namespace LAMMPS_NS

#endif
