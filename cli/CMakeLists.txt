# The lblcheck executable. Each subcommand is a cli/cmd_*.cpp that enrols
# itself; adding one needs no edit here.
file(GLOB LBLCHECK_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(lblcheck main.cpp sigint_flag.cpp image_path_options.cpp resource_options.cpp
    ${LBLCHECK_COMMAND_SOURCES})
target_compile_definitions(lblcheck PRIVATE LBLCHECK_VERSION="${PROJECT_VERSION}")
# Every library that exists joins the link; commands use what they need.
foreach(lib IN ITEMS lblcheck_core lblcheck_scenarios lblcheck_oracle lblcheck_acoustics
                     lblcheck_reports lblcheck_estimators lblcheck_transport lblcheck_sweep
                     lblcheck_fuzz lblcheck_sim lblcheck_scale)
  if(TARGET ${lib})
    target_link_libraries(lblcheck PRIVATE ${lib})
  endif()
endforeach()
target_link_libraries(lblcheck PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json lblcheck_warnings)
install(TARGETS lblcheck RUNTIME DESTINATION bin)
