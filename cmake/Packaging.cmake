# cmake --install: the plugin ABI header (installed by include/lblcheck/), the
# lblcheck and lblcheck-plugin-host executables (side by side in bin/, where
# lblcheck looks for its host), the conformance library (by conformance/),
# and a CMake package so that plugin authors write find_package(lblcheck),
# link lblcheck::abi (and lblcheck::conformance) and register the battery
# with lblcheck_add_conformance_test() (estimators/examples/CMakeLists.txt is
# such a project); pkg-config files; docs, the paper scenario and the
# examples under share/lblcheck/.
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)

# The same name inside this build as for an installed package.
add_library(lblcheck::abi ALIAS lblcheck_abi)
set_target_properties(lblcheck_abi PROPERTIES EXPORT_NAME abi)
install(TARGETS lblcheck_abi EXPORT lblcheckTargets)
if(TARGET lblcheck-plugin-host)
  install(TARGETS lblcheck-plugin-host RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# The ABI version, read from the header so that it is stated in one place.
file(STRINGS ${PROJECT_SOURCE_DIR}/include/lblcheck/estimator_abi.h LBLCHECK_ABI_VERSION_LINE
     REGEX "^#define LBLCHECK_ABI_VERSION ")
string(REGEX REPLACE ".*LBLCHECK_ABI_VERSION ([0-9]+).*" "\\1" LBLCHECK_ABI_VERSION
       "${LBLCHECK_ABI_VERSION_LINE}")

set(LBLCHECK_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/lblcheck)
set(LBLCHECK_SHARE_DIR ${CMAKE_INSTALL_DATADIR}/lblcheck)
install(EXPORT lblcheckTargets NAMESPACE lblcheck:: DESTINATION ${LBLCHECK_CMAKE_INSTALL_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/lblcheckConfig.cmake.in
    ${PROJECT_BINARY_DIR}/lblcheckConfig.cmake
    INSTALL_DESTINATION ${LBLCHECK_CMAKE_INSTALL_DIR}
    PATH_VARS CMAKE_INSTALL_BINDIR LBLCHECK_SHARE_DIR)
# 0.x releases may change the ABI between minor versions.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/lblcheckConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/lblcheckConfig.cmake
              ${PROJECT_BINARY_DIR}/lblcheckConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/LblcheckConformance.cmake
        DESTINATION ${LBLCHECK_CMAKE_INSTALL_DIR})

foreach(pc IN ITEMS lblcheck lblcheck-conformance)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/${pc}.pc.in ${PROJECT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()

install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${LBLCHECK_SHARE_DIR}/docs)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${LBLCHECK_SHARE_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/scenarios/paper.yaml DESTINATION ${LBLCHECK_SHARE_DIR}/scenarios)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/estimators/examples/
        DESTINATION ${LBLCHECK_SHARE_DIR}/examples)
