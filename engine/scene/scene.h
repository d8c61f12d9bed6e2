#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/base/result.h"
#include "engine/frame/frame.h"
#include "engine/scene/episode.h"
#include "engine/scene/primitive.h"

namespace sherlock {

/// Labels of the ground-truth label image: movable objects are numbered from 1 in the order of the
/// scene description; furniture (table tops, drawer fronts, handles, shelf floors, price tags)
/// from kFurnitureLabelBase, so that an evaluation of object segmentation can leave it out.
inline constexpr uint16_t kFurnitureLabelBase = 1000;

/// The kinds of movable object the renderer knows, after the paper's scenes.
enum class ObjectKind {
  kBox,       // cereal box, juice carton, tip box, tube rack: extent = x, y, z sizes
  kCylinder,  // a closed cylinder (can, tube): extent = diameter, diameter, height
  kBottle,    // body, neck and a cap of `cap_albedo`
  kCup,       // an open cylinder with a handle on its +x side
  kBowl,      // an open cylinder
  kPlate,     // a flat closed cylinder
  kFlat,      // a thin box lying on its support (knife, spoon: 1-2 cm high)
  kGlass,     // a transparent open cylinder: no depth inside its outline
};

/// A movable object. Its pose X_WO is the centre of its bounding box, z up; `extent_m` is its full
/// size along its own axes (metres).
struct SceneObject {
  std::string id;          // unique in the scene; events and `on:` refer to it
  std::string class_name;  // e.g. "CerealBox"
  std::string color_word;  // one of ColorWords()
  Rgb8 albedo;
  ObjectKind kind = ObjectKind::kBox;
  std::string shape;       // box, round or flat (from the kind unless the description says)
  std::string size_class;  // small, medium or big (from the largest extent unless given)
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  Rgb8 cap_albedo;      // bottles only
  bool shiny = false;   // metal: little depth, none where it faces the camera
  bool present = true;  // false until a place event when the description says so
  uint16_t label = 0;
};

/// A fixed part of the scene, always a box: a table top, a drawer front, a handle, a shelf floor.
struct SceneFurniture {
  std::string class_name;
  std::string color_word;
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();  // centre of the box
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();
  Rgb8 albedo;
  Texture texture = Texture::kSolid;
  uint16_t label = 0;
};

/// A synthetic scene: furniture, objects, a default camera and an episode. A value type; an
/// EpisodeSource keeps its own copy and applies the events to it.
struct Scene {
  std::string name;
  std::vector<SceneFurniture> furniture;
  std::vector<SceneObject> objects;
  Eigen::Vector3d camera_position_W = Eigen::Vector3d(0, -1.0, 1.45);
  Eigen::Vector3d camera_look_at_W = Eigen::Vector3d(0, 0.1, 0.75);
  Intrinsics intrinsics;  // 640x480, fx = fy = 525 unless the description says
  uint64_t seed = 1;
  Episode episode;

  /// The default camera pose (from camera_position_W and camera_look_at_W).
  Eigen::Isometry3d DefaultCameraPose() const;
  /// The solids of the present objects and the furniture, in the world frame.
  std::vector<Primitive> Primitives() const;
  /// Every present object (and the furniture) as ground truth, without the label image.
  std::vector<GroundTruthObject> GroundTruthObjects() const;
  /// The object with `id`, or null.
  SceneObject* FindObject(const std::string& id);
  /// Applies `event`; NotFound naming the object when there is none with its id.
  Status Apply(const SceneEvent& event);
};

/// "small", "medium" or "big" for an object whose largest extent is `largest_extent_m`
/// (< 0.12 m small, < 0.26 m medium, else big: a cup is small, a cereal box medium, a plate big).
std::string SizeClassOf(double largest_extent_m);

/// "box", "round" or "flat" for a kind.
std::string ShapeOf(ObjectKind kind);

}  // namespace sherlock
