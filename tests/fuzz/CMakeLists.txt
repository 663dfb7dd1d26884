# Corpus replay: each libFuzzer entry point of fuzz/targets/ compiled with the
# normal compiler and a main that runs every file of fuzz/corpus/<target>/.
foreach(pair IN ITEMS "scenario_yaml;lblcheck_scenarios" "reply_table_csv;lblcheck_replies"
                      "bellhop_arrivals;lblcheck_replies"
                      "wire_decode;lblcheck_transport" "ping_log_csv;lblcheck_logs")
  list(GET pair 0 name)
  list(GET pair 1 lib)
  add_executable(test_fuzz_replay_${name} corpus_replay_main.cpp
                 ${PROJECT_SOURCE_DIR}/fuzz/targets/fuzz_${name}.cpp)
  target_link_libraries(test_fuzz_replay_${name} PRIVATE ${lib} lblcheck_warnings)
  add_test(NAME fuzz_corpus_replay_${name}
           COMMAND test_fuzz_replay_${name} ${PROJECT_SOURCE_DIR}/fuzz/corpus/${name}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(fuzz_corpus_replay_${name} PROPERTIES TIMEOUT 120)
endforeach()

# The property suite and the fuzz runner against the planted-defect estimators.
lblcheck_add_test(NAME test_fuzz_genome SOURCES test_fuzz_genome.cpp test_fuzz_figures.cpp
                  LIBS lblcheck_fuzz)
lblcheck_add_test(NAME test_fuzz_runner SOURCES test_fuzz_runner.cpp
                  LIBS lblcheck_fuzz lblcheck_test_plugins)
add_dependencies(test_fuzz_runner lblcheck lblcheck-plugin-host)
# The whole-fix verdicts (z, flags, covariance, ambiguity, priors, time,
# sequences), each against the planted defect it must find.
lblcheck_add_test(NAME test_fuzz_verdicts SOURCES test_fuzz_verdicts.cpp
                  LIBS lblcheck_fuzz lblcheck_test_plugins)

# Latency and resident memory of every fix: DEADLINE_MISS and LEAK against
# the planted slow_fix and leak_per_fix plugins, with the reference as control.
lblcheck_add_test(NAME test_fuzz_resources SOURCES test_fuzz_resources.cpp
                  LIBS lblcheck_fuzz lblcheck_reports lblcheck_test_plugins)
add_dependencies(test_fuzz_resources lblcheck lblcheck-plugin-host)
