#!/usr/bin/env bash
# Adds the EDEM package to a LAMMPS source tree (stable 29 Aug 2024 or later) the way LAMMPS's
# own packages sit in it, for users who build their own LAMMPS:
#
#   scripts/install-into-lammps.sh /path/to/lammps
#
# then, with CMake:      cmake -S /path/to/lammps/cmake -B build -D PKG_BPM=on -D PKG_EDEM=on ...
# or the legacy make:    cd /path/to/lammps/src && make yes-bpm yes-edem && make mpi
# (the OpenMP variants of its styles, bond_style edem/omp and pair_style edem/omp: -D PKG_OPENMP=on,
# or make yes-openmp after yes-edem)
#
# It copies src/EDEM (the sources, README, Install.sh) to <tree>/src/EDEM (and removes the
# sources there that the package no longer has), the OpenMP variants of its styles
# (src/OPENMP) to <tree>/src/OPENMP, and
# cmake/Packages/EDEM.cmake to <tree>/cmake/Modules/Packages/, and adds EDEM to the package
# lists of <tree>/cmake/CMakeLists.txt. Running it again updates the files (only those that
# differ). No file of the tree is changed in place: an edited file is written anew, so a tree
# of hard links to another tree (cp -al) leaves the other one as it was.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
tree=${1:?usage: install-into-lammps.sh /path/to/lammps (the top of a LAMMPS source tree)}
tree=$(cd "$tree" && pwd)
lists=$tree/cmake/CMakeLists.txt
if [ ! -f "$lists" ] || [ ! -f "$tree/src/version.h" ]; then
  echo "install-into-lammps: $tree is not a LAMMPS source tree (no cmake/CMakeLists.txt, src/version.h)" >&2
  exit 2
fi
if [ ! -f "$tree/src/BPM/bond_bpm.h" ] || [ ! -f "$tree/src/fix_bond_history.h" ]; then
  echo "install-into-lammps: $tree has no BPM package or FixBondHistory: EDEM needs LAMMPS stable 29 Aug 2024 or later" >&2
  exit 2
fi

copy_if_different() {    # source target: a new file (the old one unlinked, not overwritten)
  cmp -s "$1" "$2" || cp --remove-destination "$1" "$2"
}

mkdir -p "$tree/src/EDEM"
for file in "$here"/src/EDEM/*.cpp "$here"/src/EDEM/*.h "$here"/src/EDEM/README "$here"/src/EDEM/Install.sh; do
  copy_if_different "$file" "$tree/src/EDEM/$(basename "$file")"
done
# sources the package no longer has (LAMMPS builds every file of the folder)
for file in "$tree"/src/EDEM/*.cpp "$tree"/src/EDEM/*.h; do
  [ -e "$file" ] && [ ! -e "$here/src/EDEM/$(basename "$file")" ] && rm -f "$file"
done
# the OpenMP variants of EDEM's styles go where LAMMPS keeps those of every package, src/OPENMP:
# LAMMPS builds them with the OPENMP package when EDEM is installed too (CMake and make alike)
for file in "$here"/src/OPENMP/*_omp.cpp "$here"/src/OPENMP/*_omp.h; do
  copy_if_different "$file" "$tree/src/OPENMP/$(basename "$file")"
done
for file in "$tree"/src/OPENMP/*_edem_omp.cpp "$tree"/src/OPENMP/*_edem_omp.h; do
  [ -e "$file" ] && [ ! -e "$here/src/OPENMP/$(basename "$file")" ] && rm -f "$file"
done
copy_if_different "$here/cmake/Packages/EDEM.cmake" "$tree/cmake/Modules/Packages/EDEM.cmake"

# EDEM in the list of standard packages (PKG_EDEM) and among the packages whose own
# Packages/<name>.cmake is included after their sources (EDEM.cmake checks its dependency)
if ! grep -q '^  EDEM$' "$lists"; then
  edited=$(mktemp "$lists.XXXXXX")
  awk '{ print }
       /^set\(STANDARD_PACKAGES$/ { print "  EDEM" }' "$lists" |
    sed 's/^foreach(PKG_WITH_INCL CORESHELL /foreach(PKG_WITH_INCL EDEM CORESHELL /' > "$edited"
  if ! grep -q '^  EDEM$' "$edited" || ! grep -q 'PKG_WITH_INCL EDEM ' "$edited"; then
    rm -f "$edited"
    echo "install-into-lammps: $lists has no package list this script knows: add EDEM to STANDARD_PACKAGES by hand" >&2
    exit 1
  fi
  chmod --reference="$lists" "$edited"
  mv "$edited" "$lists"
fi
echo "EDEM installed into $tree: cmake -D PKG_BPM=on -D PKG_EDEM=on, or make yes-bpm yes-edem"
