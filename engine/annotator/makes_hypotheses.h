#pragma once

#include "engine/annotator/descriptor.h"

namespace sherlock {

/// Whether the annotator `d` describes adds hypotheses to a Cas (a generator or detector that
/// declares what it outputs) rather than annotating those there are. The planner plans and
/// orders generators by it, a planned run describes what they add, a region search reruns them.
/// Kept out of descriptor.h, which nearly every file includes, so that it costs no rebuild.
/// (The executor's own test, kind != kAnnotator, also covers test generators that declare no
/// outputs.)
inline bool MakesHypotheses(const AnnotatorDescriptor& d) {
  return d.kind != AnnotatorKind::kAnnotator && !d.outputs.empty();
}

}  // namespace sherlock
