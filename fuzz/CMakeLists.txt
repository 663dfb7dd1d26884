# Property-based conformance fuzzing (`lblcheck fuzz`): genomes that
# shrink towards the paper's geometry, the properties, the runner with
# shrinking, signatures, reproducers, corpus and the nightly report.
# The libFuzzer targets for the parsers live in fuzz/targets/ (clang only).
add_library(lblcheck_fuzz STATIC
    genome.cpp
    fuzz_case.cpp
    properties.cpp
    property_support.cpp
    properties_single.cpp
    properties_noise.cpp
    properties_sequence.cpp
    reproducer.cpp
    option_check.cpp
    fuzz_runner.cpp
    fuzz_report.cpp)
target_link_libraries(lblcheck_fuzz
    PUBLIC lblcheck_core lblcheck_transport lblcheck_oracle lblcheck_scenarios
    PRIVATE lblcheck_reports lblcheck_resource_report nlohmann_json::nlohmann_json
            lblcheck_warnings)
