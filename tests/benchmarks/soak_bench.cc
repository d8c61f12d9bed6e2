// Soak: sherlockd runs its continuous pipeline on the built-in breakfast scene while this
// process sends a steady query load; every sample period it prints the daemon's RSS, its loop
// rate (from Status) and the query latency of that period, as a table, then the RSS growth.
//
//   soak_bench [--minutes N] [--sample-s S] [--qps Q] [--rate-hz R]
//     default: 3 minutes sampled each minute (CI); an hour: --minutes 60
//
// RSS is expected to grow while the belief state, the KB caches and DDS's per-writer buffers
// warm up (first minutes), then to stay flat: queries and answers are keyless topics and the
// world topic is keyed by a reused slot, so Cyclone 0.10.2's per-key leak (DDS-NOTES.md, about
// 350-900 B per distinct key ever written) is bounded by the number of slots, not the run time.
// The bench prints the growth over the second half of the run, per hour, and (for runs of 20
// minutes or more: shorter ones are warm-up) exits 1 if that extrapolates to more than
// --max-growth-mb-per-hour (default 16).

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sherlock/client.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

double RssMb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      double kb = 0;
      status >> kb;
      return kb / 1024.0;
    }
    status.ignore(4096, '\n');
  }
  return -1;
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())))];
}

double Arg(int argc, char** argv, const std::string& name, double fallback) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (argv[i] == name) return std::atof(argv[i + 1]);
  }
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  const double minutes = Arg(argc, argv, "--minutes", 3);
  const double sample_s = Arg(argc, argv, "--sample-s", 60);
  const double qps = Arg(argc, argv, "--qps", 5);
  const double rate_hz = Arg(argc, argv, "--rate-hz", 5);
  const double max_growth = Arg(argc, argv, "--max-growth-mb-per-hour", 16);
  const int domain = 100 + getpid() % 100;

  char config[] = "/tmp/sherlock-soak-XXXXXX";
  close(mkstemp(config));
  std::ofstream(config) << "source: {type: scene, scene: breakfast, cached_frames: 8}\n"
                        << "pipeline: continuous\nrate_hz: " << rate_hz << "\n";
  const std::string daemon_path = std::string(SHERLOCK_BINARY_DIR) + "/bin/sherlockd";
  const pid_t daemon = fork();
  if (daemon == 0) {
    const std::string d = std::to_string(domain);
    execl(daemon_path.c_str(), daemon_path.c_str(), "--config", config, "--domain", d.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }

  sherlock::client::ClientOptions options;
  options.domain_id = domain;
  options.discovery_timeout = 60s;
  auto client = sherlock::client::Client::Connect(options);
  if (!client.ok()) {
    std::fprintf(stderr, "soak_bench: %s\n", client.error().message.c_str());
    kill(daemon, SIGKILL);
    return 2;
  }
  auto& c = *client.value();

  std::mutex mu;
  std::vector<double> latencies_ms;
  std::atomic<int> failures{0};
  std::atomic<bool> stop{false};
  std::thread load([&] {
    const auto period = std::chrono::duration<double>(1.0 / qps);
    auto next = Clock::now();
    int i = 0;
    while (!stop) {
      const std::string text =
          (i++ % 2 == 0) ? "(detect (an object))" : "(detect (an object (color red)))";
      const auto start = Clock::now();
      const auto r = c.Query(text, 10s);
      const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      if (r.status_code != 0) ++failures;
      {
        std::lock_guard lock(mu);
        latencies_ms.push_back(ms);
      }
      next += std::chrono::duration_cast<Clock::duration>(period);
      std::this_thread::sleep_until(next);
    }
  });

  std::printf(
      "soak: sherlockd continuous pipeline at %.1f Hz, %.1f queries/s, %.0f min, "
      "sampled every %.0f s\n",
      rate_hz, qps, minutes, sample_s);
  std::printf("%8s %10s %10s %9s %9s %9s %9s\n", "t [min]", "RSS [MB]", "loop [Hz]", "queries",
              "failed", "p50 [ms]", "p99 [ms]");
  std::vector<double> rss;
  std::vector<double> times;
  const auto begin = Clock::now();
  const int samples = std::max(1, static_cast<int>(minutes * 60 / sample_s + 0.5));
  int last_failures = 0;
  for (int s = 1; s <= samples; ++s) {
    std::this_thread::sleep_until(begin + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(s * sample_s)));
    std::vector<double> period;
    {
      std::lock_guard lock(mu);
      period.swap(latencies_ms);
    }
    const auto health = c.ReadHealth(5s);
    const double loop = health.ok() ? health.value().loop_rate_hz : -1;
    rss.push_back(RssMb(daemon));
    times.push_back(s * sample_s / 60.0);
    const int failed = failures - last_failures;
    last_failures = failures;
    std::printf("%8.1f %10.1f %10.2f %9zu %9d %9.1f %9.1f\n", times.back(), rss.back(), loop,
                period.size(), failed, Percentile(period, 0.5), Percentile(period, 0.99));
    std::fflush(stdout);
  }
  stop = true;
  load.join();
  kill(daemon, SIGTERM);
  waitpid(daemon, nullptr, 0);
  unlink(config);

  // Growth over the second half of the run (after warm-up), extrapolated to an hour.
  const size_t half = rss.size() / 2;
  const double span_min = times.back() - times[half];
  const double growth = rss.back() - rss[half];
  const double per_hour = span_min > 0 ? growth / span_min * 60 : 0;
  std::printf(
      "RSS: %.1f MB first sample, %.1f MB last; second half +%.2f MB over %.1f min = "
      "%.1f MB/hour (bound %.0f)\n",
      rss.front(), rss.back(), growth, span_min, per_hour, max_growth);
  // A few minutes are warm-up (belief state, allocator arenas): the 3-minute CI run shows
  // +15 MB with a sample going down again. The bound is checked on runs of 20 minutes or more.
  if (minutes < 20) {
    std::printf("RSS bound not checked: a run under 20 min is inside the warm-up\n");
    return 0;
  }
  return per_hour > max_growth ? 1 : 0;
}
