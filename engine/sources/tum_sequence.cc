#include "engine/sources/tum_sequence.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/sources/png_pair.h"

namespace sherlock {
namespace {

constexpr double kTumDepthScale = 5000.0;

struct Stamped {
  int64_t stamp_ns = 0;
  double stamp_s = 0;
  std::vector<std::string> fields;
};

// Nanoseconds of a decimal stamp in seconds, without the rounding of a double.
int64_t StampNs(const std::string& stamp) {
  const size_t dot = stamp.find('.');
  const int64_t seconds = std::strtoll(stamp.substr(0, dot).c_str(), nullptr, 10);
  std::string fraction = dot == std::string::npos ? "" : stamp.substr(dot + 1);
  fraction = (fraction + "000000000").substr(0, 9);
  return seconds * 1'000'000'000 + std::strtoll(fraction.c_str(), nullptr, 10);
}

// The non-comment lines of a TUM index file, each as a stamp and the rest of its fields.
Result<std::vector<Stamped>> ReadIndex(const std::string& path, size_t fields_after_stamp) {
  std::ifstream in(path);
  if (!in) return NotFound("TUM index '" + path + "' not found");
  std::vector<Stamped> out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    Stamped s;
    std::string stamp;
    if (!(fields >> stamp)) continue;  // blank or comment
    char* end = nullptr;
    s.stamp_s = std::strtod(stamp.c_str(), &end);
    s.stamp_ns = StampNs(stamp);
    std::string f;
    while (fields >> f) s.fields.push_back(f);
    if (*end != '\0' || !std::isfinite(s.stamp_s) || s.fields.size() != fields_after_stamp) {
      return InvalidArgument(path + ":" + std::to_string(line_no) + ": expected a stamp and " +
                             std::to_string(fields_after_stamp) + " field(s), got '" + line + "'");
    }
    out.push_back(std::move(s));
  }
  std::sort(out.begin(), out.end(),
            [](const Stamped& a, const Stamped& b) { return a.stamp_s < b.stamp_s; });
  return out;
}

// Index of the entry of `sorted` nearest in time to `stamp_s`, or -1 if none within `gap_s`.
int Nearest(const std::vector<Stamped>& sorted, double stamp_s, double gap_s) {
  auto it = std::lower_bound(sorted.begin(), sorted.end(), stamp_s,
                             [](const Stamped& s, double t) { return s.stamp_s < t; });
  int best = -1;
  double best_gap = gap_s;
  for (auto c : {it, it == sorted.begin() ? it : it - 1}) {
    if (c == sorted.end()) continue;
    const double g = std::abs(c->stamp_s - stamp_s);
    if (g <= best_gap) best_gap = g, best = static_cast<int>(c - sorted.begin());
  }
  return best;
}

}  // namespace

bool IsTumFolder(const std::string& folder) {
  namespace fs = std::filesystem;
  return fs::is_regular_file(fs::path(folder) / "rgb.txt") &&
         fs::is_regular_file(fs::path(folder) / "depth.txt");
}

Result<std::unique_ptr<TumSequenceSource>> TumSequenceSource::Open(const std::string& folder,
                                                                   const Intrinsics& intrinsics,
                                                                   double max_stamp_gap_s) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(folder)) return NotFound("TUM folder '" + folder + "' not found");
  const fs::path dir(folder);
  SHERLOCK_ASSIGN_OR_RETURN(auto rgb, ReadIndex((dir / "rgb.txt").string(), 1));
  SHERLOCK_ASSIGN_OR_RETURN(auto depth, ReadIndex((dir / "depth.txt").string(), 1));
  std::vector<Stamped> truth;
  if (fs::exists(dir / "groundtruth.txt")) {
    SHERLOCK_ASSIGN_OR_RETURN(truth, ReadIndex((dir / "groundtruth.txt").string(), 7));
  }
  std::vector<TumEntry> entries;
  for (const Stamped& r : rgb) {
    const int d = Nearest(depth, r.stamp_s, max_stamp_gap_s);
    if (d < 0) continue;
    TumEntry e{r.stamp_ns,
               r.stamp_s,
               (dir / r.fields[0]).string(),
               depth[d].stamp_s,
               (dir / depth[d].fields[0]).string(),
               std::nullopt};
    if (const int t = Nearest(truth, r.stamp_s, max_stamp_gap_s); t >= 0) {
      double v[7];
      for (int i = 0; i < 7; ++i) v[i] = std::strtod(truth[t].fields[i].c_str(), nullptr);
      Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
      X_WC.linear() = Eigen::Quaterniond(v[6], v[3], v[4], v[5]).normalized().toRotationMatrix();
      X_WC.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
      e.X_WC = X_WC;
    }
    entries.push_back(std::move(e));
  }
  if (entries.empty()) {
    return InvalidArgument("TUM folder '" + folder +
                           "': no colour image has a depth image within " +
                           std::to_string(max_stamp_gap_s) + " s");
  }
  return std::unique_ptr<TumSequenceSource>(
      new TumSequenceSource(folder, intrinsics, std::move(entries)));
}

Result<std::shared_ptr<const Frame>> TumSequenceSource::Next() {
  if (next_ >= entries_.size()) {
    return OutOfRange("TUM sequence '" + folder_ + "' ended after " +
                      std::to_string(entries_.size()) + " frames");
  }
  const TumEntry& e = entries_[next_++];
  SHERLOCK_ASSIGN_OR_RETURN(Frame frame,
                            LoadPngPair(e.rgb_path, e.depth_path, intrinsics_, kTumDepthScale));
  frame.stamp_ns = e.rgb_stamp_ns;
  frame.X_WC = e.X_WC;
  frame.sensor_id = "tum:" + std::filesystem::path(folder_).filename().string();
  return std::make_shared<const Frame>(std::move(frame));
}

std::string TumSequenceSource::Describe() const { return "TUM sequence " + folder_; }

}  // namespace sherlock
