# Foundation types shared by every library: frames, errors, atomic output.
add_library(lblcheck_core STATIC atomic_file.cpp error_stats.cpp parse_values.cpp run_control.cpp
    vehicle_motion.cpp)
target_include_directories(lblcheck_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lblcheck_core PUBLIC Eigen3::Eigen lblcheck_warnings)
