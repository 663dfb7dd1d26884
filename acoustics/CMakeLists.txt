# The physics of the acoustic channel: image-method eigen-rays, the tone
# burst and its synthesis over any list of arrivals, trigger detection, and
# Gaussian ray tracing (ray_* the tracer, grt_* the Gaussian-beam summation).
# Headers at the top of the folder are what other rooms may include;
# internal/ is this library's own (and its tests' and benchmarks').
add_library(lblcheck_acoustics STATIC
    image_method.cpp
    wedge_images.cpp
    slope_ray.cpp
    slope_grt.cpp
    tone_burst.cpp
    signal_synthesis.cpp
    trigger_ramp.cpp
    trigger_scan.cpp
    trigger.cpp
    ray_profile.cpp
    ray_segment.cpp
    ray_trace.cpp
    ray_tube.cpp
    ray_fan.cpp
    grt_options.cpp
    grt_geometry.cpp
    grt_model.cpp
    grt_coalesce.cpp
    grt_general.cpp)
target_link_libraries(lblcheck_acoustics PUBLIC lblcheck_core Threads::Threads
                      PRIVATE lblcheck_warnings)
