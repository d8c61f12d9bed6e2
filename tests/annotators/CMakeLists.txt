# Tests of annotators/, one target per group.
sherlock_test(preprocessing_test SOURCES preprocessing/organized_normals_test.cc
              LIBS sherlock::annotators)
