#pragma once

#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/pipeline/pipeline_spec.h"

namespace sherlock::kb {

/// A region a hypothesis generator searches besides the whole frame, because the ontology says
/// what is looked for is usually found in or on such objects: there it looks for small things
/// standing on or sticking out of the believed object's top, which the whole-frame search joins
/// to the object (tubes in their rack). The region widens the search, never narrows it: a knife
/// beside its plate is still found by the whole-frame search.
struct RegionRestriction {
  std::string object_id;  // the believed object whose region is searched
  std::string relation;   // "in" or "on"
  std::string because;    // "Tube isFoundIn TubeRack"
  /// The believed object's box when planned: its pose in the world W and its size along its
  /// own axes (metres). Without a pose the region cannot be searched.
  std::optional<Eigen::Isometry3d> X_WO;
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();
};

/// One annotator of a planned pipeline and why it is there.
struct PlannedStep {
  std::string annotator;
  /// "continuous pipeline", "asked for: (color red)", "prerequisite of Shape: normals", ...
  std::string reason;
  bool from_continuous = false;
  /// Hypothesis generators only: regions searched besides the whole frame; empty: the frame.
  std::vector<RegionRestriction> regions;
  /// Parameters the query sets (a count's facing); the others keep their defaults.
  std::map<std::string, ParameterValue> params;
};

/// A pipeline the planner made for a query, in an order that respects every dependency.
struct Plan {
  std::vector<PlannedStep> steps;
  /// What the planner decided that is not a step: class expansions, approximations, visual
  /// properties of expanded classes that cannot be perceived.
  std::vector<std::string> notes;
  /// A count by volume: the expert whose hypotheses are the products counted (FacingCount).
  /// Empty for every other plan.
  std::string counting_expert;

  /// The steps as a pipeline (default parameters; continuous steps keep theirs).
  PipelineSpec ToPipelineSpec(const std::string& name) const;
  std::vector<std::string> AnnotatorNames() const;
  /// One line per step, "  1. Name  (reason)", each region under its step ("also in #rack-1
  /// (Tube isFoundIn TubeRack), box at 0.05 0.40 0.93 m, 0.22 x 0.06 x 0.05 m" when its box is
  /// known), then the notes.
  std::string Format() const;
  /// The original continuous steps' parameters, by annotator name.
  std::vector<StepSpec> continuous_steps;
};

}  // namespace sherlock::kb
