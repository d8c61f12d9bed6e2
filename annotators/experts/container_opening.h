#pragma once

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// The opening of a cylindrical container: the hypothesis's points in the top `band_m` along
/// its fitted cylinder's axis (ModelFit), projected onto the plane across the axis, get a
/// RANSAC circle fit (PCL SACMODEL_CIRCLE2D, fixed seed); the circle at the top is the opening.
/// For a bottle it is the cap's rim, narrower than the body; for a cup the rim itself.
///
/// Task-specific: planned for (obj-part opening) and inspect :opening queries. Inputs: view
/// cloud; ModelFit. Outputs: Opening. Thread-safety: Process() is reentrant.
class ContainerOpeningAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit ContainerOpeningAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  double band_m_;
  double distance_m_;
  int min_points_;
};

}  // namespace sherlock
