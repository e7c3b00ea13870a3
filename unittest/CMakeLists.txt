# EDEM tests, registered with ctest:
#  - GoogleTest programs that drive LAMMPS through its C++ API (as LAMMPS's unittest/commands),
#  - LAMMPS's own force-style harness, built from the LAMMPS tree, on this project's YAML files,
#  - pytest for tools/, the Python module and the multi-rank (mpirun) comparisons.
find_package(GTest 1.10 REQUIRED CONFIG)
find_package(YAML REQUIRED)    # LAMMPS's FindYAML (libyaml), from ${LAMMPS_TREE}/cmake/Modules
find_package(MPI REQUIRED COMPONENTS CXX)
string(REPLACE ";" "|" PLAIN_LAMMPS_LAUNCHER "${CMAKE_CXX_COMPILER_LAUNCHER}")

set(LAMMPS_UNITTEST_DIR ${LAMMPS_TREE}/unittest)
set(LAMMPS_FORCE_STYLE_DIR ${LAMMPS_UNITTEST_DIR}/force-styles)
set(EDEM_TEST_ENVIRONMENT
    "PYTHONPATH=${EDEM_PYTHON_DIR}:${PROJECT_SOURCE_DIR}/tools"
    "EDEM_LMP=$<TARGET_FILE:lmp>"
    "EDEM_BUILD_DIR=${CMAKE_BINARY_DIR}"
    "EDEM_PLUGIN=$<TARGET_FILE:edemplugin>"
    "EDEM_PLAIN_LMP=${CMAKE_BINARY_DIR}/plain-lammps/lmp"
    "EDEM_INTREE_LMP=${CMAKE_BINARY_DIR}/intree/build/lmp"
    "EDEM_LAMMPS_TREE=${LAMMPS_TREE}"
    "EDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "MPIEXEC=${MPIEXEC_EXECUTABLE}"
    "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    "OMPI_MCA_rmaps_base_oversubscribe=1"
    "PYTHONDONTWRITEBYTECODE=1")
