# The files lblcheck writes, read as a user's tools read them: every CSV with
# Python's csv.DictReader (and pandas.read_csv where Debian's python3-pandas
# is installed: scripts/install-deps.sh --tests), the provenance of every
# summary.json, junit.xml and CSV sidecar.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pandas"
                RESULT_VARIABLE LBLCHECK_PANDAS_MISSING OUTPUT_QUIET ERROR_QUIET)
set(LBLCHECK_FORMATS_ARGS $<TARGET_FILE:lblcheck> ${CMAKE_CURRENT_BINARY_DIR}/work)
if(LBLCHECK_PANDAS_MISSING)
  message(STATUS "python3-pandas not installed: the CSV test reads with csv.DictReader only")
else()
  list(APPEND LBLCHECK_FORMATS_ARGS --pandas)
endif()
add_test(NAME formats_user_files
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_user_files.py
                 ${LBLCHECK_FORMATS_ARGS})
set_tests_properties(formats_user_files PROPERTIES
    ENVIRONMENT "LBLCHECK_PLUGIN_HOST=$<TARGET_FILE:lblcheck-plugin-host>" TIMEOUT 600)
