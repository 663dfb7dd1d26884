# The option helpers of cli/ (each option registered once for every
# subcommand): parsing, defaults, help and the errors that name the flag.
lblcheck_add_test(NAME test_cli_options SOURCES test_estimator_options.cpp
    test_mission_flags.cpp test_run_control_options.cpp test_scenario_option.cpp
    LIBS lblcheck_cli_options)
