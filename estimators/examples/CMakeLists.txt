# The lblcheck examples as a project of their own, built against an installed
# lblcheck (cmake --install), the way a plugin author or a vehicle team would:
#
#   cmake -S estimators/examples -B build-examples -DCMAKE_PREFIX_PATH=/opt/lblcheck
#   cmake --build build-examples
#
# example_plugin: an estimator plugin in plain C (lblcheck ... --estimator
#                 ./build-examples/libexample_plugin.so).
# vehicle_tcp_client: a vehicle-side estimator in plain C (POSIX sockets) that
#                 connects to the simulator and speaks docs/protocol.md.
#
# `ctest --test-dir build-examples` runs lblcheck's conformance battery on
# the plugin (lblcheck_add_conformance_test; docs/conformance.md).
cmake_minimum_required(VERSION 3.16)
project(lblcheck_examples VERSION 1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

find_package(lblcheck 0.1 REQUIRED)
find_library(MATH_LIBRARY m)

# MODULE: a library to be dlopen'ed, never linked against.
add_library(example_plugin MODULE example_plugin.c simple_lbl_solver.c)
target_link_libraries(example_plugin PRIVATE lblcheck::abi ${MATH_LIBRARY})
set_target_properties(example_plugin PROPERTIES C_VISIBILITY_PRESET hidden)

# The whole conformance battery on the plugin, as one ctest test.
enable_testing()
lblcheck_add_conformance_test(TARGET example_plugin)

# Needs no lblcheck at all: it could be built for the vehicle computer alone.
add_executable(vehicle_tcp_client vehicle_tcp_client.c simple_lbl_solver.c)
target_link_libraries(vehicle_tcp_client PRIVATE ${MATH_LIBRARY})
