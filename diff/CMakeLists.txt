# Comparing two report folders (two versions of one estimator, before and
# after a change): failure regions new, fixed, grown or shrunk, fuzz
# signatures new and gone. Reads what sweep and fuzz wrote; computes nothing.
add_library(lblcheck_diff STATIC
    diff_report.cpp
    region_diff.cpp
    report_folder.cpp
    signature_diff.cpp)
target_link_libraries(lblcheck_diff
    PUBLIC lblcheck_core lblcheck_sweep lblcheck_reports nlohmann_json::nlohmann_json
    PRIVATE lblcheck_fccp lblcheck_warnings)
