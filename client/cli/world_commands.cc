#include "client/cli/world_commands.h"

#include <signal.h>

#include <atomic>
#include <iomanip>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "client/cli/query_command.h"

namespace sherlock::cli {
namespace {

std::string Fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

std::string Position(const client::WorldObject& o) {
  if (!o.pose_world) return "-";
  return Fixed(o.pose_world->x, 2) + " " + Fixed(o.pose_world->y, 2) + " " +
         Fixed(o.pose_world->z, 2);
}

std::string Words(const client::WorldObject& o) {
  std::string s;
  for (const auto& a : o.annotations) s += (s.empty() ? "" : ", ") + a.name + "=" + a.value;
  return s;
}

nlohmann::json ToJson(const client::WorldObject& o) {
  nlohmann::json j{{"id", o.id},
                   {"slot", o.slot},
                   {"present", o.present},
                   {"class", o.class_name},
                   {"confidence", o.confidence},
                   {"last_seen_ns", o.last_seen_ns}};
  if (o.pose_world) {
    const auto& p = *o.pose_world;
    j["pose_world"] = {p.x, p.y, p.z, p.qx, p.qy, p.qz, p.qw};
  }
  j["annotations"] = nlohmann::json::object();
  for (const auto& a : o.annotations) {
    j["annotations"][a.name] = {{"value", a.value}, {"confidence", a.confidence}};
  }
  return j;
}

// Blocks SIGINT and SIGTERM in this thread and every thread made after (DDS's too), so that the
// command can wait for them and exit cleanly, deleting its participant.
sigset_t BlockStopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  return set;
}

}  // namespace

std::string FormatWorldTable(const std::vector<client::WorldObject>& objects) {
  std::ostringstream os;
  os << std::left << std::setw(12) << "id" << std::setw(18) << "class" << std::setw(7) << "conf"
     << std::setw(9) << "present" << std::setw(22) << "position (world, m)"
     << "annotations\n";
  for (const auto& o : objects) {
    os << std::setw(12) << ("#" + o.id) << std::setw(18) << o.class_name << std::setw(7)
       << Fixed(o.confidence, 2) << std::setw(9) << (o.present ? "yes" : "no") << std::setw(22)
       << Position(o) << Words(o) << "\n";
  }
  os << objects.size() << (objects.size() == 1 ? " object" : " objects") << " believed\n";
  return os.str();
}

std::string FormatWorldObjectJson(const client::WorldObject& o) { return ToJson(o).dump(); }

int RunObjectsCommand(const WorldCommandOptions& options, std::ostream& out, std::ostream& err) {
  client::ClientOptions co;
  co.domain_id = options.domain;
  co.discovery_timeout = std::min(options.timeout, std::chrono::milliseconds(3000));
  auto c = client::Client::Connect(co);
  if (!c.ok()) {
    err << "sherlock objects: " << c.error().message << "\n";
    return kExitUnreachable;
  }
  auto world = c.value()->ReadWorld(options.timeout);
  if (!world.ok()) {
    err << "sherlock objects: " << world.error().message << "\n";
    return kExitUnreachable;
  }
  if (options.json) {
    nlohmann::json j{{"objects", nlohmann::json::array()}};
    for (const auto& o : world.value()) j["objects"].push_back(ToJson(o));
    out << j.dump(2) << "\n";
  } else {
    out << FormatWorldTable(world.value());
  }
  return kExitAnswered;
}

int RunWatchCommand(const WorldCommandOptions& options, std::ostream& out, std::ostream& err) {
  const sigset_t stop_signals = BlockStopSignals();
  client::ClientOptions co;
  co.domain_id = options.domain;
  co.discovery_timeout = std::min(options.timeout, std::chrono::milliseconds(3000));
  auto c = client::Client::Connect(co);
  if (!c.ok()) {
    err << "sherlock watch: " << c.error().message << "\n";
    return kExitUnreachable;
  }
  std::mutex mu;
  std::atomic<int> seen{0};
  auto watch = c.value()->WatchWorld([&](const client::WorldChange& change) {
    std::lock_guard lock(mu);
    if (options.count > 0 && seen >= options.count) return;
    const client::WorldObject& o = change.object;
    if (options.json) {
      nlohmann::json j = ToJson(o);
      j["change"] = client::KindName(change.kind);
      out << j.dump() << "\n";
    } else {
      out << std::left << std::setw(8) << client::KindName(change.kind) << std::setw(12)
          << ("#" + o.id) << std::setw(18) << o.class_name << std::setw(22) << Position(o)
          << (o.present ? "" : "(not seen) ") << Words(o) << "\n";
    }
    out.flush();
    ++seen;
  });
  if (!watch.ok()) {
    err << "sherlock watch: " << watch.error().message << "\n";
    return kExitUnreachable;
  }
  const auto start = std::chrono::steady_clock::now();
  while (true) {
    if (options.count > 0 && seen >= options.count) break;
    if (options.duration_s > 0 && std::chrono::steady_clock::now() - start >=
                                      std::chrono::duration<double>(options.duration_s)) {
      break;
    }
    const timespec tick{0, 50'000'000};
    if (sigtimedwait(&stop_signals, nullptr, &tick) > 0) break;  // Ctrl-C or SIGTERM
  }
  watch.value().reset();
  return kExitAnswered;
}

}  // namespace sherlock::cli
