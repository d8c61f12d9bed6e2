#include "client/cli/dispatch.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace sherlock::cli {

const std::vector<HelperCommand>& HelperCommands() {
  static const std::vector<HelperCommand> commands{
      {"pipeline", "run a pipeline in-process on a frame and print per-annotator times"},
      {"evaluate", "score the continuous pipeline's hypotheses against the mOSD human labels"},
      {"episodes", "the paper's pick-and-place episodes table: belief-state sizes, filters off/on"},
      {"fusion", "learn the experts' reliabilities; fused vs single-expert accuracy (offline)"},
      {"train", "train a classifier model (k-NN, SVM, random forest) for the Classifier"},
      {"kb", "inspect ontologies: classes, sub/superclasses, restrictions, instances (offline)"},
      {"plan", "plan the pipeline a query needs and say why each annotator is in it (offline)"},
      {"analyze", "run a pipeline in-process on one input and print its hypotheses as JSON"},
      {"record", "record the frames on the Frame topic to a recording file"},
      {"replay", "play a recording onto the Frame topic (for a daemon with source type dds)"},
  };
  return commands;
}

std::optional<std::string> FindHelper(const std::string& name) {
  namespace fs = std::filesystem;
  const std::string file = "sherlock-" + name;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = self.parent_path() / file;
    if (::access(beside.c_str(), X_OK) == 0) return beside.string();
  }
  if (const char* path = std::getenv("PATH")) {
    std::stringstream dirs(path);
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
      const fs::path candidate = fs::path(dir) / file;
      if (!dir.empty() && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    }
  }
  return std::nullopt;
}

int ExecHelper(const std::string& path, const std::vector<std::string>& args) {
  std::vector<char*> argv;
  std::string argv0 = "sherlock-" + args.at(0);
  argv.push_back(argv0.data());
  std::vector<std::string> rest(args.begin() + 1, args.end());
  for (auto& a : rest) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(path.c_str(), argv.data());
  std::fprintf(stderr, "sherlock: cannot run '%s': %s\n", path.c_str(), std::strerror(errno));
  return 126;
}

}  // namespace sherlock::cli
