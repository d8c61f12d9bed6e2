// sherlockd's acceptance figures (issue 8), each printed beside a baseline measured in the same
// run on the same loaded machine:
//   a. detect answered from the belief state, warm client to final answer: median and p99,
//      against the ddsperf ping/pong round trip (ddsperf prints half of it: doubled here);
//   b. one-shot `sherlock query`, process start to printed answer, against starting /bin/true;
//   c. queries per second to their final answers from 8 clients, with the loop rate from Status;
//   d. the daemon's RSS with VGA frames asked for at 30 Hz.
// sherlockd runs the continuous pipeline at 10 Hz on the built-in breakfast scene throughout a-c.
//
//   service_bench [latency] [cli] [throughput] [rss]     (no argument: all four)
// a and c each run twice in one run, the default config and then a comparison: a with the plan
// cache off (queries.plan_cache 0), c without the workers yielding to a late loop
// (queries.loop_calm_periods 0), or both with SHERLOCK_BENCH_YAML's config keys instead.
// Environment: SHERLOCK_BENCH_DOMAIN (default 211), SHERLOCK_BENCH_QUERIES (default 3000),
// SHERLOCK_BENCH_YAML (config keys for the compared daemons of a and c and for b and d).

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "client/dds/participant.h"
#include "sherlock/client.h"

extern char** environ;

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

const char kQuery[] = "(detect (an object (color yellow)))";

double Us(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())))];
}

// SHERLOCK_BENCH_YAML as config lines, or "" (the defaults).
std::string BenchYaml() {
  const char* v = std::getenv("SHERLOCK_BENCH_YAML");
  return v != nullptr ? std::string(v) + "\n" : "";
}

int EnvInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? std::atoi(v) : fallback;
}

// Starts argv with stdout/stderr to `out_path` (or /dev/null) and extra "K=V" environment; in a
// session of its own when `own_session` (with autogroup scheduling, its own CPU share).
pid_t Spawn(const std::vector<std::string>& argv, const std::string& out_path = "/dev/null",
            const std::vector<std::string>& env_extra = {}, bool own_session = false) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<std::string> env_store(env_extra);
  for (char** e = environ; *e != nullptr; ++e) env_store.emplace_back(*e);
  std::vector<char*> env;
  for (auto& e : env_store) env.push_back(e.data());
  env.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  if (own_session) posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSID);
  pid_t pid = -1;
  if (posix_spawn(&pid, args[0], &fa, &attr, args.data(), env.data()) != 0) pid = -1;
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

int WaitExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string Bin(const std::string& name) { return std::string(SHERLOCK_BINARY_DIR "/bin/") + name; }

// A sherlockd child process on the built-in breakfast scene, in a session of its own: a robot runs
// it as a service apart from its clients, so with autogroup scheduling (Debian's default) the
// bench's clients do not share the daemon's CPU share, as they would from one session.
class Daemon {
 public:
  // `extra_yaml`: further top-level keys of the config ("queries: {nice: 0}\n").
  Daemon(int domain, double rate_hz, const std::string& extra_yaml = "") {
    config_ = "/tmp/service-bench-" + std::to_string(getpid()) + ".yaml";
    std::ofstream(config_) << "source: {type: scene, scene: breakfast, cached_frames: 2}\n"
                           << "rate_hz: " << rate_hz << "\n"
                           << extra_yaml;
    pid_ = Spawn({Bin("sherlockd"), "--config", config_, "--domain", std::to_string(domain)},
                 "/tmp/service-bench-sherlockd.log", {}, /*own_session=*/true);
  }
  ~Daemon() {
    kill(pid_, SIGINT);
    WaitExit(pid_);
    std::remove(config_.c_str());
  }
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_;
  std::string config_;
};

std::unique_ptr<sherlock::client::Client> ConnectWarm(int domain) {
  sherlock::client::ClientOptions options;
  options.domain_id = domain;
  options.discovery_timeout = 30s;
  auto c = sherlock::client::Client::Connect(options);
  if (!c.ok()) {
    std::fprintf(stderr, "service_bench: %s\n", c.error().message.c_str());
    std::exit(1);
  }
  // Until the belief state has confirmed the cup: then detect is answered from it.
  for (int i = 0; i < 600; ++i) {
    const auto r = c.value()->Query(kQuery, 10s);
    if (r.ok() && !r.objects.empty()) return std::move(c.value());
    std::this_thread::sleep_for(100ms);
  }
  std::fprintf(stderr, "service_bench: no answer with objects to %s\n", kQuery);
  std::exit(1);
}

