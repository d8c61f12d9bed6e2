#include "engine/scene/primitive.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sherlock {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

bool IntersectBox(const Eigen::Vector3f& h, const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                  float t_min, RayHit* hit) {
  float t_near = -kInf, t_far = kInf;
  int near_axis = 0, far_axis = 0;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12f) {
      if (std::abs(o[i]) > h[i]) return false;
      continue;
    }
    const float inv = 1.0f / d[i];
    float t1 = (-h[i] - o[i]) * inv, t2 = (h[i] - o[i]) * inv;
    if (t1 > t2) std::swap(t1, t2);
    if (t1 > t_near) t_near = t1, near_axis = i;
    if (t2 < t_far) t_far = t2, far_axis = i;
    if (t_near > t_far) return false;
  }
  int axis;
  float sign;
  if (t_near > t_min) {
    hit->t = t_near;
    axis = near_axis;
    sign = d[axis] > 0 ? -1.0f : 1.0f;
  } else if (t_far > t_min) {  // the ray starts inside: the wall it leaves through faces inwards
    hit->t = t_far;
    axis = far_axis;
    sign = d[axis] > 0 ? -1.0f : 1.0f;
  } else {
    return false;
  }
  hit->n_P = Eigen::Vector3f::Zero();
  hit->n_P[axis] = sign;
  hit->p_P = o + hit->t * d;
  return true;
}

// Roots of the infinite cylinder x^2 + y^2 = r^2 along the ray; false when it misses.
bool SideRoots(float r, const Eigen::Vector3f& o, const Eigen::Vector3f& d, float* t0, float* t1) {
  const float a = d.x() * d.x() + d.y() * d.y();
  const float b = 2.0f * (o.x() * d.x() + o.y() * d.y());
  const float c = o.x() * o.x() + o.y() * o.y() - r * r;
  if (a < 1e-12f) {  // parallel to the axis
    if (c > 0) return false;
    *t0 = -kInf;
    *t1 = kInf;
    return true;
  }
  const float disc = b * b - 4 * a * c;
  if (disc < 0) return false;
  const float s = std::sqrt(disc);
  *t0 = (-b - s) / (2 * a);
  *t1 = (-b + s) / (2 * a);
  return true;
}

Eigen::Vector3f Radial(const Eigen::Vector3f& p) {
  Eigen::Vector3f n(p.x(), p.y(), 0.0f);
  const float len = n.norm();
  return len > 0 ? Eigen::Vector3f(n / len) : Eigen::Vector3f::UnitX();
}

bool IntersectClosedCylinder(const Eigen::Vector3f& h, const Eigen::Vector3f& o,
                             const Eigen::Vector3f& d, float t_min, RayHit* hit) {
  float s0, s1;
  if (!SideRoots(h.x(), o, d, &s0, &s1)) return false;
  float z0 = -kInf, z1 = kInf;
  if (std::abs(d.z()) > 1e-12f) {
    z0 = (-h.z() - o.z()) / d.z();
    z1 = (h.z() - o.z()) / d.z();
    if (z0 > z1) std::swap(z0, z1);
  } else if (std::abs(o.z()) > h.z()) {
    return false;
  }
  const float t_near = std::max(s0, z0), t_far = std::min(s1, z1);
  if (t_near > t_far || t_near <= t_min) return false;
  hit->t = t_near;
  hit->p_P = o + t_near * d;
  hit->n_P = s0 >= z0 ? Radial(hit->p_P) : Eigen::Vector3f(0, 0, d.z() > 0 ? -1.0f : 1.0f);
  return true;
}

bool IntersectOpenCylinder(const Eigen::Vector3f& h, const Eigen::Vector3f& o,
                           const Eigen::Vector3f& d, float t_min, RayHit* hit) {
  float best = kInf;
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  float s0, s1;
  if (SideRoots(h.x(), o, d, &s0, &s1)) {
    const float z_s0 = o.z() + s0 * d.z(), z_s1 = o.z() + s1 * d.z();
    if (s0 > t_min && std::abs(z_s0) <= h.z()) {  // the outer wall
      best = s0;
      normal = Radial(o + s0 * d);
    } else if (s1 > t_min && std::abs(z_s1) <= h.z()) {  // the inner wall, through the opening
      best = s1;
      normal = -Radial(o + s1 * d);
    }
  }
  if (std::abs(d.z()) > 1e-12f) {  // the floor, seen from inside or from below
    const float tb = (-h.z() - o.z()) / d.z();
    const Eigen::Vector3f pb = o + tb * d;
    if (tb > t_min && tb < best && pb.x() * pb.x() + pb.y() * pb.y() <= h.x() * h.x()) {
      best = tb;
      normal = Eigen::Vector3f(0, 0, d.z() > 0 ? -1.0f : 1.0f);
    }
  }
  if (best == kInf) return false;
  hit->t = best;
  hit->p_P = o + best * d;
  hit->n_P = normal;
  return true;
}

}  // namespace

bool IntersectRay(const Primitive& primitive, const Eigen::Vector3f& o_P,
                  const Eigen::Vector3f& d_P, float t_min, RayHit* hit) {
  switch (primitive.kind) {
    case PrimitiveKind::kBox:
      return IntersectBox(primitive.half_extent_m, o_P, d_P, t_min, hit);
    case PrimitiveKind::kCylinder:
      return IntersectClosedCylinder(primitive.half_extent_m, o_P, d_P, t_min, hit);
    case PrimitiveKind::kOpenCylinder:
      return IntersectOpenCylinder(primitive.half_extent_m, o_P, d_P, t_min, hit);
  }
  return false;
}

}  // namespace sherlock
