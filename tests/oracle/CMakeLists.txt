# The multilateration benchmark: exact and noisy fixes, invariances, geometry
# diagnostics, bad input.
lblcheck_add_test(NAME test_multilateration
    SOURCES test_multilateration_exact.cpp test_multilateration_invariance.cpp
            test_multilateration_noise.cpp test_multilateration_geometry.cpp
            test_multilateration_input.cpp test_multilateration_motion.cpp
    LIBS lblcheck_oracle)
lblcheck_add_test(NAME test_multilateration_cli
    SOURCES test_multilateration_cli.cpp
    LIBS lblcheck_oracle nlohmann_json::nlohmann_json)
add_dependencies(test_multilateration_cli lblcheck)
# The oracle's fix against a dense brute-force least-squares search (the
# search is the test's own code, and heavy: OPTIMIZED).
lblcheck_add_test(NAME test_multilateration_global
    SOURCES test_multilateration_global.cpp test_multilateration_local_minimum.cpp
            dense_least_squares.cpp oracle_cases.cpp
    LIBS lblcheck_oracle OPTIMIZED)
# The fast path (ceres::TinySolver) against the reference (ceres::Problem).
lblcheck_add_test(NAME test_multilateration_fast_path
    SOURCES test_multilateration_fast_path.cpp oracle_cases.cpp
    LIBS lblcheck_oracle)
# (LBLCHECK_SANITIZED_BUILD, defined for every test under the sanitizers,
# makes it run fewer cases there.)
