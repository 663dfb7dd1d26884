# `lblcheck demo`: the paper end to end (sweep, missions, model comparison,
# trigger study, tables, closed loop) on one page, built from the libraries
# below it; the CLI only parses its options.
add_library(lblcheck_demo STATIC
    demo_runner.cpp
    sweep_section.cpp
    mission_section.cpp
    models_section.cpp
    multipath_section.cpp
    signal_section.cpp
    tables_section.cpp)
target_link_libraries(lblcheck_demo
    PUBLIC lblcheck_core lblcheck_scenarios lblcheck_reports lblcheck_sim
    PRIVATE lblcheck_replies lblcheck_sweep lblcheck_transport lblcheck_warnings)
