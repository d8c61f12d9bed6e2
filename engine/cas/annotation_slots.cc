#include "engine/cas/annotation_slots.h"

#include <cstdio>
#include <cstdlib>

namespace sherlock {

void AnnotationSlots::AddShared(std::shared_ptr<const Annotation> annotation, int type_id) {
  if (type_id < 0 || static_cast<size_t>(type_id) >= slots_.size()) {
    // A type registered after this Cas was made: a start-up ordering bug, not bad input.
    std::fprintf(stderr, "AnnotationSlots: type %d registered after the Cas was made\n", type_id);
    std::abort();
  }
  slots_[type_id].push_back(std::move(annotation));
}

const Annotation* AnnotationSlots::Best(int type_id) const {
  const Annotation* best = nullptr;
  for (const auto& a : Of(type_id)) {
    if (best == nullptr || a->confidence > best->confidence) best = a.get();
  }
  return best;
}

const std::vector<std::shared_ptr<const Annotation>>& AnnotationSlots::Of(int type_id) const {
  static const std::vector<std::shared_ptr<const Annotation>> kNone;
  if (type_id < 0 || static_cast<size_t>(type_id) >= slots_.size()) return kNone;
  return slots_[type_id];
}

std::vector<std::shared_ptr<const Annotation>> AnnotationSlots::All() const {
  std::vector<std::shared_ptr<const Annotation>> out;
  for (const auto& slot : slots_) out.insert(out.end(), slot.begin(), slot.end());
  return out;
}

}  // namespace sherlock
