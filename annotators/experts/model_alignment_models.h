#pragma once

// Point models for ModelAlignment: the surfaces of the built-in scenes' object shapes, sampled
// in each object's own frame (origin at the centre of its bounding box, z up).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/base/result.h"

namespace sherlock {
struct Scene;
}

namespace sherlock::experts {

/// A rigid object's surface as points in its own frame O.
struct PointModel {
  std::string class_name;
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();  // full bounding-box size along O's axes
  std::vector<Eigen::Vector3f> points_O;
  std::vector<Eigen::Vector3f> normals_O;  // unit, outward, one per point
};

/// One model per object class and size of `scene`, its primitives' surfaces sampled about every
/// `spacing_m`. Open cylinders (cups, bowls) have no top.
std::vector<PointModel> PointModelsOf(const Scene& scene, double spacing_m);

/// PointModelsOf every built-in scene named in `scenes` (comma-separated), each class and size
/// once. Errors name an unknown scene.
Result<std::vector<PointModel>> BuiltinPointModels(const std::string& scenes, double spacing_m);

}  // namespace sherlock::experts
