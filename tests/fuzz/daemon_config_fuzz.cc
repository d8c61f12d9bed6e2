// Fuzzes the daemon config loader (ParseDaemonConfig): no YAML text may crash it or throw, and
// every error must name the source it was given, so that sherlockd's message points at the file.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "server/daemon/daemon_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto config = sherlock::ParseDaemonConfig(text, "fuzz.yaml");
  if (!config.ok() && config.status().message().find("fuzz.yaml") == std::string::npos) {
    std::fprintf(stderr, "daemon_config_fuzz: an error without the file name: %s\n",
                 config.status().ToString().c_str());
    std::abort();
  }
  if (config.ok() && (config->rate_hz < 0.1 || config->rate_hz > 30)) {
    std::fprintf(stderr, "daemon_config_fuzz: accepted rate_hz %g\n", config->rate_hz);
    std::abort();
  }
  return 0;
}
