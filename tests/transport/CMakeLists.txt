# Tests of the out-of-process transports (wire protocol, isolation, exec:,
# tcp://), of the C examples, and of the packaging.

# A C plugin that crashes, aborts, exits, hangs or prints on one chosen ping.
add_library(lblcheck_test_misbehaving_plugin MODULE plugins/misbehaving_plugin.c)
target_link_libraries(lblcheck_test_misbehaving_plugin PRIVATE lblcheck_abi lblcheck_warnings)
set_target_properties(lblcheck_test_misbehaving_plugin PROPERTIES PREFIX ""
                      OUTPUT_NAME misbehaving_plugin C_VISIBILITY_PRESET hidden)
# Never instrumented: its null write must be a real SIGSEGV, not a sanitizer report.
target_compile_options(lblcheck_test_misbehaving_plugin PRIVATE -fno-sanitize=all)

# The C examples (lblcheck_example_plugin, lblcheck_example_vehicle_client)
# are built by estimators/CMakeLists.txt; the packaging test also builds them
# as their own project against the installed package.

add_library(lblcheck_transport_test_support STATIC transport_test_support.cpp)
target_link_libraries(lblcheck_transport_test_support
    PUBLIC lblcheck_transport lblcheck_conformance GTest::gtest PRIVATE lblcheck_warnings)
target_compile_definitions(lblcheck_transport_test_support PUBLIC
    LBLCHECK_TEST_PLUGIN_HOST="$<TARGET_FILE:lblcheck-plugin-host>"
    LBLCHECK_TEST_MISBEHAVING_PLUGIN="$<TARGET_FILE:lblcheck_test_misbehaving_plugin>"
    LBLCHECK_TEST_EXAMPLE_PLUGIN="$<TARGET_FILE:lblcheck_example_plugin>"
    LBLCHECK_TEST_EXAMPLE_VEHICLE_CLIENT="$<TARGET_FILE:lblcheck_example_vehicle_client>")
add_dependencies(lblcheck_transport_test_support lblcheck-plugin-host
    lblcheck_test_misbehaving_plugin lblcheck_example_plugin lblcheck_example_vehicle_client)

lblcheck_add_test(NAME test_wire
    SOURCES test_wire_format.cpp test_wire_server.cpp test_estimator_under_test.cpp
            test_host_port.cpp
    LIBS lblcheck_transport lblcheck_estimators lblcheck_conformance)

# The adaptive fix deadline: the latency window, set-aside fixes.
lblcheck_add_test(NAME test_late_fixes SOURCES test_late_fixes.cpp
    LIBS lblcheck_transport_test_support lblcheck_test_plugins)
target_include_directories(test_late_fixes PRIVATE ${PROJECT_SOURCE_DIR})

lblcheck_add_test(NAME test_out_of_process
    SOURCES test_transport_equivalence.cpp test_isolation.cpp test_transport_setup_errors.cpp
            test_tcp_faults.cpp test_vehicle_client.cpp test_flags_and_capabilities.cpp
            test_beacon_turnarounds.cpp test_fork_server.cpp
    LIBS lblcheck_transport_test_support lblcheck_test_plugins)
target_compile_definitions(test_out_of_process PRIVATE LBLCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Installs this build tree into a temporary prefix and builds the examples
# against it: slow (about a minute), so labelled for selection (ctest -L / -LE).
add_executable(test_packaging test_packaging.cpp)
target_link_libraries(test_packaging PRIVATE lblcheck_transport_test_support GTest::gtest_main
                                             lblcheck_warnings)
target_compile_definitions(test_packaging PRIVATE
    LBLCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LBLCHECK_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}"
    LBLCHECK_TEST_CMAKE="${CMAKE_COMMAND}")
add_dependencies(test_packaging lblcheck)
add_test(NAME transport.packaging COMMAND test_packaging WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(transport.packaging PROPERTIES LABELS packaging TIMEOUT 600)

# The in-process transport (builtins and dlopen'ed plugins), the ABI
# conversions every transport shares, and the estimator factory.
lblcheck_add_test(NAME test_inprocess
    SOURCES test_inprocess_client.cpp test_inprocess_contract.cpp test_inprocess_abi_convert.cpp
            test_inprocess_plugin_errors.cpp test_inprocess_open_estimator.cpp
    LIBS lblcheck_transport lblcheck_conformance lblcheck_test_plugins)

# What a fix costs: the resource meter, per-fix latency from every transport,
# resident memory of the estimator's child process.
lblcheck_add_test(NAME test_resources
    SOURCES test_resource_meter.cpp
    LIBS lblcheck_transport_test_support lblcheck_test_plugins)
