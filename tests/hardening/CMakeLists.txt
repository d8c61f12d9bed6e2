# Hardening: faults the daemon must survive (crashes and hangs under supervision).
sherlock_test(supervisor_test SOURCES ../integration/daemon_process.cc believed_objects.cc supervisor_test.cc
              LIBS sherlock::client sherlock::base LABELS integration)
add_dependencies(supervisor_test sherlockd)
sherlock_test(flood_test SOURCES ../integration/daemon_process.cc flood_test.cc
              LIBS sherlock::client sherlock::base LABELS integration)
add_dependencies(flood_test sherlockd)
sherlock_test(disk_full_test SOURCES ../integration/daemon_process.cc believed_objects.cc disk_full_test.cc
              LIBS sherlock::client sherlock::base LABELS integration)
add_dependencies(disk_full_test sherlockd)
# The sensor stalls: answers from the belief state carry the staleness (client, CLI, Status).
sherlock_test(stale_source_test
              SOURCES ../integration/daemon_process.cc ../integration/camera_frames.cc
                      stale_source_test.cc
              LIBS sherlock::client sherlock::engine LABELS integration)
add_dependencies(stale_source_test sherlockd sherlock)
# Received Query samples that cannot be served safely (partition-pattern client ids).
sherlock_test(query_sample_test SOURCES ../integration/daemon_process.cc query_sample_test.cc
              LIBS sherlock::service sherlock::client)
# The daemon's threads meeting without DDS (the loop, the query executor, the belief state), for
# the TSan stage; the loop's, the plan cache's and the snapshot candidates' source files are
# compiled in so that the test needs no annotators.
sherlock_test(concurrency_test
              SOURCES ../engine/pipeline/test_annotators.cc ${PROJECT_SOURCE_DIR}/server/daemon/continuous_loop.cc
                      ${PROJECT_SOURCE_DIR}/server/daemon/plan_cache.cc
                      ${PROJECT_SOURCE_DIR}/server/daemon/belief_candidates.cc concurrency_test.cc
              LIBS sherlock::belief sherlock::engine)
# Samples DDS rejects (beyond the wire's bounds) leave the daemon unhurt. Written through a
# looser copy of the wire types: the test links no other Sherlock DDS code (same symbol names).
find_package(CycloneDDS 0.10 REQUIRED)  # its imported target is local to idl/ otherwise
idlc_generate(TARGET sherlock_loose_wire FILES ${CMAKE_CURRENT_SOURCE_DIR}/loose_wire.idl
              WARNINGS no-implicit-extensibility)
sherlock_test(rejected_samples_test SOURCES ../integration/daemon_process.cc rejected_samples_test.cc
              LIBS sherlock_loose_wire CycloneDDS::ddsc LABELS integration)
add_dependencies(rejected_samples_test sherlockd sherlock)
