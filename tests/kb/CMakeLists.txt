sherlock_test(robot_description_test SOURCES robot_description_test.cc LIBS sherlock::kb)
sherlock_test(ontology_test SOURCES ontology_test.cc LIBS sherlock::kb)
