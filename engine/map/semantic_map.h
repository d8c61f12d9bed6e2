#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/base/result.h"

namespace sherlock {

/// One named region of a semantic map: an axis-aligned box in the world frame.
struct MapRegion {
  std::string name;      // e.g. "counter_top"
  std::string category;  // e.g. "CounterTop"
  std::string relation;  // "on" for surfaces, "in" for containers (drawers, fridges)
  Eigen::Vector3d min_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_W = Eigen::Vector3d::Zero();

  bool Contains(const Eigen::Vector3d& p_W, double margin_m = 0.0) const {
    return (p_W.array() >= min_W.array() - margin_m).all() &&
           (p_W.array() <= max_W.array() + margin_m).all();
  }
};

/// A semantic map as written in config/maps/*.yaml:
///
///   frame: map
///   regions:
///     - name: counter_top
///       category: CounterTop
///       relation: on            # optional: "on" (default) or "in"
///       min: [0.2, 1.0, 0.80]   # metres, world frame
///       max: [1.2, 2.5, 1.10]
struct SemanticMap {
  std::string frame = "map";
  std::vector<MapRegion> regions;

  const MapRegion* Find(const std::string& name) const;
};

/// Parses a semantic map; errors name `source`, the region and the key that is wrong.
Result<SemanticMap> ParseSemanticMap(const std::string& yaml_text, const std::string& source);
/// Reads a semantic map file. A relative path is taken under $SHERLOCK_CONFIG_DIR, else under
/// the source tree's config/ folder.
Result<SemanticMap> LoadSemanticMap(const std::string& path);

}  // namespace sherlock
