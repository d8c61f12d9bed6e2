# Tests of client/, one target per component.
if(TARGET sherlock_cli_parse)
  sherlock_test(parse_command_test SOURCES parse_command_test.cc LIBS sherlock_cli_parse)
else()
  message(WARNING "sherlock_cli_parse is not defined (client/cli not added): parse_command_test skipped")
endif()
sherlock_test(frame_checks_test SOURCES frame_checks_test.cc LIBS sherlock::dds)
