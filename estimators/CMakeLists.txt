# The built-in estimators (builtin:reference, builtin:paper-like), each a real
# lblcheck_estimator_api table, and the pieces they share (range checks,
# closed-form start, Gauss-Newton). Test plugins link this too.
add_library(lblcheck_estimators STATIC
    builtin_registry.cpp
    fix_result.cpp
    gauss_newton.cpp
    linearised_start.cpp
    numeric_options.cpp
    paper_like_estimator.cpp
    range_measurements.cpp
    reference_estimator.cpp
    reference_solver.cpp)
target_link_libraries(lblcheck_estimators PUBLIC lblcheck_core lblcheck_abi PRIVATE lblcheck_warnings)

# The plain-C examples of estimators/examples, built in this tree too (with
# the main build, not only the tests), so a user can run them at once:
#   build/estimators/lblcheck_example_vehicle_client HOST PORT | --stdio
#   lblcheck ... --estimator build/estimators/liblblcheck_example_plugin.so
# (estimators/examples/CMakeLists.txt builds them against an installed lblcheck.)
set(LBLCHECK_EXAMPLES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/examples)
add_library(lblcheck_example_plugin MODULE ${LBLCHECK_EXAMPLES_DIR}/example_plugin.c
                                           ${LBLCHECK_EXAMPLES_DIR}/simple_lbl_solver.c)
target_link_libraries(lblcheck_example_plugin PRIVATE lblcheck_abi m lblcheck_warnings)
set_target_properties(lblcheck_example_plugin PROPERTIES C_VISIBILITY_PRESET hidden)
add_executable(lblcheck_example_vehicle_client ${LBLCHECK_EXAMPLES_DIR}/vehicle_tcp_client.c
                                               ${LBLCHECK_EXAMPLES_DIR}/simple_lbl_solver.c)
target_link_libraries(lblcheck_example_vehicle_client PRIVATE m lblcheck_warnings)
