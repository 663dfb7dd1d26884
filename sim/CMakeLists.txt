# HIL mission simulation: vehicle model, lawnmower plan and guidance,
# realtime pacing, the mission runner and its outputs.
add_library(lblcheck_sim STATIC
    lawnmower.cpp
    mission_report.cpp
    mission_files.cpp
    autopilot.cpp
    mission_runner.cpp
    realtime_pacer.cpp
    vehicle_model.cpp
    wire_autopilot.cpp)
target_link_libraries(lblcheck_sim
    PUBLIC lblcheck_core lblcheck_scenarios lblcheck_replies lblcheck_transport lblcheck_reports
           nlohmann_json::nlohmann_json
    PRIVATE lblcheck_warnings)
