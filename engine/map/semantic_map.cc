#include "engine/map/semantic_map.h"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sherlock {
namespace {

Result<Eigen::Vector3d> ReadPoint(const YAML::Node& node, const std::string& where) {
  if (!node || !node.IsSequence() || node.size() != 3) {
    return InvalidArgument(where + ": expected a list of three numbers (metres)");
  }
  Eigen::Vector3d p;
  for (int i = 0; i < 3; ++i) {
    try {
      p[i] = node[i].as<double>();
    } catch (const YAML::Exception&) {
      return InvalidArgument(where + ": element " + std::to_string(i) + " is not a number");
    }
  }
  return p;
}

}  // namespace

const MapRegion* SemanticMap::Find(const std::string& name) const {
  for (const auto& r : regions) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

Result<SemanticMap> ParseSemanticMap(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    return InvalidArgument(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  SemanticMap map;
  if (!root.IsMap()) return InvalidArgument(source + ": expected a map with 'regions'");
  if (root["frame"]) map.frame = root["frame"].as<std::string>();
  const YAML::Node regions = root["regions"];
  if (!regions || !regions.IsSequence()) {
    return InvalidArgument(source + ": 'regions' must be a list");
  }
  for (size_t i = 0; i < regions.size(); ++i) {
    const YAML::Node r = regions[i];
    const std::string where = source + ": regions[" + std::to_string(i) + "]";
    if (!r.IsMap() || !r["name"]) return InvalidArgument(where + ": missing 'name'");
    MapRegion region;
    region.name = r["name"].as<std::string>();
    const std::string named = source + ": region '" + region.name + "'";
    if (!r["category"]) return InvalidArgument(named + ": missing 'category'");
    region.category = r["category"].as<std::string>();
    region.relation = r["relation"] ? r["relation"].as<std::string>() : "on";
    if (region.relation != "on" && region.relation != "in") {
      return InvalidArgument(named + ": 'relation' must be on or in, not '" + region.relation +
                             "'");
    }
    SHERLOCK_ASSIGN_OR_RETURN(region.min_W, ReadPoint(r["min"], named + ": 'min'"));
    SHERLOCK_ASSIGN_OR_RETURN(region.max_W, ReadPoint(r["max"], named + ": 'max'"));
    if ((region.max_W.array() < region.min_W.array()).any()) {
      return InvalidArgument(named + ": 'max' must not be below 'min' on any axis");
    }
    map.regions.push_back(std::move(region));
  }
  return map;
}

Result<SemanticMap> LoadSemanticMap(const std::string& path) {
  std::filesystem::path file(path);
  if (file.is_relative()) {
    const char* env = std::getenv("SHERLOCK_CONFIG_DIR");
    file = std::filesystem::path(env != nullptr ? env : SHERLOCK_ENGINE_CONFIG_DIR) / file;
  }
  std::ifstream in(file);
  if (!in) return NotFound("semantic map '" + file.string() + "' not found");
  std::stringstream text;
  text << in.rdbuf();
  return ParseSemanticMap(text.str(), file.string());
}

}  // namespace sherlock
