#pragma once

#include <cstdint>
#include <vector>

#include "engine/cas/annotation_slots.h"

namespace sherlock {

/// Axis-aligned pixel rectangle.
struct Roi {
  int x = 0, y = 0, width = 0, height = 0;
  friend bool operator==(const Roi&, const Roi&) = default;
};

/// An object hypothesis: a region of the organized frame and its annotations.
class Hypothesis {
 public:
  Hypothesis(int id, std::vector<int32_t> pixels, Roi roi)
      : id_(id), pixels_(std::move(pixels)), roi_(roi) {}

  /// Index of the hypothesis in its Cas, stable for the frame.
  int id() const { return id_; }
  /// Indices (y * width + x) into the organized frame, ascending.
  const std::vector<int32_t>& pixels() const { return pixels_; }
  const Roi& roi() const { return roi_; }

  AnnotationSlots& annotations() { return annotations_; }
  const AnnotationSlots& annotations() const { return annotations_; }

  template <typename T>
  void Add(T annotation) {
    annotations_.Add(std::move(annotation));
  }
  template <typename T>
  const T* Get() const {
    return annotations_.Get<T>();
  }

 private:
  int id_;
  std::vector<int32_t> pixels_;
  Roi roi_;
  AnnotationSlots annotations_;
};

/// The bounding rectangle of pixel indices in an image `width` pixels wide.
Roi RoiOfPixels(const std::vector<int32_t>& pixels, int width);

}  // namespace sherlock
