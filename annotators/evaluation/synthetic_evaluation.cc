#include "annotators/evaluation/synthetic_evaluation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/renderer.h"

namespace sherlock {
namespace {

constexpr double kMatchDistance_m = 0.05;
constexpr double kHeldShare = 0.3;  // a hypothesis "holds" an object with this share of it
constexpr double kPartShare = 0.1;  // a hypothesis with this share of an object is one part

double Share(int numerator, int denominator) {
  return denominator == 0 ? 1.0 : static_cast<double>(numerator) / denominator;
}

// A hypothesis's centroid: its Cluster's, else the mean of its valid points (zero if none), so
// that the index stays the hypothesis's.
Eigen::Vector3d CentroidOf(const Hypothesis& hyp, const OrganizedCloud* cloud) {
  if (const Cluster* cluster = hyp.Get<Cluster>()) return cluster->centroid_C;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  size_t count = 0;
  for (int32_t i : hyp.pixels()) {
    if (cloud == nullptr || !OrganizedCloud::Valid(cloud->points_C[i])) continue;
    sum += cloud->points_C[i].cast<double>();
    ++count;
  }
  return count == 0 ? sum : Eigen::Vector3d(sum / static_cast<double>(count));
}

struct Visible {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int pixels = 0;
};

// How many pixels the object with `label` covers when rendered alone from the frame's camera.
int UnhiddenPixels(const std::vector<Primitive>& primitives, uint16_t label, const Frame& frame) {
  std::vector<Primitive> alone;
  for (const Primitive& p : primitives) {
    if (p.label == label) alone.push_back(p);
  }
  const CleanRender render =
      SceneRenderer::RenderClean(alone, frame.X_WC->cast<float>(), frame.intrinsics);
  int count = 0;
  for (size_t i = 0; i < render.labels.size(); ++i) count += render.labels[i] == label ? 1 : 0;
  return count;
}

// The highest point of an object's box in the world (boxes and cylinders stand upright or lie
// rotated; the box's corners bound both).
double TopOf(const SceneObject& o) {
  double top = -1e9;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d c((corner & 1 ? 0.5 : -0.5) * o.extent_m.x(),
                            (corner & 2 ? 0.5 : -0.5) * o.extent_m.y(),
                            (corner & 4 ? 0.5 : -0.5) * o.extent_m.z());
    top = std::max(top, (o.X_WO * c).z());
  }
  return top;
}

// The highest world z of each label's visible pixels in the noiseless render.
std::map<uint16_t, double> HighestVisible(const CleanRender& clean, const Frame& frame) {
  std::map<uint16_t, double> highest;
  const Eigen::Isometry3d& X_WC = *frame.X_WC;
  for (int y = 0; y < clean.labels.height(); ++y) {
    for (int x = 0; x < clean.labels.width(); ++x) {
      const float z = clean.depth_m.at(x, y);
      if (!(z > 0.f)) continue;
      const Eigen::Vector3d p_W =
          X_WC * frame.intrinsics.Unproject(static_cast<float>(x), static_cast<float>(y), z)
                     .cast<double>();
      auto [it, inserted] = highest.emplace(clean.labels.at(x, y), p_W.z());
      if (!inserted) it->second = std::max(it->second, p_W.z());
    }
  }
  return highest;
}

// The labels of objects whose common boundary with another object the noiseless render does not
// show (VisibilityRule). Depth is continuous across a seam when the step over it is the step within
// the faces on either side, give or take seam_depth_step_m: a top seen at a grazing angle steps
// centimetres from one pixel row to the next.
std::set<uint16_t> FlushObjects(const CleanRender& clean,
                                const std::map<uint16_t, const SceneObject*>& by_label,
                                const VisibilityRule& rule) {
  const int w = clean.labels.width(), h = clean.labels.height();
  auto depth = [&](int x, int y, uint16_t label) {
    const bool inside = x >= 0 && y >= 0 && x < w && y < h && clean.labels.at(x, y) == label;
    return inside ? clean.depth_m.at(x, y) : std::numeric_limits<float>::quiet_NaN();
  };
  std::map<std::pair<uint16_t, uint16_t>, size_t> seam, boundary;
  // Pixel (x, y) of object a and (x + dx, y + dy) of object b.
  auto meet = [&](int x, int y, int dx, int dy) {
    const uint16_t a = clean.labels.at(x, y), b = clean.labels.at(x + dx, y + dy);
    if (a == b || by_label.count(a) == 0 || by_label.count(b) == 0) return;
    ++boundary[std::minmax(a, b)];
    const Rgb8 ca = clean.rgb.at(x, y), cb = clean.rgb.at(x + dx, y + dy);
    if (std::abs(ca.r - cb.r) > rule.seam_color_step ||
        std::abs(ca.g - cb.g) > rule.seam_color_step ||
        std::abs(ca.b - cb.b) > rule.seam_color_step) {
      return;
    }
    const float step = depth(x + dx, y + dy, b) - depth(x, y, a);
    const float before = depth(x, y, a) - depth(x - dx, y - dy, a);
    const float after = depth(x + 2 * dx, y + 2 * dy, b) - depth(x + dx, y + dy, b);
    const bool continuous = std::abs(step - before) <= rule.seam_depth_step_m ||
                            std::abs(step - after) <= rule.seam_depth_step_m;
    if (continuous) ++seam[std::minmax(a, b)];
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (x + 1 < w) meet(x, y, 1, 0);
      if (y + 1 < h) meet(x, y, 0, 1);
    }
  }
  std::set<uint16_t> flush;
  for (const auto& [pair, pixels] : seam) {
    if (pixels < rule.seam_min_pixels || pixels < rule.seam_min_share * boundary[pair]) continue;
    flush.insert(pair.first);
    flush.insert(pair.second);
  }
  return flush;
}

