#pragma once

#include <Eigen/Geometry>
#include <cstdint>

#include "engine/frame/image.h"

namespace sherlock {

/// The solids the synthetic scenes are made of.
enum class PrimitiveKind : uint8_t {
  kBox,           // centred on its frame, half extents along x, y, z
  kCylinder,      // axis z, centred; closed by both caps (cans, plates, bottle parts)
  kOpenCylinder,  // axis z, centred; a bottom cap but no top (cups, bowls, glasses): the inner
                  // wall and floor are visible through the opening
};

/// How a surface looks to a Kinect.
enum class Surface : uint8_t {
  kMatte,
  kShiny,        // metal: little depth anywhere, none where it faces the camera
  kTransparent,  // no depth inside its outline; the colour behind shows through, brightened
};

enum class Texture : uint8_t {
  kSolid,
  kBarcode,  // black bars along the primitive's x axis on its albedo (price tags)
};

/// One solid of a scene, with the ground-truth label of the object it belongs to.
struct Primitive {
  PrimitiveKind kind = PrimitiveKind::kBox;
  Eigen::Isometry3f X_WP = Eigen::Isometry3f::Identity();  // pose of the primitive in the world
  /// Box: half sizes along x, y, z. Cylinders: (radius, radius, half height). Metres.
  Eigen::Vector3f half_extent_m = Eigen::Vector3f::Zero();
  Rgb8 albedo;
  Surface surface = Surface::kMatte;
  Texture texture = Texture::kSolid;
  uint16_t label = 0;
};

/// Where a ray meets a primitive, in the primitive's frame P.
struct RayHit {
  float t = 0;          // ray parameter: the hit is o + t d
  Eigen::Vector3f n_P;  // unit outward normal of the surface hit
  Eigen::Vector3f p_P;  // the point hit
};

/// Intersects the ray o_P + t d_P (t > t_min) with `primitive`, in its own frame. Returns false
/// when the ray misses. `d_P` need not be unit length; t is in units of it.
/// Thread-safety: pure function.
bool IntersectRay(const Primitive& primitive, const Eigen::Vector3f& o_P,
                  const Eigen::Vector3f& d_P, float t_min, RayHit* hit);

}  // namespace sherlock