// Prints the loop's rate from Status and returns it (0: unknown).
double PrintHealth(sherlock::client::Client& c, const char* when) {
  auto h = c.ReadHealth(3s);
  if (!h.ok()) {
    std::printf("  loop rate %s: unknown (%s)\n", when, h.error().message.c_str());
    return 0;
  }
  std::printf(
      "  loop rate %s (Status): %.2f Hz of %.1f Hz, %llu periods skipped so far; queries %s "
      "to the loop, %llu times so far\n",
      when, h.value().loop_rate_hz, h.value().target_rate_hz,
      static_cast<unsigned long long>(h.value().frames_skipped),
      h.value().queries_yield_to_loop ? "yielding" : "not yielding",
      static_cast<unsigned long long>(h.value().loop_share_engagements));
  return h.value().loop_rate_hz;
}

double LoadAverage() {
  double one = -1;
  std::ifstream("/proc/loadavg") >> one;
  return one;
}

// ddsperf ping/pong on loopback (its own domain), waitsets: the median and p99 of the printed
// per-second figures, doubled (ddsperf prints half the round trip).
std::pair<double, double> DdsperfRoundTripUs(int domain) {
  const std::string uri = "CYCLONEDDS_URI=" + sherlock::dds::LoopbackConfigXml();
  const std::string out = "/tmp/service-bench-ddsperf.txt";
  const pid_t pong =
      Spawn({"/usr/bin/ddsperf", "-i", std::to_string(domain), "-D", "7", "pong", "waitset"},
            "/dev/null", {uri});
  const pid_t ping = Spawn(
      {"/usr/bin/ddsperf", "-i", std::to_string(domain), "-D", "6", "ping", "waitset"}, out, {uri});
  WaitExit(ping);
  kill(pong, SIGINT);
  WaitExit(pong);
  std::ifstream in(out);
  std::string line;
  std::vector<double> medians, p99s;
  while (std::getline(in, line)) {
    const auto m = line.find(" 50% ");
    const auto p = line.find(" 99% ");
    if (m == std::string::npos || p == std::string::npos) continue;
    medians.push_back(std::atof(line.c_str() + m + 5));
    p99s.push_back(std::atof(line.c_str() + p + 5));
  }
  if (medians.size() > 2) {  // the first second includes discovery
    medians.erase(medians.begin());
    p99s.erase(p99s.begin());
  }
  return {2 * Quantile(medians, 0.5), 2 * Quantile(p99s, 0.5)};
}

// What makes the tail: the queries over 1 ms, and how strongly they keep to the phase of the loop's
// 100 ms period (1: all at one phase, as if the loop's frames caused them; near 0: spread over the
// period, as waits behind other processes are).
void PrintTail(const std::vector<double>& us, const std::vector<double>& started_us) {
  constexpr double kSlowUs = 1000, kPeriodUs = 100000;
  size_t slow = 0;
  double re = 0, im = 0;
  for (size_t i = 0; i < us.size(); ++i) {
    if (us[i] <= kSlowUs) continue;
    ++slow;
    const double phase = 2 * M_PI * std::fmod(started_us[i], kPeriodUs) / kPeriodUs;
    re += std::cos(phase);
    im += std::sin(phase);
  }
  const double coherence = slow > 0 ? std::hypot(re, im) / static_cast<double>(slow) : 0.0;
  std::printf("  over 1 ms: %zu of %zu (%.1f%%); their coherence with the loop's 10 Hz: %.2f\n",
              slow, us.size(), 100.0 * static_cast<double>(slow) / static_cast<double>(us.size()),
              coherence);
}

