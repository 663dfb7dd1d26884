lblcheck_add_test(NAME test_sim
    SOURCES test_vehicle_model.cpp test_mission_runner.cpp test_autopilot.cpp test_link_status.cpp
    LIBS lblcheck_sim lblcheck_estimators)
lblcheck_add_test(NAME test_mission_cli SOURCES test_mission_cli.cpp LIBS lblcheck_reports)
add_dependencies(test_mission_cli lblcheck)
lblcheck_add_test(NAME test_mission_estimator_cli SOURCES test_mission_estimator_cli.cpp
    LIBS lblcheck_reports lblcheck_test_plugins)
add_dependencies(test_mission_estimator_cli lblcheck lblcheck-plugin-host)
# The plain-C vehicle client and example plugin come from estimators/CMakeLists.txt.
lblcheck_add_test(NAME test_hil_cli SOURCES test_hil_cli.cpp LIBS lblcheck_reports lblcheck_transport)
add_dependencies(test_hil_cli lblcheck lblcheck_example_vehicle_client lblcheck-plugin-host
    lblcheck_example_plugin)
target_compile_definitions(test_hil_cli PRIVATE
    LBLCHECK_TEST_VEHICLE_CLIENT="$<TARGET_FILE:lblcheck_example_vehicle_client>"
    LBLCHECK_TEST_EXAMPLE_PLUGIN="$<TARGET_FILE:lblcheck_example_plugin>"
    LBLCHECK_TEST_PLUGIN_HOST="$<TARGET_FILE:lblcheck-plugin-host>")
lblcheck_add_test(NAME test_hil_faults SOURCES test_hil_faults.cpp
    LIBS lblcheck_reports lblcheck_transport)
add_dependencies(test_hil_faults lblcheck)
# Colours checked pixel by pixel: needs libpng, as tests/reports does.
find_package(PNG QUIET)
if(PNG_FOUND)
  lblcheck_add_test(NAME test_trajectory_colours
      SOURCES test_trajectory_colours.cpp ${PROJECT_SOURCE_DIR}/tests/reports/png_pixels.cpp
      LIBS lblcheck_sim lblcheck_estimators PNG::PNG)
endif()
