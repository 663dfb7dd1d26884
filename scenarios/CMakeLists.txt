# Scenario files: YAML reading, validation and writing, and the built-in
# paper scenario (scenarios/paper.yaml compiled in, so `--scenario paper`
# works from any folder).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/paper.yaml LBLCHECK_PAPER_YAML)
string(FIND "${LBLCHECK_PAPER_YAML}" ")lblcheck_yaml\"" LBLCHECK_PAPER_DELIMITER_AT)
if(NOT LBLCHECK_PAPER_DELIMITER_AT EQUAL -1)
  message(FATAL_ERROR "scenarios/paper.yaml contains the raw-string delimiter )lblcheck_yaml\"")
endif()
configure_file(builtin_paper.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_paper.cpp @ONLY)
# file(READ) is not tracked by itself: re-run configure when paper.yaml changes.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS paper.yaml)

add_library(lblcheck_scenarios STATIC
    field_locations.cpp
    geo_frame.cpp
    lbl_config.cpp
    read_environment.cpp
    read_model.cpp
    read_runs.cpp
    receiver_grid.cpp
    scenario_fingerprint.cpp
    scenario_load.cpp
    scenario_geo.cpp
    scenario_parse.cpp
    scenario_validate.cpp
    scenario_writer.cpp
    bellhop_env.cpp
    ctd_file.cpp
    yaml_document.cpp
    yaml_numbers.cpp
    yaml_reader.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/builtin_paper.cpp)
target_link_libraries(lblcheck_scenarios PUBLIC lblcheck_core yaml-cpp lblcheck_warnings
    PRIVATE lblcheck_geographiclib lblcheck_fccp)