if(EDEM_SANITIZE)
  # a sanitizer's report stops the program; MPI's own allocations are not ours to check for leaks
  list(APPEND EDEM_TEST_ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1"
                                    "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endif()

# ---- GoogleTest programs on the LAMMPS C++ API --------------------------------------------
add_library(edem_test_main STATIC commands/edem_test_main.cpp)
target_link_libraries(edem_test_main PUBLIC lammps GTest::gmock MPI::MPI_CXX)
target_include_directories(edem_test_main PUBLIC ${LAMMPS_UNITTEST_DIR}/testing ${LAMMPS_TREE}/src
                                                 ${PROJECT_SOURCE_DIR}/src/EDEM)
target_compile_definitions(edem_test_main PUBLIC
    EDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB EDEM_COMMAND_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/test_*.cpp)
foreach(test_source ${EDEM_COMMAND_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE edem_test_main)
  target_compile_options(${test_name} PRIVATE -Wall -Wextra)
  add_test(NAME Commands:${test_name} COMMAND ${test_name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(Commands:${test_name} PROPERTIES ENVIRONMENT "${EDEM_TEST_ENVIRONMENT}")
endforeach()

# ---- LAMMPS's force-style harness, compiled from the LAMMPS tree --------------------------
add_library(style_tests STATIC ${LAMMPS_FORCE_STYLE_DIR}/yaml_writer.cpp
                               ${LAMMPS_FORCE_STYLE_DIR}/error_stats.cpp
                               ${LAMMPS_FORCE_STYLE_DIR}/test_config_reader.cpp
                               ${LAMMPS_FORCE_STYLE_DIR}/test_main.cpp)
# input files (in.fourmol, data.fourmol) are LAMMPS's; a YAML file may name another folder
# with the harness's -d option
target_compile_definitions(style_tests PRIVATE TEST_INPUT_FOLDER=${LAMMPS_FORCE_STYLE_DIR}/tests)
target_include_directories(style_tests PUBLIC ${LAMMPS_FORCE_STYLE_DIR} ${LAMMPS_TREE}/src)
target_link_libraries(style_tests PUBLIC GTest::gmock Yaml::Yaml lammps MPI::MPI_CXX)

foreach(harness fix_timestep bond_style pair_style)
  add_executable(test_${harness} ${LAMMPS_FORCE_STYLE_DIR}/test_${harness}.cpp)
  target_link_libraries(test_${harness} PRIVATE style_tests)
endforeach()

# records named by the YAML files are read from the tests' working directory
configure_file(${PROJECT_SOURCE_DIR}/examples/edem/excite/synthetic-xyz.txt
               ${CMAKE_CURRENT_BINARY_DIR}/synthetic-xyz.txt COPYONLY)
file(GLOB FIX_TIMESTEP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/force-styles/fix-timestep-*.yaml)
foreach(yaml ${FIX_TIMESTEP_TESTS})
  string(REGEX REPLACE "^.*fix-timestep-(.*)\\.yaml" "FixTimestep:\\1" test_name ${yaml})
  add_test(NAME ${test_name} COMMAND test_fix_timestep ${yaml}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${test_name} PROPERTIES ENVIRONMENT "${EDEM_TEST_ENVIRONMENT}")
endforeach()

# bond and pair styles run on this project's own bonded sphere cluster (inputs/in.edem,
# data.edem); the harness's "single" tests build systems without radii, which EDEM styles
# cannot use, so the YAML files skip them and unittest/commands tests single() instead
foreach(kind bond pair)
  file(GLOB STYLE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/force-styles/${kind}-*.yaml)
  string(SUBSTRING ${kind} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${kind} 1 -1 rest)
  foreach(yaml ${STYLE_TESTS})
    string(REGEX REPLACE "^.*${kind}-(.*)\\.yaml" "\\1" style_name ${yaml})
    set(test_name "${first}${rest}Style:${style_name}")
    add_test(NAME ${test_name}
             COMMAND test_${kind}_style ${yaml} -d ${CMAKE_CURRENT_SOURCE_DIR}/force-styles/inputs
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(${test_name} PROPERTIES ENVIRONMENT "${EDEM_TEST_ENVIRONMENT}")
  endforeach()
endforeach()

# ---- a LAMMPS without EDEM, for the plugin test -------------------------------------------
# The same tree and settings (build type, integer sizes: a plugin must match them), with PLUGIN
# and the packages EDEM builds on; built only when
# asked for (scripts/test.sh does: cmake --build build --target plain-lammps).
include(ExternalProject)
ExternalProject_Add(plain-lammps
  SOURCE_DIR ${LAMMPS_TREE}/cmake
  BINARY_DIR ${CMAKE_BINARY_DIR}/plain-lammps
  LIST_SEPARATOR |
  CMAKE_ARGS -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DBUILD_MPI=ON -DBUILD_SHARED_LIBS=ON -DBUILD_OMP=OFF
             -DLAMMPS_SIZES=${LAMMPS_SIZES} -DPKG_PLUGIN=ON -DPKG_BPM=ON -DPKG_GRANULAR=ON -DPKG_MOLECULE=ON
             -DCMAKE_CXX_COMPILER_LAUNCHER=${PLAIN_LAMMPS_LAUNCHER}
  INSTALL_COMMAND ""
  EXCLUDE_FROM_ALL TRUE)

# ---- EDEM installed into a copy of the LAMMPS tree, as a user would --------------------------
# A copy of hard links (cp -al: no space, and the installer writes no file in place), EDEM
# added by scripts/install-into-lammps.sh, built with -D PKG_EDEM=on; the installer runs again
# before each build, so the copy follows src/EDEM. Built only when asked for, as plain-lammps.
set(INTREE_TREE ${CMAKE_BINARY_DIR}/intree/lammps)
set(EDEM_INSTALLER ${PROJECT_SOURCE_DIR}/scripts/install-into-lammps.sh)
ExternalProject_Add(intree-lammps
  SOURCE_DIR ${INTREE_TREE}
  SOURCE_SUBDIR cmake
  BINARY_DIR ${CMAKE_BINARY_DIR}/intree/build
  DOWNLOAD_COMMAND ${CMAKE_COMMAND} -E rm -rf ${INTREE_TREE}
           COMMAND cp -al ${LAMMPS_TREE} ${INTREE_TREE}
  PATCH_COMMAND bash ${EDEM_INSTALLER} ${INTREE_TREE}
  LIST_SEPARATOR |
  CMAKE_ARGS -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DBUILD_MPI=ON -DBUILD_SHARED_LIBS=ON -DBUILD_OMP=OFF
             -DLAMMPS_SIZES=${LAMMPS_SIZES} -DPKG_EDEM=ON -DPKG_BPM=ON -DPKG_GRANULAR=ON
             -DCMAKE_CXX_COMPILER_LAUNCHER=${PLAIN_LAMMPS_LAUNCHER}
  BUILD_COMMAND bash ${EDEM_INSTALLER} ${INTREE_TREE}
        COMMAND ${CMAKE_COMMAND} --build <BINARY_DIR>
  BUILD_ALWAYS TRUE
  INSTALL_COMMAND ""
  EXCLUDE_FROM_ALL TRUE)

# ---- pytest: one ctest entry per test file --------------------------------------------------
file(GLOB EDEM_PYTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py
                                         ${PROJECT_SOURCE_DIR}/tools/tests/test_*.py)
foreach(pytest_file ${EDEM_PYTESTS})
  get_filename_component(test_name ${pytest_file} NAME_WE)
  add_test(NAME Python:${test_name}
           COMMAND ${EDEM_PYTHON} -m pytest -q -p no:cacheprovider ${pytest_file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(Python:${test_name} PROPERTIES ENVIRONMENT "${EDEM_TEST_ENVIRONMENT}")
endforeach()
