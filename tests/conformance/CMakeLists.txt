# The conformance room's own tests: `lblcheck conform` end to end against
# correct and planted-defect estimators, and the installed kit.
lblcheck_add_test(NAME test_conform_cli SOURCES test_conform_cli.cpp LIBS lblcheck_core lblcheck_test_plugins)
target_compile_definitions(test_conform_cli PRIVATE
    LBLCHECK_TEST_EXAMPLE_PLUGIN="$<TARGET_FILE:lblcheck_example_plugin>")
add_dependencies(test_conform_cli lblcheck lblcheck-plugin-host lblcheck_example_plugin)

# Installs this build tree into a temporary prefix and builds two plugin
# projects against it (about a minute), labelled like transport.packaging.
add_executable(test_conformance_kit test_conformance_kit.cpp)
target_link_libraries(test_conformance_kit PRIVATE GTest::gtest_main lblcheck_warnings)
target_include_directories(test_conformance_kit PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_conformance_kit PRIVATE
    LBLCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LBLCHECK_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}"
    LBLCHECK_TEST_CMAKE="${CMAKE_COMMAND}"
    LBLCHECK_TEST_CTEST="${CMAKE_CTEST_COMMAND}"
    LBLCHECK_TEST_C_COMPILER="${CMAKE_C_COMPILER}"
    LBLCHECK_TEST_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
    LBLCHECK_CLI="$<TARGET_FILE:lblcheck>")
# The installed library is instrumented in a sanitizer build: so must be the
# C++ test that links it.
if(LBLCHECK_SANITIZE)
  set(kit_cxx_flags "-fsanitize=address,undefined")
endif()
target_compile_definitions(test_conformance_kit PRIVATE
    LBLCHECK_TEST_KIT_CXX_FLAGS="${kit_cxx_flags}")
add_dependencies(test_conformance_kit lblcheck lblcheck-plugin-host lblcheck_conformance_shared)
add_test(NAME conformance.kit COMMAND test_conformance_kit WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(conformance.kit PROPERTIES LABELS packaging TIMEOUT 600)