// What a hypothesis with `overlap` (pixels per label) holds besides the object with `own`: the
// largest three shares, as "<id or furniture or background> <px>", comma-separated.
std::string AlsoHolds(const std::map<uint16_t, int>& overlap, uint16_t own,
                      const std::map<uint16_t, const SceneObject*>& by_label) {
  std::vector<std::pair<int, uint16_t>> others;
  for (const auto& [label, n] : overlap) {
    if (label != own) others.emplace_back(n, label);
  }
  std::sort(others.rbegin(), others.rend());
  std::string out;
  for (size_t k = 0; k < others.size() && k < 3; ++k) {
    const auto [n, label] = others[k];
    const auto it = by_label.find(label);
    const std::string what = it != by_label.end()           ? it->second->id
                             : label >= kFurnitureLabelBase ? "furniture"
                                                            : "background";
    out += (out.empty() ? "" : ", ") + what + " " + std::to_string(n) + " px";
  }
  return out;
}

void ScoreFrame(const std::string& scene_name, uint64_t seed, const Frame& frame, const Cas& cas,
                const Scene& scene, const VisibilityRule& rule, SyntheticReport& report) {
  std::map<uint16_t, const SceneObject*> by_label;
  for (const SceneObject& o : scene.objects) {
    if (o.present) by_label[o.label] = &o;
  }
  // The visible, depth-valid pixels of every object.
  std::map<uint16_t, Visible> visible;
  std::map<uint16_t, int> labelled;  // visible pixels with or without depth
  const LabelImage& labels = frame.ground_truth->labels;
  for (int y = 0; y < labels.height(); ++y) {
    for (int x = 0; x < labels.width(); ++x) {
      const uint16_t l = labels.at(x, y);
      const float z = frame.depth_m.at(x, y);
      if (by_label.count(l) == 0) continue;
      ++labelled[l];
      if (!(z > 0.f)) continue;
      Visible& v = visible[l];
      v.sum += frame.intrinsics.Unproject(static_cast<float>(x), static_cast<float>(y), z)
                   .cast<double>();
      ++v.pixels;
    }
  }
  std::vector<Eigen::Vector3d> truth, uncounted;
  std::vector<uint16_t> truth_label;
  const std::vector<Primitive> primitives = scene.Primitives();
  const CleanRender clean =
      SceneRenderer::RenderClean(primitives, frame.X_WC->cast<float>(), frame.intrinsics);
  const std::map<uint16_t, double> highest = HighestVisible(clean, frame);
  const std::set<uint16_t> flush = FlushObjects(clean, by_label, rule);
  for (const auto& [label, v] : visible) {
    const SceneObject* o = by_label[label];
    const Eigen::Vector3d centroid = v.sum / v.pixels;
    if (o->extent_m.minCoeff() < rule.min_extent_m) {
      uncounted.push_back(centroid);
      ++report.small;
      continue;
    }
    if (static_cast<size_t>(v.pixels) < rule.min_visible_pixels ||
        labelled[label] < rule.min_visible_share * UnhiddenPixels(primitives, label, frame)) {
      uncounted.push_back(centroid);
      ++report.hidden;
      continue;
    }
    truth.push_back(centroid);
    truth_label.push_back(label);
  }
  // Hypotheses nearer an uncounted object than any counted one, and within 5 cm of it, count
  // neither way.
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  std::vector<Eigen::Vector3d> hyps;
  std::vector<const Hypothesis*> hyp_of;
  for (const Hypothesis& hyp : cas.hypotheses()) {
    const Eigen::Vector3d c = CentroidOf(hyp, cloud.get());
    double counted = 1e9, other = 1e9;
    for (const auto& t : truth) counted = std::min(counted, (c - t).norm());
    for (const auto& u : uncounted) other = std::min(other, (c - u).norm());
    if (other < kMatchDistance_m && other < counted) continue;
    hyps.push_back(c);
    hyp_of.push_back(&hyp);
  }
  // Pixels of each object in each counted hypothesis.
  std::vector<std::map<uint16_t, int>> overlap(hyps.size());
  for (size_t h = 0; h < hyps.size(); ++h) {
    for (int32_t i : hyp_of[h]->pixels()) ++overlap[h][labels.data()[i]];
  }
  std::vector<int> match;
  const MatchCounts counts = MatchCentroids(truth, hyps, kMatchDistance_m, &match);
  report.hypotheses += counts.hypotheses;
  std::vector<char> hyp_matched(hyps.size(), 0);
  for (int m : match) {
    if (m >= 0) hyp_matched[m] = 1;
  }
  for (size_t t = 0; t < truth.size(); ++t) {
    const SceneObject& o = *by_label[truth_label[t]];
    SyntheticObjectResult r;
    r.scene = scene_name;
    r.seed = seed;
    r.id = o.id;
    r.visible_pixels = static_cast<size_t>(visible[truth_label[t]].pixels);
    r.want_color = o.color_word;
    r.want_shape = o.shape;
    r.want_size = o.size_class;
    const auto seen = highest.find(o.label);
    r.top_in_view = seen != highest.end() && seen->second >= TopOf(o) - rule.top_tolerance_m;
    r.flush = flush.count(o.label) != 0;
    r.color = r.shape = r.size = "-";
    if (match[t] >= 0) {
      r.found = true;
      const Hypothesis& hyp = *hyp_of[match[t]];
      if (const auto* c = hyp.Get<SemanticColor>()) r.color = c->color;
      if (const auto* s = hyp.Get<Shape>()) r.shape = s->shape;
      if (const auto* z = hyp.Get<SemanticSize>()) {
        r.size = z->size;
        r.size_confidence = z->confidence;
      }
      r.also_holds = AlsoHolds(overlap[match[t]], o.label, by_label);
    } else {
      const int own = static_cast<int>(r.visible_pixels);
      int best = -1, best_pixels = 0, parts = 0;
      for (size_t h = 0; h < hyps.size(); ++h) {
        const auto it = overlap[h].find(truth_label[t]);
        const int n = it == overlap[h].end() ? 0 : it->second;
        if (n >= kPartShare * own) ++parts;
        if (n > best_pixels) best = static_cast<int>(h), best_pixels = n;
      }
      if (best < 0 || best_pixels < kHeldShare * own) {
        char text[80];
        std::snprintf(text, sizeof(text), "not segmented (best hypothesis holds %.0f%%)",
                      100.0 * Share(best_pixels, own));
        r.miss_reason = text;
      } else {
        std::string with;
        for (const auto& [label, n] : overlap[best]) {
          if (label == truth_label[t] || by_label.count(label) == 0) continue;
          if (n < kHeldShare * visible[label].pixels) continue;
          with += (with.empty() ? "" : ",") + by_label[label]->id;
        }
        if (!with.empty()) {
          r.miss_reason = "merged with " + with;
        } else if (parts >= 2) {
          r.miss_reason = "split into " + std::to_string(parts) + " parts";
        } else {
          char text[80];
          std::snprintf(text, sizeof(text), "off centre by %.1f cm",
                        100.0 * (hyps[best] - truth[t]).norm());
          r.miss_reason = text;
        }
      }
    }
    report.objects.push_back(std::move(r));
  }
  for (size_t h = 0; h < hyps.size(); ++h) {
    if (hyp_matched[h]) continue;
    SyntheticExtraHypothesis e;
    e.scene = scene_name;
    e.seed = seed;
    e.centroid_W = frame.X_WC ? Eigen::Vector3d(*frame.X_WC * hyps[h]) : hyps[h];
    e.pixels = hyp_of[h]->pixels().size();
    uint16_t most = 0;
    int most_pixels = -1;
    for (const auto& [label, n] : overlap[h]) {
      if (n > most_pixels) most = label, most_pixels = n;
    }
    if (by_label.count(most) != 0) {
      e.shows = by_label[most]->id + " (fragment)";
    } else {
      e.shows = most >= kFurnitureLabelBase ? "furniture" : "background";
    }
    report.extras.push_back(std::move(e));
  }
}

}  // namespace

