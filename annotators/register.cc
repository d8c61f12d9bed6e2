#include "annotators/register.h"

#include "annotators/annotation/color_annotator.h"
#include "annotators/annotation/color_prototype_annotator.h"
#include "annotators/annotation/footprint_shape_annotator.h"
#include "annotators/annotation/geometry_annotator.h"
#include "annotators/annotation/location_annotator.h"
#include "annotators/annotation/shape_annotator.h"
#include "annotators/experts/box_grasp_points.h"
#include "annotators/experts/cap_detector.h"
#include "annotators/experts/classifier.h"
#include "annotators/experts/container_opening.h"
#include "annotators/experts/cup_handle.h"
#include "annotators/experts/facing_count.h"
#include "annotators/experts/handle_detector.h"
#include "annotators/experts/model_alignment.h"
#include "annotators/experts/orb_keypoints.h"
#include "annotators/experts/sac_model_fitter.h"
#include "annotators/experts/shelf_floors.h"
#include "annotators/experts/shelf_label_strips.h"
#include "annotators/experts/shelf_separators.h"
#include "annotators/experts/sift_keypoints.h"
#include "annotators/experts/transparent_objects.h"
#include "annotators/experts/vfh_descriptor.h"
#include "annotators/filters/blur_score.h"
#include "annotators/filters/camera_motion.h"
#include "annotators/preprocessing/depth_to_cloud.h"
#include "annotators/preprocessing/organized_normals.h"
#include "annotators/segmentation/flat_objects.h"
#include "annotators/segmentation/organized_clusters.h"
#include "annotators/segmentation/region_filter.h"
#include "annotators/segmentation/support_planes.h"

namespace sherlock {

void RegisterBuiltinAnnotators(Registry& registry) {
  registry.Register<DepthToCloudAnnotator>();
  registry.Register<OrganizedNormalsAnnotator>();
  registry.Register<SupportPlanesAnnotator>();
  registry.Register<OrganizedClustersAnnotator>();
  registry.Register<RegionFilterAnnotator>();
  registry.Register<FlatObjectsAnnotator>();
  registry.Register<ColorAnnotator>();
  registry.Register<ColorPrototypeAnnotator>();
  registry.Register<GeometryAnnotator>();
  registry.Register<ShapeAnnotator>();
  registry.Register<FootprintShapeAnnotator>();
  registry.Register<LocationAnnotator>();
  registry.Register<BlurScoreAnnotator>();
  registry.Register<CameraMotionAnnotator>();
  // Task-specific experts (annotators/experts): only the planner adds them.
  registry.Register<SacModelFitterAnnotator>();
  registry.Register<ContainerOpeningAnnotator>();
  registry.Register<HandleDetectorAnnotator>();
  registry.Register<BoxGraspPointsAnnotator>();
  registry.Register<TransparentObjectsAnnotator>();
  registry.Register<ShelfFloorsAnnotator>();
  registry.Register<ShelfSeparatorsAnnotator>();
  registry.Register<ShelfLabelStripsAnnotator>();
  registry.Register<FacingCountAnnotator>();
  registry.Register<CapDetectorAnnotator>();
  registry.Register<CupHandleAnnotator>();
  registry.Register<VfhDescriptorAnnotator>();
  registry.Register<OrbKeypointsAnnotator>();
  registry.Register<SiftKeypointsAnnotator>();
  registry.Register<ClassifierAnnotator>();
  registry.Register<ModelAlignmentAnnotator>();
}

const Registry& BuiltinRegistry() {
  static const Registry* const registry = [] {
    auto* r = new Registry();
    RegisterBuiltinAnnotators(*r);
    return r;
  }();
  return *registry;
}

}  // namespace sherlock
