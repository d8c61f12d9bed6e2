// The shelf experts (ShelfFloors, ShelfSeparators, ShelfLabelStrips, FacingCount) on the built-in
// supermarket shelf, rendered with seeds never used while building them, against the scene's
// ground truth: the floors' heights, the separators' and price tags' places along the front and
// the number of products in every facing (hidden ones behind the first included).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "annotators/experts/facing_count.h"
#include "engine/cas/annotations.h"
#include "engine/scene/builtin_scenes.h"
#include "tests/annotators/experts/expert_scene.h"

namespace sherlock {
namespace {

using testing::RunAnnotator;

constexpr uint64_t kSeeds[] = {9101, 9102, 9103};

// The scene rendered with `seed`, with cloud and normals (what the shelf experts read).
std::unique_ptr<Cas> Shelf(uint64_t seed) {
  auto cas = testing::RunExpertsOnTruth("supermarket-shelf", seed, {}, {});
  return cas;
}

// Ground-truth furniture of `class_name` the sensor sees (`min_pixels` labelled pixels with
// depth), by label.
std::map<uint16_t, const GroundTruthObject*> Seen(const Cas& cas, const std::string& class_name,
                                                  int min_pixels) {
  const GroundTruth& truth = *cas.frame().ground_truth;
  std::map<uint16_t, int> pixels;
  for (size_t i = 0; i < truth.labels.size(); ++i) {
    if (cas.frame().depth_m.data()[i] > 0.f) ++pixels[truth.labels.data()[i]];
  }
  std::map<uint16_t, const GroundTruthObject*> out;
  for (const GroundTruthObject& o : truth.objects) {
    if (o.class_name == class_name && pixels[o.label] >= min_pixels) out[o.label] = &o;
  }
  return out;
}

// Ground-truth furniture of `class_name` whose front face (the 1 cm nearest the shelf front,
// world -y) the sensor sees with `min_pixels` pixels: a floor whose front edge is out of view
// cannot be fitted on the shelf front.
std::map<uint16_t, const GroundTruthObject*> SeenFronts(const Cas& cas,
                                                        const std::string& class_name,
                                                        int min_pixels) {
  const Frame& frame = cas.frame();
  const GroundTruth& truth = *frame.ground_truth;
  std::map<uint16_t, const GroundTruthObject*> by_label;
  for (const GroundTruthObject& o : truth.objects) {
    if (o.class_name == class_name) by_label[o.label] = &o;
  }
  std::map<uint16_t, int> pixels;
  for (int y = 0; y < truth.labels.height(); ++y) {
    for (int x = 0; x < truth.labels.width(); ++x) {
      const auto it = by_label.find(truth.labels.at(x, y));
      const float z = frame.depth_m.at(x, y);
      if (it == by_label.end() || !(z > 0.f)) continue;
      const Eigen::Vector3d p_W =
          *frame.X_WC * frame.intrinsics.Unproject(static_cast<float>(x), static_cast<float>(y), z)
                            .cast<double>();
      const GroundTruthObject& o = *it->second;
      if (p_W.y() < o.X_WO.translation().y() - o.extent_m.y() / 2 + 0.01) ++pixels[o.label];
    }
  }
  std::map<uint16_t, const GroundTruthObject*> out;
  for (const auto& [label, n] : pixels) {
    if (n >= min_pixels) out[label] = by_label[label];
  }
  return out;
}

std::vector<Eigen::Vector3d> Found(const Cas& cas, const std::string& class_name) {
  std::vector<Eigen::Vector3d> out;
  for (const Hypothesis& h : cas.hypotheses()) {
    const auto* cls = h.Get<Classification>();
    const auto* pose = h.Get<Pose>();
    if (cls != nullptr && cls->class_name == class_name && pose != nullptr && pose->has_world) {
      out.push_back(pose->X_WO.translation());
    }
  }
  return out;
}

struct Score {
  int truth = 0, found = 0, matched = 0;
  double worst_error_m = 0;
};

// One-to-one greedy matching of found places to true ones by `distance`, within `tolerance_m`.
template <typename Distance>
void Match(const std::vector<Eigen::Vector3d>& truth, const std::vector<Eigen::Vector3d>& found,
           double tolerance_m, Distance distance, Score& score) {
  score.truth += static_cast<int>(truth.size());
  score.found += static_cast<int>(found.size());
  std::vector<bool> used(found.size(), false);
  for (const Eigen::Vector3d& t : truth) {
    int best = -1;
    double best_d = tolerance_m;
    for (size_t f = 0; f < found.size(); ++f) {
      const double d = distance(t, found[f]);
      if (!used[f] && d < best_d) best = static_cast<int>(f), best_d = d;
    }
    if (best < 0) continue;
    used[best] = true;
    ++score.matched;
    score.worst_error_m = std::max(score.worst_error_m, best_d);
  }
}

void Print(const char* what, const Score& s) {
  std::printf("%s: %d true, %d found, %d matched (recall %.3f, precision %.3f), worst %.1f mm\n",
              what, s.truth, s.found, s.matched, static_cast<double>(s.matched) / s.truth,
              static_cast<double>(s.matched) / std::max(1, s.found), s.worst_error_m * 1000);
}

TEST(ShelfExperts, FloorsSeparatorsAndLabelsOfTheSupermarketShelf) {
  Score floors, separators, labels;
  for (uint64_t seed : kSeeds) {
    auto cas = Shelf(seed);
    ASSERT_NE(cas, nullptr);
    RunAnnotator(*cas, "ShelfFloors");
    RunAnnotator(*cas, "ShelfSeparators");
    RunAnnotator(*cas, "ShelfLabelStrips");
    // Floors: the top of each visible floor's front edge, by height (and inside the shelf).
    std::vector<Eigen::Vector3d> truth;
    for (const auto& [label, o] : SeenFronts(*cas, "ShelfFloor", 200)) {
      Eigen::Vector3d edge = o->X_WO.translation();
      edge.y() -= o->extent_m.y() / 2;
      edge.z() += o->extent_m.z() / 2;
      truth.push_back(edge);
    }
    Match(
        truth, Found(*cas, "ShelfFloor"), 0.015,
        [](const auto& t, const auto& f) {
          return std::abs(t.x() - f.x()) < 0.3 ? std::abs(t.z() - f.z()) : 1e9;
        },
        floors);
    // Separators and labels: by place across the front, on the right floor.
    const auto across = [](const auto& t, const auto& f) {
      return std::abs(t.z() - f.z()) < 0.08 ? std::abs(t.x() - f.x()) : 1e9;
    };
    // Only on the floors whose front edge is in view (the lowest one's is below the image).
    const std::vector<Eigen::Vector3d> floor_edges = truth;
    const auto on_seen_floor = [&](double floor_z) {
      for (const auto& e : floor_edges) {
        if (std::abs(e.z() - floor_z) < 0.01) return true;
      }
      return false;
    };
    truth.clear();
    for (const auto& [label, o] : Seen(*cas, "Separator", 15)) {
      const Eigen::Vector3d& p = o->X_WO.translation();
      if (on_seen_floor(p.z() - o->extent_m.z() / 2)) truth.push_back(p);
    }
    Match(truth, Found(*cas, "Separator"), 0.015, across, separators);
    truth.clear();
    for (const auto& [label, o] : Seen(*cas, "PriceTag", 60)) {
      const Eigen::Vector3d& p = o->X_WO.translation();
      if (on_seen_floor(p.z() + 0.02)) truth.push_back(p);  // it hangs 2 cm below the top
    }
    Match(truth, Found(*cas, "Barcode"), 0.03, across, labels);
  }
  Print("shelf floors", floors);
  Print("separators", separators);
  Print("price labels", labels);
  ASSERT_GT(floors.truth, 0);
  ASSERT_GT(separators.truth, 0);
  ASSERT_GT(labels.truth, 0);
  EXPECT_EQ(floors.matched, floors.truth);
  EXPECT_EQ(floors.found, floors.matched);
  EXPECT_GE(static_cast<double>(separators.matched) / separators.truth, 0.8);
  EXPECT_GE(static_cast<double>(separators.matched) / separators.found, 0.9);
  EXPECT_GE(static_cast<double>(labels.matched) / labels.truth, 0.8);
  EXPECT_GE(static_cast<double>(labels.matched) / labels.found, 0.9);
}

// Every facing of the shelf whose front product is in view, counted by volume against the
// scene's rows (the products one behind the other, most of them hidden).
TEST(ShelfExperts, FacingCountsMatchTheScenesRows) {
  auto scene = LoadBuiltinScene("supermarket-shelf");
  ASSERT_TRUE(scene.ok()) << scene.status();
  // The facings: the front product of each (ids without "/"), the count of its row.
  struct Facing {
    const SceneObject* front;
    int count;
  };
  std::map<std::string, Facing> facings;
  for (const SceneObject& o : scene->objects) {
    const std::string facing = o.id.substr(0, o.id.find('/'));
    auto [it, added] = facings.try_emplace(facing, Facing{&o, 0});
    ++it->second.count;
    if (o.X_WO.translation().y() < it->second.front->X_WO.translation().y()) it->second.front = &o;
  }
  int total = 0, right = 0, off_by_one = 0;
  for (uint64_t seed : kSeeds) {
    auto cas = Shelf(seed);
    ASSERT_NE(cas, nullptr);
    std::map<uint16_t, int> seen;
    const GroundTruth& truth = *cas->frame().ground_truth;
    for (size_t i = 0; i < truth.labels.size(); ++i) {
      if (cas->frame().depth_m.data()[i] > 0.f) ++seen[truth.labels.data()[i]];
    }
    for (const auto& [id, f] : facings) {
      if (seen[f.front->label] < 150) continue;  // its front product out of view
      const SceneObject& o = *f.front;
      FacingSpec spec;
      const double floor_z = o.X_WO.translation().z() - o.extent_m.z() / 2;
      spec.front_W = {o.X_WO.translation().x(), 0.1, floor_z};
      spec.width_m = o.extent_m.x() + 0.006;
      spec.product_size_m = o.extent_m;
      auto counted = CountFacing(*cas, spec, FacingCountOptions{});
      ASSERT_TRUE(counted.ok()) << id << ": " << counted.status();
      ++total;
      right += counted->count == f.count;
      off_by_one += std::abs(counted->count - f.count) == 1;
      if (counted->count != f.count) {
        std::printf("  seed %llu %s: counted %d of %d (first face %.3f m in, shelf %.3f m)\n",
                    static_cast<unsigned long long>(seed), id.c_str(), counted->count, f.count,
                    counted->first_front_m, counted->shelf_depth_m);
      }
    }
  }
  std::printf("facings: %d counted, %d exact, %d off by one\n", total, right, off_by_one);
  ASSERT_GT(total, 20);
  EXPECT_GE(static_cast<double>(right) / total, 0.9);
  EXPECT_EQ(right + off_by_one, total);
}

TEST(ShelfExperts, FacingCountNeedsTheCameraPoseAndASize) {
  auto cas = Shelf(kSeeds[0]);
  ASSERT_NE(cas, nullptr);
  FacingSpec spec;
  spec.width_m = 0.1;
  auto bad = CountFacing(*cas, spec, FacingCountOptions{});
  EXPECT_EQ(bad.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(bad.status().message(),
            "FacingCount: the facing's width and the product's size must be > 0");
}

}  // namespace
}  // namespace sherlock
