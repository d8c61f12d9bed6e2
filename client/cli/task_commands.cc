#include "client/cli/task_commands.h"

#include <signal.h>

#include <atomic>
#include <iomanip>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "client/cli/query_command.h"
#include "engine/base/status.h"
#include "sherlock/client.h"

namespace sherlock::cli {
namespace {

std::string Fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

}  // namespace

int RunTrackCommand(const TrackCommandOptions& options, std::ostream& out, std::ostream& err) {
  // Blocked before DDS makes its threads, so that Ctrl-C reaches only the wait below.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  client::ClientOptions co;
  co.domain_id = options.domain;
  co.discovery_timeout = std::min(options.timeout, std::chrono::milliseconds(3000));
  auto c = client::Client::Connect(co);
  if (!c.ok()) {
    err << "sherlock " << options.verb << ": " << c.error().message << "\n";
    return kExitUnreachable;
  }
  std::mutex mu;
  std::atomic<int> updates{0};
  std::atomic<bool> ended{false};
  const std::string name = "sherlock " + options.verb;
  auto on_object = [&](const client::ObjectAnswer& o) {
    std::lock_guard lock(mu);
    if (options.count > 0 && updates >= options.count) return;
    if (options.json) {
      nlohmann::json j{{"id", o.id}, {"class", o.class_name}};
      if (o.pose_world) {
        const auto& p = *o.pose_world;
        j["pose_world"] = {p.x, p.y, p.z, p.qx, p.qy, p.qz, p.qw};
      }
      j["frame"] = o.Value("frame").value_or("");
      out << j.dump() << "\n";
    } else {
      out << "#" << o.id << "  " << o.class_name << "  frame " << o.Value("frame").value_or("-")
          << "  ";
      if (o.pose_world) {
        out << Fixed(o.pose_world->x, 3) << " " << Fixed(o.pose_world->y, 3) << " "
            << Fixed(o.pose_world->z, 3);
      }
      out << "\n";
    }
    out.flush();
    ++updates;
  };
  auto on_done = [&](const client::QueryResult&) { ended = true; };
  auto task = options.verb == "scan" ? c.value()->Scan(options.target, on_object, on_done)
                                     : c.value()->Track(options.target, on_object, on_done);
  const auto start = std::chrono::steady_clock::now();
  while (!ended) {
    if (options.count > 0 && updates >= options.count) break;
    if (options.duration_s > 0 && std::chrono::steady_clock::now() - start >=
                                      std::chrono::duration<double>(options.duration_s)) {
      break;
    }
    const timespec tick{0, 50'000'000};
    if (sigtimedwait(&stop_signals, nullptr, &tick) > 0) break;
  }
  const client::QueryResult r = task->Stop(options.timeout);
  err << name << ": " << r.status_message << "\n";
  if (r.status_code == static_cast<int>(StatusCode::kDeadlineExceeded) ||
      r.status_code == static_cast<int>(StatusCode::kUnavailable)) {
    return kExitUnreachable;
  }
  if (!r.ok()) return kExitQueryError;
  return updates > 0 ? kExitAnswered : kExitNoMatch;
}

}  // namespace sherlock::cli
