# Property-based conformance fuzzing (`lblcheck fuzz`): the properties of
# the conformance library fed with generated genomes, the runner with
# shrinking towards the paper's geometry, signatures, reproducers, corpus
# and the nightly report.
# The libFuzzer targets for the parsers live in fuzz/targets/ (clang only).
add_library(lblcheck_fuzz STATIC
    reproducer.cpp
    fuzz_runner.cpp
    fuzz_report.cpp
    fuzz_figures.cpp)
target_link_libraries(lblcheck_fuzz
    PUBLIC lblcheck_conformance lblcheck_core lblcheck_transport lblcheck_oracle lblcheck_scenarios
           lblcheck_reports
    PRIVATE lblcheck_resource_report nlohmann_json::nlohmann_json
            lblcheck_warnings)