int SyntheticReport::matched() const {
  return static_cast<int>(
      std::count_if(objects.begin(), objects.end(), [](const auto& o) { return o.found; }));
}
double SyntheticReport::recall() const {
  return Share(matched(), static_cast<int>(objects.size()));
}
double SyntheticReport::precision() const { return Share(matched(), hypotheses); }
double SyntheticReport::color_share() const {
  return Share(static_cast<int>(std::count_if(objects.begin(), objects.end(),
                                              [](const auto& o) { return o.color_ok(); })),
               matched());
}
double SyntheticReport::shape_share() const {
  return Share(static_cast<int>(std::count_if(objects.begin(), objects.end(),
                                              [](const auto& o) { return o.shape_ok(); })),
               matched());
}
double SyntheticReport::size_share() const {
  return Share(static_cast<int>(std::count_if(objects.begin(), objects.end(),
                                              [](const auto& o) { return o.size_ok(); })),
               size_scored());
}
int SyntheticReport::size_scored() const {
  return static_cast<int>(
      std::count_if(objects.begin(), objects.end(), [](const auto& o) { return o.size_scored(); }));
}
int SyntheticReport::top_hidden_matched() const {
  return static_cast<int>(std::count_if(objects.begin(), objects.end(),
                                        [](const auto& o) { return o.found && !o.top_in_view; }));
}
int SyntheticReport::top_hidden_size_right() const {
  return static_cast<int>(std::count_if(objects.begin(), objects.end(), [](const auto& o) {
    return o.found && !o.top_in_view && o.size == o.want_size;
  }));
}

