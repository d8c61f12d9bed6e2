#pragma once

#include <optional>
#include <string>

#include "engine/base/result.h"
#include "engine/frame/frame.h"

namespace sherlock {

/// Loads an RGB PNG (8-bit, 3 channels) and a registered 16-bit depth PNG (`depth_scale` units per
/// metre: 1000 for millimetres, 5000 for TUM; 0 = invalid). Errors name the file and what is wrong.
Result<Frame> LoadPngPair(const std::string& rgb_path, const std::string& depth_path,
                          const Intrinsics& intrinsics, double depth_scale = 1000.0);

/// Reads a RoboSherlock viewpoint file (.vp: [translation] x y z, [rotation] x y z w): X_WC.
Result<Eigen::Isometry3d> LoadViewpoint(const std::string& path);

/// Reads a RoboSherlock data-loader config (config_data_loader.ini: [camera_info] width, height,
/// matrix=fx,0,cx,0,fy,cy,0,0,1).
Result<Intrinsics> LoadDataLoaderIntrinsics(const std::string& path);

/// Loads a folder laid out like ../shared/data/robosherlock-sample: rgb_<stamp>.png,
/// depth_<stamp>.png (mm), optional viewpoint_<stamp>.vp and config_data_loader.ini. The first
/// stamp in the folder is taken.
Result<Frame> LoadRoboSherlockFolder(const std::string& folder);

}  // namespace sherlock
