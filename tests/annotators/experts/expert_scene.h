#pragma once

// Test helpers for the experts: a built-in scene rendered with a given seed, the continuous
// pipeline plus extra steps run on it, and which ground-truth object each hypothesis covers.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/cas/cas.h"
#include "engine/pipeline/pipeline_spec.h"
#include "engine/scene/scene.h"

namespace sherlock::testing {

/// The continuous pipeline (config/pipelines/continuous.yaml) followed by `extra` annotators.
PipelineSpec ContinuousPlus(const std::vector<std::string>& extra);

/// Renders built-in scene `name` from its default camera with `seed` and runs `spec` on it.
/// Fails the calling test (gtest ASSERT) through the returned null on any error.
std::unique_ptr<Cas> RunOnScene(const std::string& name, uint64_t seed, const PipelineSpec& spec,
                                Scene* scene_out = nullptr);

/// Renders built-in scene `name` with `seed`, makes the cloud, normals and supports, adds one
/// hypothesis per visible ground-truth object whose class is in `classes` (its labelled pixels
/// with depth, a Cluster on the largest support), then runs `experts` in order by hand. So an
/// expert is scored on the object's true region, whatever the general segmenters make of it.
std::unique_ptr<Cas> RunExpertsOnTruth(const std::string& name, uint64_t seed,
                                       const std::vector<std::string>& classes,
                                       const std::vector<std::string>& experts);

/// Runs `annotator` (default parameters unless given) on `cas` directly; gtest-fails on error.
void RunAnnotator(Cas& cas, const std::string& annotator,
                  const std::map<std::string, ParameterValue>& params = {});

/// The ground-truth object (label) most of the hypothesis's pixels carry, 0 if none.
uint16_t MajorityLabel(const Cas& cas, const Hypothesis& hyp);

/// The ground-truth entry of `label` in the frame, or null.
const GroundTruthObject* TruthOf(const Cas& cas, uint16_t label);

/// The hypothesis that covers most pixels of the object with class `class_name` (the first such
/// object in the scene), or null.
const Hypothesis* HypothesisOfClass(const Cas& cas, const std::string& class_name,
                                    const GroundTruthObject** truth = nullptr);

}  // namespace sherlock::testing
