// sherlock: the command-line interface. Subcommands that need the engine are helper executables
// (sherlock-<name>), run git-style, so that this binary stays small and starts in milliseconds.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "client/cli/dispatch.h"
#include "sherlock/version.h"

#ifdef SHERLOCK_HAS_PARSE_COMMAND
#include "client/cli/parse_command.h"
#endif

namespace {

int RunHelper(const std::string& name, int argc, char** argv) {
  const auto path = sherlock::cli::FindHelper(name);
  if (!path) {
    std::fprintf(stderr, "sherlock: helper 'sherlock-%s' not found beside sherlock or on PATH\n",
                 name.c_str());
    return 127;
  }
  std::vector<std::string> args(argv + 1, argv + argc);
  return sherlock::cli::ExecHelper(*path, args);
}

}  // namespace

int main(int argc, char** argv) {
  // Helper subcommands are dispatched before parsing: their own parser handles their flags.
  if (argc >= 2) {
    for (const auto& helper : sherlock::cli::HelperCommands()) {
      if (helper.name == argv[1]) return RunHelper(helper.name, argc, argv);
    }
  }

  CLI::App app{"sherlock: ask Sherlock, the robot perception service, and inspect its parts"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(sherlock::client::Version()) + " (protocol " +
                                        std::to_string(sherlock::client::ProtocolVersion()) + ")");
  for (const auto& helper : sherlock::cli::HelperCommands()) {
    app.add_subcommand(helper.name, helper.summary + " [sherlock-" + helper.name + "]")
        ->allow_extras();
  }

#ifdef SHERLOCK_HAS_PARSE_COMMAND
  std::string parse_text;
  bool parse_json = false;
  CLI::App* parse = app.add_subcommand("parse", "parse a query and print its canonical form");
  parse->add_option("query", parse_text, "the query, e.g. \"(detect (an object (color red)))\"")
      ->required();
  parse->add_flag("--json", parse_json, "print the parsed structure as JSON");
#endif

  CLI11_PARSE(app, argc, argv);

#ifdef SHERLOCK_HAS_PARSE_COMMAND
  if (parse->parsed())
    return sherlock::cli::RunParseCommand(parse_text, parse_json, std::cout, std::cerr);
#endif
  return 0;
}
