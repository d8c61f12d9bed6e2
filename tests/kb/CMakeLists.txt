sherlock_test(robot_description_test SOURCES robot_description_test.cc LIBS sherlock::kb)
