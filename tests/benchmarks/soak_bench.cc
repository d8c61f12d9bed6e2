// Soak: sherlockd runs its continuous pipeline on the built-in breakfast scene while this
// process sends a steady query load; every sample period it prints the daemon's RSS, its loop
// rate (from Status) and the query latency of that period, as a table, then the RSS growth.
//
//   soak_bench [--minutes N] [--sample-s S] [--qps Q] [--rate-hz R] [--arena-max N]
//     default: 3 minutes sampled every 15 s (CI); an hour: --minutes 60 --sample-s 60
//
// RSS is expected to grow while the belief state, the KB caches, DDS's per-writer buffers and
// glibc's per-thread malloc arenas warm up, then to stay flat: queries and answers are keyless
// topics and the world topic is keyed by a reused slot, so Cyclone 0.10.2's per-key leak
// (DDS-NOTES.md, about 350-900 B per distinct key ever written) is bounded by the number of
// slots, not the run time. The table splits RSS into anonymous memory (heap, arenas, stacks:
// what a leak grows) and file pages (code and data of the libraries, faulted in on first use).
// The bench exits 1 only on unbounded growth: anonymous memory's high-water mark still rising
// in the second half by more than a noise floor plus --max-growth-mb-per-hour (see the end).
//   --arena-max N   runs the daemon with MALLOC_ARENA_MAX=N (allocator caching vs a leak)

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

// The daemon's memory from /proc/<pid>/smaps_rollup: resident total, its anonymous part (heap,
// malloc arenas, thread stacks: what a leak grows) and the rest (pages of the executable and its
// shared libraries, faulted in the first time code or data is touched: bounded by their size).
struct Memory {
  double rss_mb = -1, anon_mb = -1;
  double file_mb() const { return rss_mb - anon_mb; }
};

Memory MemoryOf(pid_t pid) {
  std::ifstream rollup("/proc/" + std::to_string(pid) + "/smaps_rollup");
  Memory m;
  std::string key;
  while (rollup >> key) {
    double kb = 0;
    if (key == "Rss:" && rollup >> kb) m.rss_mb = kb / 1024.0;
    if (key == "Anonymous:" && rollup >> kb) m.anon_mb = kb / 1024.0;
    rollup.ignore(4096, '\n');
  }
  return m;
}

