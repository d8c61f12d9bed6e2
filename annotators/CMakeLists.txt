# annotators/: the perception experts, one class each, grouped by role.
find_package(PCL 1.13 REQUIRED COMPONENTS common segmentation sample_consensus features surface
                                          filters search kdtree)
file(GLOB_RECURSE annotator_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
sherlock_library(annotators SOURCES ${annotator_sources})
target_link_libraries(sherlock_annotators PUBLIC sherlock::engine
                                          PRIVATE yaml-cpp opencv_core opencv_imgproc pcl_common pcl_segmentation
                                                  pcl_sample_consensus pcl_features pcl_surface
                                                  pcl_filters pcl_search pcl_kdtree)
# PCL headers only in the .cc files that need them (the textbook baseline, the evaluation).
target_include_directories(sherlock_annotators SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
