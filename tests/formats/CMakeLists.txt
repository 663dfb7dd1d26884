# The files lblcheck writes, read as a user's tools read them: every CSV with
# Python's csv.DictReader and pandas.read_csv (Debian's python3-pandas:
# scripts/install-deps.sh --tests), the provenance of every summary.json,
# junit.xml and CSV sidecar. Debian's pandas is for Debian's python3, which
# may not be the first python3 on PATH (pyenv): the test takes the first
# interpreter that imports pandas, else reads with csv.DictReader alone.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(LBLCHECK_FORMATS_PYTHON "")
foreach(candidate IN ITEMS ${Python3_EXECUTABLE} /usr/bin/python3)
  if(LBLCHECK_FORMATS_PYTHON STREQUAL "" AND EXISTS ${candidate})
    execute_process(COMMAND ${candidate} -c "import pandas"
                    RESULT_VARIABLE pandas_missing OUTPUT_QUIET ERROR_QUIET)
    if(NOT pandas_missing)
      set(LBLCHECK_FORMATS_PYTHON ${candidate})
    endif()
  endif()
endforeach()
set(LBLCHECK_FORMATS_ARGS $<TARGET_FILE:lblcheck> ${CMAKE_CURRENT_BINARY_DIR}/work)
if(LBLCHECK_FORMATS_PYTHON STREQUAL "")
  message(STATUS "python3-pandas not found: the CSV test reads with csv.DictReader only")
  set(LBLCHECK_FORMATS_PYTHON ${Python3_EXECUTABLE})
else()
  list(APPEND LBLCHECK_FORMATS_ARGS --pandas)
endif()
add_test(NAME formats_user_files
         COMMAND ${LBLCHECK_FORMATS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_user_files.py
                 ${LBLCHECK_FORMATS_ARGS})
set_tests_properties(formats_user_files PROPERTIES
    ENVIRONMENT "LBLCHECK_PLUGIN_HOST=$<TARGET_FILE:lblcheck-plugin-host>" TIMEOUT 600)

# The version results carry, from a git checkout and from a tarball.
add_test(NAME formats_build_version
         COMMAND ${CMAKE_COMMAND} -DSCRIPT=${PROJECT_SOURCE_DIR}/cmake/BuildVersion.cmake
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/version
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_build_version.cmake)
