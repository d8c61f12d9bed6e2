#include "engine/pipeline/pipeline_spec.h"

#include <yaml-cpp/yaml.h>

#include "engine/base/text_file.h"

namespace sherlock {
namespace {

std::string Where(const std::string& source, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return source;
  return source + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

// Scalars keep the type YAML suggests: true/false, integers, reals, else strings.
ParameterValue ScalarValue(const YAML::Node& node) {
  const std::string& text = node.Scalar();
  if (node.Tag() == "!") return text;  // quoted: always a string
  if (text == "true" || text == "false") return text == "true";
  char* end = nullptr;
  errno = 0;
  const long long i = std::strtoll(text.c_str(), &end, 10);
  if (!text.empty() && *end == '\0' && errno == 0) return static_cast<int64_t>(i);
  const double d = std::strtod(text.c_str(), &end);
  if (!text.empty() && *end == '\0') return d;
  return text;
}

Result<StepSpec> ParseStep(const YAML::Node& node, const std::string& source) {
  StepSpec step;
  if (node.IsScalar()) {
    step.annotator = node.Scalar();
    return step;
  }
  if (!node.IsMap() || !node["name"] || !node["name"].IsScalar()) {
    return InvalidArgument(Where(source, node) +
                           ": a step is an annotator name or a map with 'name' (and 'params')");
  }
  step.annotator = node["name"].Scalar();
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    if (key != "name" && key != "params") {
      return InvalidArgument(Where(source, kv.first) + ": unknown key '" + key + "' in step '" +
                             step.annotator + "' (expected name, params)");
    }
  }
  if (const YAML::Node params = node["params"]) {
    if (!params.IsMap()) {
      return InvalidArgument(Where(source, params) + ": params of '" + step.annotator +
                             "' must be a map");
    }
    for (const auto& kv : params) {
      if (!kv.second.IsScalar()) {
        return InvalidArgument(Where(source, kv.second) + ": parameter '" + kv.first.Scalar() +
                               "' of '" + step.annotator + "' must be a scalar");
      }
      step.params[kv.first.Scalar()] = ScalarValue(kv.second);
    }
  }
  return step;
}

}  // namespace

Result<PipelineSpec> ParsePipelineSpec(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {  // yaml-cpp reports syntax errors only by throwing; translate at this boundary
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return InvalidArgument(source + ":" + std::to_string(e.mark.line + 1) + ":" +
                           std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) return InvalidArgument(source + ": a pipeline file is a map");
  PipelineSpec spec;
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (key != "name" && key != "annotators") {
      return InvalidArgument(Where(source, kv.first) + ": unknown key '" + key +
                             "' (expected name, annotators)");
    }
  }
  if (!root["name"] || !root["name"].IsScalar()) {
    return InvalidArgument(source + ": missing key 'name'");
  }
  spec.name = root["name"].Scalar();
  const YAML::Node steps = root["annotators"];
  if (!steps || !steps.IsSequence()) {
    return InvalidArgument(source + ": 'annotators' must be a list of annotators");
  }
  for (const auto& node : steps) {
    SHERLOCK_ASSIGN_OR_RETURN(StepSpec step, ParseStep(node, source));
    spec.steps.push_back(std::move(step));
  }
  return spec;
}

Result<PipelineSpec> LoadPipelineSpec(const std::string& path) {
  SHERLOCK_ASSIGN_OR_RETURN(std::string text, ReadTextFile(path, "pipeline file"));
  return ParsePipelineSpec(text, path);
}

}  // namespace sherlock
