#pragma once

#include <string>

#include "engine/base/result.h"
#include "engine/frame/frame.h"

namespace sherlock {

/// Loads an organized PCD file (fields x y z with rgb or rgba; ascii, binary or
/// binary_compressed) through PCL's reader as a Frame. Depth is each point's z; the intrinsics are
/// recovered from the points (least squares of u = fx x/z + cx, v = fy y/z + cy). A `label` field,
/// when present, becomes the frame's ground-truth label image. Errors name the file and the
/// problem (missing, truncated, unorganized, missing fields).
Result<Frame> LoadPcdFrame(const std::string& path);

}  // namespace sherlock
