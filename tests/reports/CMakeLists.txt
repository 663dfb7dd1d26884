set(REPORTS_TEST_SOURCES
    figure_fixtures.cpp
    test_axis.cpp test_csv.cpp test_error_cdf.cpp test_heatmap_grid.cpp test_html_page.cpp
    test_ref_label_layout.cpp
    test_json_io.cpp
    test_junit.cpp test_plot_render.cpp test_provenance.cpp test_text.cpp)
# libxml2, a conforming XML parser (pugixml accepts undefined entities and
# repeated attributes): junit.xml is proven well-formed and read back with it.
find_package(LibXml2 REQUIRED)
set(REPORTS_TEST_LIBS lblcheck_reports lblcheck_fccp LibXml2::LibXml2)
# Pixel-level checks need a PNG decoder; libpng is usually present (cairo
# and freetype pull it in) but is not a hard dependency of the project.
find_package(PNG QUIET)
if(PNG_FOUND)
  list(APPEND REPORTS_TEST_SOURCES png_pixels.cpp test_plot_pixels.cpp)
  list(APPEND REPORTS_TEST_LIBS PNG::PNG)
endif()
lblcheck_add_test(NAME test_reports SOURCES ${REPORTS_TEST_SOURCES} LIBS ${REPORTS_TEST_LIBS})

# Renders the test figures into a folder, for looking at them:
#   reports_gallery /tmp/gallery
add_executable(reports_gallery gallery.cpp figure_fixtures.cpp)
target_link_libraries(reports_gallery PRIVATE lblcheck_reports lblcheck_warnings)
