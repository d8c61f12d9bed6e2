sherlock_test(scene_test SOURCES scene_test.cc renderer_test.cc episode_source_test.cc
              LIBS sherlock::engine)
