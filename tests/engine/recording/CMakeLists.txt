sherlock_test(recording_test SOURCES recording_test.cc replay_source_test.cc LIBS sherlock::engine)
