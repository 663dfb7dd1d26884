# Recorded logs (docs/log-format.md): the log reader (fccp), the replay of
# every ping through the estimator under test and the oracle, the report.
add_library(lblcheck_logs STATIC log_replay.cpp log_report.cpp log_tum.cpp ping_log.cpp)
target_link_libraries(lblcheck_logs
    PUBLIC lblcheck_core lblcheck_scenarios lblcheck_oracle lblcheck_sweep lblcheck_transport
           lblcheck_reports nlohmann_json::nlohmann_json
    PRIVATE lblcheck_fccp lblcheck_warnings)
