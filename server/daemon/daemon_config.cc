#include "server/daemon/daemon_config.h"

#include <yaml-cpp/yaml.h>

#include <set>
#include <sstream>

#include "engine/base/text_file.h"

namespace sherlock {
namespace {

// Reads typed values from a YAML map, naming the file and key in every error.
class Reader {
 public:
  Reader(const YAML::Node& node, std::string source, std::string prefix)
      : node_(node), source_(std::move(source)), prefix_(std::move(prefix)) {}

  Status CheckKeys(const std::set<std::string>& known) const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.Scalar();
      if (known.count(key) == 0) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        return InvalidArgument(Where(kv.first) + ": unknown key '" + prefix_ + key +
                               "' (expected one of: " + list + ")");
      }
    }
    return Status::Ok();
  }

  template <typename T>
  Status Get(const std::string& key, T& out) const {
    const YAML::Node v = node_[key];
    if (!v) return Status::Ok();  // keep the default
    if (!v.IsScalar())
      return InvalidArgument(Where(v) + ": '" + prefix_ + key + "' must be a value");
    try {  // yaml-cpp reports conversions only by throwing
      out = v.as<T>();
    } catch (const YAML::Exception&) {
      return InvalidArgument(Where(v) + ": '" + prefix_ + key + "' must be " + TypeName<T>() +
                             ", got '" + v.Scalar() + "'");
    }
    return Status::Ok();
  }

  Status GetList(const std::string& key, std::vector<std::string>& out) const {
    const YAML::Node v = node_[key];
    if (!v) return Status::Ok();
    if (!v.IsSequence())
      return InvalidArgument(Where(v) + ": '" + prefix_ + key + "' must be a list");
    out.clear();
    for (const auto& item : v) {
      if (!item.IsScalar())
        return InvalidArgument(Where(item) + ": '" + prefix_ + key + "' items must be strings");
      out.push_back(item.Scalar());
    }
    return Status::Ok();
  }

  Result<Reader> Child(const std::string& key) const {
    const YAML::Node v = node_[key];
    if (v && !v.IsMap())
      return InvalidArgument(Where(v) + ": '" + prefix_ + key + "' must be a map");
    return Reader(v ? v : YAML::Node(YAML::NodeType::Map), source_, prefix_ + key + ".");
  }

  std::string Where(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    return m.line < 0 ? source_ : source_ + ":" + std::to_string(m.line + 1);
  }
  std::string Key(const std::string& k) const { return prefix_ + k; }

 private:
  template <typename T>
  static const char* TypeName() {
    if constexpr (std::is_same_v<T, int>) return "an integer";
    if constexpr (std::is_same_v<T, double>) return "a number";
    return "a string";
  }
  YAML::Node node_;
  std::string source_, prefix_;
};

Status Range(const std::string& source, const std::string& key, double v, double lo, double hi) {
  if (v >= lo && v <= hi) return Status::Ok();
  std::ostringstream os;
  os << source << ": '" << key << "' is " << v << "; it must be between " << lo << " and " << hi;
  return InvalidArgument(os.str());
}

}  // namespace

