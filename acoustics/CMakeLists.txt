# Acoustic models beyond the analytic oracle: the Gaussian ray tracer (ray_*
# the tracer itself, grt_* the Gaussian-beam summation and its evaluation),
# and the reply-time sources and tables built on the acoustic models.
add_library(lblcheck_acoustics STATIC
    ray_profile.cpp
    ray_segment.cpp
    ray_trace.cpp
    ray_fan.cpp
    grt_options.cpp
    grt_geometry.cpp
    grt_model.cpp
    grt_coalesce.cpp
    grt_general.cpp
    grt_compare.cpp
    grt_reply_source.cpp)
target_link_libraries(lblcheck_acoustics PUBLIC lblcheck_oracle lblcheck_core Threads::Threads
                      PRIVATE lblcheck_warnings)
# grt_options.cpp reads GrtParams from the scenario types.
if(TARGET lblcheck_scenarios)
  target_link_libraries(lblcheck_acoustics PUBLIC lblcheck_scenarios)
endif()

# reply-time tables:
target_sources(lblcheck_acoustics PRIVATE reply_source.cpp)
target_sources(lblcheck_acoustics PRIVATE reply_table.cpp reply_table_csv.cpp reply_table_parse.cpp
               reply_table_source.cpp bilinear.cpp interp_error.cpp trigger_study.cpp)
target_link_libraries(lblcheck_acoustics PUBLIC lblcheck_reports PRIVATE lblcheck_fccp)

# Figure 6 as files (model_std.csv and its two figures), for compare-models and demo:
target_sources(lblcheck_acoustics PRIVATE model_std_report.cpp)
