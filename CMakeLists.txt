cmake_minimum_required(VERSION 3.25)
project(lblcheck VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LBLCHECK_BUILD_TESTS "Build the test suite" ON)
option(LBLCHECK_BUILD_BENCH "Build the Google Benchmark executables" ON)
option(LBLCHECK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LBLCHECK_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
# Each target's files are compiled in batches of 8, each batch parsing the
# heavy headers (Eigen, Ceres, yaml-cpp, CLI11, GoogleTest) once: about half
# the compile time of a cold build. Files of one target therefore share a
# translation unit: helpers in anonymous namespaces must have distinct names
# (or live in one header). OFF gives one object per file, which ccache can
# share between checkouts in different folders (the batch files name their
# sources by absolute path).
option(LBLCHECK_UNITY_BUILD "Compile each target's files in batches" ON)
if(LBLCHECK_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # Paths are hashed relative to the source root, so that a fresh clone in
  # another folder (CI) reuses what an earlier build on this machine compiled.
  # The sloppiness is what ccache needs to cache compiles that use the tests'
  # precompiled header (without it they would all miss).
  set(LBLCHECK_CCACHE ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
                      CCACHE_NOHASHDIR=1
                      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
                      ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${LBLCHECK_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${LBLCHECK_CCACHE})
endif()

# Every dependency comes from Debian's packages (see scripts/install-deps.sh).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(PLplot MODULE REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # CRC-32: wire messages and shard files
find_package(spdlog REQUIRED)  # the CLI's levelled, timestamped log lines
find_path(FCCP_INCLUDE_DIR libfccp/csv.h REQUIRED)
# Debian's libgeographiclib-dev ships a find module, not a package config.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
add_library(lblcheck_geographiclib INTERFACE)
target_include_directories(lblcheck_geographiclib SYSTEM INTERFACE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(lblcheck_geographiclib INTERFACE ${GeographicLib_LIBRARIES})

# No Asio: every transport (tcp://, exec: and the plugin host's pipes, the
# HIL listener) is one poll()-driven WireLink with a deadline per message,
# and names and IPv6 come from getaddrinfo (transport/tcp_client.cpp). Asio
# would wrap the same calls for TCP only, and the pipes would still need
# the POSIX path: two ways to do one thing (docs/protocol.md, Roles and transport).

add_library(lblcheck_fccp INTERFACE)
target_include_directories(lblcheck_fccp SYSTEM INTERFACE ${FCCP_INCLUDE_DIR})
target_link_libraries(lblcheck_fccp INTERFACE Threads::Threads)

# Warnings and sanitizers are carried by this interface target so that every
# lblcheck library and test gets the same flags.
add_library(lblcheck_warnings INTERFACE)
target_compile_options(lblcheck_warnings INTERFACE -Wall -Wextra -Wno-unused-parameter)
if(LBLCHECK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/LblcheckTesting.cmake)

# Libraries, lowest layer first; the dependency direction is documented in
# docs/ARCHITECTURE.md. A folder joins the build once it has a CMakeLists.txt.
set(LBLCHECK_LIBRARY_DIRS
    include/lblcheck core scenarios acoustics oracle reports replies estimators transport conformance
    sweep fuzz sim logs demo scale diff)
foreach(dir IN LISTS LBLCHECK_LIBRARY_DIRS)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(cli)
include(cmake/Packaging.cmake)

if(LBLCHECK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LBLCHECK_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(LBLCHECK_BUILD_FUZZERS AND EXISTS ${PROJECT_SOURCE_DIR}/fuzz/targets/CMakeLists.txt)
  add_subdirectory(fuzz/targets)
endif()
