# Builds the examples against an installed Sherlock (`cmake --install` of the Sherlock tree):
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build-examples
cmake_minimum_required(VERSION 3.16)
project(sherlock_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Sherlock REQUIRED)
add_executable(detect_objects detect_objects.cc)
target_link_libraries(detect_objects PRIVATE sherlock::client)
