# The fault-injection suite (docs/reliability.md): hostile plugins, hostile
# files, hostile TCP peers and interrupted runs, each with the outcome
# lblcheck promises; every test program prints how many faults it tried.
lblcheck_add_test(NAME test_reliability_plugins
    SOURCES fault_log.cpp test_hostile_plugins.cpp test_sandbox.cpp
    LIBS lblcheck_transport_test_support lblcheck_test_plugins lblcheck_conformance)
add_dependencies(test_reliability_plugins lblcheck)
lblcheck_add_test(NAME test_reliability_inputs
    SOURCES fault_log.cpp test_hostile_inputs.cpp test_hostile_peers.cpp
    LIBS lblcheck_transport_test_support lblcheck_test_plugins lblcheck_conformance)
add_dependencies(test_reliability_inputs lblcheck)
lblcheck_add_test(NAME test_reliability_interrupts
    SOURCES fault_log.cpp test_interrupted_runs.cpp
    LIBS lblcheck_transport_test_support lblcheck_test_plugins lblcheck_conformance lblcheck_reports)
add_dependencies(test_reliability_interrupts lblcheck)
