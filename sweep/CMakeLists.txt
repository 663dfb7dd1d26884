# Grid sweeps: verdicts and attribution, adaptive refinement, failure regions
# with reproducers, replay, and the report folder.
add_library(lblcheck_sweep STATIC
    cell_engine.cpp
    cell_ping.cpp
    cell_record.cpp
    create_failure.cpp
    fingerprint.cpp
    grid.cpp
    leaf_index.cpp
    partial_log.cpp
    progress_bar.cpp
    refinement.cpp
    regions.cpp
    replay.cpp
    report_html.cpp
    report_resources.cpp
    report_tables.cpp
    reproducer.cpp
    sweep_options.cpp
    sweep_runner.cpp
    verdict.cpp)
target_link_libraries(lblcheck_sweep
    PUBLIC lblcheck_core lblcheck_scenarios lblcheck_replies lblcheck_oracle lblcheck_transport
           lblcheck_reports
           lblcheck_resource_report
           nlohmann_json::nlohmann_json Threads::Threads
    PRIVATE lblcheck_warnings)
