sherlock_test(query_service_test SOURCES query_service_test.cc
              LIBS sherlock::service sherlock::client Threads::Threads)
sherlock_test(world_publisher_test SOURCES world_publisher_test.cc
              LIBS sherlock::service sherlock::client Threads::Threads)
