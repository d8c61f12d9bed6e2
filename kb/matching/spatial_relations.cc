#include "kb/matching/spatial_relations.h"

#include <Eigen/Geometry>
#include <cmath>

namespace sherlock::kb {
namespace {

// `p_W` in b's own frame.
Eigen::Vector3d InFrameOf(const CandidateObject& b, const Eigen::Vector3d& p_W) {
  return b.X_WO->inverse() * p_W;
}

bool OverFootprint(const CandidateObject& b, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_B = InFrameOf(b, p_W);
  return std::abs(p_B.x()) <= b.extent_m.x() / 2 && std::abs(p_B.y()) <= b.extent_m.y() / 2;
}

// Half the height of an object's box along world z.
double HalfHeight(const CandidateObject& o) {
  const Eigen::Matrix3d R = o.X_WO->rotation();
  return 0.5 * (std::abs(R(2, 0)) * o.extent_m.x() + std::abs(R(2, 1)) * o.extent_m.y() +
                std::abs(R(2, 2)) * o.extent_m.z());
}

}  // namespace

bool HoldsSpatially(query::RelationKind relation, const CandidateObject& a,
                    const CandidateObject& b, const Eigen::Vector3d& viewer_W, double near_m,
                    double on_tolerance_m) {
  if (!a.X_WO || !b.X_WO) return false;
  const Eigen::Vector3d pa = a.X_WO->translation(), pb = b.X_WO->translation();
  using R = query::RelationKind;
  switch (relation) {
    case R::kOn: {
      const double gap = (pa.z() - HalfHeight(a)) - (pb.z() + HalfHeight(b));
      return std::abs(gap) <= on_tolerance_m && OverFootprint(b, pa);
    }
    case R::kIn: {
      const Eigen::Vector3d p_B = InFrameOf(b, pa);
      return (p_B.cwiseAbs().array() <= (b.extent_m / 2).array()).all();
    }
    case R::kUnder:
      return pa.z() + HalfHeight(a) <= pb.z() - HalfHeight(b) + on_tolerance_m &&
             OverFootprint(b, pa);
    case R::kNear:
      return (pa - pb).norm() < near_m;
    case R::kInFrontOf:
    case R::kBehind:
    case R::kLeftOf:
    case R::kRightOf: {
      // Horizontal directions seen from the viewer looking at b.
      Eigen::Vector3d forward = pb - viewer_W;
      forward.z() = 0;
      if (forward.norm() < 1e-6) return false;
      forward.normalize();
      const Eigen::Vector3d left = Eigen::Vector3d::UnitZ().cross(forward);
      Eigen::Vector3d d = pa - pb;
      d.z() = 0;
      const double along = d.dot(forward), across = d.dot(left);
      if (relation == R::kInFrontOf) return along < 0 && std::abs(across) < -along;
      if (relation == R::kBehind) return along > 0 && std::abs(across) < along;
      if (relation == R::kLeftOf) return across > 0 && std::abs(along) < across;
      return across < 0 && std::abs(along) < -across;
    }
  }
  return false;
}

}  // namespace sherlock::kb
