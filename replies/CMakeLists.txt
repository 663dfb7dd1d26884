# Reply times for a vehicle position, from a scenario: the reply-time sources
# (exact, image, grt, table:FILE, arr:FILE with Bellhop's arrivals files)
# and the factory that picks one, reply-time
# tables with the paper's bilinear interpolation and their interpolation
# error, the trigger study, and the comparison of GRT with the image method
# (Figure 6). This is where scenario types meet the physics of acoustics/.
add_library(lblcheck_replies STATIC
    reply_source.cpp
    reply_source_factory.cpp
    moving_replies.cpp one_way_replies.cpp
    analytic_reply_sources.cpp
    grt_reply_source.cpp
    grt_scenario_options.cpp
    reply_table.cpp
    reply_table_csv.cpp
    reply_table_parse.cpp
    reply_table_source.cpp
    bellhop_arrivals.cpp
    arrivals_grid.cpp
    arrivals_reply_source.cpp
    bilinear.cpp
    interp_error.cpp
    trigger_study.cpp
    direct_path_map.cpp
    direct_map_report.cpp
    paper_figures.cpp
    model_comparison.cpp
    model_std_report.cpp)
target_link_libraries(lblcheck_replies
    PUBLIC lblcheck_acoustics lblcheck_scenarios lblcheck_reports lblcheck_core
    PRIVATE lblcheck_fccp lblcheck_warnings)
