# lblcheck_add_conformance_test(TARGET mynav [NAME test_name] [OPTIONS k=v ...]
#                               [PROPERTY_CASES n] [SEED s] [IN_PROCESS])
#
# Registers lblcheck's whole conformance battery for the estimator plugin
# built by TARGET (a MODULE or SHARED library) as one ctest test: it runs
# `lblcheck conform --estimator $<TARGET_FILE:mynav>`, which passes when every
# check does and otherwise names each failing check in the test's output
# ("FAIL battery: <check> -- <what went wrong>"). The certificate (index.html,
# junit.xml) is written to ${CMAKE_CURRENT_BINARY_DIR}/conformance/<TARGET>/.
#
# Needs LBLCHECK_EXECUTABLE and LBLCHECK_PLUGIN_HOST (set by find_package(lblcheck)).
function(lblcheck_add_conformance_test)
  cmake_parse_arguments(A "IN_PROCESS" "TARGET;NAME;PROPERTY_CASES;SEED" "OPTIONS" ${ARGN})
  if(NOT A_TARGET)
    message(FATAL_ERROR "lblcheck_add_conformance_test: TARGET is required (the plugin target)")
  endif()
  if(NOT TARGET ${A_TARGET})
    message(FATAL_ERROR "lblcheck_add_conformance_test: '${A_TARGET}' is not a target")
  endif()
  if(A_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "lblcheck_add_conformance_test: unknown arguments ${A_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT A_NAME)
    set(A_NAME ${A_TARGET}.conformance)
  endif()
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/conformance/${A_TARGET})
  set(args conform --estimator $<TARGET_FILE:${A_TARGET}> -o ${out_dir})
  foreach(option IN LISTS A_OPTIONS)
    list(APPEND args --estimator-opt ${option})
  endforeach()
  if(DEFINED A_PROPERTY_CASES)
    list(APPEND args --property-cases ${A_PROPERTY_CASES})
  endif()
  if(DEFINED A_SEED)
    list(APPEND args --seed ${A_SEED})
  endif()
  if(A_IN_PROCESS)
    list(APPEND args --in-process)
  endif()
  add_test(NAME ${A_NAME} COMMAND ${LBLCHECK_EXECUTABLE} ${args})
  set_tests_properties(${A_NAME} PROPERTIES
      ENVIRONMENT "LBLCHECK_PLUGIN_HOST=${LBLCHECK_PLUGIN_HOST}"
      LABELS conformance TIMEOUT 600)
endfunction()
