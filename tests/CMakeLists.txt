find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per concept, so a failure names its area.
set(POURPACK_TEST_FILES
  test_random
  test_distributions
  test_io
  test_validate
  test_stepped_engine
  test_exact_engine
  test_tall_columns
  test_rolling_friction
  test_calibration
  test_cylinder
  test_cylinder_commands
  test_sphere_engine
  test_sphere_stepped
  test_contacts
  test_deposition_properties
  test_methods_agree
  test_cli
  test_cli_paper
  test_cli_3d
  test_circle_rectangle
  test_statistics
  test_analysis
  test_ensemble
  test_render
  test_render_spheres
  test_plot
  test_percolation
  test_npy
  test_trace
  test_folder
  test_packing_checksums
  test_export
  test_foreign_packings
  test_tapping
  test_voronoi
  test_voronoi_cli
  test_rsa
  test_bond_order
  test_shards
  test_sweep
  test_mpi
  test_rdf
  test_packing_stream
  test_validate_streamed
  test_reachable_floor
  test_packing_figures
  test_streaming
)
# Build time (CI runs two builds on two cores): GoogleTest and nlohmann-json
# are parsed once, into a header precompiled by the first test and reused by
# the others (the test executables share every flag and definition), and the
# test files themselves are optimised at -O1 (the library they test keeps the
# build type's -O2/-O3; at -O2 the expanded assertions took twice as long to
# compile, for tests whose time is spent in the library).
set(pch_owner "")
foreach(name IN LISTS POURPACK_TEST_FILES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    add_executable(${name} ${name}.cpp)
    target_compile_options(${name} PRIVATE -O1)
    if(pch_owner)
      target_precompile_headers(${name} REUSE_FROM ${pch_owner})
    else()
      target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <nlohmann/json.hpp> <string> <vector>)
      set(pch_owner ${name})
    endif()
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PRIVATE pourpack pourpack_render GTest::gtest_main nlohmann_json::nlohmann_json)
    target_compile_definitions(${name} PRIVATE
      POURPACK_CLI="$<TARGET_FILE:pourpack_cli>"
      POURPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  endif()
endforeach()

# These run the `pourpack` program, so it is built with them. The byte-identity
# test (its packing files against tests/data/packing-checksums.txt) names its
# tests from that file: a change there rebuilds it and lists them again.
foreach(name IN ITEMS test_cli test_cli_3d test_streaming test_validate_streamed test_exact_engine test_packing_checksums test_export test_foreign_packings test_voronoi_cli
                     test_cylinder_commands test_rsa test_tapping test_rdf test_shards test_sweep test_mpi)
  if(TARGET ${name})
    add_dependencies(${name} pourpack_cli)
  endif()
endforeach()
# MPI ranks (docs/cluster.md): run under mpirun when the program has --mpi.
if(TARGET test_mpi AND POURPACK_MPI AND POURPACK_MPIEXEC)
  target_compile_definitions(test_mpi PRIVATE POURPACK_MPIEXEC="${POURPACK_MPIEXEC}")
endif()
set_source_files_properties(test_packing_checksums.cpp PROPERTIES
  OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/packing-checksums.txt)

# Crash safety: kills the real `pourpack` program at random moments (about a
# minute; needs the program built first).
add_executable(test_crash_safety test_crash_safety.cpp)
target_compile_options(test_crash_safety PRIVATE -O1)
target_include_directories(test_crash_safety PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_crash_safety PRIVATE pourpack GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(test_crash_safety PRIVATE POURPACK_CLI="$<TARGET_FILE:pourpack_cli>"
  $<$<BOOL:${POURPACK_SANITIZE}>:POURPACK_SANITIZED>)
add_dependencies(test_crash_safety pourpack_cli)
gtest_discover_tests(test_crash_safety DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# The Python module (tests/python, pytest): in process against the real
# `pourpack` program (POURPACK_CLI). Not in the sanitizer build: there the
# extension is ASan-instrumented and the interpreter is not, which needs
# libasan preloaded into python3, and detect_leaks=1 then reports CPython's
# own allocations; the module's C++ is the library, which the sanitizer build
# tests through every other test.
if(TARGET _pourpack AND NOT POURPACK_SANITIZE)
  add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -p no:cacheprovider -q ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${POURPACK_PYTHON_PATH};POURPACK_CLI=$<TARGET_FILE:pourpack_cli>;PYTHONDONTWRITEBYTECODE=1")
endif()

# The exchange formats (docs/formats.md): test_export reads .mat back with
# matio; tests/formats/ reads every format with the real programs (scipy,
# Octave, LAMMPS, VTK). Exit 77 is a skip (program missing), a failure under
# CI=true.
if(TARGET test_export)
  target_link_libraries(test_export PRIVATE PkgConfig::MATIO)
endif()
set(POURPACK_FORMAT_TESTS mat_scipy mat_octave xyz lammps vtp doc_snippets)
foreach(name IN LISTS POURPACK_FORMAT_TESTS)
  set(script ${CMAKE_CURRENT_SOURCE_DIR}/formats/check_${name}.py)
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/formats-scratch/${name})
  if(EXISTS /usr/bin/python3)
    add_test(NAME formats_${name} COMMAND /usr/bin/python3 ${script} $<TARGET_FILE:pourpack_cli> ${scratch})
  else()
    add_test(NAME formats_${name} COMMAND sh -c "echo 'SKIP: /usr/bin/python3 not found'; [ \"$CI\" = true ] && exit 1; exit 77")
  endif()
  set_tests_properties(formats_${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()
