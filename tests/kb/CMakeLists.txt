sherlock_test(robot_description_test SOURCES robot_description_test.cc LIBS sherlock::kb)
sherlock_test(ontology_test SOURCES ontology_test.cc LIBS sherlock::kb)
sherlock_test(knowledge_base_test SOURCES knowledge_base_test.cc LIBS sherlock::kb)
sherlock_test(capability_ontology_test SOURCES capability_ontology_test.cc
              LIBS sherlock::kb sherlock::annotators)
sherlock_test(planner_test SOURCES planner_test.cc LIBS sherlock::kb sherlock::annotators)
sherlock_test(matcher_test SOURCES matcher_test.cc LIBS sherlock::kb)
sherlock_test(candidate_from_cas_test SOURCES candidate_from_cas_test.cc LIBS sherlock::kb)
sherlock_test(expert_planning_test SOURCES expert_planning_test.cc
              ${PROJECT_SOURCE_DIR}/tests/integration/daemon_process.cc
              LIBS sherlock::kb sherlock::annotators)
add_dependencies(expert_planning_test sherlock sherlock-plan)
# Count regions: pose and width checked by kind of unit (issue 9).
sherlock_test(count_region_test SOURCES count_region_test.cc LIBS sherlock::kb sherlock::query)
