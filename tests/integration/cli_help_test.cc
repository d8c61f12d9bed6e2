// `--help` on every command of `sherlock`: the ones it serves itself and the helper executables
// it dispatches to. The list comes from `sherlock --help`, so a new command is covered by itself.

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "daemon_process.h"

namespace sherlock {
namespace {

using testing::BinaryPath;
using testing::RunCommand;

// The subcommand names of CLI11's "Subcommands:" section.
std::vector<std::string> Subcommands(const std::string& help) {
  std::vector<std::string> names;
  std::istringstream lines(help);
  std::string line;
  bool in_section = false;
  while (std::getline(lines, line)) {
    if (line.rfind("Subcommands:", 0) == 0) {
      in_section = true;
      continue;
    }
    if (!in_section || line.empty() || line[0] != ' ') continue;
    std::istringstream words(line);
    std::string name;
    words >> name;
    if (!name.empty()) names.push_back(name);
  }
  return names;
}

TEST(CliHelpTest, EveryCommandAnswersHelp) {
  std::string out;
  ASSERT_EQ(RunCommand({BinaryPath("sherlock"), "--help"}, out), 0) << out;
  const std::vector<std::string> commands = Subcommands(out);
  // The daemon commands, the world and tasks, and the helpers are all listed.
  for (const char* expected :
       {"query", "status", "objects", "watch", "count", "track", "scan", "annotators", "snapshot",
        "record", "replay", "plan", "analyze", "kb", "parse"}) {
    EXPECT_NE(std::find(commands.begin(), commands.end(), expected), commands.end())
        << expected << " not in:\n"
        << out;
  }
  for (const std::string& command : commands) {
    std::string help;
    EXPECT_EQ(RunCommand({BinaryPath("sherlock"), command, "--help"}, help), 0)
        << "sherlock " << command << " --help:\n"
        << help;
    EXPECT_NE(help.find("Usage: "), std::string::npos) << "sherlock " << command << ":\n" << help;
    EXPECT_NE(help.find("--help"), std::string::npos) << "sherlock " << command << ":\n" << help;
  }
  // `annotators --offline` is served by its helper without a daemon.
  ASSERT_EQ(RunCommand({BinaryPath("sherlock"), "annotators", "--offline", "--help"}, out), 0)
      << out;
  EXPECT_NE(out.find("Usage: "), std::string::npos) << out;
}

}  // namespace
}  // namespace sherlock
