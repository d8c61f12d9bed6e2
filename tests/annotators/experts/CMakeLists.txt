# Tests of the task-specific experts (annotators/experts), on built-in scenes with render seeds
# never used while building them, and on the real RoboSherlock sample.
sherlock_test(experts_test SOURCES expert_scene.cc model_fitter_test.cc handle_detector_test.cc
              transparent_objects_test.cc shelf_test.cc parts_test.cc
              LIBS sherlock::annotators)
# Descriptors, classifiers (trained on the fly on training seeds, scored on held-out ones) and
# model alignment by ICP.
# The SIFT test warps a real frame with OpenCV (rotation and scale).
sherlock_test(descriptors_test SOURCES expert_scene.cc descriptors_test.cc
              LIBS sherlock::annotators opencv_core opencv_imgproc)
target_include_directories(descriptors_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
sherlock_test(classifier_test SOURCES expert_scene.cc classifier_test.cc
              LIBS sherlock::annotators sherlock::belief)
sherlock_test(model_alignment_test SOURCES expert_scene.cc model_alignment_test.cc
              LIBS sherlock::annotators)
sherlock_test(descriptor_planning_test SOURCES descriptor_planning_test.cc
              LIBS sherlock::kb sherlock::annotators)
# The breakfast scene's knife (FlatObjects) and spoon, one hypothesis each on 20 unseen seeds.
sherlock_test(flat_objects_test SOURCES expert_scene.cc flat_objects_test.cc LIBS sherlock::annotators)
# The shipped classifier model on the breakfast knife and spoon as FlatObjects and the 3D clusters
# find them, per-class confusion on 20 unseen seeds.
sherlock_test(cutlery_classification_test SOURCES expert_scene.cc cutlery_classification_test.cc
              LIBS sherlock::annotators)
# The breakfast drawers' handles on their drawers of the semantic map (Location), 10 unseen seeds.
sherlock_test(drawer_handles_test SOURCES expert_scene.cc drawer_handles_test.cc
              LIBS sherlock::annotators)
