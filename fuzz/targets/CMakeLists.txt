# libFuzzer targets, one per parser (clang only; see scripts/ci-fuzz.sh).
# -fsanitize=fuzzer goes on the executables only; the libraries are built with
# the project's sanitizer flags (-DLBLCHECK_SANITIZE=ON) and need no fuzzer hooks.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LBLCHECK_BUILD_FUZZERS=ON needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()

set(LBLCHECK_FUZZ_TARGETS "")
function(lblcheck_add_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN} lblcheck_warnings)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set(LBLCHECK_FUZZ_TARGETS ${LBLCHECK_FUZZ_TARGETS} fuzz_${name} PARENT_SCOPE)
endfunction()

lblcheck_add_fuzzer(scenario_yaml lblcheck_scenarios)
lblcheck_add_fuzzer(reply_table_csv lblcheck_replies)
lblcheck_add_fuzzer(bellhop_arrivals lblcheck_replies)
lblcheck_add_fuzzer(wire_decode lblcheck_transport)
lblcheck_add_fuzzer(ping_log_csv lblcheck_logs)
add_custom_target(lblcheck_fuzzers DEPENDS ${LBLCHECK_FUZZ_TARGETS})
