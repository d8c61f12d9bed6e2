# The `sherlock` command. Each subcommand is a small library or a helper executable.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/parse_command.cc)
  add_library(sherlock_cli_parse STATIC parse_command.cc)
  sherlock_warnings(sherlock_cli_parse)
  target_link_libraries(sherlock_cli_parse PUBLIC sherlock::query PRIVATE nlohmann_json::nlohmann_json)
endif()

add_executable(sherlock main.cc dispatch.cc query_command.cc world_commands.cc
                        task_commands.cc info_commands.cc progress.cc helper_progress.cc)
sherlock_warnings(sherlock)
target_link_libraries(sherlock PRIVATE sherlock::client CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET sherlock_cli_parse)
  target_link_libraries(sherlock PRIVATE sherlock_cli_parse)
  target_compile_definitions(sherlock PRIVATE SHERLOCK_HAS_PARSE_COMMAND=1)
endif()
set_target_properties(sherlock PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS sherlock RUNTIME DESTINATION bin)
