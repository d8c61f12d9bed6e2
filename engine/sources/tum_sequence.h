#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/sources/frame_source.h"

namespace sherlock {

/// One associated pair of a TUM RGB-D sequence.
struct TumEntry {
  int64_t rgb_stamp_ns = 0;  // exact, from the stamp's digits
  double rgb_stamp_s = 0;
  std::string rgb_path;
  double depth_stamp_s = 0;
  std::string depth_path;
  std::optional<Eigen::Isometry3d> X_WC;  // from groundtruth.txt, when it has a nearby stamp
};

/// Reads a sequence in the TUM RGB-D layout: `rgb.txt` and `depth.txt` list "stamp path" lines
/// ('#' starts a comment; stamps in seconds), depth PNGs hold 5000 units per metre. Each colour
/// image is paired with the depth image nearest in time, if within `max_stamp_gap_s`; colour
/// images without one are skipped. An optional `groundtruth.txt` ("stamp tx ty tz qx qy qz qw")
/// gives X_WC by nearest stamp. Frames are stamped with the colour image's time.
/// Thread-safety: not thread-safe; one consumer calls Next().
class TumSequenceSource final : public FrameSource {
 public:
  /// Reads the index files of `folder`. Errors name the folder or the file and line.
  /// `intrinsics` default to the TUM/ROS default (fx = fy = 525, cx = 319.5, cy = 239.5).
  static Result<std::unique_ptr<TumSequenceSource>> Open(const std::string& folder,
                                                         const Intrinsics& intrinsics = {},
                                                         double max_stamp_gap_s = 0.02);

  /// The next frame; OutOfRange after the last; errors of a bad image name its file.
  Result<std::shared_ptr<const Frame>> Next() override;
  std::string Describe() const override;

  const std::vector<TumEntry>& entries() const { return entries_; }

 private:
  TumSequenceSource(std::string folder, Intrinsics intrinsics, std::vector<TumEntry> entries)
      : folder_(std::move(folder)), intrinsics_(intrinsics), entries_(std::move(entries)) {}

  std::string folder_;
  Intrinsics intrinsics_;
  std::vector<TumEntry> entries_;
  size_t next_ = 0;
};

/// True when `folder` has the TUM layout (rgb.txt and depth.txt).
bool IsTumFolder(const std::string& folder);

}  // namespace sherlock
