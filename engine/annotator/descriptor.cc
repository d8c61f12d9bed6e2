#include "engine/annotator/descriptor.h"

namespace sherlock {

std::string_view AnnotatorKindName(AnnotatorKind kind) {
  switch (kind) {
    case AnnotatorKind::kHypothesisGenerator:
      return "hypothesis generator";
    case AnnotatorKind::kAnnotator:
      return "annotator";
    case AnnotatorKind::kBoth:
      return "hypothesis generator and annotator";
  }
  return "?";
}

bool AnnotatorDescriptor::Produces(const std::string& type) const {
  return Output(type) != nullptr;
}

const OutputSpec* AnnotatorDescriptor::Output(const std::string& type) const {
  for (const auto& o : outputs) {
    if (o.type == type) return &o;
  }
  return nullptr;
}

}  // namespace sherlock
