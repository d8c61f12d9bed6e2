#include "engine/belief/belief_options.h"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>

namespace sherlock {
namespace {

// A key of a section and how to read it into the options.
using Reader = std::function<Status(const YAML::Node&, const std::string& key)>;

template <typename T>
Reader Scalar(T* out) {
  return [out](const YAML::Node& node, const std::string& key) -> Status {
    if (!node.IsScalar()) return InvalidArgument(key + ": expected a scalar");
    try {
      *out = node.as<T>();
    } catch (const YAML::Exception&) {
      return InvalidArgument(key + ": cannot read '" + node.Scalar() + "' as a " +
                             (std::is_same_v<T, bool>          ? "boolean"
                              : std::is_same_v<T, std::string> ? "string"
                              : std::is_integral_v<T>          ? "integer"
                                                               : "number"));
    }
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      if (*out < 0) return InvalidArgument(key + ": must not be negative");
    }
    return Status::Ok();
  };
}

Status ReadSection(const YAML::Node& node, const std::string& where,
                   const std::map<std::string, Reader>& readers) {
  if (!node) return Status::Ok();
  if (!node.IsMap()) return InvalidArgument(where + ": expected a map");
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    auto it = readers.find(key);
    if (it == readers.end()) {
      std::string known;
      for (const auto& [name, reader] : readers) known += (known.empty() ? "" : ", ") + name;
      return InvalidArgument(where + "." + key + ": unknown key (known: " + known + ")");
    }
    SHERLOCK_RETURN_IF_ERROR(it->second(entry.second, where + "." + key));
  }
  return Status::Ok();
}

Result<Eigen::Vector3d> ReadVector3(const YAML::Node& node, const std::string& key) {
  if (!node || !node.IsSequence() || node.size() != 3) {
    return InvalidArgument(key + ": expected [x, y, z] in metres");
  }
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    try {
      v[i] = node[i].as<double>();
    } catch (const YAML::Exception&) {
      return InvalidArgument(key + ": element " + std::to_string(i) + " is not a number");
    }
  }
  return v;
}

Status ReadRegions(const YAML::Node& node, const std::string& where,
                   std::vector<MapRegion>* regions) {
  if (!node.IsSequence()) return InvalidArgument(where + ": expected a list of regions");
  for (size_t i = 0; i < node.size(); ++i) {
    const std::string at = where + "[" + std::to_string(i) + "]";
    const YAML::Node& r = node[i];
    if (!r.IsMap() || !r["name"]) return InvalidArgument(at + ": expected {name, min, max}");
    MapRegion region;
    region.name = r["name"].as<std::string>();
    auto min_W = ReadVector3(r["min"], at + ".min");
    if (!min_W.ok()) return min_W.status();
    auto max_W = ReadVector3(r["max"], at + ".max");
    if (!max_W.ok()) return max_W.status();
    region.min_W = *min_W;
    region.max_W = *max_W;
    if ((region.min_W.array() > region.max_W.array()).any()) {
      return InvalidArgument(at + ": min must not exceed max");
    }
    regions->push_back(std::move(region));
  }
  return Status::Ok();
}

}  // namespace

Result<BeliefStateOptions> ParseBeliefStateOptions(const YAML::Node& node,
                                                   const std::string& where) {
  BeliefStateOptions options;
  if (!node || node.IsNull()) return options;
  if (!node.IsMap()) return InvalidArgument(where + ": expected a map");
  IdentityOptions& id = options.identity;
  FilterOptions& f = options.filters;
  const std::map<std::string, Reader> identity_keys = {
      {"gate_radius_m", Scalar(&id.gate_radius_m)},
      {"gate_growth_per_s", Scalar(&id.gate_growth_per_s)},
      {"max_cost", Scalar(&id.max_cost)},
      {"position_weight", Scalar(&id.position_weight)},
      {"histogram_weight", Scalar(&id.histogram_weight)},
      {"size_weight", Scalar(&id.size_weight)},
      {"attribute_weight", Scalar(&id.attribute_weight)},
      {"reappear_max_cost", Scalar(&id.reappear_max_cost)},
      {"reappear_window_s", Scalar(&id.reappear_window_s)},
      {"confirm_after", Scalar(&id.confirm_after)},
      {"forget_tentative_after", Scalar(&id.forget_tentative_after)},
      {"disappear_after", Scalar(&id.disappear_after)},
      {"max_view_distance_m", Scalar(&id.max_view_distance_m)},
      {"border_px", Scalar(&id.border_px)},
      {"occlusion_margin_m", Scalar(&id.occlusion_margin_m)},
      {"min_visible_share", Scalar(&id.min_visible_share)},
      {"grid_cell_m", Scalar(&id.grid_cell_m)},
  };
  const std::map<std::string, Reader> filter_keys = {
      {"blur", Scalar(&f.blur)},
      {"min_blur_score", Scalar(&f.min_blur_score)},
      {"camera_motion", Scalar(&f.camera_motion)},
      {"max_rotation_rad_per_s", Scalar(&f.max_rotation_rad_per_s)},
      {"max_translation_m_per_s", Scalar(&f.max_translation_m_per_s)},
      {"static_scene", Scalar(&f.static_scene)},
      {"static_depth_change_m", Scalar(&f.static_depth_change_m)},
      {"static_changed_share", Scalar(&f.static_changed_share)},
      {"region_of_interest", Scalar(&f.region_of_interest)},
  };
  const std::map<std::string, Reader> top_keys = {
      {"identity", [&](const YAML::Node& n,
                       const std::string& key) { return ReadSection(n, key, identity_keys); }},
      {"filters", [&](const YAML::Node& n,
                      const std::string& key) { return ReadSection(n, key, filter_keys); }},
      {"regions", [&](const YAML::Node& n,
                      const std::string& key) { return ReadRegions(n, key, &options.regions); }},
      {"persist_dir", Scalar(&options.persist_dir)},
      {"compact_after_records", Scalar(&options.compact_after_records)},
      {"reliabilities_file", Scalar(&options.reliabilities_file)},
  };
  SHERLOCK_RETURN_IF_ERROR(ReadSection(node, where, top_keys));
  if (id.gate_radius_m <= 0) return InvalidArgument(where + ".identity.gate_radius_m: must be > 0");
  if (id.grid_cell_m <= 0) return InvalidArgument(where + ".identity.grid_cell_m: must be > 0");
  if (!(id.min_visible_share >= 0 && id.min_visible_share <= 1)) {
    return InvalidArgument(where + ".identity.min_visible_share: must be in [0, 1]");
  }
  if (id.confirm_after < 1) return InvalidArgument(where + ".identity.confirm_after: must be >= 1");
  return options;
}

Result<BeliefStateOptions> LoadBeliefStateOptions(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return NotFound(path + ": cannot read the file");
  } catch (const YAML::Exception& e) {
    return InvalidArgument(path + ": " + e.what());
  }
  if (root.IsMap() && root["belief"])
    return ParseBeliefStateOptions(root["belief"], path + ": belief");
  return ParseBeliefStateOptions(root, path);
}

}  // namespace sherlock
