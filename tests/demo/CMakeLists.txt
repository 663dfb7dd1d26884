# The demo page: its sections (library) and `lblcheck demo` end to end.
lblcheck_add_test(NAME test_demo SOURCES test_demo_sections.cpp LIBS lblcheck_demo)
lblcheck_add_test(NAME test_demo_cli SOURCES test_demo_cli.cpp LIBS lblcheck_reports)
add_dependencies(test_demo_cli lblcheck)
