# Deployment: the container's entrypoint run outside a container, the compose file and the
# image's configs checked, the DDS configs under config/dds accepted by Cyclone.
sherlock_test(entrypoint_test SOURCES ../integration/daemon_process.cc entrypoint_test.cc
              LIBS sherlock::base LABELS integration)
add_dependencies(entrypoint_test sherlockd sherlock)
sherlock_test(deploy_files_test SOURCES deploy_files_test.cc
              LIBS sherlock::daemon sherlock::dds yaml-cpp LABELS deploy)
sherlock_test(security_test SOURCES ../integration/daemon_process.cc security_test.cc
              LIBS sherlock::base LABELS integration)
add_dependencies(security_test sherlockd sherlock)
sherlock_test(netns_test SOURCES ../integration/daemon_process.cc netns_test.cc
              LIBS sherlock::base LABELS integration)
add_dependencies(netns_test sherlockd sherlock)
