# How the harness reaches an estimator: the factory (open_estimator), the
# ABI conversions every transport shares, the in-process client, and the
# out-of-process transports (isolated plugin host, exec:, tcp://).
add_library(lblcheck_transport STATIC
    abi_convert.cpp
    estimator_client.cpp
    estimator_under_test.cpp  # the estimator under test as one value (spec, options, deadline)
    inprocess_client.cpp
    open_estimator.cpp
    # what a fix costs: latency and resident memory (fuzz and sweep meter with them)
    metered_client.cpp process_tree.cpp resident_memory.cpp resource_meter.cpp
    latency_window.cpp  # what the adaptive deadline of a late fix is taken from
    option_blame.cpp  # a refused create(): the options or the estimator
    sandbox_limits.cpp  # what the isolated plugin host's sandbox allows
    # out-of-process transports:
    fork_server_channel.cpp fork_server_client.cpp  # sessions forked from a waiting plugin host
    host_port.cpp process_client.cpp spawn_thread.cpp tcp_client.cpp wire_channel.cpp wire_checksum.cpp wire_client.cpp
    wire_messages.cpp wire_server.cpp wire_text.cpp
)
target_link_libraries(lblcheck_transport
    PUBLIC lblcheck_core lblcheck_abi
    PRIVATE lblcheck_estimators ZLIB::ZLIB ${CMAKE_DL_LIBS} lblcheck_warnings)

# The resources part of fuzz and sweep reports (JSON, HTML, JUnit), written
# once for both; apart from lblcheck_transport, which knows no report format.
add_library(lblcheck_resource_report STATIC resource_report.cpp)
target_link_libraries(lblcheck_resource_report
    PUBLIC lblcheck_transport lblcheck_reports nlohmann_json::nlohmann_json
    PRIVATE lblcheck_warnings)

# Out-of-process transports: the plugin host serves a .so or builtin:NAME over
# the wire protocol (docs/protocol.md); the harness finds it beside its own
# executable, via $LBLCHECK_PLUGIN_HOST, or at its place in this build tree.
target_compile_definitions(lblcheck_transport PRIVATE
    LBLCHECK_VERSION="${PROJECT_VERSION}"
    LBLCHECK_PLUGIN_HOST_BUILD_PATH="$<TARGET_FILE:lblcheck-plugin-host>")
# The host enters a sandbox (rlimits, seccomp) before loading the plugin.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SECCOMP REQUIRED IMPORTED_TARGET libseccomp)
add_executable(lblcheck-plugin-host plugin_host_main.cpp fork_server_host.cpp sandbox.cpp)
target_compile_definitions(lblcheck-plugin-host PRIVATE LBLCHECK_VERSION="${PROJECT_VERSION}")
target_link_libraries(lblcheck-plugin-host
    PRIVATE lblcheck_transport PkgConfig::SECCOMP Threads::Threads lblcheck_warnings)
