# Tests mirror the source tree: tests/<folder>/..., one gtest target per component.
find_package(GTest REQUIRED)

# Absolute path of the shared real data (../shared/data beside the checkout). Tests that need it
# fail loudly when it is missing.
set(SHERLOCK_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Real data for tests")

# sherlock_test(name SOURCES a.cc b.cc LIBS sherlock::x [LABELS l])
function(sherlock_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  sherlock_warnings(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SHERLOCK_DATA_DIR="${SHERLOCK_DATA_DIR}"
                                             SHERLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SHERLOCK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  include(GoogleTest)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

if(SHERLOCK_BUILD_TESTS)
  file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
  foreach(dir ${test_dirs})
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
      get_filename_component(sub ${dir} NAME)
      if(NOT sub STREQUAL "benchmarks" AND NOT sub STREQUAL "fuzz")
        add_subdirectory(${sub})
      endif()
    endif()
  endforeach()
endif()
if(SHERLOCK_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()
if(SHERLOCK_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
