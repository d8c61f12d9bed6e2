#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace sherlock {

/// The fused value of one attribute of a belief-state object (colour, shape, size, class, ...),
/// keyed by the annotation type that carries it ("SemanticColor", "Shape", "Classification").
struct FusedAttribute {
  std::string value;        // the most probable word
  double confidence = 0.0;  // its posterior probability in [0, 1]
  /// Accumulated log-likelihood of each candidate word over every expert and frame so far.
  std::map<std::string, double> log_evidence;
  friend bool operator==(const FusedAttribute&, const FusedAttribute&) = default;
};

/// What an inspect query's experts measured of an object (its volume, opening, grasp points, ...),
/// kept with the object so that it is known when the object is out of view, after a pick and
/// place and after a restart. Written by the query pool, applied by the loop (AddInspected).
struct InspectedAttribute {
  std::string value;        // the inspect answer's text, world frame ("4.8e-04 m^3")
  double confidence = 0.0;  // the expert's
  std::string measured_by;  // the experts that ran ("SacModelFitter, ContainerOpening")
  int64_t stamp_ns = 0;     // the measured frame's stamp
  /// Where the object was believed when measured: a place-bound value (an opening, grasp
  /// points) no longer holds once the object has moved.
  Eigen::Vector3d object_position_W = Eigen::Vector3d::Zero();
  friend bool operator==(const InspectedAttribute&, const InspectedAttribute&) = default;
};

/// One object of the belief state: what the matcher, the query service and the published world
/// state read (the "candidate object" view). Immutable once in a WorldSnapshot; the belief state
/// copies an object before it changes it (copy-on-write), so snapshots never see a change.
struct BeliefObject {
  /// Stable id, usable as `#uid` in queries: "obj-<n>", characters [a-z0-9-].
  std::string id;
  /// Centre of the object in the world frame (metres); the camera frame when frames had no pose.
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();
  /// Full size along the world axes (metres), smoothed over observations.
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();
  /// Normalised colour histogram used for identity (bins sum to 1; empty when never seen).
  std::vector<double> histogram;
  /// Fused attributes by annotation type name.
  std::map<std::string, FusedAttribute> attributes;
  /// The latest measurement of each inspected keyword ("volume", "opening"), by keyword.
  std::map<std::string, InspectedAttribute> inspected;
  /// Region of the semantic map the object is in, empty when outside every region.
  std::string region;
  int64_t first_seen_ns = 0;
  int64_t last_seen_ns = 0;
  int observations = 0;  // frames in which it was matched
  int misses = 0;        // consecutive frames in which it should have been seen but was not
  /// True once it has been seen often enough to be believed (tentative objects are not published).
  bool confirmed = false;
  /// True when it should be visible but has not been seen for several frames.
  bool disappeared = false;

  /// The fused class (the "Classification" attribute), or "object" when no classifier said.
  std::string class_name() const {
    auto it = attributes.find("Classification");
    return it == attributes.end() ? std::string("object") : it->second.value;
  }
  friend bool operator==(const BeliefObject&, const BeliefObject&) = default;
};

}  // namespace sherlock
