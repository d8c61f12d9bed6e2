# Integration tests: sherlockd and the CLI as real processes over loopback DDS.
sherlock_test(daemon_test SOURCES daemon_process.cc test_client.cc daemon_test.cc
              LIBS sherlock::client sherlock::base LABELS integration)
add_dependencies(daemon_test sherlockd sherlock)
sherlock_test(analyze_test SOURCES daemon_process.cc analyze_test.cc
              LIBS nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(analyze_test sherlock sherlock-analyze)
sherlock_test(restart_test SOURCES daemon_process.cc test_client.cc restart_test.cc
              LIBS sherlock::client sherlock::base LABELS integration)
add_dependencies(restart_test sherlockd)
sherlock_test(planned_query_test SOURCES daemon_process.cc planned_query_test.cc
              LIBS sherlock::client sherlock::base LABELS integration)
add_dependencies(planned_query_test sherlockd)
sherlock_test(demo_test SOURCES daemon_process.cc demo_test.cc LABELS integration)
add_dependencies(demo_test sherlockd sherlock)
sherlock_test(world_test SOURCES daemon_process.cc test_client.cc world_test.cc
              LIBS sherlock::client sherlock::engine nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(world_test sherlockd sherlock)
sherlock_test(frame_source_test SOURCES daemon_process.cc camera_frames.cc frame_source_test.cc
              LIBS sherlock::client sherlock::engine LABELS integration)
add_dependencies(frame_source_test sherlockd)
# Its daemons get the sanitizer's annotator budget and Scaled() waits: it runs in the ASan stage.
sherlock_test(task_test SOURCES daemon_process.cc test_client.cc task_test.cc
              LIBS sherlock::client sherlock::base sherlock::engine LABELS integration)
add_dependencies(task_test sherlockd sherlock)
sherlock_test(record_test SOURCES daemon_process.cc record_test.cc
              LIBS sherlock::client sherlock::engine LABELS integration)
add_dependencies(record_test sherlockd sherlock sherlock-record sherlock-replay)
# sherlock annotators and snapshot over DDS; --help on every command (issue 8).
sherlock_test(cli_info_test SOURCES daemon_process.cc test_client.cc cli_info_test.cc
              LIBS sherlock::client sherlock::annotators sherlock::engine
                   nlohmann_json::nlohmann_json opencv_imgcodecs LABELS integration)
target_include_directories(cli_info_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
add_dependencies(cli_info_test sherlockd sherlock sherlock-replay)
sherlock_test(cli_help_test SOURCES daemon_process.cc cli_help_test.cc LABELS integration)
# Every helper executable sherlock dispatches to (server/ makes them: sherlock-<name>).
get_property(server_targets DIRECTORY ${PROJECT_SOURCE_DIR}/server PROPERTY BUILDSYSTEM_TARGETS)
list(FILTER server_targets INCLUDE REGEX "^sherlock-")
add_dependencies(cli_help_test sherlock ${server_targets})
# As task_test: the sanitizer's annotator budget and Scaled() waits; it runs in the ASan stage.
sherlock_test(replay_world_test SOURCES daemon_process.cc test_client.cc replay_world_test.cc
              LIBS sherlock::client sherlock::engine LABELS integration)
add_dependencies(replay_world_test sherlockd sherlock sherlock-record sherlock-replay)
# inspect runs the experts its plan names, on built-in scenes through sherlockd (issue 9).
sherlock_test(inspect_experts_test SOURCES daemon_process.cc test_client.cc inspect_experts_test.cc
              LIBS sherlock::client sherlock::base LABELS integration)
add_dependencies(inspect_experts_test sherlockd sherlock)
# The paper's scenarios on built-in scenes, against their ground truth (issue 9). As task_test:
# the sanitizer's annotator budget and Scaled() waits; it runs in the ASan stage.
sherlock_test(scenario_test SOURCES daemon_process.cc test_client.cc scenario_test.cc
              LIBS sherlock::client sherlock::base sherlock::engine LABELS integration)
add_dependencies(scenario_test sherlockd)
# The chemistry lab's tubes found in their believed rack by the found-in rule (issue 9); as
# scenario_test, with the sanitizer's annotator budget and Scaled() waits.
sherlock_test(chemistry_lab_scenario_test
              SOURCES daemon_process.cc test_client.cc chemistry_lab_scenario_test.cc
              LIBS sherlock::client sherlock::base sherlock::engine LABELS integration)
add_dependencies(chemistry_lab_scenario_test sherlockd sherlock sherlock-plan)
