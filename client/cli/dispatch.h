#pragma once

#include <optional>
#include <string>
#include <vector>

namespace sherlock::cli {

/// An offline subcommand run by a helper executable `sherlock-<name>` beside `sherlock`.
struct HelperCommand {
  std::string name;
  std::string summary;
};

/// The subcommands served by helper executables (they link the engine, which `sherlock` must not).
const std::vector<HelperCommand>& HelperCommands();

/// Path of helper `sherlock-<name>`: beside the running executable, else on PATH; nullopt if
/// neither has it.
std::optional<std::string> FindHelper(const std::string& name);

/// Replaces this process with the helper, passing args (args[0] is the subcommand name).
/// Returns only on failure, with the exit code to use after printing why.
int ExecHelper(const std::string& path, const std::vector<std::string>& args);

}  // namespace sherlock::cli
