cmake_minimum_required(VERSION 3.18)
# Debian's VTK 9.1 config needs C enabled (MPI::MPI_C), so C is listed on purpose.
project(cropcloud VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(CROPCLOUD_BUILD_GUI "Build the Qt/VTK desktop application" ON)
option(CROPCLOUD_BUILD_TESTS "Build the tests" ON)
option(CROPCLOUD_BUILD_BENCH "Build the benchmarks" ON)
option(CROPCLOUD_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
# Core's hand-vectorised loops (SSE2, AVX2) each have a scalar twin with the same numbers, used on other CPUs;
# this forces the twins on x86 too, to check that they agree (tests pass with the same figures).
option(CROPCLOUD_NO_SIMD "Build core with its scalar loops instead of SSE2/AVX2" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(PCL 1.12 REQUIRED COMPONENTS common io kdtree search filters sample_consensus segmentation features surface)

set(CROPCLOUD_SOURCE_DATA_DIR ${CMAKE_SOURCE_DIR}/tests/data)
# The shared folder (third-party data) beside the checkout; a worktree elsewhere can point at it with -D.
if(NOT CROPCLOUD_SHARED_DIR)
  get_filename_component(CROPCLOUD_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)
endif()

# The core's modules: each has core/src/<module>/sources.cmake and, optionally, tests/core/<module>.cmake.
set(CROPCLOUD_CORE_MODULES
    common
    io
    io_las
    io_laz
    io_formats
    synth
    filters
    ground
    heights
    cluster
    traits
    trees
    eval
    geo
    plots
    project
    register
    assemble
    growth
    selection
)
add_subdirectory(core)
if(CROPCLOUD_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
add_subdirectory(resources)
if(CROPCLOUD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CROPCLOUD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# Installation rules and the Debian package (CPack); last, so every target it installs exists.
add_subdirectory(packaging)
