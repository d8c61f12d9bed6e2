# server/: sherlockd, and the offline helper executables of the CLI (sherlock-<name>), which link
# the engine in-process without a daemon.
set(SHERLOCK_CONFIG_DIR "${PROJECT_SOURCE_DIR}/config" CACHE PATH "Default config folder")
set(SHERLOCK_DEFAULT_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Sample data")

file(GLOB server_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cc)
sherlock_library(server SOURCES ${server_sources})
target_link_libraries(sherlock_server PUBLIC sherlock::engine sherlock::annotators sherlock::kb)

# The DDS side of sherlockd: query service, answer streaming, world and health publishing.
file(GLOB service_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/service/*.cc)
sherlock_library(service SOURCES ${service_sources})
target_link_libraries(sherlock_service PUBLIC sherlock::base sherlock::dds Threads::Threads)
target_compile_definitions(sherlock_server PRIVATE
  SHERLOCK_CONFIG_DIR="${SHERLOCK_CONFIG_DIR}" SHERLOCK_DEFAULT_DATA_DIR="${SHERLOCK_DEFAULT_DATA_DIR}")

# sherlock_helper(name source...) makes bin/sherlock-<name>.
function(sherlock_helper name)
  add_executable(sherlock-${name} ${ARGN})
  sherlock_warnings(sherlock-${name})
  target_link_libraries(sherlock-${name} PRIVATE sherlock::server CLI11::CLI11)
  set_target_properties(sherlock-${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  install(TARGETS sherlock-${name} RUNTIME DESTINATION bin)
endfunction()

sherlock_helper(pipeline offline/pipeline_main.cc)
sherlock_helper(annotators offline/annotators_main.cc)
sherlock_helper(evaluate offline/evaluate_main.cc)
sherlock_helper(kb offline/kb_main.cc)
sherlock_helper(plan offline/plan_main.cc)
sherlock_helper(analyze offline/analyze_main.cc)
target_link_libraries(sherlock-analyze PRIVATE nlohmann_json::nlohmann_json opencv_core
                                               opencv_imgproc opencv_imgcodecs)
target_include_directories(sherlock-analyze SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# sherlockd itself.
file(GLOB daemon_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/daemon/*.cc)
list(FILTER daemon_sources EXCLUDE REGEX "_main\\.cc$")
sherlock_library(daemon SOURCES ${daemon_sources})
target_link_libraries(sherlock_daemon PUBLIC sherlock::server sherlock::service sherlock::query
                                             sherlock::kb sherlock::belief
                                      PRIVATE yaml-cpp opencv_imgproc opencv_imgcodecs)
# sherlock snapshot: the daemon draws and PNG-encodes the latest frame (server/daemon/snapshot_image).
target_include_directories(sherlock_daemon SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
add_executable(sherlockd daemon/sherlockd_main.cc)
sherlock_warnings(sherlockd)
target_link_libraries(sherlockd PRIVATE sherlock::daemon CLI11::CLI11)
set_target_properties(sherlockd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS sherlockd RUNTIME DESTINATION bin)
sherlock_helper(episodes offline/episodes_main.cc)
target_link_libraries(sherlock-episodes PRIVATE sherlock::belief)
sherlock_helper(fusion offline/fusion_main.cc)
target_link_libraries(sherlock-fusion PRIVATE sherlock::belief)
# sherlock train: classifier models for the Classifier annotator (annotators/experts).
sherlock_helper(train offline/train_main.cc)
target_compile_definitions(sherlock-train PRIVATE SHERLOCK_DEFAULT_DATA_DIR="${SHERLOCK_DEFAULT_DATA_DIR}")
# sherlock record / replay: the Frame topic to and from a recording file.
sherlock_helper(record daemon/record_main.cc)
target_link_libraries(sherlock-record PRIVATE sherlock::daemon)
sherlock_helper(replay daemon/replay_main.cc)
target_link_libraries(sherlock-replay PRIVATE sherlock::daemon)
