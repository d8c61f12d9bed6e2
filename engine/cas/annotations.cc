#include "engine/cas/annotations.h"

namespace sherlock {
namespace {

std::vector<double> PoseVector(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.rotation());
  const Eigen::Vector3d t = X.translation();
  return {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
}

}  // namespace

FieldList Pose::Fields() const {
  FieldList fields{{"camera", PoseVector(X_CO)}};
  if (has_world) fields.emplace_back("world", PoseVector(X_WO));
  return fields;
}

}  // namespace sherlock