// `extra_yaml` and `label`: the daemon's config beyond the defaults, and how the figures name it.
void Latency(int domain, const std::string& extra_yaml, const char* label) {
  Daemon daemon(domain, 10, extra_yaml);
  auto c = ConnectWarm(domain);
  const int n = EnvInt("SHERLOCK_BENCH_QUERIES", 3000);
  std::vector<double> us, started_us;  // each query's latency, and when it was sent
  us.reserve(n);
  started_us.reserve(n);
  for (int i = 0; i < 100; ++i) c->Query(kQuery);  // warm caches and the answer path
  int failed = 0;
  std::string first_failure;
  for (int i = 0; i < n; ++i) {
    const auto t0 = Clock::now();
    const auto r = c->Query(kQuery);
    us.push_back(Us(Clock::now() - t0));
    started_us.push_back(Us(t0.time_since_epoch()));
    if (r.ok() && !r.objects.empty()) continue;
    if (failed++ == 0) first_failure = r.status_message;
  }
  const auto [rtt, rtt_p99] = DdsperfRoundTripUs(domain + 1);
  const double median = Quantile(us, 0.5), p99 = Quantile(us, 0.99);
  std::printf("a. detect from the belief state, warm client, %s, %d queries (%d failed):\n", label,
              n, failed);
  if (failed > 0) std::printf("  first failure: %s\n", first_failure.c_str());
  std::printf("  median %.1f us, p99 %.1f us (target p99 < 1000 us); load %.2f\n", median, p99,
              LoadAverage());
  std::printf("  ddsperf ping/pong round trip (2 x printed): median %.1f us, p99 %.1f us\n", rtt,
              rtt_p99);
  std::printf("  ratio median / ddsperf RTT: %.2f (target <= 3)\n", median / rtt);
  PrintTail(us, started_us);
  PrintHealth(*c, "during a");
}

// Runs argv with stdout on a pipe; returns the ms from the spawn until the last line of the answer
// table ("N objects: ...") has been read, and the exit code in `rc`.
double MsToPrintedAnswer(const std::vector<std::string>& argv, int& rc) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  const auto t0 = Clock::now();
  pid_t pid = -1;
  posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(fds[1]);
  std::string out;
  double ms = -1;
  char buf[4096];
  while (true) {
    const ssize_t n = read(fds[0], buf, sizeof(buf));
    if (n <= 0) break;
    out.append(buf, static_cast<size_t>(n));
    if (ms < 0 &&
        (out.find(" object: ") != std::string::npos ||
         out.find(" objects: ") != std::string::npos) &&
        out.back() == '\n') {
      ms = Us(Clock::now() - t0) / 1000;
    }
  }
  close(fds[0]);
  rc = WaitExit(pid);
  return ms;
}

void Cli(int domain) {
  Daemon daemon(domain, 10, BenchYaml());
  auto c = ConnectWarm(domain);
  constexpr int kRuns = 40;
  std::vector<double> cli_ms, exit_ms, true_ms;
  int failed = 0;
  for (int i = 0; i < kRuns; ++i) {
    auto t0 = Clock::now();
    WaitExit(Spawn({"/bin/true"}));
    true_ms.push_back(Us(Clock::now() - t0) / 1000);
    t0 = Clock::now();
    int rc = 0;
    const double ms = MsToPrintedAnswer(
        {Bin("sherlock"), "query", "--domain", std::to_string(domain), kQuery}, rc);
    exit_ms.push_back(Us(Clock::now() - t0) / 1000);
    if (rc != 0 || ms < 0) {
      ++failed;
    } else {
      cli_ms.push_back(ms);
    }
  }
  const double cli = Quantile(cli_ms, 0.5), base = Quantile(true_ms, 0.5);
  std::printf("b. one-shot `sherlock query`, start to printed answer, %d runs (%d failed):\n",
              kRuns, failed);
  std::printf("  median %.1f ms, p90 %.1f ms (target median < 50 ms); to exit: median %.1f ms\n",
              cli, Quantile(cli_ms, 0.9), Quantile(exit_ms, 0.5));
  std::printf("  baseline /bin/true start to exit: median %.1f ms; ratio %.1f\n", base, cli / base);
}

