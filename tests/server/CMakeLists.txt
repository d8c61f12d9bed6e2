sherlock_test(query_service_test SOURCES query_service_test.cc
              LIBS sherlock::service sherlock::client Threads::Threads)
sherlock_test(world_publisher_test SOURCES world_publisher_test.cc
              LIBS sherlock::service sherlock::client Threads::Threads)
# The Status topic from the daemon's report to the client's Health (issue 8).
sherlock_test(health_publisher_test SOURCES health_publisher_test.cc
              LIBS sherlock::service sherlock::client Threads::Threads)
# The daemon's cache of planned pipelines (issue 8); its source is compiled in, so that the test
# links the planner but not the daemon.
sherlock_test(plan_cache_test
              SOURCES ${PROJECT_SOURCE_DIR}/server/daemon/plan_cache.cc plan_cache_test.cc
              LIBS sherlock::kb sherlock::annotators)
# When the query workers yield to a late continuous loop (issue 8).
sherlock_test(loop_share_test SOURCES loop_share_test.cc LIBS sherlock::service)
# A planned run's search of a believed object's region (issue 9: the tubes in their rack); the
# planned run's sources are compiled in, so that the test links the planner but not the daemon.
sherlock_test(region_search_test
              SOURCES ${PROJECT_SOURCE_DIR}/server/daemon/region_search.cc
                      ${PROJECT_SOURCE_DIR}/server/daemon/planned_run.cc region_search_test.cc
              LIBS sherlock::kb sherlock::annotators)
