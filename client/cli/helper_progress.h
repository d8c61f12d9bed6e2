#pragma once

#include <string>
#include <vector>

namespace sherlock::cli {

/// Runs helper `path` with `args` (args[0] is the subcommand name) as a child whose stdout and
/// stderr pass through this process, and shows progress on stderr while it runs: after a second
/// without output, "sherlock <name>: running... 3.0 s" (rewritten in place on a terminal, a line a
/// second otherwise), cleared before the helper's next output. Ctrl-C reaches the helper; this
/// process waits for it. Returns the helper's exit code (128 + signal when a signal ended it).
int RunHelperWithProgress(const std::string& path, const std::vector<std::string>& args);

}  // namespace sherlock::cli
