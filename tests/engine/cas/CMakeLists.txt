sherlock_test(cas_test SOURCES cas_test.cc LIBS sherlock::engine)
