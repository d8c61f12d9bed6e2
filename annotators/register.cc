#include "annotators/register.h"

#include "annotators/preprocessing/depth_to_cloud.h"
#include "annotators/preprocessing/organized_normals.h"

namespace sherlock {

void RegisterBuiltinAnnotators(Registry& registry) {
  registry.Register<DepthToCloudAnnotator>();
  registry.Register<OrganizedNormalsAnnotator>();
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
