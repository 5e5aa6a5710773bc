add_executable(pourpack_bench bench_pourpack.cpp)
target_link_libraries(pourpack_bench PRIVATE pourpack benchmark::benchmark)
# The engine and geometry kernels are private: their headers sit beside the sources.
target_include_directories(pourpack_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The scale benchmark of scripts/bench: a plain main (no Google Benchmark).
add_executable(pourpack_bench_scale bench_scale.cpp)
target_link_libraries(pourpack_bench_scale PRIVATE pourpack)

# Deposition rate of the exact sphere engine (issue 11): a plain main.
add_executable(pourpack_bench_sphere bench_sphere.cpp)
target_link_libraries(pourpack_bench_sphere PRIVATE pourpack)
target_include_directories(pourpack_bench_sphere PRIVATE ${PROJECT_SOURCE_DIR}/src)
