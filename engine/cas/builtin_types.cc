#include "engine/cas/builtin_types.h"

#include <cmath>
#include <limits>

#include "engine/cas/annotations.h"
#include "engine/cas/cas.h"
#include "engine/cas/type_system.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

std::shared_ptr<const void> DeriveCloud(const Cas& cas) {
  const Frame& f = cas.frame();
  const Intrinsics& k = f.intrinsics;
  if (f.depth_m.width() != k.width || f.depth_m.height() != k.height) return nullptr;
  auto cloud = std::make_shared<OrganizedCloud>();
  cloud->width = k.width;
  cloud->height = k.height;
  cloud->points_C.resize(static_cast<size_t>(k.width) * k.height);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inv_fx = static_cast<float>(1.0 / k.fx), inv_fy = static_cast<float>(1.0 / k.fy);
  const float cx = static_cast<float>(k.cx), cy = static_cast<float>(k.cy);
  for (int y = 0; y < k.height; ++y) {
    const float* depth = f.depth_m.data() + static_cast<size_t>(y) * k.width;
    Eigen::Vector3f* out = cloud->points_C.data() + static_cast<size_t>(y) * k.width;
    const float ry = (static_cast<float>(y) - cy) * inv_fy;
    for (int x = 0; x < k.width; ++x) {
      const float z = depth[x];
      if (std::isfinite(z) && z > 0.f) {
        out[x] = {(static_cast<float>(x) - cx) * inv_fx * z, ry * z, z};
      } else {
        out[x] = {nan, nan, nan};
      }
    }
  }
  return cloud;
}

}  // namespace

void RegisterBuiltinTypes(TypeSystem& types) {
  types.RegisterAnnotation({"SemanticColor",
                            "dominant colour word and the share of each word",
                            {{"color", "string", "", "dominant colour word"},
                             {"shares", "distribution", "", "colour word -> share of pixels"}}});
  types.RegisterAnnotation({"ColorHistogram",
                            "normalised hue-saturation-value histogram",
                            {{"bins", "vector", "", "bin weights summing to 1"}}});
  types.RegisterAnnotation({"Shape",
                            "semantic shape: box, round or flat",
                            {{"shape", "string", "", "best shape word"},
                             {"scores", "distribution", "", "shape word -> fit score"}}});
  types.RegisterAnnotation({"Geometry",
                            "oriented bounding box, volume, height above support",
                            {{"center", "vector", "m", "box centre, camera frame"},
                             {"orientation", "vector", "", "quaternion x y z w, camera frame"},
                             {"extent", "vector", "m", "full box size"},
                             {"volume", "number", "m^3", "box volume"},
                             {"height", "number", "m", "top above the support"}}});
  types.RegisterAnnotation({"SemanticSize",
                            "size class: small, medium or big",
                            {{"size", "string", "", "size word"},
                             {"scores", "distribution", "", "size word -> share"}}});
  types.RegisterAnnotation({"Pose",
                            "6-DoF pose",
                            {{"camera", "vector", "m", "x y z qx qy qz qw in the camera frame"},
                             {"world", "vector", "m", "x y z qx qy qz qw in the world frame"}}});
  types.RegisterAnnotation({"Classification",
                            "object class from a classifier",
                            {{"class", "string", "", "class name of the knowledge base"}}});
  types.RegisterAnnotation({"Location",
                            "semantic-map region the object is on or in",
                            {{"region", "string", "", "region name"},
                             {"category", "string", "", "region category"},
                             {"relation", "string", "", "on or in"}}});
  types.RegisterAnnotation({"Detection",
                            "a named detection by a task-specific expert",
                            {{"name", "string", "", "what was detected"}}});
  types.RegisterAnnotation({"ModelFit",
                            "parametric model (cylinder, sphere) fitted to the points",
                            {{"model", "string", "", "cylinder or sphere"},
                             {"center", "vector", "m", "model centre, camera frame"},
                             {"axis", "vector", "", "cylinder axis, camera frame"},
                             {"radius", "number", "m", "model radius"},
                             {"height", "number", "m", "cylinder height along its axis"},
                             {"volume", "number", "m^3", "enclosed volume"},
                             {"inlier_ratio", "number", "", "share of points on the model"}}});
  types.RegisterAnnotation({"Opening",
                            "the opening at the top of a container: a circle",
                            {{"center", "vector", "m", "circle centre, camera frame"},
                             {"normal", "vector", "", "out of the container, camera frame"},
                             {"radius", "number", "m", "circle radius"}}});
  types.RegisterAnnotation({"GraspPoints",
                            "where a gripper can take the object",
                            {{"on", "string", "", "handle or faces"},
                             {"points", "vector", "m", "x y z per point, camera frame"},
                             {"approach", "vector", "", "unit approach direction per point"}}});
  types.RegisterAnnotation({"VfhDescriptor",
                            "viewpoint feature histogram of the points with normals (PCL VFH)",
                            {{"histogram", "vector", "", "308 bins summing to 1"}}});
  types.RegisterAnnotation({"Keypoints",
                            "image keypoints with binary descriptors (ORB)",
                            {{"count", "number", "", "keypoints found"},
                             {"points", "vector", "px", "x y per keypoint"},
                             {"descriptor_bytes", "number", "", "bytes per descriptor"}}});
  types.RegisterAnnotation({"Cluster",
                            "3D cluster the hypothesis came from",
                            {{"centroid", "vector", "m", "centroid, camera frame"},
                             {"support", "number", "", "index into the planes view"}}});
  types.RegisterAnnotation({"BlurScore",
                            "scene: sharpness as the variance of the Laplacian",
                            {{"laplacian_variance", "number", "", "grey levels squared"}}});
  types.RegisterAnnotation({"CameraMotion",
                            "scene: camera motion since the previous frame",
                            {{"from_pose", "number", "", "1 when computed from camera poses"},
                             {"translation", "number", "m", "camera translation"},
                             {"rotation", "number", "rad", "camera rotation angle"},
                             {"image_shift", "number", "px", "global image shift"},
                             {"elapsed", "number", "s", "time since the previous frame"}}});

  ViewSpec rgb{kRgbView, "8-bit RGB image of the frame", true, nullptr};
  rgb.derive = [](const Cas& cas) -> std::shared_ptr<const void> {
    if (cas.frame().rgb.empty()) return nullptr;
    return std::shared_ptr<const RgbImage>(cas.frame_ptr(), &cas.frame().rgb);
  };
  rgb.derive_type = typeid(RgbImage);
  types.RegisterView(std::move(rgb));

  ViewSpec depth{kDepthView, "depth in metres, NaN where invalid", true, nullptr};
  depth.derive = [](const Cas& cas) -> std::shared_ptr<const void> {
    return std::shared_ptr<const DepthImage>(cas.frame_ptr(), &cas.frame().depth_m);
  };
  depth.derive_type = typeid(DepthImage);
  types.RegisterView(std::move(depth));

  ViewSpec cloud{kCloudView, "organized XYZ cloud in the camera frame, made from depth", true,
                 DeriveCloud};
  cloud.derive_type = typeid(OrganizedCloud);
  types.RegisterView(std::move(cloud));

  types.RegisterView({kNormalsView, "unit normals per pixel, camera frame", false, nullptr});
  types.RegisterView({kPlanesView, "horizontal supporting surfaces (SupportPlanes), camera frame",
                      false, nullptr});
}

}  // namespace sherlock
