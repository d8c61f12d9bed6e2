# engine/belief/: the belief state (world model) and its CAS consumers: frame filters, identity
# resolution, annotation merging, persistence. sherlock::belief; no DDS, no server headers.
# Protobuf is found by engine/CMakeLists.txt for recordings; the guard keeps this folder whole
# if that ever moves.
if(NOT Protobuf_FOUND)
  find_package(Protobuf REQUIRED)
endif()
find_package(ZLIB REQUIRED)  # CRC-32 of the log records

# Generated as <build>/engine/belief/proto/belief.pb.h, included as
# "engine/belief/proto/belief.pb.h"; compiled without our warning flags.
add_library(sherlock_belief_proto STATIC ${CMAKE_CURRENT_SOURCE_DIR}/proto/belief.proto)
set_target_properties(sherlock_belief_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
protobuf_generate(TARGET sherlock_belief_proto LANGUAGE cpp
                  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${PROJECT_BINARY_DIR}/engine/belief)
target_include_directories(sherlock_belief_proto SYSTEM PUBLIC ${PROJECT_BINARY_DIR}
                           ${Protobuf_INCLUDE_DIRS} PRIVATE ${PROJECT_BINARY_DIR}/engine/belief)
target_link_libraries(sherlock_belief_proto PUBLIC protobuf::libprotobuf)

file(GLOB belief_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
sherlock_library(belief SOURCES ${belief_sources})
target_link_libraries(sherlock_belief PUBLIC sherlock::engine PRIVATE sherlock_belief_proto yaml-cpp
                                             ZLIB::ZLIB)
add_dependencies(sherlock_belief sherlock_belief_proto)
