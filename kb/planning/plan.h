#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/pipeline/pipeline_spec.h"

namespace sherlock::kb {

/// A hypothesis generator limited to the region of a believed object, because the ontology says
/// what is looked for is usually found in or on such objects.
struct RegionRestriction {
  std::string object_id;  // the believed object whose region is searched
  std::string relation;   // "in" or "on"
  std::string because;    // "Tube isFoundIn TubeRack"
};

/// One annotator of a planned pipeline and why it is there.
struct PlannedStep {
  std::string annotator;
  /// "continuous pipeline", "asked for: (color red)", "prerequisite of Shape: normals", ...
  std::string reason;
  bool from_continuous = false;
  std::vector<RegionRestriction> regions;  // hypothesis generators only; empty: whole frame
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
  /// One line per step, "  1. Name  (reason)", then the notes.
  std::string Format() const;
  /// The original continuous steps' parameters, by annotator name.
  std::vector<StepSpec> continuous_steps;
};

}  // namespace sherlock::kb
