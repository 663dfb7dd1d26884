# Figures (PLplot), self-contained HTML pages, JUnit XML, JSON and CSV output.
add_library(lblcheck_reports STATIC
    axis_range.cpp
    axis_ticks.cpp
    base64.cpp
    csv_format.cpp
    csv_writer.cpp
    error_cdf.cpp
    error_stats_json.cpp
    heatmap.cpp
    heatmap_grid.cpp
    html_page.cpp
    json_io.cpp
    junit.cpp
    line_plot.cpp
    markup_escape.cpp
    number_format.cpp
    palette.cpp
    plot_layout.cpp
    plot_series.cpp
    plot_session.cpp
    plot_text.cpp
    ref_label_layout.cpp
    png_info.cpp
    provenance.cpp
    tum_trajectory.cpp
    utf8.cpp)
target_link_libraries(lblcheck_reports
    PUBLIC lblcheck_core nlohmann_json::nlohmann_json
    PRIVATE PLPLOT::plplot lblcheck_warnings)
