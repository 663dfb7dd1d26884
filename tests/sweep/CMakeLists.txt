lblcheck_add_test(NAME test_sweep
    SOURCES test_sweep_units.cpp test_sweep_engine.cpp
    LIBS lblcheck_sweep)
target_include_directories(test_sweep PRIVATE ${PROJECT_SOURCE_DIR})

# Shared-library estimators run out of process, in the plugin host.
lblcheck_add_test(NAME test_sweep_estimators
    SOURCES test_sweep_estimators.cpp test_sweep_velocity.cpp test_sweep_one_way.cpp
    LIBS lblcheck_sweep lblcheck_test_plugins)
add_dependencies(test_sweep_estimators lblcheck-plugin-host)

lblcheck_add_test(NAME test_sweep_cli SOURCES test_sweep_cli.cpp
                  LIBS lblcheck_sweep lblcheck_test_plugins)
add_dependencies(test_sweep_cli lblcheck lblcheck-plugin-host)

# A create() that crashes for a valid layout, a refused option, and the
# resource verdicts of a sweep (planted crash_in_create_5plus and slow_fix).
lblcheck_add_test(NAME test_sweep_resources SOURCES test_sweep_resources.cpp
                  LIBS lblcheck_sweep lblcheck_test_plugins)
target_include_directories(test_sweep_resources PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_sweep_resources lblcheck lblcheck-plugin-host)

# The adaptive fix deadline: a hang region found as with the full deadline,
# a slow but correct plugin never TIMEOUT, the full deadline still the cap.
lblcheck_add_test(NAME test_sweep_late_fixes SOURCES test_sweep_late_fixes.cpp
                  LIBS lblcheck_sweep lblcheck_test_plugins)
target_include_directories(test_sweep_late_fixes PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_sweep_late_fixes lblcheck-plugin-host)
