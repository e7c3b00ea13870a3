# The EDEM package in a LAMMPS tree (placed there by scripts/install-into-lammps.sh of the
# EDEM for LAMMPS project): its styles derive from the BPM package's classes.
if(NOT PKG_BPM)
  message(FATAL_ERROR "The EDEM package needs the BPM package: configure with -D PKG_BPM=on")
endif()
