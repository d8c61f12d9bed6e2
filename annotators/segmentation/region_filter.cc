#include "annotators/segmentation/region_filter.h"

#include <sstream>

#include "engine/cas/annotations.h"

namespace sherlock {

const AnnotatorDescriptor& RegionFilterAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "RegionFilter",
      .doc = "keeps only the hypotheses inside named regions of the semantic map",
      .kind = AnnotatorKind::kHypothesisGenerator,
      .per_hypothesis = true,
      .input_annotations = {"Cluster"},
      .outputs = {},
      .capabilities = {"localization"},
      .parameters = {{"map", ParameterType::kString, std::string("maps/robosherlock-kitchen.yaml"),
                      "semantic map file, relative to the config folder"},
                     {"regions", ParameterType::kString, std::string(""),
                      "comma-separated region names to keep; empty keeps every region"},
                     {"margin_m", ParameterType::kDouble, 0.05,
                      "regions are grown by this much for the test, metres"}},
      .cost_ms = 0.05,
  };
  return d;
}

RegionFilterAnnotator::RegionFilterAnnotator(const ParameterMap& params)
    : margin_m_(params.GetDouble("margin_m")) {
  auto map = LoadSemanticMap(params.GetString("map"));
  if (!map.ok()) {
    status_ = map.status().WithContext("RegionFilter");
    return;
  }
  const std::string& names = params.GetString("regions");
  if (names.empty()) {
    regions_ = map->regions;
    return;
  }
  std::stringstream list(names);
  std::string name;
  while (std::getline(list, name, ',')) {
    const MapRegion* region = map->Find(name);
    if (region == nullptr) {
      status_ = InvalidArgument("RegionFilter: region '" + name + "' is not in the map");
      return;
    }
    regions_.push_back(*region);
  }
}

Status RegionFilterAnnotator::Process(Cas& cas, const RunContext& /*context*/) {
  if (!status_.ok()) return status_;
  if (!cas.frame().X_WC) return Status::Ok();
  const Eigen::Isometry3d& X_WC = *cas.frame().X_WC;
  std::vector<Hypothesis> kept;
  for (Hypothesis& hyp : cas.hypotheses()) {
    const Cluster* cluster = hyp.Get<Cluster>();
    if (cluster == nullptr) continue;
    const Eigen::Vector3d p_W = X_WC * cluster->centroid_C;
    for (const MapRegion& region : regions_) {
      if (region.Contains(p_W, margin_m_)) {
        kept.push_back(std::move(hyp));
        break;
      }
    }
  }
  cas.hypotheses().clear();
  for (Hypothesis& old : kept) {
    std::vector<int32_t> pixels = old.pixels();
    Hypothesis& hyp = cas.AddHypothesis(std::move(pixels));
    hyp.annotations() = old.annotations();
  }
  return Status::Ok();
}

}  // namespace sherlock