int SyntheticReport::flush_matched() const {
  return static_cast<int>(std::count_if(objects.begin(), objects.end(), [](const auto& o) {
    return o.found && o.top_in_view && o.flush;
  }));
}
int SyntheticReport::flush_size_right() const {
  return static_cast<int>(std::count_if(objects.begin(), objects.end(), [](const auto& o) {
    return o.found && o.top_in_view && o.flush && o.size == o.want_size;
  }));
}

SyntheticReport::TopTest SyntheticReport::top_test() const {
  TopTest t;
  for (const auto& o : objects) {
    if (!o.found || o.size == "big" || o.size == "-") continue;
    const int k = o.top_in_view ? 1 : 0;
    ++t.objects[k];
    if (o.size_confidence < 1.0) ++t.said_hidden[k];
  }
  return t;
}

Result<SyntheticReport> EvaluateSynthetic(
    const Pipeline& pipeline, Executor& executor, const std::vector<std::string>& scenes,
    const std::vector<uint64_t>& seeds, const VisibilityRule& rule,
    const std::function<void(const std::string&, uint64_t, const Cas&)>& inspect) {
  SyntheticReport report;
  for (const std::string& name : scenes) {
    SHERLOCK_ASSIGN_OR_RETURN(Scene scene, LoadBuiltinScene(name));
    for (uint64_t seed : seeds) {
      auto frame = std::make_shared<const Frame>(
          SceneRenderer::Render(scene, scene.DefaultCameraPose(), seed));
      Cas cas(frame);
      const FrameReport run = executor.Run(pipeline, cas);
      if (!run.ok()) {
        return run.FirstError().WithContext("scene " + name + " seed " + std::to_string(seed));
      }
      if (inspect) inspect(name, seed, cas);
      ScoreFrame(name, seed, *frame, cas, scene, rule, report);
    }
  }
  return report;
}

