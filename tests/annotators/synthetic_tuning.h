#pragma once

// What the tests of the continuous pipeline on the synthetic scenes share: the shipped pipeline,
// and a run of it over scenes rendered with the tuning seeds.

#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "annotators/evaluation/synthetic_evaluation.h"
#include "annotators/register.h"
#include "engine/pipeline/executor.h"
#include "engine/pipeline/pipeline_spec.h"

namespace sherlock::testing {

/// The shipped continuous pipeline (config/pipelines/continuous.yaml), as sherlockd runs it.
inline Result<Pipeline> ContinuousPipeline() {
  auto spec =
      LoadPipelineSpec(std::string(SHERLOCK_SOURCE_DIR) + "/config/pipelines/continuous.yaml");
  if (!spec.ok()) return spec.status();
  return Pipeline::Build(BuiltinRegistry(), *spec);
}

/// The continuous pipeline on the built-in `scenes` rendered with `seeds`, scored under the
/// default VisibilityRule; `inspect`, when given, sees each frame's Cas.
inline Result<SyntheticReport> OnSeeds(
    const std::vector<std::string>& scenes, const std::vector<uint64_t>& seeds,
    const std::function<void(const std::string&, uint64_t, const Cas&)>& inspect = nullptr) {
  auto pipeline = ContinuousPipeline();
  if (!pipeline.ok()) return pipeline.status();
  Executor executor;
  return EvaluateSynthetic(*pipeline, executor, scenes, seeds, VisibilityRule{}, inspect);
}

/// OnSeeds with kSyntheticTuningSeeds.
inline Result<SyntheticReport> OnTuningSeeds(
    const std::vector<std::string>& scenes,
    const std::function<void(const std::string&, uint64_t, const Cas&)>& inspect = nullptr) {
  return OnSeeds(
      scenes,
      std::vector<uint64_t>(std::begin(kSyntheticTuningSeeds), std::end(kSyntheticTuningSeeds)),
      inspect);
}

}  // namespace sherlock::testing
