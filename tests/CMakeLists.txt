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
  test_contacts
  test_deposition_properties
  test_methods_agree
  test_cli
  test_circle_rectangle
  test_statistics
  test_analysis
  test_ensemble
  test_render
  test_plot
  test_percolation
  test_npy
  test_trace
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
