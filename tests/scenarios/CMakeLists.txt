# Library tests: no dependency on the lblcheck executable, so they build
# while other folders are still in progress.
lblcheck_add_test(NAME scenarios_test
    SOURCES paper_scenario_test.cpp
            receiver_grid_test.cpp
            scenario_validation_test.cpp
            scenario_roundtrip_test.cpp
            lbl_config_test.cpp
            scenario_garbage_test.cpp
            yaml_numbers_test.cpp
            geo_frame_test.cpp
            scenario_fingerprint_test.cpp
            bellhop_env_test.cpp
            bathymetry_scenario_test.cpp
    LIBS lblcheck_scenarios lblcheck_geographiclib)

# End-to-end tests of `lblcheck scenario ...` through the built binary.
lblcheck_add_test(NAME scenarios_cli_test SOURCES scenario_cli_test.cpp LIBS lblcheck_scenarios)
add_dependencies(scenarios_cli_test lblcheck)
