#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/annotator/parameters.h"
#include "engine/base/result.h"

namespace sherlock {

/// One entry of a pipeline file: an annotator by name and the parameters it is given.
struct StepSpec {
  std::string annotator;
  std::map<std::string, ParameterValue> params;
};

/// An aggregate engine as written in config/pipelines/*.yaml:
///
///   name: continuous
///   annotators:
///     - DepthToCloud                      # a bare name takes every default
///     - name: OrganizedNormals
///       params: {window: 2}
struct PipelineSpec {
  std::string name;
  std::vector<StepSpec> steps;
};

/// Parses pipeline YAML; `source` names the file in errors ("continuous.yaml:4:7: ...").
Result<PipelineSpec> ParsePipelineSpec(const std::string& yaml_text, const std::string& source);
/// Reads and parses a pipeline file.
Result<PipelineSpec> LoadPipelineSpec(const std::string& path);

}  // namespace sherlock
