#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/cas/annotation.h"
#include "engine/cas/hypothesis.h"
#include "engine/frame/frame.h"

namespace sherlock {

/// An annotation as a recording keeps it: the generic form every annotation type has.
struct RecordedAnnotation {
  std::string type_name;
  std::string source;
  double confidence = 1.0;
  FieldList fields;
  friend bool operator==(const RecordedAnnotation&, const RecordedAnnotation&) = default;
};

struct RecordedHypothesis {
  int id = 0;
  std::vector<int32_t> pixels;
  Roi roi;
  std::vector<RecordedAnnotation> annotations;
  friend bool operator==(const RecordedHypothesis&, const RecordedHypothesis&) = default;
};

/// One frame of a recording, with the Cas annotations recorded beside it (empty when the
/// recording kept frames only).
struct RecordedFrame {
  std::shared_ptr<const Frame> frame;
  std::vector<RecordedHypothesis> hypotheses;
  std::vector<RecordedAnnotation> scene_annotations;
};

}  // namespace sherlock
