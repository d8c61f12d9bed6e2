#include "engine/scene/scene.h"

#include <algorithm>
#include <cmath>

namespace sherlock {
namespace {

Primitive MakePrimitive(PrimitiveKind kind, const Eigen::Isometry3d& X_WP,
                        const Eigen::Vector3d& half_extent_m, Rgb8 albedo, uint16_t label) {
  Primitive p;
  p.kind = kind;
  p.X_WP = X_WP.cast<float>();
  p.half_extent_m = half_extent_m.cast<float>();
  p.albedo = albedo;
  p.label = label;
  return p;
}

// The pose of a part whose centre sits at `offset_O` in the object frame.
Eigen::Isometry3d Offset(const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& offset_O) {
  Eigen::Isometry3d X_WP = X_WO;
  X_WP.translation() = X_WO * offset_O;
  return X_WP;
}

void AddObjectPrimitives(const SceneObject& o, std::vector<Primitive>* out) {
  const Eigen::Vector3d half = o.extent_m / 2;
  const double r = half.x(), hz = half.z();
  const Eigen::Vector3d round(r, r, hz);
  switch (o.kind) {
    case ObjectKind::kBox:
    case ObjectKind::kFlat:
      out->push_back(MakePrimitive(PrimitiveKind::kBox, o.X_WO, half, o.albedo, o.label));
      break;
    case ObjectKind::kCylinder:
    case ObjectKind::kPlate:
      out->push_back(MakePrimitive(PrimitiveKind::kCylinder, o.X_WO, round, o.albedo, o.label));
      break;
    case ObjectKind::kBowl:
    case ObjectKind::kGlass:
      out->push_back(MakePrimitive(PrimitiveKind::kOpenCylinder, o.X_WO, round, o.albedo, o.label));
      if (o.kind == ObjectKind::kGlass) out->back().surface = Surface::kTransparent;
      break;
    case ObjectKind::kCup: {
      out->push_back(MakePrimitive(PrimitiveKind::kOpenCylinder, o.X_WO, round, o.albedo, o.label));
      // The handle: a block on the +x side, half the cup's height, 2 cm out from the wall.
      out->push_back(MakePrimitive(PrimitiveKind::kBox, Offset(o.X_WO, {r + 0.01, 0, 0.05 * hz}),
                                   {0.012, 0.007, 0.45 * hz}, o.albedo, o.label));
      break;
    }
    case ObjectKind::kBottle: {
      // Body 65% of the height, neck 23%, cap 12%.
      const double h = o.extent_m.z();
      out->push_back(MakePrimitive(PrimitiveKind::kCylinder,
                                   Offset(o.X_WO, {0, 0, -hz + 0.325 * h}), {r, r, 0.325 * h},
                                   o.albedo, o.label));
      out->push_back(MakePrimitive(PrimitiveKind::kCylinder,
                                   Offset(o.X_WO, {0, 0, -hz + 0.765 * h}),
                                   {0.4 * r, 0.4 * r, 0.115 * h}, o.albedo, o.label));
      out->push_back(MakePrimitive(PrimitiveKind::kCylinder, Offset(o.X_WO, {0, 0, -hz + 0.94 * h}),
                                   {0.5 * r, 0.5 * r, 0.06 * h}, o.cap_albedo, o.label));
      break;
    }
  }
  if (o.shiny) {
    for (auto& p : *out) {
      if (p.label == o.label && p.surface == Surface::kMatte) p.surface = Surface::kShiny;
    }
  }
}

}  // namespace

Eigen::Isometry3d Scene::DefaultCameraPose() const {
  return LookAt(camera_position_W, camera_look_at_W);
}

std::vector<Primitive> Scene::Primitives() const {
  std::vector<Primitive> out;
  out.reserve(furniture.size() + 3 * objects.size());
  for (const SceneFurniture& f : furniture) {
    out.push_back(MakePrimitive(PrimitiveKind::kBox, f.X_WF, f.extent_m / 2, f.albedo, f.label));
    out.back().texture = f.texture;
  }
  for (const SceneObject& o : objects) {
    if (o.present) AddObjectPrimitives(o, &out);
  }
  return out;
}

std::vector<GroundTruthObject> Scene::GroundTruthObjects() const {
  std::vector<GroundTruthObject> out;
  for (const SceneObject& o : objects) {
    if (!o.present) continue;
    out.push_back({o.label, o.class_name, o.color_word, o.shape, o.size_class, o.X_WO, o.extent_m});
  }
  for (const SceneFurniture& f : furniture) {
    if (f.label == 0) continue;
    out.push_back({f.label, f.class_name, f.color_word, "", "", f.X_WF, f.extent_m});
  }
  return out;
}

SceneObject* Scene::FindObject(const std::string& id) {
  for (SceneObject& o : objects) {
    if (o.id == id) return &o;
  }
  return nullptr;
}

Status Scene::Apply(const SceneEvent& event) {
  SceneObject* o = FindObject(event.object_id);
  if (o == nullptr) {
    return NotFound("scene '" + name + "': event at t=" + std::to_string(event.t_s) +
                    " names no object '" + event.object_id + "'");
  }
  if (event.has_position) {
    o->X_WO.translation().x() = event.position_W.x();
    o->X_WO.translation().y() = event.position_W.y();
  }
  if (event.has_yaw) {
    o->X_WO.linear() = Eigen::AngleAxisd(event.yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ())
                           .toRotationMatrix();
  }
  switch (event.action) {
    case SceneEventAction::kPlace:
      o->present = true;
      break;
    case SceneEventAction::kRemove:
      o->present = false;
      break;
    case SceneEventAction::kMove:
      break;
    case SceneEventAction::kPick:
      o->X_WO.translation().z() += event.lift_m;
      break;
  }
  return Status::Ok();
}

std::string SizeClassOf(double largest_extent_m) {
  if (largest_extent_m < 0.12) return "small";
  if (largest_extent_m < 0.26) return "medium";
  return "big";
}

std::string ShapeOf(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kBox:
      return "box";
    case ObjectKind::kFlat:
      return "flat";
    default:
      return "round";
  }
}

}  // namespace sherlock
