#pragma once

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"
#include "engine/map/semantic_map.h"

namespace sherlock {

/// Which region of the semantic map each hypothesis is on or in: the smallest region whose box
/// (grown by `margin_m`) holds the object's base point (the centre of the bottom of its Geometry
/// box, 2 cm up) for "on" regions, or its centre for "in" regions; a hypothesis without a Geometry
/// box (a drawer's handle, below every support) is tested at its Cluster's centroid for both.
/// Needs the camera pose; without Frame::X_WC it adds nothing. The map is read once, when the
/// annotator is made; a missing or bad map makes every Process() fail with the map's error.
///
/// Inputs: Pose, Geometry. Outputs: Location (region names of the map; relation on or in).
/// Thread-safety: Process() is reentrant (the map is immutable after construction).
class LocationAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit LocationAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  Status map_status_;
  SemanticMap map_;
  double margin_m_;
};

}  // namespace sherlock
