#include "engine/sources/pcd_file.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

namespace sherlock {
namespace {

const pcl::PCLPointField* FindField(const pcl::PCLPointCloud2& cloud, const std::string& name) {
  for (const auto& f : cloud.fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

template <typename T>
T ReadAt(const uint8_t* point, const pcl::PCLPointField& field) {
  T value;
  std::memcpy(&value, point + field.offset, sizeof(T));
  return value;
}

// Fits u = fx * x/z + cx and v = fy * y/z + cy over valid points; organized clouds from a
// registered depth camera satisfy this exactly up to float rounding.
Result<Intrinsics> FitIntrinsics(const std::vector<Eigen::Vector3f>& pts, int width, int height,
                                 const std::string& path) {
  Eigen::Matrix2d au = Eigen::Matrix2d::Zero(), av = Eigen::Matrix2d::Zero();
  Eigen::Vector2d bu = Eigen::Vector2d::Zero(), bv = Eigen::Vector2d::Zero();
  size_t n = 0;
  for (int y = 0; y < height; y += 2) {
    for (int x = 0; x < width; x += 2) {
      const Eigen::Vector3f& p = pts[static_cast<size_t>(y) * width + x];
      if (!(p.z() > 0.f) || !std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
      const double a = p.x() / p.z(), b = p.y() / p.z();
      au += Eigen::Vector2d(a, 1) * Eigen::RowVector2d(a, 1);
      bu += Eigen::Vector2d(a, 1) * x;
      av += Eigen::Vector2d(b, 1) * Eigen::RowVector2d(b, 1);
      bv += Eigen::Vector2d(b, 1) * y;
      ++n;
    }
  }
  if (n < 100)
    return InvalidArgument("'" + path + "' has too few valid points to recover intrinsics");
  const Eigen::Vector2d su = au.ldlt().solve(bu), sv = av.ldlt().solve(bv);
  Intrinsics k;
  k.width = width;
  k.height = height;
  k.fx = su[0];
  k.cx = su[1];
  k.fy = sv[0];
  k.cy = sv[1];
  if (!(k.fx > 0) || !(k.fy > 0) || !std::isfinite(k.cx) || !std::isfinite(k.cy)) {
    return InvalidArgument("'" + path + "' is not a projective organized cloud");
  }
  return k;
}

}  // namespace

Result<Frame> LoadPcdFrame(const std::string& path) {
  if (!std::filesystem::exists(path)) return NotFound("PCD file '" + path + "' not found");
  pcl::PCLPointCloud2 cloud;
  pcl::PCDReader reader;
  // PCL prints its own complaints to stderr; the Status below is what callers see.
  if (reader.read(path, cloud) < 0) {
    return DataLoss("'" + path + "' is not a readable PCD file (corrupt or truncated)");
  }
  if (cloud.height <= 1) {
    return InvalidArgument("'" + path + "' is not organized (height " +
                           std::to_string(cloud.height) + "); an organized RGB-D cloud is needed");
  }
  const size_t count = static_cast<size_t>(cloud.width) * cloud.height;
  if (cloud.data.size() < count * cloud.point_step) {
    return DataLoss("'" + path + "' holds fewer points than its header says");
  }
  const pcl::PCLPointField* fx = FindField(cloud, "x");
  const pcl::PCLPointField* fy = FindField(cloud, "y");
  const pcl::PCLPointField* fz = FindField(cloud, "z");
  const pcl::PCLPointField* frgb = FindField(cloud, "rgba");
  if (frgb == nullptr) frgb = FindField(cloud, "rgb");
  const pcl::PCLPointField* flabel = FindField(cloud, "label");
  if (fx == nullptr || fy == nullptr || fz == nullptr) {
    return InvalidArgument("'" + path + "' lacks the x, y and z fields");
  }
  if (fx->datatype != pcl::PCLPointField::FLOAT32 || fz->datatype != pcl::PCLPointField::FLOAT32) {
    return InvalidArgument("'" + path + "': x y z must be 32-bit floats");
  }
  if (frgb == nullptr) return InvalidArgument("'" + path + "' lacks an rgb or rgba field");

  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  Frame frame;
  frame.rgb = RgbImage(w, h);
  frame.depth_m = DepthImage(w, h);
  std::vector<Eigen::Vector3f> pts(count);
  auto truth = std::make_shared<GroundTruth>();
  if (flabel != nullptr) truth->labels = LabelImage(w, h);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (size_t i = 0; i < count; ++i) {
    const uint8_t* p = cloud.data.data() + i * cloud.point_step;
    const float x = ReadAt<float>(p, *fx), y = ReadAt<float>(p, *fy), z = ReadAt<float>(p, *fz);
    const uint32_t rgba = ReadAt<uint32_t>(p, *frgb);
    frame.rgb[i] = {static_cast<uint8_t>((rgba >> 16) & 0xff),
                    static_cast<uint8_t>((rgba >> 8) & 0xff), static_cast<uint8_t>(rgba & 0xff)};
    const bool valid = std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && z > 0.f;
    frame.depth_m[i] = valid ? z : nan;
    pts[i] = valid ? Eigen::Vector3f(x, y, z) : Eigen::Vector3f(nan, nan, nan);
    if (flabel != nullptr) {
      truth->labels[i] =
          static_cast<uint16_t>(std::min<uint32_t>(ReadAt<uint32_t>(p, *flabel), 65535));
    }
  }
  SHERLOCK_ASSIGN_OR_RETURN(frame.intrinsics, FitIntrinsics(pts, w, h, path));
  if (flabel != nullptr) frame.ground_truth = std::move(truth);
  frame.sensor_id = "pcd:" + std::filesystem::path(path).filename().string();
  return frame;
}

}  // namespace sherlock
