#pragma once

#include <memory>
#include <vector>

#include "engine/cas/annotation.h"
#include "engine/cas/type_system.h"

namespace sherlock {

/// Annotations grouped by type, one slot per registered type, sized when made.
/// Thread-safety: distinct slots may be written from distinct threads at once (the executor only
/// lets one annotator write a given type at a time, and orders readers after writers). The slot
/// vector never grows after construction, so no write moves another slot.
class AnnotationSlots {
 public:
  AnnotationSlots() : slots_(TypeSystem::Global().annotation_count()) {}

  template <typename T>
  void Add(T annotation) {
    AddShared(std::make_shared<const T>(std::move(annotation)), AnnotationTypeId<T>());
  }
  void AddShared(std::shared_ptr<const Annotation> annotation, int type_id);

  /// The annotation of type T with the highest confidence, or null.
  template <typename T>
  const T* Get() const {
    const Annotation* best = Best(AnnotationTypeId<T>());
    return static_cast<const T*>(best);
  }
  /// Every annotation of type T, in the order they were added.
  template <typename T>
  std::vector<const T*> GetAll() const {
    std::vector<const T*> out;
    for (const auto& a : Of(AnnotationTypeId<T>())) out.push_back(static_cast<const T*>(a.get()));
    return out;
  }

  const Annotation* Best(int type_id) const;
  const std::vector<std::shared_ptr<const Annotation>>& Of(int type_id) const;
  /// All annotations, ordered by type id then insertion.
  std::vector<std::shared_ptr<const Annotation>> All() const;

 private:
  std::vector<std::vector<std::shared_ptr<const Annotation>>> slots_;
};

}  // namespace sherlock
