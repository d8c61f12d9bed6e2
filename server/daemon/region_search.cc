#include "server/daemon/region_search.h"

#include <algorithm>
#include <cmath>

#include "engine/annotator/makes_hypotheses.h"
#include "engine/cas/annotations.h"
#include "engine/cas/type_system.h"
#include "engine/cas/views.h"
#include "engine/pipeline/pipeline.h"

namespace sherlock {
namespace {

// Two hypotheses are one region of pixels when their overlap is more than this share of their
// union; a hypothesis is split by the found ones when they cover more than this share of it.
constexpr double kSameShare = 0.5;

bool HasBox(const kb::RegionRestriction& r) {
  return r.X_WO.has_value() && r.extent_m.minCoeff() > 0;
}

// The believed box in the camera frame: its centre, the axis of its own closest to world up
// (pointing up) and the two others, with the half sizes along them.
struct BoxInCamera {
  Eigen::Vector3d center_C, up_C, u_C;
  double half_up = 0, half_u = 0, half_v = 0;
};

std::optional<BoxInCamera> BoxOf(const kb::RegionRestriction& region, const Cas& cas,
                                 const SupportPlanes& planes) {
  if (!HasBox(region) || !cas.frame().X_WC) return std::nullopt;
  const Eigen::Isometry3d X_CO = cas.frame().X_WC->inverse() * *region.X_WO;
  const Eigen::Vector3d up_C = planes.up_C.cast<double>().normalized();
  int k = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(X_CO.linear().col(i).dot(up_C)) > std::abs(X_CO.linear().col(k).dot(up_C))) k = i;
  }
  BoxInCamera box;
  box.center_C = X_CO.translation();
  box.up_C = X_CO.linear().col(k);
  if (box.up_C.dot(up_C) < 0) box.up_C = -box.up_C;
  const int u = (k + 1) % 3, v = (k + 2) % 3;
  box.u_C = (X_CO.linear().col(u) - X_CO.linear().col(u).dot(box.up_C) * box.up_C).normalized();
  box.half_up = region.extent_m[k] / 2;
  box.half_u = region.extent_m[u] / 2;
  box.half_v = region.extent_m[v] / 2;
  return box;
}

// `h` with its Cluster (if any) standing on support `support` of the run's planes, as number
// `id`.
Hypothesis OnSupport(const Hypothesis& h, int support, int id) {
  Hypothesis out(id, h.pixels(), h.roi());
  const int cluster_type = AnnotationTypeId<Cluster>();
  for (int t = 0; t < static_cast<int>(TypeSystem::Global().annotation_count()); ++t) {
    for (const auto& a : h.annotations().Of(t)) {
      if (t != cluster_type) {
        out.annotations().AddShared(a, t);
        continue;
      }
      Cluster moved = *static_cast<const Cluster*>(a.get());
      moved.support_index = support;
      out.Add(std::move(moved));
    }
  }
  return out;
}

size_t Overlap(const std::vector<int32_t>& a, const std::vector<int32_t>& b) {
  size_t n = 0;
  for (size_t i = 0, j = 0; i < a.size() && j < b.size();) {
    if (a[i] < b[j]) {
      ++i;
    } else if (b[j] < a[i]) {
      ++j;
    } else {
      ++n, ++i, ++j;
    }
  }
  return n;
}

bool SameRegion(const Hypothesis& a, const Hypothesis& b) {
  const size_t common = Overlap(a.pixels(), b.pixels());
  const size_t either = a.pixels().size() + b.pixels().size() - common;
  return either > 0 && static_cast<double>(common) > kSameShare * static_cast<double>(either);
}

// A hypothesis a region search found, with the top of the region it was found above.
struct Found {
  Hypothesis hyp;
  SupportPlane region_top;
};

