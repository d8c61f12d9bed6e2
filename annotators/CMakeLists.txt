# annotators/: the perception experts, one class each, grouped by role.
find_package(PCL 1.13 REQUIRED COMPONENTS common segmentation sample_consensus features surface
                                          filters search kdtree registration)
file(GLOB_RECURSE annotator_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
sherlock_library(annotators SOURCES ${annotator_sources})
target_link_libraries(sherlock_annotators PUBLIC sherlock::engine
                                          PRIVATE yaml-cpp opencv_core opencv_imgproc opencv_features2d opencv_ml pcl_common pcl_segmentation
                                                  pcl_sample_consensus pcl_features pcl_surface
                                                  pcl_filters pcl_search pcl_kdtree pcl_registration)
# PCL headers only in the .cc files that need them (the textbook baseline, the evaluation).
target_include_directories(sherlock_annotators SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
# Where the Classifier looks for a relative model_file (models written by `sherlock train`).
target_compile_definitions(sherlock_annotators PRIVATE
                           SHERLOCK_MODELS_DIR="${PROJECT_SOURCE_DIR}/config/models")
# GCC 12 reports a false -Warray-bounds inside Eigen's umeyama (an SSE load of a 3-float mean),
# which PCL's ICP instantiates; the code is Eigen's, not ours.
set_source_files_properties(experts/model_alignment.cc PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
# The per-pixel loops of the continuous pipeline at -O3 (loop unswitching, more inlining): 3.4%
# fewer instructions per mOSD frame than at -O2 (callgrind, 8 frames), output bit-identical (no
# fast-math, and no FMA without -march). The rest stays at the build type's level, for compile
# time; so do the sanitizer builds (Debug).
set_source_files_properties(preprocessing/organized_normals.cc segmentation/support_planes.cc
                            segmentation/organized_clusters.cc segmentation/occlusion_merge.cc
                            common/convex_polygon.cc annotation/color_annotator.cc
                            PROPERTIES COMPILE_OPTIONS $<$<NOT:$<CONFIG:Debug>>:-O3>)
