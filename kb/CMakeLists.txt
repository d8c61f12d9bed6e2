# kb/: the knowledge base: robot descriptions, OWL ontologies and their reasoning, the capability
# ontology generated from the annotator descriptors, the planner and the matcher.
# The planner and matcher live here rather than in engine/ because they need the reasoner
# directly, and engine/ must not depend on kb/.
find_package(PkgConfig REQUIRED)
pkg_check_modules(RAPTOR2 REQUIRED IMPORTED_TARGET raptor2)

file(GLOB_RECURSE kb_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
sherlock_library(kb SOURCES ${kb_sources})
target_link_libraries(sherlock_kb PUBLIC sherlock::engine sherlock::query
                                  PRIVATE yaml-cpp PkgConfig::RAPTOR2)
# The ontology files of the project, for tests and the offline helpers.
target_compile_definitions(sherlock_kb PRIVATE
  SHERLOCK_KB_ONTOLOGY_DIR="${CMAKE_CURRENT_SOURCE_DIR}/ontologies")
