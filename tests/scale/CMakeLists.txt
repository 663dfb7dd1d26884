lblcheck_add_test(NAME test_scale_units SOURCES test_scale_units.cpp LIBS lblcheck_scale)
target_include_directories(test_scale_units PRIVATE ${PROJECT_SOURCE_DIR})

# End-to-end: sharded sweeps and fuzz campaigns through the built CLI.
lblcheck_add_test(NAME test_scale_cli SOURCES test_scale_cli.cpp
                  LIBS lblcheck_scale lblcheck_test_plugins)
target_include_directories(test_scale_cli PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_scale_cli lblcheck lblcheck-plugin-host)
