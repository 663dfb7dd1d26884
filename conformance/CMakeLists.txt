# The conformance library (lblcheck::conformance, installed): the verdict,
# the case builders (genomes, exact pings, hand-picked hard cases) and the
# checks. The fixed battery and the fuzz properties are the same checks, fed
# with hand-picked or generated cases; fuzz/ adds generation and shrinking.
# Public headers: include/lblcheck/conformance/; src/ is internal.
# Compiled once, linked twice: a static library inside this build, a shared
# one for installation (below).
add_library(lblcheck_conformance_objects OBJECT
    src/genome.cpp
    src/cases.cpp
    src/fix_measures.cpp
    src/properties.cpp
    src/guarded_check.cpp
    src/property_support.cpp
    src/properties_single.cpp
    src/properties_noise.cpp
    src/properties_sequence.cpp
    src/option_check.cpp
    src/battery.cpp
    src/battery_checks.cpp
    src/conform_run.cpp
    src/certificate.cpp
    src/version.cpp)
target_include_directories(lblcheck_conformance_objects PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lblcheck_conformance_objects
    PUBLIC lblcheck_core lblcheck_transport
    PRIVATE lblcheck_oracle lblcheck_reports lblcheck_warnings)
add_library(lblcheck_conformance STATIC $<TARGET_OBJECTS:lblcheck_conformance_objects>)
target_include_directories(lblcheck_conformance PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lblcheck_conformance
    PUBLIC lblcheck_core lblcheck_transport PRIVATE lblcheck_oracle lblcheck_reports)
add_library(lblcheck::conformance ALIAS lblcheck_conformance)

# The installed library is shared: every part of lblcheck it uses (the
# transports, the oracle, the reports) is inside it, so a plugin project
# links lblcheck::conformance alone. Its headers need Eigen and the few
# harness headers they name (installed under include/lblcheck/harness/).
add_library(lblcheck_conformance_shared SHARED $<TARGET_OBJECTS:lblcheck_conformance_objects>)
target_link_libraries(lblcheck_conformance_shared
    PRIVATE lblcheck_core lblcheck_transport lblcheck_oracle lblcheck_reports
    INTERFACE Eigen3::Eigen)
target_include_directories(lblcheck_conformance_shared INTERFACE
    $<INSTALL_INTERFACE:include> $<INSTALL_INTERFACE:include/lblcheck/harness>)
set_target_properties(lblcheck_conformance_shared PROPERTIES
    OUTPUT_NAME lblcheck_conformance EXPORT_NAME conformance)
include(GNUInstallDirs)
install(TARGETS lblcheck_conformance_shared EXPORT lblcheckTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/lblcheck/conformance DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lblcheck)
foreach(header IN ITEMS core/geometry.h core/vehicle_motion.h core/ping.h core/errors.h core/clock_model.h
                        transport/estimator_client.h)
  get_filename_component(header_dir ${header} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/${header}
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lblcheck/harness/${header_dir})
endforeach()
