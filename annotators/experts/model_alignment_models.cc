#include "annotators/experts/model_alignment_models.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <sstream>

#include "engine/scene/builtin_scenes.h"
#include "engine/scene/scene.h"

namespace sherlock::experts {
namespace {

// Objects of one class may differ in size (two lab bottles, the breakfast and the shelf cereal
// box): each size is a model of its own.
std::string ShapeKey(const std::string& class_name, const Eigen::Vector3d& extent_m) {
  char key[96];
  std::snprintf(key, sizeof key, "%s %.3f %.3f %.3f", class_name.c_str(), extent_m.x(),
                extent_m.y(), extent_m.z());
  return key;
}

void Add(PointModel& model, const Eigen::Isometry3f& X_OP, const Eigen::Vector3f& p_P,
         const Eigen::Vector3f& n_P) {
  model.points_O.push_back(X_OP * p_P);
  model.normals_O.push_back(X_OP.linear() * n_P);
}

// The six faces of a box of half sizes h, on a grid of about `spacing` metres.
void SampleBox(PointModel& model, const Eigen::Isometry3f& X_OP, const Eigen::Vector3f& h,
               float spacing) {
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const int nu = std::max(1, static_cast<int>(std::ceil(2 * h[u] / spacing)));
    const int nv = std::max(1, static_cast<int>(std::ceil(2 * h[v] / spacing)));
    for (float sign : {-1.f, 1.f}) {
      for (int i = 0; i <= nu; ++i) {
        for (int j = 0; j <= nv; ++j) {
          Eigen::Vector3f p, n = Eigen::Vector3f::Zero();
          p[axis] = sign * h[axis];
          p[u] = -h[u] + 2 * h[u] * static_cast<float>(i) / static_cast<float>(nu);
          p[v] = -h[v] + 2 * h[v] * static_cast<float>(j) / static_cast<float>(nv);
          n[axis] = sign;
          Add(model, X_OP, p, n);
        }
      }
    }
  }
}

// A cylinder about z of radius h.x and half height h.z: its side, its bottom and (closed) top.
void SampleCylinder(PointModel& model, const Eigen::Isometry3f& X_OP, const Eigen::Vector3f& h,
                    bool closed, float spacing) {
  const float r = h.x(), hz = h.z();
  const int around =
      std::max(8, static_cast<int>(std::ceil(2 * std::numbers::pi_v<float> * r / spacing)));
  const int up = std::max(1, static_cast<int>(std::ceil(2 * hz / spacing)));
  for (int a = 0; a < around; ++a) {
    const float t = 2 * std::numbers::pi_v<float> * static_cast<float>(a) / around;
    const Eigen::Vector3f radial(std::cos(t), std::sin(t), 0.f);
    for (int k = 0; k <= up; ++k) {
      const float z = -hz + 2 * hz * static_cast<float>(k) / static_cast<float>(up);
      Add(model, X_OP, r * radial + Eigen::Vector3f(0, 0, z), radial);
    }
  }
  const int rings = std::max(1, static_cast<int>(std::ceil(r / spacing)));
  for (float sign : closed ? std::vector<float>{-1.f, 1.f} : std::vector<float>{-1.f}) {
    for (int ring = 0; ring < rings; ++ring) {
      const float rr = r * static_cast<float>(ring) / static_cast<float>(rings);
      const int n = std::max(1, static_cast<int>(2 * std::numbers::pi_v<float> * rr / spacing));
      for (int a = 0; a < n; ++a) {
        const float t = 2 * std::numbers::pi_v<float> * static_cast<float>(a) / n;
        Add(model, X_OP, Eigen::Vector3f(rr * std::cos(t), rr * std::sin(t), sign * hz),
            Eigen::Vector3f(0, 0, closed ? sign : 1.f));  // an open one's floor faces up
      }
    }
  }
}

}  // namespace

std::vector<PointModel> PointModelsOf(const Scene& scene, double spacing_m) {
  const float spacing = static_cast<float>(spacing_m);
  const std::vector<Primitive> primitives = scene.Primitives();
  std::vector<PointModel> models;
  std::set<std::string> seen;
  for (const SceneObject& object : scene.objects) {
    if (!seen.insert(ShapeKey(object.class_name, object.extent_m)).second) continue;
    PointModel model;
    model.class_name = object.class_name;
    model.extent_m = object.extent_m;
    const Eigen::Isometry3f X_OW = object.X_WO.inverse().cast<float>();
    for (const Primitive& p : primitives) {
      if (p.label != object.label || object.label == 0) continue;
      const Eigen::Isometry3f X_OP = X_OW * p.X_WP;
      switch (p.kind) {
        case PrimitiveKind::kBox:
          SampleBox(model, X_OP, p.half_extent_m, spacing);
          break;
        case PrimitiveKind::kCylinder:
          SampleCylinder(model, X_OP, p.half_extent_m, true, spacing);
          break;
        case PrimitiveKind::kOpenCylinder:
          SampleCylinder(model, X_OP, p.half_extent_m, false, spacing);
          break;
      }
    }
    if (!model.points_O.empty()) models.push_back(std::move(model));
  }
  return models;
}

Result<std::vector<PointModel>> BuiltinPointModels(const std::string& scenes, double spacing_m) {
  std::vector<PointModel> out;
  std::set<std::string> shapes;
  std::stringstream list(scenes);
  for (std::string name; std::getline(list, name, ',');) {
    if (name.empty()) continue;
    SHERLOCK_ASSIGN_OR_RETURN(Scene scene, LoadBuiltinScene(name));
    for (PointModel& model : PointModelsOf(scene, spacing_m)) {
      if (shapes.insert(ShapeKey(model.class_name, model.extent_m)).second) {
        out.push_back(std::move(model));
      }
    }
  }
  return out;
}

}  // namespace sherlock::experts
