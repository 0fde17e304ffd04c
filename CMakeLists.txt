cmake_minimum_required(VERSION 3.22)
# C is enabled because FindHDF5 needs it.
project(robotour VERSION 0.1.0 DESCRIPTION "Minimum-time tours for industrial robots" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every library goes into the shared librobotour (the installed package) and the Python module,
# so every object is position-independent; -fno-semantic-interposition keeps GCC inlining calls
# within a library as it does without -fPIC (no symbol of ours is meant to be interposed).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROBOTOUR_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(ROBOTOUR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ROBOTOUR_BUILD_BENCH "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-semantic-interposition)
endif()
if(ROBOTOUR_WERROR)
  add_compile_options(-Werror)
endif()

# Sanitizer builds (scripts/sanitize.sh builds them into build-asan/ and build-tsan/):
#   ROBOTOUR_SANITIZE=address,undefined  AddressSanitizer + UndefinedBehaviorSanitizer
#   ROBOTOUR_SANITIZE=thread             ThreadSanitizer
# UB is fatal (-fno-sanitize-recover) so a finding fails the test that triggered it.
set(ROBOTOUR_SANITIZE "" CACHE STRING "Sanitizers to build with: address,undefined | thread | empty")
if(ROBOTOUR_SANITIZE)
  if(ROBOTOUR_SANITIZE MATCHES "thread" AND ROBOTOUR_SANITIZE MATCHES "address")
    message(FATAL_ERROR "ROBOTOUR_SANITIZE: thread cannot be combined with address")
  endif()
  # -O2 -g1 instead of Release's -O3 -g: the instrumented build costs half the compile time (GCC 12
  # with ASan + UBSan on the TOPP-RA solver, then one 900-line file: 10.4 s of CPU against 21.7 s)
  # and the tests run at nearly Release speed; -g1 keeps the line tables that the reports' stack
  # traces need.
  set(ROBOTOUR_SANITIZE_FLAGS "-O2 -g1" CACHE STRING "Optimisation and debug flags of sanitizer builds")
  separate_arguments(sanitize_flags UNIX_COMMAND "${ROBOTOUR_SANITIZE_FLAGS}")
  add_compile_options(-fsanitize=${ROBOTOUR_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer ${sanitize_flags})
  add_link_options(-fsanitize=${ROBOTOUR_SANITIZE})
endif()

# libFuzzer harnesses (tests/fuzz/, scripts/fuzz.sh): needs clang; every library is instrumented
# for coverage and built with ASan + UBSan so a harness finds memory errors, not only crashes.
option(ROBOTOUR_FUZZ "Build the libFuzzer harnesses in tests/fuzz (clang only)" OFF)
if(ROBOTOUR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROBOTOUR_FUZZ needs clang (configure with CC=clang-14 CXX=clang++-14)")
  endif()
  # -O2 -g1 for the same reason as the sanitizer builds above: a cold CI build of build-fuzz/.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O2 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(urdfdom REQUIRED)
find_package(fcl REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# Cluster runs under mpirun / srun (engine/pipeline/cluster.hpp, docs/mpi.md): on when an MPI is found.
find_package(MPI COMPONENTS C QUIET)
option(ROBOTOUR_MPI "Run under mpirun/srun across ranks (needs MPI, e.g. Debian's libopenmpi-dev)" ${MPI_C_FOUND})
if(ROBOTOUR_MPI AND NOT MPI_C_FOUND)
  message(FATAL_ERROR "ROBOTOUR_MPI is ON but no MPI was found: install libopenmpi-dev or pass -DROBOTOUR_MPI=OFF")
endif()
message(STATUS "robotour: MPI cluster runs ${ROBOTOUR_MPI}")

include(GNUInstallDirs)
# Where the installed library and executable find the installed scripts (report.py and the
# viewer's files), relative to their own folder, so an installed tree can be moved as a whole.
set(ROBOTOUR_INSTALL_SCRIPTS_DIR ${CMAKE_INSTALL_DATADIR}/robotour/scripts)
file(RELATIVE_PATH ROBOTOUR_SCRIPTS_FROM_BIN ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${ROBOTOUR_INSTALL_SCRIPTS_DIR})
file(RELATIVE_PATH ROBOTOUR_SCRIPTS_FROM_LIB ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}
     ${CMAKE_INSTALL_PREFIX}/${ROBOTOUR_INSTALL_SCRIPTS_DIR})

configure_file(${CMAKE_CURRENT_SOURCE_DIR}/engine/version.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/robotour/version.hpp @ONLY)

add_subdirectory(solvers)
add_subdirectory(io)
add_subdirectory(engine)
add_subdirectory(api)

# The Python module `robotour` (python/, docs/python.md): on when pybind11 and the Python
# headers are found (Debian: pybind11-dev, python3-dev).
# Debian's interpreter, as the report scripts use (engine/output/outputs.cpp), not one first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
# Off by default in sanitizer and fuzz builds: an instrumented module cannot load into Debian's
# uninstrumented interpreter (the sanitizer runtime must come first).
set(ROBOTOUR_PYTHON_DEFAULT OFF)
set(ROBOTOUR_PYTHON_FOUND OFF)
if(Python3_FOUND AND pybind11_FOUND)
  set(ROBOTOUR_PYTHON_FOUND ON)
  if(NOT ROBOTOUR_SANITIZE AND NOT ROBOTOUR_FUZZ)
    set(ROBOTOUR_PYTHON_DEFAULT ON)
  endif()
endif()
option(ROBOTOUR_PYTHON "Build the Python module robotour (needs pybind11-dev and python3-dev)" ${ROBOTOUR_PYTHON_DEFAULT})
if(ROBOTOUR_PYTHON AND NOT ROBOTOUR_PYTHON_FOUND)
  message(FATAL_ERROR "ROBOTOUR_PYTHON is ON but pybind11 or the Python headers were not found: install pybind11-dev and python3-dev")
endif()
message(STATUS "robotour: Python module ${ROBOTOUR_PYTHON}")
if(ROBOTOUR_PYTHON)
  add_subdirectory(python)
endif()

include(cmake/install.cmake)

if(ROBOTOUR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(orocos_kdl REQUIRED)
  add_subdirectory(tests)
  if(ROBOTOUR_SANITIZE MATCHES "thread")
    add_subdirectory(tests/sanitizers)
  endif()
endif()
if(ROBOTOUR_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
if(ROBOTOUR_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
