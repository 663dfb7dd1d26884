# Foundation types shared by every library: frames, errors, atomic output.
# build_version.cpp is generated at every build (cmake/BuildVersion.cmake) so
# results name the commit they came from, not the one last configured.
set(LBLCHECK_BUILD_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/build_version.cpp)
add_custom_target(lblcheck_build_version
    BYPRODUCTS ${LBLCHECK_BUILD_VERSION_CPP}
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
            -DOUT=${LBLCHECK_BUILD_VERSION_CPP} -P ${PROJECT_SOURCE_DIR}/cmake/BuildVersion.cmake
    COMMENT "lblcheck build version"
    VERBATIM)
add_library(lblcheck_core STATIC atomic_file.cpp error_stats.cpp fnv1a.cpp invocation.cpp
                                 parse_values.cpp run_control.cpp seawater_sound_speed.cpp
                                 vehicle_motion.cpp ping.cpp clock_model.cpp bathymetry.cpp
                                 ${LBLCHECK_BUILD_VERSION_CPP})
add_dependencies(lblcheck_core lblcheck_build_version)
target_include_directories(lblcheck_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lblcheck_core PUBLIC Eigen3::Eigen lblcheck_warnings)
