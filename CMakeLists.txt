cmake_minimum_required(VERSION 3.25)
project(asvsim VERSION 0.1.0 LANGUAGES CXX)

# asvsim: a simulator for small autonomous surface vehicles.
# Layers (DESIGN.md section 2): core (no Qt, no sockets) -> io -> apps.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ASVSIM_WERROR "Treat warnings as errors (CI builds)" OFF)
option(ASVSIM_BUILD_TESTS "Build the tests" ON)
option(ASVSIM_BUILD_BENCH "Build the benchmarks" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake" /usr/share/cmake/geographiclib)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GeographicLib REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
# the service adapters only (src/io/service); the core stays Qt-free
find_package(Qt6 REQUIRED COMPONENTS Core Network SerialBus)

add_library(asvsim_warnings INTERFACE)
target_compile_options(asvsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(ASVSIM_WERROR)
  target_compile_options(asvsim_warnings INTERFACE -Werror)
endif()

# where the shipped data (maps, presets) lives, for the programs run from the build tree
set(ASVSIM_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

add_subdirectory(src)
add_subdirectory(apps)

if(PROJECT_IS_TOP_LEVEL AND ASVSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(PROJECT_IS_TOP_LEVEL AND ASVSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
