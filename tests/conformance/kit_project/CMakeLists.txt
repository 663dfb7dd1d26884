# A plugin author's project against an installed lblcheck, as the kit test
# (test_conformance_kit.cpp) builds it: the C example with a planted defect
# (tests/estimators/broken/example_ignores_turnaround.c) registered with
# lblcheck_add_conformance_test, which must fail naming the check, and a C++
# GoogleTest that enrols builtin:reference with LBLCHECK_CONFORMANCE_SUITE
# through lblcheck::conformance, which must pass.
cmake_minimum_required(VERSION 3.16)
project(lblcheck_kit_project LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(lblcheck 0.1 REQUIRED)
find_package(GTest REQUIRED)
enable_testing()

set(examples ${LBLCHECK_SHARE_DIR}/examples)
add_library(broken_example MODULE ${BROKEN_SOURCE} ${examples}/example_plugin.c
                                  ${examples}/simple_lbl_solver.c)
set_source_files_properties(${examples}/simple_lbl_solver.c
    PROPERTIES COMPILE_DEFINITIONS simple_lbl_solve=simple_lbl_solve_as_shipped)
target_include_directories(broken_example PRIVATE ${examples})
target_link_libraries(broken_example PRIVATE lblcheck::abi m)
lblcheck_add_conformance_test(TARGET broken_example PROPERTY_CASES 5)

add_executable(kit_suite kit_suite.cpp)
target_link_libraries(kit_suite PRIVATE lblcheck::conformance GTest::gtest GTest::gtest_main)
target_compile_definitions(kit_suite PRIVATE BROKEN_EXAMPLE_PATH="$<TARGET_FILE:broken_example>")
add_dependencies(kit_suite broken_example)
include(GoogleTest)
gtest_discover_tests(kit_suite PROPERTIES ENVIRONMENT "LBLCHECK_PLUGIN_HOST=${LBLCHECK_PLUGIN_HOST}")
