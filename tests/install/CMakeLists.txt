# The installed client: install into a temporary prefix, build examples/ against it with CMake and
# with pkg-config, run it without and with a sherlockd (DDS domain 93, loopback).
# Not in sanitized builds: the installed library is the release artefact, and a sanitized one
# needs the sanitizer runtime loaded first by every program that links it.
if(SHERLOCK_SANITIZE)
  return()
endif()
add_test(NAME install_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} $<TARGET_FILE:sherlockd> 93)
set_tests_properties(install_test PROPERTIES LABELS integration TIMEOUT 300)
