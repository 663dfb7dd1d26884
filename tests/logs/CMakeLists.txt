lblcheck_add_test(NAME test_logs SOURCES test_ping_log.cpp test_log_replay.cpp
    LIBS lblcheck_logs lblcheck_estimators)
lblcheck_add_test(NAME test_replay_log_cli SOURCES test_replay_log_cli.cpp
    LIBS lblcheck_reports lblcheck_test_plugins)
add_dependencies(test_replay_log_cli lblcheck lblcheck-plugin-host)