// Per hypothesis of `before`: whether the found ones cover more than kSameShare of its pixels
// (it is their union: three tubes the whole-frame search joined).
std::vector<char> SplitByFound(const std::vector<Hypothesis>& before,
                               const std::vector<Found>& found) {
  std::vector<char> mask;
  for (const Found& f : found) {
    for (int32_t i : f.hyp.pixels()) {
      if (static_cast<size_t>(i) >= mask.size()) mask.resize(i + 1, 0);
      mask[i] = 1;
    }
  }
  std::vector<char> split(before.size(), 0);
  for (size_t k = 0; k < before.size(); ++k) {
    size_t covered = 0;
    for (int32_t i : before[k].pixels()) {
      if (static_cast<size_t>(i) < mask.size() && mask[i]) ++covered;
    }
    split[k] =
        !before[k].pixels().empty() &&
        static_cast<double>(covered) > kSameShare * static_cast<double>(before[k].pixels().size());
  }
  return split;
}

// Whether more than kSameShare of `part`'s pixels are pixels of `whole`.
bool MostlyWithin(const Hypothesis& part, const Hypothesis& whole) {
  return static_cast<double>(Overlap(part.pixels(), whole.pixels())) >
         kSameShare * static_cast<double>(part.pixels().size());
}

// Whether `h` is mostly below the region's top: the container's own body, not another object
// standing on it.
bool IsContainer(const Hypothesis& h, const SupportPlane& region_top, const OrganizedCloud& cloud) {
  size_t valid = 0, below = 0;
  for (int32_t i : h.pixels()) {
    const Eigen::Vector3f& p = cloud.points_C[i];
    if (!OrganizedCloud::Valid(p)) continue;
    ++valid;
    if (region_top.HeightOf(p) < 0.f) ++below;
  }
  return valid > 0 && static_cast<double>(below) > kSameShare * static_cast<double>(valid);
}

// Whether the found parts of `whole` are separate objects: two or more of them, and no pixel of
// one within kApartPixels of another's. The whole-frame search may join things standing apart
// (tubes above their rack's top, 2.4 cm between them); the pieces a finer search cuts one object
// into (the bowl on the plate, cut at its creases) touch.
constexpr int kApartPixels = 2;

bool FoundApart(const Hypothesis& whole, const std::vector<Found>& found,
                const OrganizedCloud& cloud) {
  std::vector<int> label(static_cast<size_t>(cloud.width) * cloud.height, -1);
  std::vector<int> parts;
  for (size_t f = 0; f < found.size(); ++f) {
    if (!MostlyWithin(found[f].hyp, whole)) continue;
    parts.push_back(static_cast<int>(f));
    for (int32_t i : found[f].hyp.pixels()) label[i] = static_cast<int>(f);
  }
  if (parts.size() < 2) return false;
  for (int f : parts) {
    for (int32_t i : found[f].hyp.pixels()) {
      const int x = i % cloud.width, y = i / cloud.width;
      for (int dy = -kApartPixels; dy <= kApartPixels; ++dy) {
        for (int dx = -kApartPixels; dx <= kApartPixels; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= cloud.width || ny >= cloud.height) continue;
          const int other = label[static_cast<size_t>(ny) * cloud.width + nx];
          if (other >= 0 && other != f) return false;
        }
      }
    }
  }
  return true;
}

// Whether `h` is the container of one of `found`: it overlaps a find and is mostly below that
// find's region top (the rack, with the tubes found on it).
bool ContainsAFind(const Hypothesis& h, const std::vector<Found>& found,
                   const OrganizedCloud& cloud) {
  return std::any_of(found.begin(), found.end(), [&](const Found& f) {
    return Overlap(f.hyp.pixels(), h.pixels()) > 0 && IsContainer(h, f.region_top, cloud);
  });
}

