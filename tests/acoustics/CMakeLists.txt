# Image method, signal synthesis and trigger detection.
lblcheck_add_test(NAME test_image_signal
    SOURCES image_test_util.cpp
            test_image_method_paper.cpp test_image_method_input.cpp
            test_image_method_properties.cpp test_wedge_image_method.cpp
            test_signal.cpp test_trigger.cpp test_trigger_properties.cpp
            test_trigger_skip.cpp test_trigger_phase.cpp
    LIBS lblcheck_acoustics)
# End-to-end: `lblcheck arrivals | signal | trigger-bound` through the binary.
lblcheck_add_test(NAME test_acoustics_cli SOURCES test_acoustics_cli.cpp LIBS lblcheck_core)
add_dependencies(test_acoustics_cli lblcheck)
# Gaussian ray tracing: the tracer against closed forms, the fan's weights,
# GRT against the image method (through the model comparison of replies/),
# the general 3-D path.
lblcheck_add_test(NAME test_grt
    SOURCES test_ray_trace.cpp test_ray_fan.cpp test_grt_model.cpp test_grt_input.cpp
            exact_eigenrays.cpp test_grt_profile.cpp test_slope_grt.cpp
            test_slope_trigger.cpp
    LIBS lblcheck_acoustics lblcheck_replies)
