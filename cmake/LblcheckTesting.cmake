# lblcheck_add_test(NAME name SOURCES a.cpp ... LIBS lib ... [LABELS label ...] [OPTIMIZED])
# One GoogleTest (+ RapidCheck) executable, registered with ctest test by test
# (each test carrying LABELS, for ctest -L / -LE).
# RapidCheck gets a fixed seed so that a ctest run is reproducible; run a test
# binary by hand (without RC_PARAMS) to explore with a fresh random seed.
# Tests run from the source root so they can open scenarios/... by path; the
# built CLI's path is given to them as LBLCHECK_CLI (for end-to-end tests).
if(LBLCHECK_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
  include(GoogleTest)
endif()

# lblcheck_test_optimization(TARGET): a test's own code is compiled for
# compile time, not speed: -O1 where a Release build asks for -O3. The code
# under test is the libraries', which keep their flags; what a test computes
# itself (references, generators, checks) is light, except in the tests
# marked OPTIMIZED (a dense brute-force search, say), which keep -O3.
function(lblcheck_test_optimization target)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
endfunction()

function(lblcheck_add_test)
  cmake_parse_arguments(T "OPTIMIZED" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  # GoogleTest and RapidCheck are heavy to compile: a test's files are built
  # in batches, each batch parsing them once.
  set_target_properties(${T_NAME} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  if(NOT T_OPTIMIZED)
    lblcheck_test_optimization(${T_NAME})
  endif()
  # ...and under clang the headers themselves are parsed once for all tests
  # (not by an OPTIMIZED test of a Release build, whose flags differ from the
  # header's).
  if(TARGET lblcheck_test_pch AND (NOT T_OPTIMIZED OR NOT CMAKE_BUILD_TYPE STREQUAL "Release"))
    target_precompile_headers(${T_NAME} REUSE_FROM lblcheck_test_pch)
  endif()
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} rapidcheck GTest::gtest GTest::gmock
                                          GTest::gtest_main lblcheck_warnings)
  target_compile_definitions(${T_NAME} PRIVATE
      LBLCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      LBLCHECK_CLI="$<TARGET_FILE:lblcheck>")
  # Under the sanitizers a few measurements mean something else (resident
  # memory holds ASan's quarantine; a segfault is ASan's report and exit).
  if(LBLCHECK_SANITIZE)
    target_compile_definitions(${T_NAME} PRIVATE LBLCHECK_SANITIZED_BUILD)
  endif()
  set(properties TIMEOUT 300 ENVIRONMENT "RC_PARAMS=seed=20261213")
  if(T_LABELS)
    list(APPEND properties LABELS "${T_LABELS}")
  endif()
  gtest_discover_tests(${T_NAME} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

# lblcheck_add_test_pch(): the precompiled GoogleTest, GoogleMock and
# RapidCheck headers every lblcheck_add_test executable reuses, under clang
# only. From a cold cache the sanitizer stage's (clang's) test batches took
# 481 s of CPU with it against 549 s without; GCC's Release batches took the
# same with it as without (533 s and 535 s: its large .gch costs about what
# it saves), so GCC parses the headers per batch. The header is built by an
# executable with the tests' own flags (-fPIE, warnings, sanitizers).
# LBLCHECK_TEST_PCH=OFF turns it off.
function(lblcheck_add_test_pch)
  option(LBLCHECK_TEST_PCH "Precompile GoogleTest and RapidCheck for the tests (clang)" ON)
  if(NOT LBLCHECK_TEST_PCH OR NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    return()
  endif()
  add_executable(lblcheck_test_pch ${PROJECT_SOURCE_DIR}/tests/support/pch_anchor.cpp)
  lblcheck_test_optimization(lblcheck_test_pch)  # the header's flags must be the tests'
  target_link_libraries(lblcheck_test_pch PRIVATE rapidcheck GTest::gtest GTest::gmock
                                                  GTest::gtest_main lblcheck_warnings)
  target_precompile_headers(lblcheck_test_pch PRIVATE
      "$<$<COMPILE_LANGUAGE:CXX>:<gtest/gtest.h$<ANGLE-R>>"
      "$<$<COMPILE_LANGUAGE:CXX>:<gmock/gmock.h$<ANGLE-R>>"
      "$<$<COMPILE_LANGUAGE:CXX>:<rapidcheck.h$<ANGLE-R>>"
      "$<$<COMPILE_LANGUAGE:CXX>:<rapidcheck/gtest.h$<ANGLE-R>>")
endfunction()
