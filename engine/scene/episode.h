#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace sherlock {

/// One pose of the camera on its trajectory: at `t_s` seconds it sits at `position_W` and looks at
/// `look_at_W` (world frame, z up, metres). Between keyframes both are interpolated linearly, so
/// two keyframes close in time make a fast head move.
struct CameraKeyframe {
  double t_s = 0;
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d look_at_W = Eigen::Vector3d::UnitY();
};

/// Something that happens to an object during an episode.
enum class SceneEventAction {
  kPlace,   // the object appears (at `position_W` when given)
  kRemove,  // the object disappears
  kMove,    // the object is put elsewhere on its support (`position_W`, `yaw_deg`)
  kPick,    // the object is lifted `lift_m` above where it stood (a robot holding it)
};

struct SceneEvent {
  double t_s = 0;
  SceneEventAction action = SceneEventAction::kPlace;
  std::string object_id;
  bool has_position = false;
  Eigen::Vector2d position_W = Eigen::Vector2d::Zero();  // x, y on the support
  bool has_yaw = false;
  double yaw_deg = 0;
  double lift_m = 0.25;
};

/// A scripted run through a scene: frames at `rate_hz` for `duration_s`, the camera along
/// `trajectory` (sorted by time, at least one keyframe), `events` applied in time order.
struct Episode {
  double rate_hz = 10;
  double duration_s = 10;
  double exposure_s = 0.03;  // motion blur averages sub-frames over this window before each stamp
  std::vector<CameraKeyframe> trajectory;
  std::vector<SceneEvent> events;
};

/// The camera pose X_WC (camera z forward, x right, y down) at `position_W` looking at
/// `look_at_W`, with world z up. REQUIRES: the two points differ and the view is not vertical.
Eigen::Isometry3d LookAt(const Eigen::Vector3d& position_W, const Eigen::Vector3d& look_at_W);

/// The camera pose at time `t_s` on `trajectory` (clamped to its ends). REQUIRES: not empty.
Eigen::Isometry3d CameraPoseAt(const std::vector<CameraKeyframe>& trajectory, double t_s);

/// A default episode for a scene whose description has none: the camera at `X_WC`'s position
/// looks left and right across `look_at_W`, with one fast head move in the middle.
Episode LookAroundEpisode(const Eigen::Vector3d& position_W, const Eigen::Vector3d& look_at_W);

}  // namespace sherlock
