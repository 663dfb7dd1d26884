# Image-method oracle, signal synthesis and trigger detection.
lblcheck_add_test(NAME test_oracle_signal
    SOURCES oracle_test_util.cpp
            test_image_method_paper.cpp test_image_method_input.cpp
            test_image_method_properties.cpp
            test_signal.cpp test_trigger.cpp test_trigger_properties.cpp
    LIBS lblcheck_oracle)
# Multilateration oracle (issue 5).
lblcheck_add_test(NAME test_multilateration
    SOURCES test_multilateration_exact.cpp test_multilateration_invariance.cpp
            test_multilateration_noise.cpp test_multilateration_geometry.cpp
            test_multilateration_input.cpp
    LIBS lblcheck_oracle)
# End-to-end: `lblcheck arrivals | signal | trigger-bound` through the binary.
lblcheck_add_test(NAME test_oracle_cli SOURCES test_oracle_cli.cpp LIBS lblcheck_core)
add_dependencies(test_oracle_cli lblcheck)
lblcheck_add_test(NAME test_multilateration_cli
    SOURCES test_multilateration_cli.cpp
    LIBS lblcheck_oracle nlohmann_json::nlohmann_json)
add_dependencies(test_multilateration_cli lblcheck)
# The oracle's fix against a dense brute-force least-squares search.
lblcheck_add_test(NAME test_multilateration_global
    SOURCES test_multilateration_global.cpp test_multilateration_local_minimum.cpp
            dense_least_squares.cpp
    LIBS lblcheck_oracle)
# (LBLCHECK_SANITIZED_BUILD, defined for every test under the sanitizers,
# makes it run fewer cases there.)
