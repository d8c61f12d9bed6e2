# Tests of the task-specific experts (annotators/experts), on built-in scenes with render seeds
# never used while building them, and on the real RoboSherlock sample.
sherlock_test(experts_test SOURCES expert_scene.cc model_fitter_test.cc handle_detector_test.cc
              transparent_objects_test.cc shelf_test.cc parts_test.cc
              LIBS sherlock::annotators)
