# lblcheck_add_test(NAME name SOURCES a.cpp ... LIBS lib ...)
# One GoogleTest (+ RapidCheck) executable, registered with ctest test by test.
# RapidCheck gets a fixed seed so that a ctest run is reproducible; run a test
# binary by hand (without RC_PARAMS) to explore with a fresh random seed.
# Tests run from the source root so they can open scenarios/... by path; the
# built CLI's path is given to them as LBLCHECK_CLI (for end-to-end tests).
if(LBLCHECK_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
  include(GoogleTest)
endif()

function(lblcheck_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  # GoogleTest and RapidCheck are heavy to compile: a test's files are built
  # in batches, each batch parsing them once.
  set_target_properties(${T_NAME} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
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
  gtest_discover_tests(${T_NAME} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 300 ENVIRONMENT "RC_PARAMS=seed=20261213")
endfunction()
