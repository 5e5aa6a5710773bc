cmake_minimum_required(VERSION 3.25)
project(pourpack VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(POURPACK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POURPACK_TESTS "Build the tests" ON)
option(POURPACK_BENCH "Build the benchmarks" ON)
option(POURPACK_FUZZ "Build the libFuzzer harnesses of every reader (clang++ only; tests/fuzz)" OFF)
# Unity builds (scripts/build turns them on): the files of the program and of
# the pictures compiled in batches, so CLI11's and nlohmann-json's headers and
# templates are compiled once a batch instead of once a file (the program's
# 15 files: 253 s of CPU one by one, 38 s in two batches), and the core
# library's (release: 251 s one by one, 161 s in four batches; its private
# helpers have names of their own, shared ones live in private headers). Off
# by default: an edit then recompiles one file, not its batch.
option(POURPACK_UNITY "Compile the library, the program and the pictures in unity batches (clean builds)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(POURPACK_SANITIZE)
  # float-cast-overflow is not part of -fsanitize=undefined: every
  # double -> integer conversion must be guarded, and this checks it.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(Boost REQUIRED)  # header-only: Boost.Math (Student t)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)  # .mat export (libmatio-dev)

add_library(pourpack
  src/packing.cpp
  src/memory/huge_pages.cpp
  src/distributions/radius_distribution.cpp
  src/distributions/sieve_file.cpp
  src/distributions/distribution_spec.cpp
  src/distributions/normal_quantile.cpp
  src/deposition/deposition.cpp
  src/deposition/exact_engine.cpp
  src/deposition/sphere_engine.cpp
  src/deposition/sphere_stepped_engine.cpp
  src/deposition/stepped_engine.cpp
  src/tapping/tapping.cpp
  src/tapping/knight_fit.cpp
  src/tapping/taps_csv.cpp
  src/deposition/rsa.cpp
  src/contacts/contact_graph.cpp
  src/contacts/contact_finder.cpp
  src/streaming/reachable_floor.cpp
  src/geometry/disc_rectangle_area.cpp
  src/geometry/sphere_box_volume.cpp
  src/geometry/sphere_cylinder_volume.cpp
  src/analysis/coordination.cpp
  src/analysis/packing_figures.cpp
  src/analysis/packing_analysis.cpp
  src/analysis/radial_profile.cpp
  src/analysis/bond_order.cpp
  src/analysis/rdf.cpp
  src/analysis/statistics.cpp
  src/analysis/ensemble.cpp
  src/analysis/validate.cpp
  src/analysis/validate_streamed.cpp
  src/io/packing_file_stream.cpp
  src/analysis/summary_checks.cpp
  src/io/atomic_file.cpp
  src/io/particles_csv.cpp
  src/io/matrix_market.cpp
  src/io/mtx_parsing.cpp
  src/io/connectivity_txt.cpp
  src/io/npy.cpp
  src/io/npy_parsing.cpp
  src/io/trace_csv.cpp
  src/io/folder.cpp
  src/io/output_folder.cpp
  src/io/packing_writer.cpp
  src/io/packing_stream.cpp
  src/options/generate_options.cpp
  src/io/foreign_particles.cpp
  src/io/extxyz_reader.cpp
  src/io/lammps_dump_reader.cpp
  src/analysis/defects.cpp
  src/io/export_common.cpp
  src/io/export_mat.cpp
  src/io/export_xyz.cpp
  src/io/export_lammps.cpp
  src/io/export_vtp.cpp
  src/options/analysis_options.cpp
  src/options/percolate_options.cpp
  src/analysis/percolation_run.cpp
  src/io/analysis_json.cpp
  src/io/ensemble_folders.cpp
  src/cluster/shards.cpp
  src/cluster/sweep.cpp
  src/cluster/sweep_csv.cpp
  src/calibration/calibration.cpp
)
# The calibrations that ship (data/calibration/*.json, made by
# scripts/make-calibrations) are built into the library as string literals,
# so `generate --target-eta` needs no data files at run time.
file(GLOB POURPACK_CALIBRATIONS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/calibration/*.json)
list(SORT POURPACK_CALIBRATIONS)
set(POURPACK_CALIBRATIONS_INC "")
foreach(f IN LISTS POURPACK_CALIBRATIONS)
  file(READ ${f} text)
  get_filename_component(name ${f} NAME)
  string(APPEND POURPACK_CALIBRATIONS_INC "{\"${name}\", R\"pourpack_json(${text})pourpack_json\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${f})
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/generated/shipped_calibrations.inc.new "${POURPACK_CALIBRATIONS_INC}")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/generated/shipped_calibrations.inc.new
               ${CMAKE_CURRENT_BINARY_DIR}/generated/shipped_calibrations.inc COPYONLY)
target_include_directories(pourpack
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(pourpack PUBLIC Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(pourpack PRIVATE PkgConfig::MATIO)
target_link_libraries(pourpack PRIVATE Boost::headers)  # Boost.Math, header-only
# Percolation (Newman-Ziff, clusters): its own folder and source list.
include(src/percolation/sources.cmake)
target_sources(pourpack PRIVATE ${POURPACK_PERCOLATION_SOURCES})
# Voronoi / Laguerre tessellation (CGAL in 2D, voro++ in 3D): src/voronoi/.
include(src/voronoi/sources.cmake)
target_sources(pourpack PRIVATE ${POURPACK_VORONOI_SOURCES})
target_link_libraries(pourpack PRIVATE ${POURPACK_VORONOI_LIBRARIES})
if(POURPACK_UNITY)
  set_target_properties(pourpack PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
endif()
# Position-independent for the Python module, the library's functions would
# be interposable, and GCC inlines none of them into the drops
# ([[gnu::flatten]]): the stability rule and the choice of motion stayed
# calls, 11 % more instructions per drop. The library is static: nothing is
# interposed.
target_compile_options(pourpack PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-semantic-interposition>)

# Pictures (cairo) in a library of their own, so the core needs no graphics.
include(src/render/sources.cmake)
add_library(pourpack_render ${POURPACK_RENDER_SOURCES})
if(POURPACK_UNITY)
  set_target_properties(pourpack_render PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 12)
endif()
target_include_directories(pourpack_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pourpack_render PUBLIC pourpack PkgConfig::CAIRO)

# MPI ranks (include/pourpack/cluster.hpp): one translation unit with <mpi.h>,
# in a small library of its own so that only the program links MPI. Without
# MPI, --mpi is an error (src/cluster/mpi_none.cpp).
# (FindMPI's C component needs the C language, enabled only for it.)
include(CheckLanguage)
check_language(C)
if(CMAKE_C_COMPILER)
  enable_language(C)
  find_package(MPI COMPONENTS C QUIET)
endif()
option(POURPACK_MPI "Build the MPI mode of pourpack (--mpi; needs MPI, e.g. libopenmpi-dev)" ${MPI_FOUND})
if(POURPACK_MPI)
  find_package(MPI COMPONENTS C REQUIRED)
  add_library(pourpack_cluster src/cluster/distributed_runs.cpp src/cluster/mpi_job.cpp)
  target_link_libraries(pourpack_cluster PUBLIC pourpack PRIVATE MPI::MPI_C)
  find_program(POURPACK_MPIEXEC NAMES mpirun mpiexec HINTS ${MPI_HOME} ENV MPI_HOME)
else()
  add_library(pourpack_cluster src/cluster/distributed_runs.cpp src/cluster/mpi_none.cpp)
  target_link_libraries(pourpack_cluster PUBLIC pourpack)
endif()

add_executable(pourpack_cli
  apps/pourpack/main.cpp
  apps/pourpack/options.cpp
  apps/pourpack/cmd_generate.cpp
  apps/pourpack/cmd_validate.cpp
  apps/pourpack/cmd_analyze.cpp
  apps/pourpack/cmd_ensemble.cpp
  apps/pourpack/cmd_paper.cpp
  apps/pourpack/analysis_json.cpp
  apps/pourpack/packing_input.cpp
  apps/pourpack/cmd_render.cpp
  apps/pourpack/cmd_plot.cpp
  apps/pourpack/cmd_percolate.cpp
  apps/pourpack/cmd_export.cpp
  apps/pourpack/cmd_tap.cpp
  apps/pourpack/cmd_voronoi.cpp
  apps/pourpack/cmd_merge.cpp
  apps/pourpack/cmd_sweep.cpp
  apps/pourpack/cmd_calibrate.cpp
)
set_target_properties(pourpack_cli PROPERTIES OUTPUT_NAME pourpack)
target_include_directories(pourpack_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/apps/pourpack)
target_link_libraries(pourpack_cli PRIVATE pourpack pourpack_render pourpack_cluster nlohmann_json::nlohmann_json CLI11::CLI11)
# CLI11 2.1 (header-only) and nlohmann-json: their templates and CLI11's
# global validators are compiled in every file that includes them, most of
# each file's compile time. A unity build compiles them once a batch; else a
# precompiled header saves their parsing.
if(POURPACK_UNITY)
  set_target_properties(pourpack_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
else()
  target_precompile_headers(pourpack_cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)
endif()

# The Python module `pourpack` (pybind11, numpy): python/, docs/python.md.
# Debian's interpreter by default: the first python3 on PATH may lack numpy.
if(EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python 3 interpreter of the module and its tests")
endif()
find_package(Python3 COMPONENTS Interpreter Development QUIET)
find_package(pybind11 CONFIG QUIET)
option(POURPACK_PYTHON "Build the Python module pourpack (needs pybind11 and Python 3)" ${pybind11_FOUND})
if(POURPACK_PYTHON)
  add_subdirectory(python)
endif()

if(POURPACK_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(POURPACK_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  endif()
endif()
if(POURPACK_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
