# The EDEM package in a LAMMPS tree (placed there by scripts/install-into-lammps.sh of the
# EDEM for LAMMPS project), and in this project's own build: its styles derive from the BPM
# package's classes, and compute edem/stability (the time-step check of bond_style edem) uses
# Eigen 3's eigen-solver, header only: Debian's libeigen3-dev, or the folder of an
# Eigen3Config.cmake named with -D Eigen3_DIR=...
if(NOT PKG_BPM)
  message(FATAL_ERROR "The EDEM package needs the BPM package: configure with -D PKG_BPM=on")
endif()
# (no version in find_package: Eigen's config accepts only its own major version; another
# package of the tree, MACHDYN with DOWNLOAD_EIGEN3, may have made the target already)
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 NO_MODULE)
endif()
if(NOT TARGET Eigen3::Eigen OR (DEFINED Eigen3_VERSION AND Eigen3_VERSION VERSION_LESS 3.3))
  message(FATAL_ERROR "The EDEM package needs Eigen 3.3 or later (the eigen-solver of compute "
                      "edem/stability): install libeigen3-dev, or name the folder of "
                      "Eigen3Config.cmake with -D Eigen3_DIR=/path/to/share/eigen3/cmake")
endif()
message(STATUS "EDEM: Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")
target_link_libraries(lammps PRIVATE Eigen3::Eigen)
