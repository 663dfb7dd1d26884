lblcheck_add_test(NAME test_scale_units SOURCES test_scale_units.cpp LIBS lblcheck_scale)
target_include_directories(test_scale_units PRIVATE ${PROJECT_SOURCE_DIR})

# End-to-end: sharded sweeps and fuzz campaigns through the built CLI.
lblcheck_add_test(NAME test_scale_cli SOURCES test_scale_cli.cpp
                  LIBS lblcheck_scale lblcheck_test_plugins)
target_include_directories(test_scale_cli PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_scale_cli lblcheck lblcheck-plugin-host)

# The binary shard format and framed files of binary records.
lblcheck_add_test(NAME test_shard_record SOURCES test_shard_record.cpp LIBS lblcheck_scale)
target_include_directories(test_shard_record PRIVATE ${PROJECT_SOURCE_DIR})

# End-to-end: damaged copies and shards of another format as the merge meets them.
lblcheck_add_test(NAME test_scale_shard_files SOURCES test_scale_shard_files.cpp
                  LIBS lblcheck_scale)
target_include_directories(test_scale_shard_files PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_scale_shard_files lblcheck)
