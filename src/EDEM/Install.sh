# Install (mode 1), update (2) or remove (0) the EDEM package's files in LAMMPS's src/ for the
# legacy make build:  make yes-bpm yes-edem  /  make no-edem  (and the OpenMP variants of its
# styles with make yes-openmp)
# EDEM's styles derive from the BPM package's classes, so BPM must be installed first.
# compute edem/stability uses Eigen 3 (header only): its include flags come from pkg-config
# (Debian's libeigen3-dev) or from EIGEN3_CFLAGS (-I/path/to/eigen3), and go into
# Makefile.package as the variable edem_eigen, named in PKG_SYSINC; no-edem removes both.

mode=$1
LC_ALL=C
export LC_ALL

if (test $mode = 1 || test $mode = 2) && (test ! -e ../bond_bpm.h); then
  echo "Must install the BPM package before EDEM (make yes-bpm)"
  exit 1
fi

eigen_flags=${EIGEN3_CFLAGS:-}
if (test $mode = 1 || test $mode = 2) && (test -z "$eigen_flags"); then
  if ! eigen_flags=$(pkg-config --cflags eigen3 2> /dev/null); then
    echo "EDEM needs Eigen 3 (compute edem/stability): install libeigen3-dev, or set"
    echo "EIGEN3_CFLAGS=-I/path/to/eigen3"
    exit 1
  fi
fi

for file in *.cpp *.h; do
  test -f ${file} || continue
  if (test $mode = 0); then
    rm -f ../${file}
  elif (! cmp -s ${file} ../${file}); then
    cp ${file} ..
    if (test $mode = 2); then
      echo "  updating src/${file}"
    fi
  fi
done

# the OpenMP variants of EDEM's styles, which the installer put into ../OPENMP: with the OPENMP
# package installed they come and go with EDEM (OPENMP's own Install.sh copies them only when
# EDEM is in already, and does not remove them with it)
for file in ../OPENMP/*_edem_omp.cpp ../OPENMP/*_edem_omp.h; do
  test -f ${file} || continue
  name=$(basename ${file})
  if (test $mode = 0); then
    rm -f ../${name}
  elif (test -e ../thr_omp.h) && (! cmp -s ${file} ../${name}); then
    cp ${file} ..
  fi
done

# Makefile.package: "edem_eigen = <flags>" before PKG_SYSINC's line, $(edem_eigen) in it
if (test -e ../Makefile.package); then
  sed -i -e 's/ *$(edem_eigen)//' -e '/^edem_eigen =/d' ../Makefile.package
  if (test $mode = 1 || test $mode = 2); then
    sed -i -e "s|^PKG_SYSINC =.*|& \$(edem_eigen)|" ../Makefile.package
    sed -i -e "/^PKG_SYSINC =/i edem_eigen = $eigen_flags" ../Makefile.package
  fi
fi
