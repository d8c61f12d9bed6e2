#include "engine/sources/png_pair.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <vector>

#include "engine/sources/ini_file.h"

namespace sherlock {
namespace {

Result<double> ParseNumber(const std::map<std::string, std::string>& ini, const std::string& key,
                           const std::string& path) {
  auto it = ini.find(key);
  if (it == ini.end()) return InvalidArgument(path + ": missing key '" + key + "'");
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (it->second.empty() || *end != '\0' || !std::isfinite(v)) {
    return InvalidArgument(path + ": '" + key + "' is not a number: '" + it->second + "'");
  }
  return v;
}

std::string Type(const cv::Mat& m) {
  std::ostringstream os;
  os << m.channels() << "-channel "
     << (m.depth() == CV_8U    ? "8-bit"
         : m.depth() == CV_16U ? "16-bit"
                               : "non-integer");
  return os.str();
}

// A PNG file's image, decoded only once its first 8 bytes are the PNG signature: cv::imread picks
// its decoder by the content, so a corrupt file that looks like a DICOM (or JPEG 2000, TIFF, ...)
// image reached that library's reader, and GDCM's aborts the process on some inputs (found by
// png_fuzz; reproducer in tests/fuzz/known/png_dicom_abort). OpenCV tries its PNG decoder before
// those, so a buffer with the PNG signature goes to libpng.
Result<cv::Mat> ReadPng(const std::string& path) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::ifstream in(path, std::ios::binary);
  if (!in) return NotFound("image '" + path + "' cannot be opened");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  if (bytes.size() < sizeof(kSignature) ||
      !std::equal(std::begin(kSignature), std::end(kSignature), bytes.begin())) {
    return DataLoss("'" + path + "' is not a PNG file (it does not begin with the PNG signature)");
  }
  cv::Mat image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  if (image.empty()) return DataLoss("'" + path + "' is not a readable image");
  return image;
}

}  // namespace

Result<Frame> LoadPngPair(const std::string& rgb_path, const std::string& depth_path,
                          const Intrinsics& intrinsics, double depth_scale) {
  if (!std::filesystem::exists(rgb_path)) return NotFound("rgb image '" + rgb_path + "' not found");
  if (!std::filesystem::exists(depth_path)) {
    return NotFound("depth image '" + depth_path + "' not found");
  }
  SHERLOCK_ASSIGN_OR_RETURN(const cv::Mat bgr, ReadPng(rgb_path));
  if (bgr.depth() != CV_8U || bgr.channels() != 3) {
    return InvalidArgument("'" + rgb_path + "' is " + Type(bgr) +
                           "; an rgb image must be 3-channel 8-bit");
  }
  SHERLOCK_ASSIGN_OR_RETURN(const cv::Mat depth, ReadPng(depth_path));
  if (depth.depth() != CV_16U || depth.channels() != 1) {
    return InvalidArgument("'" + depth_path + "' is " + Type(depth) +
                           "; a depth image must be 1-channel 16-bit");
  }
  if (bgr.cols != intrinsics.width || bgr.rows != intrinsics.height ||
      depth.cols != intrinsics.width || depth.rows != intrinsics.height) {
    std::ostringstream os;
    os << "image sizes do not match the intrinsics (" << intrinsics.width << "x"
       << intrinsics.height << "): '" << rgb_path << "' is " << bgr.cols << "x" << bgr.rows << ", '"
       << depth_path << "' is " << depth.cols << "x" << depth.rows;
    return InvalidArgument(os.str());
  }
  if (!(depth_scale > 0)) return InvalidArgument("depth scale must be positive");
  Frame frame;
  frame.intrinsics = intrinsics;
  frame.rgb = RgbImage(bgr.cols, bgr.rows);
  frame.depth_m = DepthImage(depth.cols, depth.rows);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inv_scale = static_cast<float>(1.0 / depth_scale);
  for (int y = 0; y < bgr.rows; ++y) {
    const cv::Vec3b* src = bgr.ptr<cv::Vec3b>(y);
    const uint16_t* d = depth.ptr<uint16_t>(y);
    for (int x = 0; x < bgr.cols; ++x) {
      frame.rgb.at(x, y) = {src[x][2], src[x][1], src[x][0]};
      frame.depth_m.at(x, y) = d[x] == 0 ? nan : static_cast<float>(d[x]) * inv_scale;
    }
  }
  frame.sensor_id = "png:" + std::filesystem::path(rgb_path).filename().string();
  return frame;
}

