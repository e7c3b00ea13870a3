# Install (mode 1), update (2) or remove (0) the EDEM package's files in LAMMPS's src/ for the
# legacy make build:  make yes-bpm yes-edem  /  make no-edem
# EDEM's styles derive from the BPM package's classes, so BPM must be installed first.

mode=$1
LC_ALL=C
export LC_ALL

if (test $mode = 1 || test $mode = 2) && (test ! -e ../bond_bpm.h); then
  echo "Must install the BPM package before EDEM (make yes-bpm)"
  exit 1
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