Result<DaemonConfig> ParseDaemonConfig(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {  // yaml-cpp reports syntax errors only by throwing
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return InvalidArgument(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);  // an empty file: every default
  if (!root.IsMap()) return InvalidArgument(source + ": the config must be a map of keys");
  DaemonConfig c;
  Reader top(root, source, "");
  SHERLOCK_RETURN_IF_ERROR(top.CheckKeys({"source", "pipeline", "rate_hz", "annotator_timeout_ms",
                                          "robot", "semantic_map", "knowledge_base",
                                          "persistence_dir", "queries", "dds", "belief"}));
  SHERLOCK_RETURN_IF_ERROR(top.Get("pipeline", c.pipeline));
  SHERLOCK_RETURN_IF_ERROR(top.Get("rate_hz", c.rate_hz));
  SHERLOCK_RETURN_IF_ERROR(top.Get("annotator_timeout_ms", c.annotator_timeout_ms));
  SHERLOCK_RETURN_IF_ERROR(top.Get("robot", c.robot));
  SHERLOCK_RETURN_IF_ERROR(top.Get("semantic_map", c.semantic_map));
  SHERLOCK_RETURN_IF_ERROR(top.GetList("knowledge_base", c.knowledge_base));
  SHERLOCK_RETURN_IF_ERROR(top.Get("persistence_dir", c.persistence_dir));
  SHERLOCK_RETURN_IF_ERROR(Range(source, "rate_hz", c.rate_hz, 0.1, 30.0));
  SHERLOCK_RETURN_IF_ERROR(Range(source, "annotator_timeout_ms", c.annotator_timeout_ms, 1, 60000));

  SHERLOCK_ASSIGN_OR_RETURN(Reader src, top.Child("source"));
  SHERLOCK_RETURN_IF_ERROR(
      src.CheckKeys({"type", "scene", "path", "seed", "cached_frames", "sensor_id"}));
  SHERLOCK_RETURN_IF_ERROR(src.Get("sensor_id", c.source.sensor_id));
  SHERLOCK_RETURN_IF_ERROR(src.Get("type", c.source.type));
  SHERLOCK_RETURN_IF_ERROR(src.Get("scene", c.source.scene));
  SHERLOCK_RETURN_IF_ERROR(src.Get("path", c.source.path));
  SHERLOCK_RETURN_IF_ERROR(src.Get("seed", c.source.seed));
  SHERLOCK_RETURN_IF_ERROR(src.Get("cached_frames", c.source.cached_frames));
  const std::set<std::string> types{"scene", "pcd", "robosherlock", "tum", "dds"};
  if (types.count(c.source.type) == 0) {
    return InvalidArgument(source + ": 'source.type' is '" + c.source.type +
                           "'; expected one of: dds, pcd, robosherlock, scene, tum");
  }
  if (c.source.type != "scene" && c.source.type != "dds" && c.source.path.empty()) {
    return InvalidArgument(source + ": 'source.path' is needed for source type '" + c.source.type +
                           "'");
  }
  SHERLOCK_RETURN_IF_ERROR(Range(source, "source.cached_frames", c.source.cached_frames, 1, 1000));

  SHERLOCK_ASSIGN_OR_RETURN(Reader q, top.Child("queries"));
  SHERLOCK_RETURN_IF_ERROR(q.CheckKeys(
      {"workers", "nice", "max_queued", "default_deadline_ms", "plan_cache", "loop_calm_periods"}));
  SHERLOCK_RETURN_IF_ERROR(q.Get("workers", c.queries.workers));
  SHERLOCK_RETURN_IF_ERROR(q.Get("nice", c.queries.nice));
  SHERLOCK_RETURN_IF_ERROR(q.Get("max_queued", c.queries.max_queued));
  SHERLOCK_RETURN_IF_ERROR(q.Get("default_deadline_ms", c.queries.default_deadline_ms));
  SHERLOCK_RETURN_IF_ERROR(q.Get("plan_cache", c.queries.plan_cache));
  SHERLOCK_RETURN_IF_ERROR(q.Get("loop_calm_periods", c.queries.loop_calm_periods));
  SHERLOCK_RETURN_IF_ERROR(Range(source, "queries.workers", c.queries.workers, 1, 64));
  SHERLOCK_RETURN_IF_ERROR(Range(source, "queries.nice", c.queries.nice, 0, 19));
  SHERLOCK_RETURN_IF_ERROR(Range(source, "queries.plan_cache", c.queries.plan_cache, 0, 100000));
  SHERLOCK_RETURN_IF_ERROR(Range(source, "queries.max_queued", c.queries.max_queued, 1, 100000));
  SHERLOCK_RETURN_IF_ERROR(
      Range(source, "queries.loop_calm_periods", c.queries.loop_calm_periods, 0, 100000));
  SHERLOCK_RETURN_IF_ERROR(
      Range(source, "queries.default_deadline_ms", c.queries.default_deadline_ms, 1, 600000));

  if (root["belief"]) {
    if (!root["belief"].IsMap()) return InvalidArgument(source + ": 'belief' must be a map");
    c.belief_yaml = YAML::Dump(root["belief"]);
  }

  SHERLOCK_ASSIGN_OR_RETURN(Reader d, top.Child("dds"));
  SHERLOCK_RETURN_IF_ERROR(d.CheckKeys({"domain", "config_file"}));
  SHERLOCK_RETURN_IF_ERROR(d.Get("domain", c.dds.domain));
  SHERLOCK_RETURN_IF_ERROR(d.Get("config_file", c.dds.config_file));
  SHERLOCK_RETURN_IF_ERROR(Range(source, "dds.domain", c.dds.domain, 0, 229));
  return c;
}

Result<DaemonConfig> LoadDaemonConfig(const std::string& path) {
  SHERLOCK_ASSIGN_OR_RETURN(std::string text, ReadTextFile(path, "config file"));
  return ParseDaemonConfig(text, path);
}

}  // namespace sherlock
