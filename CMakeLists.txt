cmake_minimum_required(VERSION 3.25)
# C as well as C++: Cyclone's idlc generates C sources for the wire types.
project(sherlock VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SHERLOCK_BUILD_TESTS "Build the tests" ON)
option(SHERLOCK_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(SHERLOCK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHERLOCK_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SherlockOptions)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)

add_subdirectory(engine)
add_subdirectory(annotators)
add_subdirectory(kb)
add_subdirectory(idl)
add_subdirectory(client)
add_subdirectory(server)

if(SHERLOCK_BUILD_TESTS OR SHERLOCK_BUILD_BENCHMARKS OR SHERLOCK_FUZZ)
  enable_testing()
  add_subdirectory(tests)
endif()
