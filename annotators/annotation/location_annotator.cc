#include "annotators/annotation/location_annotator.h"

#include <limits>

#include "engine/cas/annotations.h"

namespace sherlock {

const AnnotatorDescriptor& LocationAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "Location",
      .doc = "the semantic-map region each hypothesis is on or in (needs the camera pose)",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_annotations = {"Pose", "Geometry"},
      .outputs = {{"Location", false, {}}},
      .capabilities = {"localization"},
      .parameters = {{"map", ParameterType::kString, std::string("maps/robosherlock-kitchen.yaml"),
                      "semantic map file, relative to the config folder"},
                     {"margin_m", ParameterType::kDouble, 0.03,
                      "regions are grown by this much for the test, metres"}},
      .cost_ms = 0.05,
  };
  return d;
}

LocationAnnotator::LocationAnnotator(const ParameterMap& params)
    : margin_m_(params.GetDouble("margin_m")) {
  auto map = LoadSemanticMap(params.GetString("map"));
  if (map.ok()) {
    map_ = std::move(map).value();
  } else {
    map_status_ = map.status().WithContext("Location");
  }
}

Status LocationAnnotator::Process(Cas& cas, const RunContext& /*context*/) {
  if (!map_status_.ok()) return map_status_;
  if (!cas.frame().X_WC) return Status::Ok();
  for (Hypothesis& hyp : cas.hypotheses()) {
    const Pose* pose = hyp.Get<Pose>();
    const Geometry* geometry = hyp.Get<Geometry>();
    const Cluster* cluster = hyp.Get<Cluster>();
    Eigen::Vector3d center_W, base_W;
    if (pose != nullptr && geometry != nullptr && pose->has_world) {
      center_W = pose->X_WO.translation();
      base_W = pose->X_WO * Eigen::Vector3d(0, 0, -0.5 * geometry->extent_m.z() + 0.02);
    } else if (cluster != nullptr && geometry == nullptr) {
      // No box (a drawer's handle below the counter top, a glass without depth inside): it is
      // where its generator put it, as the belief state places it (CandidatesFromCas), and it has
      // no base apart from that.
      center_W = base_W = *cas.frame().X_WC * cluster->centroid_C;
    } else {
      continue;
    }
    const MapRegion* best = nullptr;
    double best_volume = std::numeric_limits<double>::max();
    for (const MapRegion& region : map_.regions) {
      const Eigen::Vector3d& probe = region.relation == "in" ? center_W : base_W;
      if (!region.Contains(probe, margin_m_)) continue;
      const double volume = (region.max_W - region.min_W).prod();
      if (volume < best_volume) best_volume = volume, best = &region;
    }
    if (best == nullptr) continue;
    Location location;
    location.source = "Location";
    location.region = best->name;
    location.category = best->category;
    location.relation = best->relation;
    hyp.Add(std::move(location));
  }
  return Status::Ok();
}

}  // namespace sherlock
