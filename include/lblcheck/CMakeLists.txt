# The public plugin ABI: a C99 header only.
add_library(lblcheck_abi INTERFACE)
target_include_directories(lblcheck_abi INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
install(FILES estimator_abi.h DESTINATION include/lblcheck)
