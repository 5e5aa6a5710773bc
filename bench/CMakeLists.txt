add_executable(pourpack_bench bench_pourpack.cpp)
target_link_libraries(pourpack_bench PRIVATE pourpack benchmark::benchmark)
