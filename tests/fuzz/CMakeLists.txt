# libFuzzer harnesses of every reader and option parser (README.md here).
# Configured by the top CMakeLists.txt when POURPACK_FUZZ is ON; clang++ only:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DPOURPACK_FUZZ=ON -DPOURPACK_TESTS=OFF -DPOURPACK_BENCH=OFF
#   cmake --build build-fuzz --target fuzzers
# (scripts/fuzz does all of it). Each harness is fuzz_<name>; the library is
# rebuilt with the same instrumentation (-fsanitize=fuzzer-no-link plus the
# sanitizers), so that libFuzzer sees the readers' branches.
#
# POURPACK_FUZZ_COVERAGE=ON instruments for clang's source-based coverage
# instead of the sanitizers (scripts/fuzz --coverage, in build-cov).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "POURPACK_FUZZ needs clang++ (configure with -DCMAKE_CXX_COMPILER=clang++)")
endif()
option(POURPACK_FUZZ_COVERAGE "Instrument the fuzz build for source-based coverage instead of the sanitizers" OFF)
set(POURPACK_FUZZ_SECONDS 10 CACHE STRING "How long each harness's ctest fuzzing run lasts")

if(POURPACK_FUZZ_COVERAGE)
  set(instrument -fprofile-instr-generate -fcoverage-mapping)
else()
  # float-cast-overflow is part of clang's 'undefined'; named anyway, since
  # every double -> integer conversion in the readers must be guarded.
  set(instrument -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer)
endif()
target_compile_options(pourpack PRIVATE -fsanitize=fuzzer-no-link ${instrument})

set(POURPACK_FUZZERS
  particles_csv
  contacts_mtx
  summary_json
  sieve_csv
  particles_npy
  contacts_npy
  trace_csv
  radius_option
  mixture_option
  conducting_option
  extxyz
  lammps_dump
  shard_files
  sweep_csv
  taps_csv
  voronoi_files
  percolation_sums
  packing_file_stream
  calibration_json
)
add_custom_target(fuzzers)
foreach(name IN LISTS POURPACK_FUZZERS)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${instrument})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${instrument})
  target_link_libraries(fuzz_${name} PRIVATE pourpack)
  add_dependencies(fuzzers fuzz_${name})

  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  # Replays the seed corpus and the regression inputs (every input once).
  add_test(NAME fuzz_${name}_corpus COMMAND fuzz_${name} -runs=0 ${corpus})
  # A short bounded fuzzing run from the corpus (new inputs go to the build
  # folder, never into the source tree); fails on any crash, leak or hang.
  add_test(NAME fuzz_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-harness $<TARGET_FILE:fuzz_${name}> ${name}
                   ${POURPACK_FUZZ_SECONDS} ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(fuzz_${name}_corpus fuzz_${name} PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
    TIMEOUT 300)
endforeach()
