find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE _test_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(gaplan_tests ${_test_src})
target_link_libraries(gaplan_tests PRIVATE gaplan::gaplan GTest::gtest GTest::gtest_main fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(gaplan_tests PRIVATE GAPLAN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(gaplan_tests DISCOVERY_TIMEOUT 60)

# Command-line tests: bad input, determinism, the documented examples.
add_test(NAME cli_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_tests.sh $<TARGET_FILE:gaplan_cli>
         ${CMAKE_CURRENT_SOURCE_DIR}/data)
