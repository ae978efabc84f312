# SPDX-License-Identifier: MIT
# Every dependency comes from a Debian 12 package; nothing is vendored or downloaded at build time.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)              # libeigen3-dev
find_package(OpenMP REQUIRED COMPONENTS CXX)              # libgomp (g++)
# libnlopt-cxx-dev installs its config under cmake/nlopt_cxx, beside the C library's cmake/nlopt; ask for
# that folder first so that the C++ build (with the StoGO and AGS algorithms) is the one linked.
find_package(NLopt 2.7 REQUIRED CONFIG NO_DEFAULT_PATH PATHS "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx"
             "${CMAKE_INSTALL_PREFIX}/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx")
if(NOT TARGET NLopt::nlopt_cxx)
  message(FATAL_ERROR "NLopt C++ library not found (apt-get install libnlopt-cxx-dev); found ${NLopt_DIR}")
endif()
find_package(HDF5 REQUIRED COMPONENTS C)                  # libhdf5-dev (serial)
find_package(tomlplusplus 3 REQUIRED CONFIG)              # libtomlplusplus-dev
find_package(CLI11 2 REQUIRED CONFIG)                     # libcli11-dev
find_package(Boost 1.74 REQUIRED)                         # libboost-dev (Math, Random headers)
find_package(PkgConfig REQUIRED)
# Debian's FFTW CMake config is incomplete (it names files the package does not ship); pkg-config is reliable.
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)   # libfftw3-dev
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)  # librandom123-dev (header only)
add_library(seacable_random123 INTERFACE)
target_include_directories(seacable_random123 SYSTEM INTERFACE "${RANDOM123_INCLUDE_DIR}")

# MPI is optional: the program builds and runs without it (one rank).
find_package(MPI COMPONENTS CXX QUIET)
option(SEACABLE_WITH_MPI "Distribute runs over MPI ranks" ${MPI_CXX_FOUND})
if(SEACABLE_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "SEACABLE_WITH_MPI=ON but no MPI was found (apt-get install libopenmpi-dev openmpi-bin)")
endif()
message(STATUS "seacable: MPI ${SEACABLE_WITH_MPI}, HDF5 ${HDF5_VERSION}, Eigen ${Eigen3_VERSION}")
