# Hardening: faults the daemon must survive (crashes and hangs under supervision).
sherlock_test(supervisor_test SOURCES ../integration/daemon_process.cc believed_objects.cc supervisor_test.cc
              LIBS sherlock::client sherlock::base LABELS integration)
add_dependencies(supervisor_test sherlockd)
sherlock_test(flood_test SOURCES ../integration/daemon_process.cc flood_test.cc
              LIBS sherlock::client sherlock::base LABELS integration)
add_dependencies(flood_test sherlockd)
# release_only: its daemon must confirm objects within the test's waits, which the ASan build's
# continuous pipeline does not (scripts/test leaves the label out of the sanitizer stage).
sherlock_test(disk_full_test SOURCES ../integration/daemon_process.cc believed_objects.cc disk_full_test.cc
              LIBS sherlock::client sherlock::base LABELS release_only)
add_dependencies(disk_full_test sherlockd)
# The sensor stalls: answers from the belief state carry the staleness (client, CLI, Status).
sherlock_test(stale_source_test
              SOURCES ../integration/daemon_process.cc ../integration/camera_frames.cc
                      stale_source_test.cc
              LIBS sherlock::client sherlock::engine LABELS integration)
add_dependencies(stale_source_test sherlockd sherlock)
