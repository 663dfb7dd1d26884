# Scenario files: YAML reading, validation and writing, and the built-in
# scenarios (compiled in, so `--scenario paper` works from any folder): the
# paper's, and the sloping thermocline site of the demo's multipath section.
function(lblcheck_embed_scenario name yaml_file)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${yaml_file} LBLCHECK_BUILTIN_YAML)
  string(FIND "${LBLCHECK_BUILTIN_YAML}" ")lblcheck_yaml\"" delimiter_at)
  if(NOT delimiter_at EQUAL -1)
    message(FATAL_ERROR "scenarios/${yaml_file} contains the raw-string delimiter )lblcheck_yaml\"")
  endif()
  set(LBLCHECK_BUILTIN_NAME ${name})
  set(LBLCHECK_BUILTIN_FILE scenarios/${yaml_file})
  configure_file(builtin_scenario.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_${name}.cpp @ONLY)
  # file(READ) is not tracked by itself: re-run configure when the YAML changes.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${yaml_file})
endfunction()
lblcheck_embed_scenario(paper paper.yaml)
lblcheck_embed_scenario(sloping_thermocline examples/sloping_thermocline.yaml)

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
    bellhop_env_text.cpp
    bellhop3d_env.cpp
    ctd_file.cpp
    yaml_document.cpp
    yaml_numbers.cpp
    yaml_reader.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/builtin_paper.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/builtin_sloping_thermocline.cpp)
target_link_libraries(lblcheck_scenarios PUBLIC lblcheck_core yaml-cpp lblcheck_warnings
    PRIVATE lblcheck_geographiclib lblcheck_fccp)
