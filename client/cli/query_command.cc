#include "client/cli/query_command.h"

#include <cstdio>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/base/status.h"

namespace sherlock::cli {
namespace {

constexpr int kDeadlineExceeded = static_cast<int>(StatusCode::kDeadlineExceeded);
constexpr int kUnavailable = static_cast<int>(StatusCode::kUnavailable);
// What was asked for is not there (no object #x, a facing out of view): nothing matched, exit 1
// as the README promises, not a refusal of the query (2).
constexpr int kNotFound = static_cast<int>(StatusCode::kNotFound);

std::string Fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

}  // namespace

std::string FormatTable(const client::QueryResult& r) {
  std::ostringstream os;
  os << std::left << std::setw(12) << "id" << std::setw(18) << "class" << std::setw(7) << "conf"
     << std::setw(26) << "position (world, m)"
     << "annotations\n";
  for (const auto& o : r.objects) {
    std::string pos = "-";
    if (o.pose_world) {
      pos = Fixed(o.pose_world->x, 2) + " " + Fixed(o.pose_world->y, 2) + " " +
            Fixed(o.pose_world->z, 2);
    }
    std::string annotations;
    for (const auto& a : o.annotations) {
      annotations += (annotations.empty() ? "" : ", ") + a.name + "=" + a.value;
    }
    for (const auto& a : o.inspected)
      annotations += (annotations.empty() ? "" : ", ") + a.name + "=" + a.value;
    os << std::setw(12) << ("#" + o.id) << std::setw(18) << o.class_name << std::setw(7)
       << Fixed(o.confidence, 2) << std::setw(26) << pos << annotations << "\n";
  }
  os << r.objects.size() << (r.objects.size() == 1 ? " object" : " objects");
  if (!r.status_message.empty()) os << ": " << r.status_message;
  os << "\n";
  if (r.stale) {
    os << "stale: the latest frame was analysed "
       << (r.frame_age_s < 0 ? "never" : Fixed(r.frame_age_s, 1) + " s ago")
       << " (source: " << r.source_state << ")\n";
  }
  return os.str();
}

std::string FormatJson(const client::QueryResult& r) {
  nlohmann::json j;
  j["query_id"] = r.query_id;
  j["status"] = {{"code", r.status_code}, {"message", r.status_message}};
  j["freshness"] = {
      {"stale", r.stale}, {"frame_age_s", r.frame_age_s}, {"source_state", r.source_state}};
  j["objects"] = nlohmann::json::array();
  for (const auto& o : r.objects) {
    nlohmann::json jo{{"id", o.id}, {"class", o.class_name}, {"confidence", o.confidence}};
    if (o.pose_world) {
      const auto& p = *o.pose_world;
      jo["pose_world"] = {p.x, p.y, p.z, p.qx, p.qy, p.qz, p.qw};
    }
    for (const auto& a : o.annotations) {
      jo["annotations"][a.name] = {{"value", a.value}, {"confidence", a.confidence}};
    }
    for (const auto& a : o.inspected) {
      jo["inspected"][a.name] = {{"value", a.value}, {"confidence", a.confidence}};
    }
    j["objects"].push_back(jo);
  }
  return j.dump(2) + "\n";
}

int RunQueryCommand(const QueryCommandOptions& options, std::ostream& out, std::ostream& err) {
  client::ClientOptions co;
  co.domain_id = options.domain;
  co.discovery_timeout = std::min(options.timeout, std::chrono::milliseconds(3000));
  auto c = client::Client::Connect(co);
  if (!c.ok()) {
    err << "sherlock query: " << c.error().message << "\n";
    return kExitUnreachable;
  }
  const client::QueryResult r = c.value()->Query(options.text, options.timeout);
  if (r.status_code == kDeadlineExceeded || r.status_code == kUnavailable) {
    err << "sherlock query: " << r.status_message << "\n";
    if (!options.json) return kExitUnreachable;
  }
  if (!r.ok() && !options.json) {
    err << "sherlock query: " << r.status_message << "\n";
    return r.status_code == kNotFound ? kExitNoMatch : kExitQueryError;
  }
  // Flushed now: on a pipe std::cout holds the answer until exit, behind DDS's shutdown.
  out << (options.json ? FormatJson(r) : FormatTable(r)) << std::flush;
  if (!r.ok()) {
    if (r.status_code == kDeadlineExceeded || r.status_code == kUnavailable) {
      return kExitUnreachable;
    }
    return r.status_code == kNotFound ? kExitNoMatch : kExitQueryError;
  }
  return r.objects.empty() ? kExitNoMatch : kExitAnswered;
}

int RunStatusCommand(std::optional<uint32_t> domain, bool json, std::ostream& out,
                     std::ostream& err) {
  client::ClientOptions co;
  co.domain_id = domain;
  auto c = client::Client::Connect(co);
  if (!c.ok()) {
    err << "sherlock status: " << c.error().message << "\n";
    return kExitUnreachable;
  }
  auto h = c.value()->ReadHealth();
  if (!h.ok()) {
    err << "sherlock status: " << h.error().message << "\n";
    return kExitUnreachable;
  }
  const client::Health& s = h.value();
  if (json) {
    nlohmann::json j{{"loop_rate_hz", s.loop_rate_hz},
                     {"target_rate_hz", s.target_rate_hz},
                     {"frames_skipped", s.frames_skipped},
                     {"queue_depth", s.queue_depth},
                     {"source_state", s.source_state},
                     {"latest_frame_age_s", s.latest_frame_age_s},
                     {"frames_incomplete", s.frames_incomplete},
                     {"disabled_annotators", s.disabled_annotators},
                     {"queries_yield_to_loop", s.queries_yield_to_loop},
                     {"loop_share_engagements", s.loop_share_engagements}};
    for (const auto& [name, ms] : s.annotator_median_ms) j["annotator_median_ms"][name] = ms;
    out << j.dump(2) << "\n";
    return kExitAnswered;
  }
  out << "loop: " << Fixed(s.loop_rate_hz, 1) << " Hz of " << Fixed(s.target_rate_hz, 1) << " Hz, "
      << s.frames_skipped << " periods skipped\n";
  if (s.queries_yield_to_loop) {
    out << "queries: yielding to the loop (a flood made it late; idle-priority workers only)\n";
  }
  if (s.loop_share_engagements > 0) {
    out << "queries yielded to the loop " << s.loop_share_engagements << " times since start-up\n";
  }
  if (s.frames_incomplete > 0 || !s.disabled_annotators.empty()) {
    out << "incomplete: " << s.frames_incomplete
        << " frames kept from the belief state (hypotheses cut short)";
    if (!s.disabled_annotators.empty()) out << "; disabled:";
    for (const auto& name : s.disabled_annotators) out << " " << name;
    out << "\n";
  }
  out << "source: " << s.source_state << ", latest frame " << Fixed(s.latest_frame_age_s, 2)
      << " s old\nqueries waiting: " << s.queue_depth << "\nannotators (median ms):\n";
  for (const auto& [name, ms] : s.annotator_median_ms) {
    out << "  " << std::left << std::setw(32) << name << Fixed(ms, 3) << "\n";
  }
  return kExitAnswered;
}

}  // namespace sherlock::cli
