# EDEM for LAMMPS: builds LAMMPS (4 Feb 2025 or a user's tree, stable 29 Aug 2024 or later)
# with the EDEM package of this repository compiled in, plus the tests.
#
#   cmake -S . -B build [-DLAMMPS_SOURCE_DIR=/path/to/lammps]
#   cmake --build build
#
# Without LAMMPS_SOURCE_DIR the verified source of Debian's `lammps` package (trixie,
# 20250204+dfsg.1) is fetched into a cache outside the clone by scripts/fetch-lammps.sh.
cmake_minimum_required(VERSION 3.18)
project(edem-lammps LANGUAGES CXX)

set(LAMMPS_SOURCE_DIR "" CACHE PATH
    "Top directory of a LAMMPS source tree (holds cmake/ and src/); empty: fetch LAMMPS 4Feb2025")
if(NOT LAMMPS_SOURCE_DIR)
  execute_process(COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/fetch-lammps.sh
                  OUTPUT_VARIABLE fetched_tree OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE fetch_status)
  if(NOT fetch_status EQUAL 0)
    message(FATAL_ERROR "Fetching the LAMMPS source failed; name a tree with -DLAMMPS_SOURCE_DIR=")
  endif()
  set(LAMMPS_SOURCE_DIR "${fetched_tree}" CACHE PATH "Top directory of a LAMMPS source tree" FORCE)
endif()
# LAMMPS's own CMake uses LAMMPS_SOURCE_DIR for <tree>/src in its scope; here it is the top.
get_filename_component(LAMMPS_TREE "${LAMMPS_SOURCE_DIR}" ABSOLUTE)
if(NOT EXISTS "${LAMMPS_TREE}/cmake/CMakeLists.txt" OR NOT EXISTS "${LAMMPS_TREE}/src/version.h")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} is not a LAMMPS source tree "
                      "(expected cmake/CMakeLists.txt and src/version.h in it)")
endif()
if(NOT EXISTS "${LAMMPS_TREE}/src/BPM/bond_bpm.h" OR NOT EXISTS "${LAMMPS_TREE}/src/fix_bond_history.h")
  message(FATAL_ERROR "The LAMMPS tree ${LAMMPS_TREE} has no BPM package or FixBondHistory: "
                      "EDEM needs LAMMPS stable 29 Aug 2024 or later")
endif()
message(STATUS "EDEM: building on the LAMMPS tree ${LAMMPS_TREE}")

# ccache, with the paths inside this clone made relative (CCACHE_BASEDIR), so that every clone
# of the project on the machine reuses the objects another clone compiled
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER
      "${CMAKE_COMMAND};-E;env;CCACHE_BASEDIR=${CMAKE_CURRENT_SOURCE_DIR};${CCACHE_PROGRAM}"
      CACHE STRING "compiler launcher")
endif()

# The LAMMPS packages EDEM needs (see README.md): BPM (BondBPM, fix bond/history users,
# atom style bpm/sphere, bpm/rotational for comparisons), GRANULAR (pair granular as the
# contact-law reference, fix wall/gran), MOLECULE (bond/angle styles and atom styles used by
# LAMMPS's force-style test harness). MPI and the shared library are always on.
set(BUILD_MPI ON CACHE BOOL "Build MPI version" FORCE)
set(BUILD_SHARED_LIBS ON CACHE BOOL "Build shared library" FORCE)
foreach(pkg BPM GRANULAR MOLECULE)
  set(PKG_${pkg} ON CACHE BOOL "Build ${pkg} Package" FORCE)
endforeach()
# Threads: LAMMPS's OPENMP package and EDEM's styles for it (bond_style edem/omp, pair_style
# edem/omp, in src/OPENMP as LAMMPS keeps the OpenMP variants of other packages' styles), where
# the compiler has OpenMP; -D PKG_OPENMP=off leaves them out (a build folder keeps the setting it
# was first configured with: -D BUILD_OMP=on -D PKG_OPENMP=on turns them on in an older one)
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  set(BUILD_OMP ON CACHE BOOL "Build with OpenMP support")
else()
  set(BUILD_OMP OFF CACHE BOOL "Build with OpenMP support")
endif()
set(PKG_OPENMP ${BUILD_OMP} CACHE BOOL "Build OPENMP Package")

# Register the EDEM styles before LAMMPS generates its style headers. The package cannot be
# added to LAMMPS's fixed package list without editing the tree, so it is compiled into the
# lammps target from here and added to the "Installed packages" list below.
set(EDEM_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/EDEM)
list(APPEND CMAKE_MODULE_PATH ${LAMMPS_TREE}/cmake/Modules)
include(StyleHeaderUtils)
RegisterStyles(${EDEM_SOURCE_DIR})
# the OpenMP variants of the EDEM styles that have one (LAMMPS's own rule: <style>_omp.h beside
# the style's header name), registered with the styles
set(EDEM_OPENMP_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/OPENMP)
if(PKG_OPENMP)
  # a tree EDEM was installed into has them in its src/OPENMP, which LAMMPS's OPENMP package
  # would compile too (two definitions of each class)
  if(EXISTS ${LAMMPS_TREE}/src/OPENMP/bond_edem_omp.h)
    message(FATAL_ERROR "The LAMMPS tree ${LAMMPS_TREE} has EDEM installed (its src/OPENMP holds "
                        "bond_edem_omp.h): build that tree itself with -D PKG_EDEM=on, or name "
                        "a tree without EDEM, or configure with -D PKG_OPENMP=off")
  endif()
  RegisterStylesExt(${EDEM_OPENMP_DIR} omp EDEM_OMP_SOURCES)