// `container` without the pixels of the finds that overlap it (the rack without the tube that
// was joined to it through its top), as hypothesis `id` with only its Cluster (its centroid that
// of what is left), to be described again; nullopt when no find overlaps it or nothing of it with
// depth is left.
std::optional<Hypothesis> WithoutFound(const Hypothesis& container, const std::vector<Found>& found,
                                       const OrganizedCloud& cloud, int id) {
  std::vector<char> taken(static_cast<size_t>(cloud.width) * cloud.height, 0);
  bool any = false;
  for (const Found& f : found) {
    if (Overlap(f.hyp.pixels(), container.pixels()) == 0) continue;
    for (int32_t i : f.hyp.pixels()) taken[i] = 1;
    any = true;
  }
  if (!any) return std::nullopt;
  std::vector<int32_t> kept;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int valid = 0, x0 = cloud.width, y0 = cloud.height, x1 = -1, y1 = -1;
  for (int32_t i : container.pixels()) {
    if (taken[i]) continue;
    kept.push_back(i);
    const int x = i % cloud.width, y = i / cloud.width;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    const Eigen::Vector3f& p = cloud.points_C[i];
    if (OrganizedCloud::Valid(p)) sum += p.cast<double>(), ++valid;
  }
  if (kept.size() == container.pixels().size() || valid == 0) return std::nullopt;
  const Cluster* had = container.Get<Cluster>();
  Cluster cluster = had != nullptr ? *had : Cluster{};
  cluster.centroid_C = sum / valid;
  Hypothesis out(id, std::move(kept), Roi{x0, y0, x1 - x0 + 1, y1 - y0 + 1});
  out.Add(std::move(cluster));
  return out;
}

// The step of `plan`'s pipeline for `annotator`, with the parameters the plan gives it.
StepSpec StepOf(const kb::Plan& plan, const std::string& annotator) {
  for (const StepSpec& s : plan.ToPipelineSpec("region").steps) {
    if (s.annotator == annotator) return s;
  }
  return {annotator, {}};
}

}  // namespace

std::optional<SupportPlane> RegionTop(const kb::RegionRestriction& region, const Cas& cas,
                                      const SupportPlanes& planes) {
  const std::optional<BoxInCamera> box = BoxOf(region, cas, planes);
  if (!box) return std::nullopt;
  SupportPlane top;
  top.normal_C = box->up_C.cast<float>();
  top.centroid_C = (box->center_C + box->half_up * box->up_C).cast<float>();
  top.offset_m = -top.normal_C.dot(top.centroid_C);
  top.axis_u_C = box->u_C.cast<float>();
  top.axis_v_C = top.normal_C.cross(top.axis_u_C);
  const float a = static_cast<float>(box->half_u + kRegionWideningM),
              b = static_cast<float>(box->half_v + kRegionWideningM);
  top.hull_uv_m = {{-a, -b}, {a, -b}, {a, b}, {-a, b}};
  return top;
}

std::map<std::string, ParameterValue> RegionParameters(
    const AnnotatorDescriptor& descriptor, std::map<std::string, ParameterValue> params) {
  // Tubes stand 1.6 cm wide in their rack: a few hundred pixels each at a metre, a few
  // centimetres apart. The whole-frame defaults drop such clusters, absorb them into a nearby
  // larger part as fragments, or take what rises through a top for a panel. Crease merging
  // stays: a bowl on a plate is one object, not its concave faces.
  static const std::map<std::string, ParameterValue> kSmallThings = {
      {"min_points", int64_t{40}},
      {"fragment_points", int64_t{20}},
      {"furniture_boundary_share", 1.0},
  };
  for (const ParameterSpec& p : descriptor.parameters) {
    const auto it = kSmallThings.find(p.name);
    if (it != kSmallThings.end() && it->second.index() == p.default_value.index()) {
      params[p.name] = it->second;
    }
  }
  return params;
}

