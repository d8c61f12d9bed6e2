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

# The installed form of the client library (`cmake --install <build> --component client`):
# shared, with the internal static libraries linked in privately; a version script exports the
# public API only, so that a user's program links libsherlock_client.so and nothing else. In-tree targets keep the
# static sherlock::client above.
add_library(sherlock_client_shared SHARED ${client_sources})
sherlock_warnings(sherlock_client_shared)
set_target_properties(sherlock_client_shared PROPERTIES OUTPUT_NAME sherlock_client
                      EXPORT_NAME client VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(sherlock_client_shared PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(sherlock_client_shared PRIVATE sherlock::dds Threads::Threads)
set(client_map ${PROJECT_SOURCE_DIR}/cmake/sherlock_client.map)
target_link_options(sherlock_client_shared PRIVATE -Wl,--version-script=${client_map}
                    -Wl,--no-undefined)
set_target_properties(sherlock_client_shared PROPERTIES LINK_DEPENDS ${client_map})
target_compile_definitions(sherlock_client_shared PRIVATE SHERLOCK_VERSION="${PROJECT_VERSION}")
include(SherlockInstall)
sherlock_install_client(sherlock_client_shared ${CMAKE_CURRENT_SOURCE_DIR}/include)
