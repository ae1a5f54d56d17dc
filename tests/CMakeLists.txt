include(GoogleTest)
add_executable(antenna_tests
  cantilever_test.cc
)
target_link_libraries(antenna_tests PRIVATE antenna_io GTest::gtest_main)
target_compile_definitions(antenna_tests PRIVATE ANTENNA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(antenna_tests DISCOVERY_TIMEOUT 60)
