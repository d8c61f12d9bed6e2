#pragma once

/// The annotator registry of a running sherlockd, as Client::ReadAnnotators() reads it: every
/// annotator's descriptor. Standard C++ only.

#include <string>
#include <vector>

namespace sherlock::client {

/// Something an annotator produces: an annotation type (or a view) and the values it can take.
struct AnnotatorOutputInfo {
  std::string type;  // e.g. "Shape", or a view name such as "normals"
  bool is_view = false;
  std::vector<std::string> domain;  // e.g. {"box", "round", "flat"}; empty when open or numeric
};

/// One parameter with its default, as the daemon's registry declares it.
struct AnnotatorParameterInfo {
  std::string name;
  std::string type;           // "bool", "int", "double", "string", ...
  std::string default_value;  // textual form
  std::string doc;
};

/// One annotator's descriptor.
struct AnnotatorInfo {
  std::string name;
  std::string doc;
  std::string kind;  // "hypothesis generator", "annotator", or both
  /// True when the daemon's continuous pipeline runs it on every frame; false for an expert the
  /// planner adds only when a query needs it.
  bool continuous = false;
  bool per_hypothesis = true;  // false: frame-level work on views only
  std::vector<std::string> input_views;
  std::vector<std::string> input_annotations;
  std::vector<AnnotatorOutputInfo> outputs;
  std::vector<std::string> capabilities;  // robot capabilities it needs: "depth", "color"
  std::vector<AnnotatorParameterInfo> parameters;
  double cost_ms = 0;  // estimated cost per frame on VGA input
};

/// The whole registry, annotators ordered by name.
struct AnnotatorCatalog {
  std::string continuous_pipeline;  // the name of the pipeline the daemon's loop runs
  std::vector<AnnotatorInfo> annotators;
};

}  // namespace sherlock::client
