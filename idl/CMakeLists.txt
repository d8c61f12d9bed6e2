# idl/: the DDS wire types, generated to C by Cyclone's idlc.
find_package(CycloneDDS 0.10 REQUIRED)
idlc_generate(TARGET sherlock_idl_gen FILES ${CMAKE_CURRENT_SOURCE_DIR}/sherlock.idl
              WARNINGS no-implicit-extensibility)
add_library(sherlock_idl INTERFACE)
add_library(sherlock::idl ALIAS sherlock_idl)
target_link_libraries(sherlock_idl INTERFACE sherlock_idl_gen CycloneDDS::ddsc)
