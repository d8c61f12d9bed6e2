# kb/: the knowledge base. Robot descriptions now; ontologies, reasoning and object knowledge
# come with the knowledge-base issue.
file(GLOB_RECURSE kb_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
sherlock_library(kb SOURCES ${kb_sources})
target_link_libraries(sherlock_kb PUBLIC sherlock::engine PRIVATE yaml-cpp)
