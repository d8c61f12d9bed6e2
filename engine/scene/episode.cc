#include "engine/scene/episode.h"

#include <algorithm>
#include <cassert>

namespace sherlock {

Eigen::Isometry3d LookAt(const Eigen::Vector3d& position_W, const Eigen::Vector3d& look_at_W) {
  const Eigen::Vector3d z_C = (look_at_W - position_W).normalized();
  const Eigen::Vector3d x_C = z_C.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y_C = z_C.cross(x_C);
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = x_C;
  X_WC.linear().col(1) = y_C;
  X_WC.linear().col(2) = z_C;
  X_WC.translation() = position_W;
  return X_WC;
}

Eigen::Isometry3d CameraPoseAt(const std::vector<CameraKeyframe>& trajectory, double t_s) {
  assert(!trajectory.empty());
  if (t_s <= trajectory.front().t_s) {
    return LookAt(trajectory.front().position_W, trajectory.front().look_at_W);
  }
  for (size_t i = 1; i < trajectory.size(); ++i) {
    const CameraKeyframe& a = trajectory[i - 1];
    const CameraKeyframe& b = trajectory[i];
    if (t_s <= b.t_s) {
      const double span = b.t_s - a.t_s;
      const double s = span > 0 ? (t_s - a.t_s) / span : 1.0;
      return LookAt(a.position_W + s * (b.position_W - a.position_W),
                    a.look_at_W + s * (b.look_at_W - a.look_at_W));
    }
  }
  return LookAt(trajectory.back().position_W, trajectory.back().look_at_W);
}

Episode LookAroundEpisode(const Eigen::Vector3d& position_W, const Eigen::Vector3d& look_at_W) {
  Episode episode;
  episode.duration_s = 8;
  const Eigen::Vector3d side =
      (look_at_W - position_W).cross(Eigen::Vector3d::UnitZ()).normalized();
  const auto key = [&](double t, double offset_m) {
    return CameraKeyframe{t, position_W, look_at_W + offset_m * side};
  };
  // A slow pan to the left and back, then a fast head move (0.5 m of gaze in 0.2 s) and a rest.
  episode.trajectory = {key(0, 0),     key(2, -0.3),  key(4, 0.0),
                        key(4.8, 0.0), key(5.0, 0.5), key(8, 0.5)};
  return episode;
}

}  // namespace sherlock
