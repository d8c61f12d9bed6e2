# engine/: the analysis structure, annotator contract, pipelines and query language.
# Sub-libraries keep heavy headers away from code that does not need them:
#   sherlock::base   Status and Result (no dependencies)
#   sherlock::query  the query language (no PCL, no OpenCV: the CLI links it)
#   sherlock::engine everything else in this folder

sherlock_library(base SOURCES base/status.cc base/text_file.cc)
target_include_directories(sherlock_base PUBLIC ${PROJECT_SOURCE_DIR})

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/query/CMakeLists.txt)
  add_subdirectory(query)
endif()

file(GLOB engine_sources CONFIGURE_DEPENDS
  frame/*.cc cas/*.cc annotator/*.cc pipeline/*.cc sources/*.cc scene/*.cc recording/*.cc map/*.cc)
sherlock_library(engine SOURCES ${engine_sources})
target_link_libraries(sherlock_engine PUBLIC sherlock::base Eigen3::Eigen Threads::Threads
                                      PRIVATE yaml-cpp spdlog::spdlog opencv_core opencv_imgcodecs
                                              pcl_common pcl_io)
# Relative semantic-map paths resolve against this folder (or $SHERLOCK_CONFIG_DIR).
target_compile_definitions(sherlock_engine PRIVATE
  SHERLOCK_ENGINE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
# PCL headers only in the .cc files that read PCD files.
target_include_directories(sherlock_engine SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})

# Recordings: the Protobuf messages of engine/recording/recording.proto, generated into the build
# tree and compiled without our warning flags (generated code keeps its own rules).
find_package(Protobuf REQUIRED)
add_library(sherlock_recording_proto STATIC ${CMAKE_CURRENT_SOURCE_DIR}/recording/recording.proto)
set_target_properties(sherlock_recording_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Generated as <build>/engine/recording/recording.pb.h, included as "engine/recording/recording.pb.h".
protobuf_generate(TARGET sherlock_recording_proto LANGUAGE cpp
                  PROTOC_OUT_DIR ${PROJECT_BINARY_DIR}/engine)
target_include_directories(sherlock_recording_proto SYSTEM PUBLIC ${PROJECT_BINARY_DIR}
                           ${Protobuf_INCLUDE_DIRS} PRIVATE ${PROJECT_BINARY_DIR}/engine)
target_link_libraries(sherlock_recording_proto PUBLIC protobuf::libprotobuf)
target_link_libraries(sherlock_engine PRIVATE sherlock_recording_proto)
add_dependencies(sherlock_engine sherlock_recording_proto)  # the header exists before we compile

# The belief state and its consumers (sherlock::belief).
add_subdirectory(belief)
