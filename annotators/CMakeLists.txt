# annotators/: the perception experts, one class each, grouped by role.
file(GLOB_RECURSE annotator_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
sherlock_library(annotators SOURCES ${annotator_sources})
target_link_libraries(sherlock_annotators PUBLIC sherlock::engine)
