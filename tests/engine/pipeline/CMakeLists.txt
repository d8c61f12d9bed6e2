sherlock_test(pipeline_test SOURCES test_annotators.cc pipeline_spec_test.cc pipeline_test.cc
                                    executor_test.cc parallel_for_test.cc registry_test.cc
              LIBS sherlock::engine)
