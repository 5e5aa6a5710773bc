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
)
foreach(name IN LISTS POURPACK_TEST_FILES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    add_executable(${name} ${name}.cpp)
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
foreach(name IN ITEMS test_cli test_cli_3d test_exact_engine test_packing_checksums)
  if(TARGET ${name})
    add_dependencies(${name} pourpack_cli)
  endif()
endforeach()
set_source_files_properties(test_packing_checksums.cpp PROPERTIES
  OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/packing-checksums.txt)

# Crash safety: kills the real `pourpack` program at random moments (about a
# minute; needs the program built first).
add_executable(test_crash_safety test_crash_safety.cpp)
target_include_directories(test_crash_safety PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_crash_safety PRIVATE pourpack GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(test_crash_safety PRIVATE POURPACK_CLI="$<TARGET_FILE:pourpack_cli>")
add_dependencies(test_crash_safety pourpack_cli)
gtest_discover_tests(test_crash_safety DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
