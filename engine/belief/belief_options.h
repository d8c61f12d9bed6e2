#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/base/result.h"
#include "engine/map/semantic_map.h"

namespace YAML {
class Node;
}

namespace sherlock {

/// How frame hypotheses are matched to belief-state objects.
struct IdentityOptions {
  /// Largest distance (m) between an observation and an object just seen for them to match.
  /// Default: 0.12.
  double gate_radius_m = 0.12;
  /// The gate grows by this factor per second since the object was last seen (the time decay:
  /// an object not seen for long may have been nudged). Default: 0.02.
  double gate_growth_per_s = 0.02;
  /// Largest total matching cost (sum of the weighted distances below). Default: 1.6.
  double max_cost = 1.6;
  /// Weights of the per-annotation distances: position (distance / gate), colour histogram
  /// (1 - Bhattacharyya coefficient), size (relative difference of the largest extents) and
  /// attribute words that disagree (fused colour, shape, class). Defaults: 1.0, 1.0, 0.5, 0.3.
  double position_weight = 1.0;
  double histogram_weight = 1.0;
  double size_weight = 0.5;
  double attribute_weight = 0.3;
  /// Largest appearance cost (histogram + size + attributes, position ignored) for an
  /// observation to take over an object that vanished elsewhere: a picked-and-placed object keeps
  /// its id. Default: 0.45.
  double reappear_max_cost = 0.45;
  /// When an object is marked disappeared, an object first seen at most this long after it was
  /// last seen that looks alike (reappear_max_cost) is taken for it, moved: its id goes back to
  /// the vanished one. A picked-and-placed object is often seen at its new place before its old
  /// place has been seen empty often enough to call it gone. 0 turns this off. Default: 3 s.
  double reappear_window_s = 3.0;
  /// Frames an object must be matched in before it is confirmed (published). Default: 3.
  int confirm_after = 3;
  /// A tentative object that should have been seen this many times in a row and was not is
  /// forgotten. Default: 2.
  int forget_tentative_after = 2;
  /// A confirmed object that should have been seen this many frames in a row and was not is
  /// marked disappeared (kept, with its last pose). Default: 3.
  int disappear_after = 3;
  /// Objects farther than this from the camera are not expected to be seen. Default: 3.5 m.
  double max_view_distance_m = 3.5;
  /// Pixels near the image border where objects are not expected to be seen whole. Default: 20.
  int border_px = 20;
  /// An object is hidden (not expected) when the depth at its projection is this much nearer
  /// than the object. Default: 0.08 m.
  double occlusion_margin_m = 0.08;
  /// Share of the sampled points of an object's top face that must be in the image and not
  /// hidden for the object to be expected in view (judged by points, not its centre alone: an
  /// object behind another shows its top). Default: 0.5.
  double min_visible_share = 0.5;
  /// Cell size of the spatial grid over objects. Default: 0.25 m.
  double grid_cell_m = 0.25;
};

/// The knowledge-based frame filters; each can be switched off alone.
struct FilterOptions {
  /// Drop frames whose variance of the Laplacian (8-bit grey) is below `min_blur_score`.
  /// Defaults: on, 60.
  bool blur = true;
  double min_blur_score = 60.0;
  /// Drop frames taken while the camera turns faster than `max_rotation_rad_per_s` or moves
  /// faster than `max_translation_m_per_s`. Defaults: on, 0.35 rad/s, 0.25 m/s.
  bool camera_motion = true;
  double max_rotation_rad_per_s = 0.35;
  double max_translation_m_per_s = 0.25;
  /// Skip a frame when the camera has not moved and the depth image is unchanged since the last
  /// frame used: nothing can have changed. A sampled pixel has changed when its depth moved by more
  /// than `static_depth_change_m` (plus the Kinect's noise, 0.01 m at 1 m growing with the square
  /// of the depth) or gained or lost depth; the scene is unchanged when fewer than
  /// `static_changed_share` of the pixels changed. Defaults: on, 0.02 m, 0.001.
  bool static_scene = true;
  double static_depth_change_m = 0.02;
  double static_changed_share = 0.001;
  /// Keep only hypotheses inside the active regions of the semantic map (all regions unless a
  /// task narrowed them, e.g. a pick and place to its source and destination). Default: on.
  bool region_of_interest = true;
};

/// The `belief:` section of the daemon config. Every field documents its default; a missing key
/// keeps it.
struct BeliefStateOptions {
  IdentityOptions identity;
  FilterOptions filters;
  /// The semantic map's regions (empty: every hypothesis is in the region of interest).
  std::vector<MapRegion> regions;
  /// Where the snapshot and log are kept; empty for a belief state that is not persisted.
  /// Default: empty.
  std::string persist_dir;
  /// The log is folded into a new snapshot after this many records. Default: 2000.
  int compact_after_records = 2000;
  /// YAML file of learned expert reliabilities (see ExpertReliabilities, `sherlock fusion
  /// --learn`), relative to the config folder unless absolute; empty: every expert counts as 70%
  /// accurate. Default: "reliabilities.yaml" (config/reliabilities.yaml, learned on synthetic
  /// ground truth).
  std::string reliabilities_file = "reliabilities.yaml";
};

/// Reads a `belief:` section. `where` names it in errors ("sherlockd.yaml: belief"); every
/// error names the key and what is wrong; unknown keys are errors.
Result<BeliefStateOptions> ParseBeliefStateOptions(const YAML::Node& node,
                                                   const std::string& where);

/// Reads a file whose top level holds a `belief:` section (or is one).
Result<BeliefStateOptions> LoadBeliefStateOptions(const std::string& path);

}  // namespace sherlock
