#pragma once

#include <string>
#include <utility>
#include <vector>

#include "engine/base/result.h"
#include "engine/cas/cas.h"
#include "server/service/snapshot_service.h"

namespace sherlock {

/// The label drawn for a hypothesis: its believed object's id ("#obj-3", or "h<n>" when the
/// belief state has not assigned it) and its class, colour, shape and size words.
std::string SnapshotLabel(const Hypothesis& hypothesis, const std::string& object_id);

/// Draws every hypothesis of `cas` on its frame's colour image (the region's outline, its
/// bounding box and its label, one colour per hypothesis) and encodes it as PNG.
/// `assignments` maps hypothesis ids to believed object ids (as the belief state's update gives
/// them). A frame without colour is drawn on black.
Result<SnapshotImage> RenderSnapshot(const Cas& cas,
                                     const std::vector<std::pair<int, std::string>>& assignments);

}  // namespace sherlock
