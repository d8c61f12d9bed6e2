// sherlockd: the Sherlock perception daemon. Owns the continuous pipeline and the world model,
// answers queries over DDS, and publishes its health. Stops cleanly on SIGINT or SIGTERM.
// With --supervise it runs itself as a child and restarts that child when it crashes or hangs.

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <thread>

#include "server/daemon/daemon.h"
#include "server/daemon/supervisor.h"

int main(int argc, char** argv) {
  using namespace sherlock;
  CLI::App app{"sherlockd: the Sherlock perception daemon"};
  std::string config_path;
  std::string persistence_dir;
  int domain = -1;
  bool supervise = false;
  bool test_faults = false;
  int hang_timeout_ms = 10000;
  int heartbeat_fd = -1;
  app.add_option("--config", config_path, "daemon config (YAML); default: every default value");
  app.add_option("--domain", domain, "DDS domain, overriding the config")
      ->check(CLI::Range(0, 229));
  app.add_option("--persistence-dir", persistence_dir,
                 "folder of the persisted belief state, overriding the config");
  app.add_flag("--supervise", supervise,
               "run the daemon as a child process and restart it when it crashes or hangs");
  app.add_option("--hang-timeout-ms", hang_timeout_ms,
                 "with --supervise: a loop without progress for this long is a hang (default "
                 "10000)")
      ->check(CLI::Range(500, 3600000));
  app.add_option("--heartbeat-fd", heartbeat_fd, "set by --supervise: where to write heartbeats");
  app.add_flag("--enable-test-faults", test_faults,
               "tests only: register the FaultInjection annotator (crash, hang, overrun)");
  CLI11_PARSE(app, argc, argv);

  if (supervise) {
    SupervisorOptions options;
    for (int i = 0; i < argc; ++i) {
      if (std::string(argv[i]) != "--supervise") options.child_argv.emplace_back(argv[i]);
    }
    options.hang_timeout = std::chrono::milliseconds(hang_timeout_ms);
    return Supervise(options);
  }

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
  if (!persistence_dir.empty()) config->persistence_dir = persistence_dir;
  config->test_faults = test_faults;
  auto daemon = Daemon::Start(*config);
  if (!daemon.ok()) {
    std::fprintf(stderr, "sherlockd: %s\n", daemon.status().ToString().c_str());
    return 2;
  }
  std::fprintf(stderr, "sherlockd: %s\n", (*daemon)->Describe().c_str());

  // Under a supervisor: a heartbeat whenever the loop finished an iteration since the last look
  // (every 100 ms); a loop stuck in an annotator stops them and the supervisor restarts us.
  std::jthread heartbeat;
  if (heartbeat_fd >= 0) {
    signal(SIGPIPE, SIG_IGN);
    const Daemon* d = daemon->get();
    heartbeat = std::jthread([d, heartbeat_fd](const std::stop_token& stop) {
      uint64_t seen = 0;
      while (!stop.stop_requested()) {
        const uint64_t now = d->LoopIterations();
        if (now != seen) WriteHeartbeat(heartbeat_fd);
        seen = now;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    });
  }

  int signal = 0;
  sigwait(&stop_signals, &signal);
  std::fprintf(stderr, "sherlockd: %s received, stopping\n",
               signal == SIGINT ? "SIGINT" : "SIGTERM");
  heartbeat = {};
  daemon->reset();
  std::fprintf(stderr, "sherlockd: stopped\n");
  return 0;
}
