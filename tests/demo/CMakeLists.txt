# The demo page: its sections (library) and `lblcheck demo` end to end.
lblcheck_add_test(NAME test_demo SOURCES test_demo_sections.cpp LIBS lblcheck_demo)
lblcheck_add_test(NAME test_demo_cli SOURCES test_demo_cli.cpp LIBS lblcheck_reports)
add_dependencies(test_demo_cli lblcheck)
# Both report pages in headless Chromium, checked on the screenshot's pixels
# (libpng decodes them, as in tests/reports).
find_package(PNG QUIET)
if(PNG_FOUND)
  lblcheck_add_test(NAME test_report_screenshots
      SOURCES test_report_screenshots.cpp ${PROJECT_SOURCE_DIR}/tests/reports/png_pixels.cpp
      LIBS lblcheck_reports PNG::PNG
      LABELS browser)
  target_include_directories(test_report_screenshots PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(test_report_screenshots lblcheck)
endif()
