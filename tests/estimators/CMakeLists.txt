add_subdirectory(broken)


lblcheck_add_test(NAME test_estimators
    SOURCES test_builtin_registry.cpp test_numeric_options.cpp test_reference_estimator.cpp
            test_reference_3d.cpp test_reference_thin_layouts.cpp test_paper_like_estimator.cpp
    LIBS lblcheck_estimators lblcheck_transport lblcheck_conformance lblcheck_oracle)

lblcheck_add_test(NAME test_conformance
    SOURCES test_conformance_reference.cpp test_conformance_detects_defects.cpp
    LIBS lblcheck_conformance lblcheck_test_plugins)

# careful_lm, the second control estimator: its own checks through its ABI
# table, and the conformance battery through the isolated plugin host.
lblcheck_add_test(NAME test_careful_lm
    SOURCES test_careful_lm.cpp
    LIBS lblcheck_conformance lblcheck_test_plugins ${CMAKE_DL_LIBS})
add_dependencies(test_careful_lm lblcheck-plugin-host)

# The Python example estimator (exec:), swept, fuzzed and certified end to end.
lblcheck_add_test(NAME test_python_example SOURCES test_python_example.cpp LIBS lblcheck_reports)
target_include_directories(test_python_example PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_python_example lblcheck)