endif()

add_subdirectory(${LAMMPS_TREE}/cmake lammps)

file(GLOB EDEM_SOURCES CONFIGURE_DEPENDS ${EDEM_SOURCE_DIR}/[^.]*.cpp)
get_property(EDEM_OMP_SOURCES GLOBAL PROPERTY EDEM_OMP_SOURCES)
set(EDEM_COMPILE_OPTIONS -Wall -Wextra)
# EDEM_SANITIZE (scripts/test.sh --sanitize, in a build folder of its own): EDEM's sources with
# AddressSanitizer and UndefinedBehaviorSanitizer, every program linked with their run-time
# libraries; LAMMPS's own objects are compiled as always (ccache gives them back from the
# normal build)
option(EDEM_SANITIZE "Build the EDEM sources with AddressSanitizer and UBSan" OFF)
if(EDEM_SANITIZE)
  list(APPEND EDEM_COMPILE_OPTIONS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                                   -fno-omit-frame-pointer)
  target_link_options(lammps PUBLIC -fsanitize=address,undefined)
endif()
target_sources(lammps PRIVATE ${EDEM_SOURCES} ${EDEM_OMP_SOURCES})
target_include_directories(lammps PRIVATE ${EDEM_SOURCE_DIR} ${EDEM_OPENMP_DIR})
# the checks and dependencies of the package, as a LAMMPS tree with EDEM installed has them
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/Packages/EDEM.cmake)
# the warnings (and sanitizers) for EDEM's own files only (LAMMPS's are not ours to fix); the
# property must be set in the directory of the lammps target, LAMMPS's cmake/ folder
set_source_files_properties(${EDEM_SOURCES} ${EDEM_OMP_SOURCES} TARGET_DIRECTORY lammps
                            PROPERTIES COMPILE_OPTIONS "${EDEM_COMPILE_OPTIONS}")

# The same sources as a plugin (edemplugin.so) for LAMMPS's PLUGIN package, to load into a
# LAMMPS built from the same source and settings without EDEM: "plugin load edemplugin.so".
# It is not linked to this build's liblammps: the host LAMMPS provides the symbols.
find_package(MPI REQUIRED COMPONENTS CXX)
add_library(edemplugin MODULE ${CMAKE_CURRENT_SOURCE_DIR}/plugin/edemplugin.cpp ${EDEM_SOURCES})
target_include_directories(edemplugin PRIVATE ${EDEM_SOURCE_DIR} ${LAMMPS_TREE}/src
                                              ${LAMMPS_TREE}/src/BPM ${LAMMPS_TREE}/src/GRANULAR)
target_compile_definitions(edemplugin PRIVATE
                           $<TARGET_PROPERTY:lammps,INTERFACE_COMPILE_DEFINITIONS>)
target_compile_options(edemplugin PRIVATE ${EDEM_COMPILE_OPTIONS})
target_link_libraries(edemplugin PRIVATE MPI::MPI_CXX Eigen3::Eigen)
set_target_properties(edemplugin PROPERTIES PREFIX "" SUFFIX ".so")

# Add EDEM to the sorted package list LAMMPS generated (shown by `lmp -h` and `info`).
set(installed_pkgs_header ${CMAKE_CURRENT_BINARY_DIR}/lammps/styles/lmpinstalledpkgs.h)
file(READ ${installed_pkgs_header} installed_pkgs)
string(REGEX MATCHALL "\"[^\"]+\"" pkg_list "${installed_pkgs}")
list(APPEND pkg_list "\"EDEM\"")
list(REMOVE_DUPLICATES pkg_list)
list(SORT pkg_list)
string(REPLACE ";" ",\n  " pkg_lines "${pkg_list}")
file(WRITE ${installed_pkgs_header}.edem
     "#ifndef LMP_INSTALLED_PKGS_H\n#define LMP_INSTALLED_PKGS_H\n"
     "const char * LAMMPS_NS::LAMMPS::installed_packages[] =  {\n  ${pkg_lines},\n  NULL\n};\n#endif\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different
                ${installed_pkgs_header}.edem ${installed_pkgs_header})

# The LAMMPS Python module of the same tree, next to this build's liblammps.so, so that
# `from lammps import lammps` with PYTHONPATH=build/python loads this build and no other.
set(EDEM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
file(GLOB lammps_python_files ${LAMMPS_TREE}/python/lammps/*.py)
add_custom_target(python-module ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${EDEM_PYTHON_DIR}/lammps
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${lammps_python_files} ${EDEM_PYTHON_DIR}/lammps/
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:lammps> ${EDEM_PYTHON_DIR}/lammps/liblammps.so
  DEPENDS lammps
  COMMENT "Staging the LAMMPS Python module in ${EDEM_PYTHON_DIR}")

find_program(EDEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT EDEM_PYTHON)
  find_program(EDEM_PYTHON NAMES python3)
endif()

option(EDEM_ENABLE_TESTING "Build and register the EDEM tests" ON)
if(EDEM_ENABLE_TESTING)
  enable_testing()
  add_subdirectory(unittest)
endif()