std::string FormatSyntheticReport(const SyntheticReport& report, bool details) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof(line), "%-18s %7s %5s %7s %7s %9s %6s %6s %6s\n", "scene", "objects",
                "hyps", "matched", "recall", "precision", "colour", "shape", "size");
  out += line;
  std::vector<std::string> names;
  for (const auto& o : report.objects) {
    if (std::find(names.begin(), names.end(), o.scene) == names.end()) names.push_back(o.scene);
  }
  auto row = [&](const std::string& title, const SyntheticReport& r) {
    std::snprintf(line, sizeof(line), "%-18s %7zu %5d %7d %7.3f %9.3f %6.3f %6.3f %6.3f\n",
                  title.c_str(), r.objects.size(), r.hypotheses, r.matched(), r.recall(),
                  r.precision(), r.color_share(), r.shape_share(), r.size_share());
    out += line;
  };
  for (const std::string& name : names) {
    SyntheticReport part;
    for (const auto& o : report.objects) {
      if (o.scene == name) part.objects.push_back(o);
    }
    for (const auto& e : report.extras) {
      if (e.scene == name) part.extras.push_back(e);
    }
    part.hypotheses = part.matched() + static_cast<int>(part.extras.size());
    row(name, part);
  }
  row("all", report);
  std::snprintf(line, sizeof(line),
                "left out: %d objects in view below 3 cm, %d hidden (under 200 px or half)\n",
                report.small, report.hidden);
  out += line;
  std::snprintf(
      line, sizeof(line),
      "size not scored: %d matched objects whose top is hidden (%d of them right anyway)\n",
      report.top_hidden_matched(), report.top_hidden_size_right());
  out += line;
  std::snprintf(line, sizeof(line),
                "size not scored: %d matched objects flush with another one along a seam not in "
                "view (%d of them right anyway)\n",
                report.flush_matched(), report.flush_size_right());
  out += line;
  const SyntheticReport::TopTest top = report.top_test();
  std::snprintf(line, sizeof(line),
                "Geometry says the top is hidden for %d of %d such objects (sized below big), and "
                "for %d of %d whose top is in view\n",
                top.said_hidden[0], top.objects[0], top.said_hidden[1], top.objects[1]);
  out += line;
  if (!details) return out;
  for (const auto& o : report.objects) {
    if (!o.found) {
      std::snprintf(line, sizeof(line), "  %s seed %llu: missed %s (%zu px): %s\n", o.scene.c_str(),
                    static_cast<unsigned long long>(o.seed), o.id.c_str(), o.visible_pixels,
                    o.miss_reason.c_str());
      out += line;
    } else if (!o.color_ok() || !o.shape_ok() || o.size != o.want_size) {
      std::string notes;
      if (!o.top_in_view) notes += "; top hidden, size not scored";
      if (o.top_in_view && o.flush) notes += "; flush with another object, size not scored";
      if (!o.also_holds.empty()) notes += "; its hypothesis also holds " + o.also_holds;
      if (o.size_confidence < 1.0) notes += "; Geometry: top hidden";
      std::snprintf(line, sizeof(line),
                    "  %s seed %llu: %s colour %s/%s shape %s/%s size %s/%s (got/want%s)\n",
                    o.scene.c_str(), static_cast<unsigned long long>(o.seed), o.id.c_str(),
                    o.color.c_str(), o.want_color.c_str(), o.shape.c_str(), o.want_shape.c_str(),
                    o.size.c_str(), o.want_size.c_str(), notes.c_str());
      out += line;
    }
  }
  for (const auto& e : report.extras) {
    std::snprintf(line, sizeof(line),
                  "  %s seed %llu: extra hypothesis at (%.2f %.2f %.2f), %zu px, shows %s\n",
                  e.scene.c_str(), static_cast<unsigned long long>(e.seed), e.centroid_W.x(),
                  e.centroid_W.y(), e.centroid_W.z(), e.pixels, e.shows.c_str());
    out += line;
  }
  return out;
}

}  // namespace sherlock
