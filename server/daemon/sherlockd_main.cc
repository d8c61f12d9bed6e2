// sherlockd: the Sherlock perception daemon. Owns the continuous pipeline and the world model,
// answers queries over DDS, and publishes its health. Stops cleanly on SIGINT or SIGTERM.

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>

#include "server/daemon/daemon.h"

int main(int argc, char** argv) {
  using namespace sherlock;
  CLI::App app{"sherlockd: the Sherlock perception daemon"};
  std::string config_path;
  int domain = -1;
  app.add_option("--config", config_path, "daemon config (YAML); default: every default value");
  app.add_option("--domain", domain, "DDS domain, overriding the config")
      ->check(CLI::Range(0, 229));
  CLI11_PARSE(app, argc, argv);

  // Block the stop signals in every thread (threads inherit the mask); main waits for them.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  auto config =
      config_path.empty() ? ParseDaemonConfig("", "<defaults>") : LoadDaemonConfig(config_path);
  if (!config.ok()) {
    std::fprintf(stderr, "sherlockd: %s\n", config.status().ToString().c_str());
    return 2;
  }
  if (domain >= 0) config->dds.domain = domain;
  auto daemon = Daemon::Start(*config);
  if (!daemon.ok()) {
    std::fprintf(stderr, "sherlockd: %s\n", daemon.status().ToString().c_str());
    return 2;
  }
  std::fprintf(stderr, "sherlockd: %s\n", (*daemon)->Describe().c_str());

  int signal = 0;
  sigwait(&stop_signals, &signal);
  std::fprintf(stderr, "sherlockd: %s received, stopping\n",
               signal == SIGINT ? "SIGINT" : "SIGTERM");
  daemon->reset();
  std::fprintf(stderr, "sherlockd: stopped\n");
  return 0;
}
