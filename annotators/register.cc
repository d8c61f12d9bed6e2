#include "annotators/register.h"

#include "annotators/preprocessing/depth_to_cloud.h"
#include "annotators/preprocessing/organized_normals.h"
#include "annotators/segmentation/organized_clusters.h"
#include "annotators/segmentation/support_planes.h"

namespace sherlock {

void RegisterBuiltinAnnotators(Registry& registry) {
  registry.Register<DepthToCloudAnnotator>();
  registry.Register<OrganizedNormalsAnnotator>();
  registry.Register<SupportPlanesAnnotator>();
  registry.Register<OrganizedClustersAnnotator>();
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
