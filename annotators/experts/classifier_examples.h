#pragma once

// Labelled examples for training and scoring the classifiers: the true regions of the objects in
// the built-in scenes (rendered from a camera moved by the seed) and in the mOSD learn scenes
// (their human labels), each described by VfhDescriptor and the Color annotator's histogram.

#include <cstdint>
#include <string>
#include <vector>

#include "annotators/experts/classifier_model.h"
#include "engine/base/result.h"

namespace sherlock::experts {

/// Fewest labelled pixels with depth an object needs to be an example.
inline constexpr int kMinExamplePixels = 200;

/// The examples of every visible object of built-in scene `scene` seen from its default camera
/// moved by `seed` (up to 10 cm sideways and 5 cm in height, the look-at point up to 10 cm), with
/// sensor noise of `seed`. Labels are the objects' class names. Errors name the scene.
Result<std::vector<LabelledExample>> SceneExamples(const std::string& scene, uint64_t seed);

/// SceneExamples of every scene in `scenes` for every seed in [first_seed, first_seed + seeds).
Result<std::vector<LabelledExample>> SceneExamples(const std::vector<std::string>& scenes,
                                                   uint64_t first_seed, int seeds);

/// The examples of the objects of folder/learn<index>.pcd for each index: label "Box" for the
/// box scenes (0-24: boxes and stacked boxes), "Cylinder" for the cylindric ones (33-44); the
/// occluded scenes (25-32) mix both and are refused. A missing file is an error naming it.
Result<std::vector<LabelledExample>> MosdExamples(const std::string& folder,
                                                  const std::vector<int>& indices);

}  // namespace sherlock::experts
