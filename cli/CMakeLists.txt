# The lblcheck executable. Each subcommand is a cli/cmd_*.cpp that enrols
# itself; adding one needs no edit here.
file(GLOB LBLCHECK_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
# The options several subcommands share, each registered by one function:
# a library of its own, so that tests/cli checks their parsing and help.
add_library(lblcheck_cli_options STATIC
    estimator_options.cpp figure_format_option.cpp image_path_options.cpp log_output.cpp mission_flags.cpp option_errors.cpp parse_guards.cpp
    resource_options.cpp run_control_options.cpp scenario_option.cpp sigint_flag.cpp
    times_option.cpp tolerance_options.cpp)
target_link_libraries(lblcheck_cli_options
    PUBLIC CLI11::CLI11 lblcheck_core lblcheck_scenarios lblcheck_acoustics lblcheck_transport
           lblcheck_sim lblcheck_sweep
    PRIVATE spdlog::spdlog lblcheck_reports lblcheck_warnings)
add_executable(lblcheck main.cpp ${LBLCHECK_COMMAND_SOURCES})
target_link_libraries(lblcheck
    PRIVATE lblcheck_cli_options lblcheck_core lblcheck_scenarios lblcheck_acoustics lblcheck_oracle
            lblcheck_replies lblcheck_reports lblcheck_estimators lblcheck_transport
            lblcheck_conformance lblcheck_sweep lblcheck_fuzz lblcheck_sim lblcheck_demo
            lblcheck_scale lblcheck_diff lblcheck_logs CLI11::CLI11 nlohmann_json::nlohmann_json
            lblcheck_warnings)
install(TARGETS lblcheck RUNTIME DESTINATION bin)
# The subcommands share CLI11 and nlohmann/json, header-only and heavy to
# compile: built in batches, each batch parses them once instead of per file.
set_target_properties(lblcheck PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 9)
