# The analytic oracles: image-method eigen-rays, signal synthesis and trigger
# detection (one implementation for every acoustic model), and the benchmark
# multilateration solver (its sources are added below by their owner).
add_library(lblcheck_oracle STATIC
    image_method.cpp
    tone_burst.cpp
    signal_synthesis.cpp
    trigger_ramp.cpp
    trigger_scan.cpp
    trigger.cpp)
target_link_libraries(lblcheck_oracle PUBLIC lblcheck_core Ceres::ceres PRIVATE lblcheck_warnings)
target_sources(lblcheck_oracle PRIVATE
    multilateration.cpp multilateration_options.cpp multilateration_input.cpp
    multilateration_linear.cpp multilateration_ceres.cpp multilateration_dop.cpp
    multilateration_classify.cpp multilateration_mirror.cpp
    multilateration_cost.cpp multilateration_global.cpp
    multilateration_newton.cpp)
