# Comparing report folders: region matching on hand-made sweeps, and the
# command end to end on planted regressions of the paper-like estimator.
lblcheck_add_test(NAME test_diff SOURCES test_region_diff.cpp LIBS lblcheck_diff)

lblcheck_add_test(NAME test_diff_cli SOURCES test_diff_cli.cpp LIBS lblcheck_reports)
target_include_directories(test_diff_cli PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_diff_cli lblcheck)
