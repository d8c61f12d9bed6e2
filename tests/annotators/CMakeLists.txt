# Tests of annotators/, one target per group.
sherlock_test(preprocessing_test SOURCES preprocessing/organized_normals_test.cc
              LIBS sherlock::annotators)
sherlock_test(convex_polygon_test SOURCES common/convex_polygon_test.cc
              LIBS sherlock::annotators opencv_core opencv_imgproc)
sherlock_test(segmentation_test SOURCES segmentation/mosd_segmentation_test.cc
              segmentation/synthetic_supports_test.cc
              segmentation/occlusion_merge_test.cc
              LIBS sherlock::annotators)
sherlock_test(organized_clusters_test SOURCES segmentation/organized_clusters_test.cc
              LIBS sherlock::annotators)
sherlock_test(continuous_pipeline_test SOURCES pipeline/continuous_pipeline_test.cc
              LIBS sherlock::annotators)
# Also in the TSan stage (scripts/test): the race check of the annotators' shared loops.
sherlock_test(parallel_loops_test SOURCES pipeline/parallel_loops_test.cc LIBS sherlock::annotators)
sherlock_test(synthetic_scenes_test SOURCES pipeline/synthetic_scenes_test.cc
              LIBS sherlock::annotators)
sherlock_test(synthetic_evaluation_test SOURCES evaluation/synthetic_evaluation_test.cc
              LIBS sherlock::annotators)
sherlock_test(annotation_test SOURCES annotation/annotation_test.cc LIBS sherlock::annotators)
sherlock_test(second_experts_test SOURCES annotation/second_experts_test.cc LIBS sherlock::annotators)
add_subdirectory(experts)
