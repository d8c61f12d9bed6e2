#pragma once

#include <string>
#include <vector>

#include "engine/annotator/parameters.h"

namespace sherlock {

/// Whether an annotator adds hypotheses, enriches them, or both.
enum class AnnotatorKind { kHypothesisGenerator, kAnnotator, kBoth };
std::string_view AnnotatorKindName(AnnotatorKind kind);

/// Something an annotator produces: an annotation type (with the values it can take) or a view.
struct OutputSpec {
  std::string type;  // annotation type or view name
  bool is_view = false;
  std::vector<std::string> domain;  // e.g. Shape: {box, round, flat}; empty when open or numeric
};

/// The static self-description of an annotator, read by the registry, the planner and the
/// knowledge base without constructing anything.
struct AnnotatorDescriptor {
  std::string name;
  std::string doc;
  AnnotatorKind kind = AnnotatorKind::kAnnotator;
  /// True when it reads or writes the hypotheses (per-hypothesis work); false for frame-level
  /// work on views only (normals, planes, blur). The executor orders by it.
  bool per_hypothesis = true;
  std::vector<std::string> input_views;        // e.g. {"cloud", "normals"}
  std::vector<std::string> input_annotations;  // e.g. {"Cluster"}
  std::vector<OutputSpec> outputs;
  std::vector<std::string> capabilities;  // robot capabilities needed: "depth", "color"
  std::vector<ParameterSpec> parameters;
  double cost_ms = 1.0;  // estimated cost per frame on VGA input

  bool Produces(const std::string& type) const;
  const OutputSpec* Output(const std::string& type) const;
};

}  // namespace sherlock
