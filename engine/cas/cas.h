#pragma once

#include <memory>
#include <mutex>
#include <string_view>
#include <typeindex>
#include <vector>

#include "engine/cas/annotation_slots.h"
#include "engine/cas/hypothesis.h"
#include "engine/frame/frame.h"

namespace sherlock {

/// The common analysis structure of one frame: named views (sofas) and object hypotheses.
///
/// Thread-safety: views may be read and set from any thread (each view slot has its own lock; a
/// derivable view is made once, by its first reader). Hypotheses and annotations are not locked:
/// the pipeline executor orders annotators so that a generator never runs beside a reader of the
/// hypothesis list and a type is never written beside its readers. Copying a Cas (for a planned
/// query) shares the immutable frame, views and annotations, so it is cheap.
class Cas {
 public:
  /// REQUIRES: frame is not null.
  explicit Cas(std::shared_ptr<const Frame> frame);
  Cas(const Cas& other);
  Cas& operator=(const Cas&) = delete;

  const Frame& frame() const { return *frame_; }
  const std::shared_ptr<const Frame>& frame_ptr() const { return frame_; }

  /// The view `name` if it is present (or derivable) and of type T; null otherwise.
  template <typename T>
  std::shared_ptr<const T> View(std::string_view name) const {
    auto [ptr, type] = GetView(name);
    if (ptr == nullptr || type != std::type_index(typeid(T))) return nullptr;
    return std::static_pointer_cast<const T>(ptr);
  }
  template <typename T>
  void SetView(std::string_view name, std::shared_ptr<const T> view) {
    PutView(name, std::move(view), std::type_index(typeid(T)));
  }
  bool HasView(std::string_view name) const;

  std::vector<Hypothesis>& hypotheses() { return hypotheses_; }
  const std::vector<Hypothesis>& hypotheses() const { return hypotheses_; }
  /// Adds a hypothesis over `pixels` (indices into the organized frame); returns it.
  Hypothesis& AddHypothesis(std::vector<int32_t> pixels);

  /// Annotations of the frame as a whole (blur score, camera motion, ...).
  AnnotationSlots& scene() { return scene_; }
  const AnnotationSlots& scene() const { return scene_; }

 private:
  struct ViewSlot {
    mutable std::mutex mu;
    std::shared_ptr<const void> ptr;
    std::type_index type = std::type_index(typeid(void));
    bool derived = false;
  };
  std::pair<std::shared_ptr<const void>, std::type_index> GetView(std::string_view name) const;
  void PutView(std::string_view name, std::shared_ptr<const void> view, std::type_index type);

  std::shared_ptr<const Frame> frame_;
  std::unique_ptr<ViewSlot[]> views_;
  size_t view_count_ = 0;
  std::vector<Hypothesis> hypotheses_;
  AnnotationSlots scene_;
};

}  // namespace sherlock
