#include "engine/belief/spatial_grid.h"

#include <algorithm>
#include <cmath>

namespace sherlock {

void SpatialGrid::Insert(int key, const Eigen::Vector3d& p_W) {
  cells_[CellKey(Index(p_W.x()), Index(p_W.y()))].push_back(key);
  ++size_;
}

void SpatialGrid::Remove(int key, const Eigen::Vector3d& p_W) {
  auto it = cells_.find(CellKey(Index(p_W.x()), Index(p_W.y())));
  if (it == cells_.end()) return;
  auto& keys = it->second;
  auto found = std::find(keys.begin(), keys.end(), key);
  if (found == keys.end()) return;
  *found = keys.back();
  keys.pop_back();
  --size_;
  if (keys.empty()) cells_.erase(it);
}

void SpatialGrid::Near(const Eigen::Vector3d& p_W, double radius_m, std::vector<int>* keys) const {
  InBox({p_W.x() - radius_m, p_W.y() - radius_m}, {p_W.x() + radius_m, p_W.y() + radius_m}, keys);
}

void SpatialGrid::InBox(const Eigen::Vector2d& lo_W, const Eigen::Vector2d& hi_W,
                        std::vector<int>* keys) const {
  const int64_t x0 = Index(lo_W.x()), x1 = Index(hi_W.x());
  const int64_t y0 = Index(lo_W.y()), y1 = Index(hi_W.y());
  // A huge box (a camera without pose looking far) visits the cells that exist instead.
  if ((x1 - x0 + 1) * (y1 - y0 + 1) > static_cast<int64_t>(cells_.size())) {
    for (const auto& [cell, cell_keys] : cells_) {
      const int64_t ix = cell >> 32;
      const int64_t iy = static_cast<int32_t>(cell & 0xffffffff);
      if (ix >= x0 && ix <= x1 && iy >= y0 && iy <= y1) {
        keys->insert(keys->end(), cell_keys.begin(), cell_keys.end());
      }
    }
    return;
  }
  for (int64_t ix = x0; ix <= x1; ++ix) {
    for (int64_t iy = y0; iy <= y1; ++iy) {
      auto it = cells_.find(CellKey(ix, iy));
      if (it != cells_.end()) keys->insert(keys->end(), it->second.begin(), it->second.end());
    }
  }
}

}  // namespace sherlock