int ThreadsOf(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (status >> key) {
    if (key == "Threads:") {
      int n = 0;
      status >> n;
      return n;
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
  const double sample_s = Arg(argc, argv, "--sample-s", 15);
  const double qps = Arg(argc, argv, "--qps", 5);
  const double rate_hz = Arg(argc, argv, "--rate-hz", 5);
  const double max_growth = Arg(argc, argv, "--max-growth-mb-per-hour", 16);
  // glibc's malloc gives each thread that allocates its own arena (up to 8 per core) and keeps
  // freed memory in them: --arena-max 1 runs the daemon with one, to tell that apart from a leak.
  const int arena_max = static_cast<int>(Arg(argc, argv, "--arena-max", 0));
  const int domain = 100 + getpid() % 100;

  char config[] = "/tmp/sherlock-soak-XXXXXX";
  close(mkstemp(config));
  std::ofstream(config) << "source: {type: scene, scene: breakfast, cached_frames: 8}\n"
                        << "pipeline: continuous\nrate_hz: " << rate_hz << "\n";
  const std::string daemon_path = std::string(SHERLOCK_BINARY_DIR) + "/bin/sherlockd";
  const pid_t daemon = fork();
  if (daemon == 0) {
    const std::string d = std::to_string(domain);
    if (arena_max > 0) setenv("MALLOC_ARENA_MAX", std::to_string(arena_max).c_str(), 1);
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

  // The load starts once the daemon answers: before its first frame it answers "no frame has
  // been analysed yet", which is right but no failure of the soak.
  for (const auto give_up = Clock::now() + 60s;
       c.Query("(detect (an object))", 10s).status_code != 0 && Clock::now() < give_up;) {
    std::this_thread::sleep_for(100ms);
  }

  std::mutex mu;
  std::vector<double> latencies_ms;
  std::atomic<int> failures{0};
  std::string first_failure;  // under mu
  const auto begin_load = Clock::now();
  std::atomic<bool> stop{false};
  std::atomic<int> objects{0};  // in the latest answer to (detect (an object))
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
      if (r.status_code != 0 && failures++ == 0) {
        std::lock_guard lock(mu);
        first_failure = "'" + text + "': status " + std::to_string(r.status_code) + ", " +
                        r.status_message + " (after " +
                        std::to_string(std::chrono::duration<double>(start - begin_load).count()) +
                        " s)";
      }
      if (i % 2 == 1 && r.status_code == 0) objects = static_cast<int>(r.objects.size());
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
  std::printf("%8s %9s %9s %9s %8s %8s %9s %8s %7s %9s %9s\n", "t [min]", "RSS [MB]", "anon [MB]",
              "file [MB]", "threads", "objects", "loop [Hz]", "queries", "failed", "p50 [ms]",
              "p99 [ms]");
  std::vector<double> rss, anon, times;
  const auto begin = Clock::now();
  const int samples = std::max(2, static_cast<int>(minutes * 60 / sample_s + 0.5));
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
    const Memory m = MemoryOf(daemon);
    rss.push_back(m.rss_mb);
    anon.push_back(m.anon_mb);
    times.push_back(s * sample_s / 60.0);
    const int failed = failures - last_failures;
    last_failures = failures;
    std::printf("%8.2f %9.1f %9.1f %9.1f %8d %8d %9.2f %8zu %7d %9.1f %9.1f\n", times.back(),
                m.rss_mb, m.anon_mb, m.file_mb(), ThreadsOf(daemon), objects.load(), loop,
                period.size(), failed, Percentile(period, 0.5), Percentile(period, 0.99));
    std::fflush(stdout);
  }
  stop = true;
  load.join();
  kill(daemon, SIGTERM);
  waitpid(daemon, nullptr, 0);
  unlink(config);

  // A leak raises anonymous memory's high-water mark for as long as the daemon runs; warm-up
  // (belief state filling, glibc's per-thread malloc arenas reaching their working set, KB and
  // DDS caches) raises it early and then stops, and malloc trimming makes single samples swing
  // by several MB (measured: +-7 MB around a flat line). So the rise of the high-water mark over
  // the second half is what is judged: unbounded when it exceeds a 4 MB noise floor plus
  // --max-growth-mb-per-hour for that span. A 3-minute CI run thus catches fast leaks only
  // (over ~160 MB/hour); an hour's run holds the daemon to the bound.
  const size_t half = anon.size() / 2;
  const double peak_first = *std::max_element(anon.begin(), anon.begin() + half + 1);
  const double peak_all = *std::max_element(anon.begin(), anon.end());
  const double span_h = (times.back() - times[half]) / 60.0;
  const double rise = peak_all - peak_first;
  const double allowed = 4.0 + max_growth * span_h;
  std::printf(
      "RSS %.1f -> %.1f MB (anonymous %.1f -> %.1f MB, file %.1f -> %.1f MB); anonymous "
      "high-water mark %.1f MB in the first half, %.1f MB at the end: +%.1f MB over %.1f min "
      "(allowed %.1f: 4 MB noise + %.0f MB/hour)\n",
      rss.front(), rss.back(), anon.front(), anon.back(), rss.front() - anon.front(),
      rss.back() - anon.back(), peak_first, peak_all, rise, span_h * 60, allowed, max_growth);
  const bool unbounded = rise > allowed;
  std::printf("%s\n", unbounded ? "RSS: UNBOUNDED growth (a leak)" : "RSS: bounded");
  if (failures > 0) {
    std::printf("%d queries failed; the first: %s\n", failures.load(), first_failure.c_str());
  }
  return unbounded ? 1 : 0;
}
