cmake_minimum_required(VERSION 3.25)
project(mba VERSION 0.1.0 DESCRIPTION "Motivated Behavioral Architecture with reactive temporal planning" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(MBA_WERROR "Treat compiler warnings as errors" ON)
option(MBA_BUILD_TESTS "Build the unit and end-to-end tests" ON)
option(MBA_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
set(MBA_SANITIZE "" CACHE STRING "Sanitizers to build with: address,undefined or thread (empty for none)")

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(MbaCompileOptions)
include(MbaModule)

find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(src)
add_subdirectory(apps/mba)

if(MBA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MBA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
