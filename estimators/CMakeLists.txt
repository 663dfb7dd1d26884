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
