# The option helpers of cli/ (each option registered once for every
# subcommand): parsing, defaults, help and the errors that name the flag.
lblcheck_add_test(NAME test_cli_options SOURCES test_estimator_options.cpp
    test_mission_flags.cpp test_parse_guards.cpp test_run_control_options.cpp
    test_scenario_option.cpp test_times_option.cpp
    LIBS lblcheck_cli_options)

# The top-level help and typo suggestions, from the built executable.
lblcheck_add_test(NAME test_cli_help SOURCES test_help.cpp)
target_include_directories(test_cli_help PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_cli_help lblcheck)

# --quiet / --verbose and the log lines' form, from the built executable.
lblcheck_add_test(NAME test_cli_verbosity SOURCES test_verbosity.cpp)
target_include_directories(test_cli_verbosity PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_cli_verbosity lblcheck)
