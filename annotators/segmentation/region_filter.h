#pragma once

#include <string>
#include <vector>

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"
#include "engine/map/semantic_map.h"

namespace sherlock {

/// Keeps only the hypotheses inside named regions of the semantic map: a hypothesis stays when
/// its centroid (Cluster), in the world frame, lies in one of `regions` (comma-separated names;
/// empty = every region of the map) grown by `margin_m`. The survivors are renumbered in order.
/// Without Frame::X_WC nothing can be decided and every hypothesis stays.
///
/// Inputs: Cluster. Outputs: the filtered hypothesis list (it rewrites the list, so it is a
/// generator for the executor's ordering). Thread-safety: Process() is reentrant.
class RegionFilterAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit RegionFilterAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  Status status_;
  std::vector<MapRegion> regions_;
  double margin_m_;
};

}  // namespace sherlock
