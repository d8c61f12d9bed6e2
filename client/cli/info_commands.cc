#include "client/cli/info_commands.h"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "client/cli/query_command.h"
#include "engine/base/status.h"
#include "sherlock/client.h"

namespace sherlock::cli {
namespace {

std::string Join(const std::vector<std::string>& v, const char* separator = ", ") {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : separator) + x;
  return s.empty() ? "-" : s;
}

std::string Output(const client::AnnotatorOutputInfo& o) {
  std::string s = o.type + (o.is_view ? " (view)" : "");
  if (!o.domain.empty()) s += " {" + Join(o.domain, ",") + "}";
  return s;
}

std::string Inputs(const client::AnnotatorInfo& a) {
  std::vector<std::string> inputs = a.input_views;
  inputs.insert(inputs.end(), a.input_annotations.begin(), a.input_annotations.end());
  return Join(inputs);
}

std::string Outputs(const client::AnnotatorInfo& a) {
  std::vector<std::string> outputs;
  for (const auto& o : a.outputs) outputs.push_back(Output(o));
  return Join(outputs, "; ");
}

// "hypothesis generator" -> "generator": the table's kind column stays narrow.
std::string ShortKind(const std::string& kind) {
  if (kind == "hypothesis generator") return "generator";
  if (kind == "hypothesis generator and annotator") return "both";
  return kind;
}

std::string Fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

nlohmann::json ToJson(const client::AnnotatorInfo& a) {
  nlohmann::json outputs = nlohmann::json::array();
  for (const auto& o : a.outputs) {
    outputs.push_back({{"type", o.type}, {"is_view", o.is_view}, {"domain", o.domain}});
  }
  nlohmann::json parameters = nlohmann::json::array();
  for (const auto& p : a.parameters) {
    parameters.push_back(
        {{"name", p.name}, {"type", p.type}, {"default", p.default_value}, {"doc", p.doc}});
  }
  return {{"name", a.name},
          {"doc", a.doc},
          {"kind", a.kind},
          {"continuous", a.continuous},
          {"per_hypothesis", a.per_hypothesis},
          {"input_views", a.input_views},
          {"input_annotations", a.input_annotations},
          {"outputs", outputs},
          {"capabilities", a.capabilities},
          {"parameters", parameters},
          {"cost_ms", a.cost_ms}};
}

std::unique_ptr<client::Client> ConnectOrSay(const InfoCommandOptions& options,
                                             const std::string& name, std::ostream& err) {
  client::ClientOptions co;
  co.domain_id = options.domain;
  co.discovery_timeout = std::min(options.timeout, std::chrono::milliseconds(3000));
  auto c = client::Client::Connect(co);
  if (!c.ok()) {
    err << name << ": " << c.error().message << "\n";
    return nullptr;
  }
  return std::move(c.value());
}

}  // namespace

std::string FormatAnnotatorTable(const client::AnnotatorCatalog& catalog) {
  std::ostringstream os;
  os << std::left << std::setw(24) << "annotator" << std::setw(11) << "kind" << std::setw(11)
     << "runs" << std::setw(9) << "cost ms" << std::setw(36) << "inputs"
     << "outputs\n";
  int continuous = 0;
  for (const auto& a : catalog.annotators) {
    continuous += a.continuous ? 1 : 0;
    os << std::setw(24) << a.name << std::setw(11) << ShortKind(a.kind) << std::setw(11)
       << (a.continuous ? "continuous" : "on demand") << std::setw(9) << Fixed(a.cost_ms, 1)
       << std::setw(36) << Inputs(a) << Outputs(a) << "\n";
  }
  os << catalog.annotators.size() << " annotators, " << continuous
     << " in the continuous pipeline '" << catalog.continuous_pipeline
     << "'; the planner adds the others when a query needs them\n";
  return os.str();
}

std::string FormatAnnotatorDetail(const client::AnnotatorInfo& a) {
  std::ostringstream os;
  os << a.name << " (" << a.kind << ", ~" << Fixed(a.cost_ms, 1) << " ms, "
     << (a.continuous ? "in the continuous pipeline" : "planned on demand") << ")\n";
  if (!a.doc.empty()) os << "  " << a.doc << "\n";
  os << "  inputs: " << Inputs(a) << "\n";
  for (const auto& o : a.outputs) os << "  output: " << Output(o) << "\n";
  os << "  capabilities: " << Join(a.capabilities) << "\n";
  os << "  per hypothesis: " << (a.per_hypothesis ? "yes" : "no (frame-level)") << "\n";
  for (const auto& p : a.parameters) {
    os << "  param " << p.name << ": " << p.type << " = " << p.default_value;
    if (!p.doc.empty()) os << "  (" << p.doc << ")";
    os << "\n";
  }
  return os.str();
}

std::string FormatAnnotatorsJson(const client::AnnotatorCatalog& catalog) {
  nlohmann::json j{{"continuous_pipeline", catalog.continuous_pipeline},
                   {"annotators", nlohmann::json::array()}};
  for (const auto& a : catalog.annotators) j["annotators"].push_back(ToJson(a));
  return j.dump(2);
}

int RunAnnotatorsCommand(const InfoCommandOptions& options, std::ostream& out, std::ostream& err) {
  const std::string name = "sherlock annotators";
  auto c = ConnectOrSay(options, name, err);
  if (c == nullptr) return kExitUnreachable;
  auto catalog = c->ReadAnnotators(options.timeout);
  if (!catalog.ok()) {
    err << name << ": " << catalog.error().message << "\n";
    return kExitUnreachable;
  }
  if (options.name.empty()) {
    out << (options.json ? FormatAnnotatorsJson(catalog.value()) + "\n"
                         : FormatAnnotatorTable(catalog.value()));
    return kExitAnswered;
  }
  for (const auto& a : catalog.value().annotators) {
    if (a.name != options.name) continue;
    out << (options.json ? ToJson(a).dump(2) + "\n" : FormatAnnotatorDetail(a));
    return kExitAnswered;
  }
  err << name << ": sherlockd has no annotator '" << options.name
      << "' (sherlock annotators lists them)\n";
  return kExitQueryError;
}

int RunSnapshotCommand(const InfoCommandOptions& options, std::ostream& out, std::ostream& err) {
  const std::string name = "sherlock snapshot";
  auto c = ConnectOrSay(options, name, err);
  if (c == nullptr) return kExitUnreachable;
  auto snapshot = c->TakeSnapshot(options.timeout);
  if (!snapshot.ok()) {
    err << name << ": " << snapshot.error().message << "\n";
    return snapshot.error().code == static_cast<int>(StatusCode::kFailedPrecondition)
               ? kExitNoMatch
               : kExitUnreachable;
  }
  const auto& s = snapshot.value();
  std::ofstream file(options.output, std::ios::binary | std::ios::trunc);
  if (!file) {
    err << name << ": cannot write '" << options.output << "'\n";
    return kExitQueryError;
  }
  file.write(reinterpret_cast<const char*>(s.png.data()),
             static_cast<std::streamsize>(s.png.size()));
  file.close();
  if (!file) {
    err << name << ": writing '" << options.output << "' failed\n";
    return kExitQueryError;
  }
  out << "wrote " << options.output << ": " << s.width << "x" << s.height << " PNG, "
      << s.png.size() << " bytes, " << s.hypotheses
      << (s.hypotheses == 1 ? " hypothesis" : " hypotheses") << " drawn\n";
  return kExitAnswered;
}

}  // namespace sherlock::cli
