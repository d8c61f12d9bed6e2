#include "engine/sources/pcd_file.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <vector>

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

// PCL's reader trusts the header: it allocates what the header declares (in readHeader already)
// and some inconsistent headers (repeated or mismatched FIELDS/SIZE/TYPE/COUNT lines) make it
// write outside its buffers (found by tests/fuzz/pcd_fuzz). So the header is checked here first,
// strictly: each of VERSION? FIELDS SIZE TYPE COUNT? WIDTH HEIGHT VIEWPOINT? POINTS DATA once, in
// that order, with one entry per field, sizes 1/2/4/8 with types F (4/8), I or U, POINTS equal
// to WIDTH x HEIGHT, and a size the file can hold (even LZF packs at most about 100 bytes into
// one).
Status CheckHeader(const std::string& path) {
  const auto bad = [&](const std::string& what) {
    return DataLoss("'" + path + "' is not a readable PCD file (header: " + what + ")");
  };
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::string> order{"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                       "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  const std::set<std::string> optional{"VERSION", "COUNT", "VIEWPOINT"};
  std::map<std::string, std::vector<std::string>> values;
  size_t next = 0;
  std::string line;
  for (int i = 0; i < 64 && !values.count("DATA") && std::getline(in, line); ++i) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string key, word;
    words >> key;
    size_t at = next;
    while (at < order.size() && order[at] != key) ++at;
    if (at == order.size()) return bad("unexpected or repeated '" + key.substr(0, 16) + "'");
    for (size_t k = next; k < at; ++k) {
      if (!optional.count(order[k])) return bad("'" + order[k] + "' missing");
    }
    next = at + 1;
    while (words >> word) values[key].push_back(word);
  }
  if (!values.count("DATA")) return bad("no DATA line");
  // PCL goes on reading header lines after DATA for as long as they start with a keyword (by
  // prefix, comments and blank lines skipped), so a body that does would be read as a second
  // header: a crafted COUNT there kept its binary reader busy for half a minute (pcd_fuzz).
  for (int i = 0; i < 64 && std::getline(in, line); ++i) {
    if (line.empty() || line[0] == '#') continue;
    for (const char* keyword : {"VERSION", "FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT", "WIDTH",
                                "HEIGHT", "VIEWPOINT", "POINTS", "DATA"}) {
      if (line.rfind(keyword, 0) == 0) return bad("a header line after DATA");
    }
    break;
  }
  const size_t fields = values["FIELDS"].size();
  if (fields == 0 || fields > 64 || values["SIZE"].size() != fields ||
      values["TYPE"].size() != fields ||
      (values.count("COUNT") && values["COUNT"].size() != fields)) {
    return bad("FIELDS, SIZE, TYPE and COUNT disagree");
  }
  const auto number = [](const std::string& w, double& v) {
    char* end = nullptr;
    v = std::strtod(w.c_str(), &end);
    return end != w.c_str() && *end == '\0' && v >= 0 && v == std::floor(v);
  };
  double step = 0;
  for (size_t f = 0; f < fields; ++f) {
    double size = 0, count = 1;
    const std::string& type = values["TYPE"][f];
    if (!number(values["SIZE"][f], size) ||
        (values.count("COUNT") && (!number(values["COUNT"][f], count) || count < 1)) ||
        !(size == 1 || size == 2 || size == 4 || size == 8) ||
        !(type == "I" || type == "U" || (type == "F" && size >= 4))) {
      return bad("field '" + values["FIELDS"][f].substr(0, 16) + "' has a bad size, type or count");
    }
    step += size * count;
  }
  double width = 0, height = 0, points = 0;
  if (values["WIDTH"].size() != 1 || values["HEIGHT"].size() != 1 || values["POINTS"].size() != 1 ||
      !number(values["WIDTH"][0], width) || !number(values["HEIGHT"][0], height) ||
      !number(values["POINTS"][0], points) || points != width * height || points == 0) {
    return bad("WIDTH x HEIGHT must equal POINTS");
  }
  const double file_bytes = static_cast<double>(std::filesystem::file_size(path));
  if (points * step > 256.0 * file_bytes + 4096.0 || points * step > 1024.0 * 1024 * 1024) {
    return bad("more points than the file can hold");
  }
  const std::string& data = values["DATA"].empty() ? std::string() : values["DATA"][0];
  if (values["DATA"].size() != 1 ||
      !(data == "ascii" || data == "binary" || data == "binary_compressed")) {
    return bad("DATA must be ascii, binary or binary_compressed");
  }
  return Status::Ok();
}

}  // namespace

Result<Frame> LoadPcdFrame(const std::string& path) {
  if (!std::filesystem::exists(path)) return NotFound("PCD file '" + path + "' not found");
  SHERLOCK_RETURN_IF_ERROR(CheckHeader(path));
  pcl::PCLPointCloud2 cloud;
  pcl::PCDReader reader;
  // PCL prints its own complaints to stderr; the Status below is what callers see.
  // The header first: PCL 1.13's read() dereferences null on a file whose header declares no
  // points or no fields (an empty file does), and both throw on some malformed headers (found
  // by tests/fuzz/pcd_fuzz): PCL's exceptions become a DataLoss here, at the library boundary.
  try {
    pcl::PCLPointCloud2 header;
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    int version = 0, type = 0;
    unsigned int data_index = 0;
    if (reader.readHeader(path, header, origin, orientation, version, type, data_index) < 0 ||
        header.fields.empty() || static_cast<size_t>(header.width) * header.height == 0) {
      return DataLoss("'" + path + "' is not a readable PCD file (no header, fields or points)");
    }
    if (reader.read(path, cloud) < 0) {
      return DataLoss("'" + path + "' is not a readable PCD file (corrupt or truncated)");
    }
  } catch (const std::exception& e) {
    return DataLoss("'" + path + "' is not a readable PCD file (" + e.what() + ")");
  }
  if (cloud.height <= 1) {
    return InvalidArgument("'" + path + "' is not organized (height " +
                           std::to_string(cloud.height) + "); an organized RGB-D cloud is needed");
  }
  const size_t count = static_cast<size_t>(cloud.width) * cloud.height;
  if (cloud.point_step == 0 || count > cloud.data.size() / cloud.point_step) {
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
  // Each field is read as 4 bytes: it must be a 4-byte type lying inside the point (a header
  // can claim anything; found by tests/fuzz/pcd_fuzz).
  const auto four_bytes = [&](const pcl::PCLPointField* f) {
    const bool size4 = f->datatype == pcl::PCLPointField::FLOAT32 ||
                       f->datatype == pcl::PCLPointField::INT32 ||
                       f->datatype == pcl::PCLPointField::UINT32;
    return size4 && f->count >= 1 && static_cast<size_t>(f->offset) + 4 <= cloud.point_step;
  };
  if (fy->datatype != pcl::PCLPointField::FLOAT32 || !four_bytes(fx) || !four_bytes(fy) ||
      !four_bytes(fz) || !four_bytes(frgb) || (flabel != nullptr && !four_bytes(flabel))) {
    return InvalidArgument("'" + path +
                           "': x, y, z (float), rgb and label must be 4-byte fields inside each "
                           "point");
  }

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
