#pragma once

#include <map>
#include <optional>
#include <vector>

#include "engine/annotator/registry.h"
#include "engine/base/result.h"
#include "engine/cas/annotations.h"
#include "engine/cas/cas.h"
#include "engine/pipeline/executor.h"
#include "kb/planning/plan.h"

namespace sherlock {

/// How far the top of a believed object is widened on each side for a region search, metres:
/// a tube leans or a believed box is a little small, and what stands in it is still looked at.
inline constexpr double kRegionWideningM = 0.02;

/// The support a region search hands its generator: the top face of the believed box of
/// `region`, widened by kRegionWideningM on each side, as a plane in the camera frame of `cas`
/// (upwards as `planes`' up). Null when the region has no box or the frame no camera pose.
std::optional<SupportPlane> RegionTop(const kb::RegionRestriction& region, const Cas& cas,
                                      const SupportPlanes& planes);

/// The parameters a generator gets for a region search: `params` with those the descriptor
/// declares set for small things standing in or on a container (a cluster of a few hundred
/// pixels is an object, small parts are not joined to their neighbours, nothing rising above
/// the top is furniture).
std::map<std::string, ParameterValue> RegionParameters(
    const AnnotatorDescriptor& descriptor, std::map<std::string, ParameterValue> params);

/// Searches the regions of `plan`'s hypothesis generators in `cas` (a planned run's copy of the
/// latest Cas, whose continuous views are there): each generator with regions runs again once
/// per region that has a box, with RegionParameters and the region's top as its only support.
/// What it finds is appended to `cas`'s hypotheses, standing on the region's top (appended to
/// `cas`'s planes view, after the frame's supports, for the describers after it), unless a
/// hypothesis already there is the same region of pixels (more than half of their union in both). A
/// hypothesis of `cas` that the found ones cover for more than half of its pixels (three tubes
/// joined into one cluster) is dropped: the found ones are its parts. A found one mostly within a
/// hypothesis that stays is dropped as that object's part (a piece of the bowl on the plate),
/// unless that hypothesis lies mostly below the region's top (the rack's cluster that took in
/// tubes). Everything else is kept, so that the search is widened, never narrowed (the knife beside
/// the plate stays). `already_run` are the descriptors whose outputs `cas` holds; the steps'
/// reports go to `report`. Returns the index in the new hypothesis list of the first hypothesis
/// that was at or after `first_new` before (the hypotheses the describers have yet to describe).
/// Fails when a generator cannot be built for its region.
Result<size_t> SearchRegions(const Registry& registry, Executor& executor, const kb::Plan& plan,
                             const std::vector<const AnnotatorDescriptor*>& already_run, Cas& cas,
                             size_t first_new, FrameReport& report);

/// True when a step of `plan` has a region with a box to search.
bool HasRegionToSearch(const kb::Plan& plan);

}  // namespace sherlock
