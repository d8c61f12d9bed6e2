#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace sherlock {

/// A uniform hash grid over the world's x-y plane holding small integer keys (object slots), so
/// that the objects near a point are found without scanning all of them.
/// Thread-safety: none; owned by the belief state's loop thread.
class SpatialGrid {
 public:
  /// REQUIRES: cell_m > 0.
  explicit SpatialGrid(double cell_m) : cell_m_(cell_m) {}

  void Insert(int key, const Eigen::Vector3d& p_W);
  /// REQUIRES: `key` was inserted at `p_W` (the same point).
  void Remove(int key, const Eigen::Vector3d& p_W);
  /// Every key whose point may lie within `radius_m` of `p_W` (x-y only, a superset: the caller
  /// checks the distance).
  void Near(const Eigen::Vector3d& p_W, double radius_m, std::vector<int>* keys) const;
  /// Every key in the x-y rectangle [lo, hi] (a superset by up to one cell).
  void InBox(const Eigen::Vector2d& lo_W, const Eigen::Vector2d& hi_W,
             std::vector<int>* keys) const;
  size_t size() const { return size_; }

 private:
  int64_t CellKey(int64_t ix, int64_t iy) const { return (ix << 32) ^ (iy & 0xffffffff); }
  int64_t Index(double v) const { return static_cast<int64_t>(std::floor(v / cell_m_)); }

  double cell_m_;
  size_t size_ = 0;
  std::unordered_map<int64_t, std::vector<int>> cells_;
};

}  // namespace sherlock