Result<Eigen::Isometry3d> LoadViewpoint(const std::string& path) {
  SHERLOCK_ASSIGN_OR_RETURN(auto ini, ReadIniFile(path));
  double v[7];
  const char* keys[7] = {"translation.x", "translation.y", "translation.z", "rotation.x",
                         "rotation.y",    "rotation.z",    "rotation.w"};
  for (int i = 0; i < 7; ++i) {
    SHERLOCK_ASSIGN_OR_RETURN(v[i], ParseNumber(ini, keys[i], path));
  }
  Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  if (std::abs(q.norm() - 1.0) > 1e-3) {
    return InvalidArgument(path + ": rotation is not a unit quaternion (norm " +
                           std::to_string(q.norm()) + ")");
  }
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = q.normalized().toRotationMatrix();
  X_WC.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return X_WC;
}

Result<Intrinsics> LoadDataLoaderIntrinsics(const std::string& path) {
  SHERLOCK_ASSIGN_OR_RETURN(auto ini, ReadIniFile(path));
  Intrinsics k;
  SHERLOCK_ASSIGN_OR_RETURN(double width, ParseNumber(ini, "camera_info.width", path));
  SHERLOCK_ASSIGN_OR_RETURN(double height, ParseNumber(ini, "camera_info.height", path));
  k.width = static_cast<int>(width);
  k.height = static_cast<int>(height);
  auto it = ini.find("camera_info.matrix");
  if (it == ini.end()) return InvalidArgument(path + ": missing key 'camera_info.matrix'");
  std::vector<double> m;
  std::stringstream ss(it->second);
  std::string item;
  while (std::getline(ss, item, ',')) m.push_back(std::strtod(item.c_str(), nullptr));
  if (m.size() != 9 || !(m[0] > 0) || !(m[4] > 0)) {
    return InvalidArgument(path + ": 'camera_info.matrix' must be 9 numbers fx,0,cx,0,fy,cy,0,0,1");
  }
  k.fx = m[0];
  k.cx = m[2];
  k.fy = m[4];
  k.cy = m[5];
  if (k.width <= 0 || k.height <= 0) return InvalidArgument(path + ": image size must be positive");
  return k;
}

Result<Frame> LoadRoboSherlockFolder(const std::string& folder) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(folder)) return NotFound("folder '" + folder + "' not found");
  std::vector<std::string> stamps;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("rgb_", 0) == 0 && entry.path().extension() == ".png") {
      stamps.push_back(name.substr(4, name.size() - 8));
    }
  }
  if (stamps.empty()) return NotFound("no rgb_<stamp>.png in '" + folder + "'");
  std::sort(stamps.begin(), stamps.end());
  const std::string stamp = stamps.front();
  Intrinsics k;
  const fs::path ini = fs::path(folder) / "config_data_loader.ini";
  if (fs::exists(ini)) {
    SHERLOCK_ASSIGN_OR_RETURN(k, LoadDataLoaderIntrinsics(ini.string()));
  }
  SHERLOCK_ASSIGN_OR_RETURN(
      Frame frame,
      LoadPngPair((fs::path(folder) / ("rgb_" + stamp + ".png")).string(),
                  (fs::path(folder) / ("depth_" + stamp + ".png")).string(), k, 1000.0));
  const fs::path vp = fs::path(folder) / ("viewpoint_" + stamp + ".vp");
  if (fs::exists(vp)) {
    SHERLOCK_ASSIGN_OR_RETURN(Eigen::Isometry3d X_WC, LoadViewpoint(vp.string()));
    frame.X_WC = X_WC;
  }
  // The stamp is nanoseconds since the epoch in RoboSherlock's file names.
  frame.stamp_ns = std::strtoll(stamp.c_str(), nullptr, 10);
  frame.sensor_id = "robosherlock:" + stamp;
  return frame;
}

}  // namespace sherlock
