# engine/: the analysis structure, annotator contract, pipelines and query language.
# Sub-libraries keep heavy headers away from code that does not need them:
#   sherlock::base   Status and Result (no dependencies)
#   sherlock::query  the query language (no PCL, no OpenCV: the CLI links it)
#   sherlock::engine everything else in this folder

sherlock_library(base SOURCES base/status.cc)
target_include_directories(sherlock_base PUBLIC ${PROJECT_SOURCE_DIR})

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/query/CMakeLists.txt)
  add_subdirectory(query)
endif()

file(GLOB engine_sources CONFIGURE_DEPENDS
  frame/*.cc cas/*.cc annotator/*.cc pipeline/*.cc sources/*.cc scene/*.cc)
sherlock_library(engine SOURCES ${engine_sources})
target_link_libraries(sherlock_engine PUBLIC sherlock::base Eigen3::Eigen Threads::Threads
                                      PRIVATE yaml-cpp spdlog::spdlog opencv_core opencv_imgcodecs
                                              pcl_common pcl_io)
# PCL headers only in the .cc files that read PCD files.
target_include_directories(sherlock_engine SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
