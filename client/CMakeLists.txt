# client/: libsherlock_client (public headers in include/sherlock/) and the CLI `sherlock`.
# The CLI links only the client library and the query language, so it starts in milliseconds;
# subcommands that need the engine run as helper executables beside it (sherlock-<name>).

# sherlock::dds: RAII wrappers over Cyclone's C API, shared by the client and sherlockd. Private:
# none of it appears in the client's public headers.
file(GLOB dds_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dds/*.cc)
sherlock_library(dds SOURCES ${dds_sources})
target_link_libraries(sherlock_dds PUBLIC sherlock::base sherlock::idl)

file(GLOB client_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
sherlock_library(client SOURCES ${client_sources})
target_include_directories(sherlock_client PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(sherlock_client PRIVATE sherlock::dds Threads::Threads)
target_compile_definitions(sherlock_client PRIVATE SHERLOCK_VERSION="${PROJECT_VERSION}")

add_subdirectory(cli)