Result<size_t> SearchRegions(const Registry& registry, Executor& executor, const kb::Plan& plan,
                             const std::vector<const AnnotatorDescriptor*>& already_run, Cas& cas,
                             size_t first_new, FrameReport& report) {
  const auto planes = cas.View<SupportPlanes>(kPlanesView);
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  if (planes == nullptr || cloud == nullptr) return first_new;
  std::vector<Found> found;
  std::vector<SupportPlane> tops;  // the regions' tops, after the frame's supports
  for (const kb::PlannedStep& step : plan.steps) {
    const AnnotatorDescriptor* d = registry.Find(step.annotator);
    if (d == nullptr || !MakesHypotheses(*d) || step.regions.empty()) continue;
    StepSpec spec = StepOf(plan, step.annotator);
    spec.params = RegionParameters(*d, std::move(spec.params));
    const PipelineSpec one{"region search of " + step.annotator, {spec}};
    auto pipeline = Pipeline::Build(registry, one, already_run);
    if (!pipeline.ok()) return pipeline.status().WithContext(one.name);
    for (const kb::RegionRestriction& region : step.regions) {
      const std::optional<SupportPlane> top = RegionTop(region, cas, *planes);
      if (!top) continue;
      auto only_top = std::make_shared<SupportPlanes>(*planes);
      only_top->planes = {*top};
      Cas search(cas);
      search.hypotheses().clear();
      search.SetView<SupportPlanes>(kPlanesView, std::move(only_top));
      const FrameReport searched = executor.Run(*pipeline, search);
      report.steps.insert(report.steps.end(), searched.steps.begin(), searched.steps.end());
      report.total_ms += searched.total_ms;
      // What is found there stands on the region's top: the describers measure a tube from
      // the rack's top, not from the bench under the rack.
      const int support = static_cast<int>(planes->planes.size() + tops.size());
      tops.push_back(*top);
      for (const Hypothesis& h : search.hypotheses()) {
        // (Finds that repeat a hypothesis of the frame are dropped below, once it is known
        // which hypotheses are split: one of two tubes joined above the rack is most of them.)
        const bool known = std::any_of(found.begin(), found.end(),
                                       [&](const Found& f) { return SameRegion(f.hyp, h); });
        if (!known) found.push_back({OnSupport(h, support, 0), *top});
      }
    }
  }
  if (found.empty()) return first_new;
  const std::vector<Hypothesis>& before = cas.hypotheses();
  std::vector<char> split = SplitByFound(before, found);
  // Only a container is split into what was found in it (the rack the whole-frame search joined
  // with its tubes), or a hypothesis the finer search found to be separate objects (tubes joined
  // above the rack's top); an object standing on the region's top (the bowl on the plate) stays
  // whole, and what the finer search found of it are its fragments.
  for (size_t i = 0; i < before.size(); ++i) {
    if (!split[i]) continue;
    split[i] = ContainsAFind(before[i], found, *cloud) || FoundApart(before[i], found, *cloud);
  }
  // A found part of a hypothesis that stays whole is that object's part (a fragment of the bowl
  // on the plate), unless the hypothesis is the container itself (the rack with its tubes).
  // A find that repeats a hypothesis that stays is that hypothesis.
  std::erase_if(found, [&](const Found& f) {
    for (size_t i = 0; i < before.size(); ++i) {
      if (split[i]) continue;
      if (SameRegion(f.hyp, before[i])) return true;
      if (MostlyWithin(f.hyp, before[i]) && !IsContainer(before[i], f.region_top, *cloud)) {
        return true;
      }
    }
    return false;
  });
  std::vector<Hypothesis> all, trimmed;
  size_t first_undescribed = 0;
  for (size_t i = 0; i < before.size(); ++i) {
    if (split[i]) continue;
    if (ContainsAFind(before[i], found, *cloud)) {
      std::optional<Hypothesis> rest = WithoutFound(before[i], found, *cloud, 0);
      if (rest) {
        trimmed.push_back(std::move(*rest));
        continue;
      }
    }
    if (i < first_new) ++first_undescribed;
    all.emplace_back(static_cast<int>(all.size()), before[i].pixels(), before[i].roi());
    all.back().annotations() = before[i].annotations();
  }
  // Described again, after those that keep their annotations.
  for (Hypothesis& t : trimmed) {
    all.emplace_back(static_cast<int>(all.size()), t.pixels(), t.roi());
    all.back().annotations() = t.annotations();
  }
  for (const Found& f : found) {
    all.emplace_back(static_cast<int>(all.size()), f.hyp.pixels(), f.hyp.roi());
    all.back().annotations() = f.hyp.annotations();
  }
  cas.hypotheses() = std::move(all);
  auto with_tops = std::make_shared<SupportPlanes>(*planes);
  with_tops->planes.insert(with_tops->planes.end(), tops.begin(), tops.end());
  cas.SetView<SupportPlanes>(kPlanesView, std::move(with_tops));
  return first_undescribed;
}

bool HasRegionToSearch(const kb::Plan& plan) {
  return std::any_of(plan.steps.begin(), plan.steps.end(), [](const kb::PlannedStep& s) {
    return std::any_of(s.regions.begin(), s.regions.end(), HasBox);
  });
}

}  // namespace sherlock