// `extra_yaml` and `label`: the daemon's config beyond the defaults, and how the figures name it.
void Throughput(int domain, const std::string& extra_yaml, const char* label) {
  Daemon daemon(domain, 10, extra_yaml);
  constexpr int kClients = 8, kInFlight = 16;
  std::vector<std::unique_ptr<sherlock::client::Client>> clients;
  for (int i = 0; i < kClients; ++i) clients.push_back(ConnectWarm(domain));
  std::this_thread::sleep_for(4s);  // Status measures the rate over the last 3 s
  std::printf("c. %s:\n", label);
  const double before_hz = PrintHealth(*clients[0], "before the queries (last 3 s)");
  std::atomic<bool> stop{false};
  std::atomic<long> ok{0}, failed{0};
  std::mutex mu;
  std::condition_variable cv;
  int outstanding = 0;
  // Each client keeps kInFlight queries outstanding; every final answer sends the next query.
  std::function<void(sherlock::client::Client*)> ask = [&](sherlock::client::Client* c) {
    c->QueryAsync(kQuery, nullptr, [&, c](const sherlock::client::QueryResult& r) {
      (r.ok() && !r.objects.empty() ? ok : failed)++;
      if (!stop) {
        ask(c);
        return;
      }
      std::lock_guard lock(mu);
      if (--outstanding == 0) cv.notify_all();
    });
  };
  const auto t0 = Clock::now();
  {
    std::lock_guard lock(mu);
    outstanding = kClients * kInFlight;
  }
  for (auto& c : clients) {
    for (int i = 0; i < kInFlight; ++i) ask(c.get());
  }
  std::this_thread::sleep_for(5s);
  const long answered = ok.load();
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  const double flood_hz = PrintHealth(*clients[0], "under load (last 3 s)");
  const double load = LoadAverage();
  stop = true;
  std::unique_lock lock(mu);
  cv.wait_for(lock, 10s, [&] { return outstanding == 0; });
  std::printf("  %d clients, %d queries in flight each, %.1f s:\n", kClients, kInFlight, seconds);
  std::printf("  %.0f queries/s to their final answers (target >= 5000), %ld failed\n",
              static_cast<double>(answered) / seconds, failed.load());
  std::printf("  loop rate under the flood / before it: %.0f%% (target >= 95%%); load %.2f\n",
              before_hz > 0 ? 100 * flood_hz / before_hz : 0.0, load);
}

long RssKb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  }
  return -1;
}

void Rss(int domain) {
  Daemon daemon(domain, 30, BenchYaml());
  auto c = ConnectWarm(domain);
  long peak = 0, last = 0;
  for (int i = 0; i < 40; ++i) {
    std::this_thread::sleep_for(500ms);
    last = RssKb(daemon.pid());
    peak = std::max(peak, last);
    c->Query(kQuery);
  }
  std::printf("d. sherlockd RSS, built-in scene (640x480 RGB-D) asked for at 30 Hz, 20 s:\n");
  std::printf("  peak %.1f MB, last %.1f MB (target < 200 MB)\n", peak / 1024.0, last / 1024.0);
  PrintHealth(*c, "during d");
}

}  // namespace

int main(int argc, char** argv) {
  signal(SIGPIPE, SIG_IGN);
  std::set<std::string> parts(argv + 1, argv + argc);
  if (parts.empty()) parts = {"latency", "cli", "throughput", "rss"};
  const int domain = EnvInt("SHERLOCK_BENCH_DOMAIN", 211);
  setvbuf(stdout, nullptr, _IOLBF, 0);
  const char* yaml = std::getenv("SHERLOCK_BENCH_YAML");
  if (parts.count("latency")) {
    // The default config, then the same with every query planned (the plan cache off), or with
    // SHERLOCK_BENCH_YAML's keys when given.
    Latency(domain, "", "default config");
    Latency(domain, yaml != nullptr ? BenchYaml() : "queries: {plan_cache: 0}\n",
            yaml != nullptr ? yaml : "plan cache off");
  }
  if (parts.count("cli")) Cli(domain);
  if (parts.count("throughput")) {
    // The default config, then the same without yielding to a late loop (queries.
    // loop_calm_periods 0), or with SHERLOCK_BENCH_YAML's keys when given: the loop's rate under
    // the flood compared in one run.
    Throughput(domain, "", "default config (query workers yield to a late loop)");
    Throughput(domain, yaml != nullptr ? BenchYaml() : "queries: {loop_calm_periods: 0}\n",
               yaml != nullptr ? yaml : "query workers never yield (loop_calm_periods 0)");
  }
  if (parts.count("rss")) Rss(domain);
  return 0;
}
