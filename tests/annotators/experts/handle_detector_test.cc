// HandleDetector on the built-in scenes' drawer fronts (render seeds never used while building
// it) against the ground truth's Handle labels, and on the real RoboSherlock sample's drawers.
// The chemistry lab's handles are black: the sensor model drops most of their depth (as a Kinect
// does), and a detector of protrusions in depth finds none of them; they are counted apart.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

#include "engine/cas/annotations.h"
#include "engine/sources/png_pair.h"
#include "tests/annotators/experts/expert_scene.h"

namespace sherlock {
namespace {

using testing::MajorityLabel;
using testing::RunAnnotator;
using testing::TruthOf;

std::vector<const Hypothesis*> Handles(const Cas& cas) {
  std::vector<const Hypothesis*> out;
  for (const Hypothesis& h : cas.hypotheses()) {
    const Detection* d = h.Get<Detection>();
    if (d != nullptr && d->name == "handle") out.push_back(&h);
  }
  return out;
}

void Preprocess(Cas& cas) {
  for (const char* pre : {"DepthToCloud", "OrganizedNormals", "SupportPlanes"}) {
    RunAnnotator(cas, pre);
  }
}

TEST(HandleDetector, DrawerHandlesOfBuiltInScenes) {
  std::map<std::string, int> truth_handles, found;
  int hypotheses = 0, correct = 0;
  for (const std::string scene : {"breakfast", "chemistry-lab"}) {
    for (uint64_t seed : {4201u, 4202u}) {
      auto cas = testing::RunExpertsOnTruth(scene, seed, {}, {"HandleDetector"});
      ASSERT_NE(cas, nullptr);
      const GroundTruth& truth = *cas->frame().ground_truth;
      // Handles seen by the sensor: 30 labelled pixels with depth at least.
      std::map<uint16_t, int> seen;
      for (size_t i = 0; i < truth.labels.size(); ++i) {
        const GroundTruthObject* o = nullptr;
        const uint16_t l = truth.labels.data()[i];
        if (l == 0 || !(cas->frame().depth_m.data()[i] > 0.f)) continue;
        o = TruthOf(*cas, l);
        if (o != nullptr && o->class_name == "Handle") ++seen[l];
      }
      std::set<uint16_t> visible, hit;
      for (const auto& [label, count] : seen) {
        if (count >= 30) visible.insert(label);
      }
      for (const Hypothesis* h : Handles(*cas)) {
        ++hypotheses;
        const uint16_t l = MajorityLabel(*cas, *h);
        const GroundTruthObject* o = TruthOf(*cas, l);
        const bool ok = o != nullptr && o->class_name == "Handle";
        correct += ok;
        if (ok) hit.insert(l);
        std::printf("%s seed %llu: handle hypothesis of %zu px at (%d, %d) on %s\n", scene.c_str(),
                    static_cast<unsigned long long>(seed), h->pixels().size(), h->roi().x,
                    h->roi().y, o ? o->class_name.c_str() : "nothing");
      }
      truth_handles[scene] += static_cast<int>(visible.size());
      for (uint16_t l : visible) found[scene] += static_cast<int>(hit.count(l));
    }
  }
  std::printf(
      "breakfast: handles %d found %d; chemistry lab (black): handles %d found %d; "
      "hypotheses %d on a handle %d\n",
      truth_handles["breakfast"], found["breakfast"], truth_handles["chemistry-lab"],
      found["chemistry-lab"], hypotheses, correct);
  ASSERT_GT(truth_handles["breakfast"], 0);
  EXPECT_GE(static_cast<double>(found["breakfast"]) / truth_handles["breakfast"], 0.9);
  EXPECT_GE(static_cast<double>(correct) / std::max(1, hypotheses), 0.9);
}

TEST(HandleDetector, RoboSherlockSampleDrawers) {
  const std::string folder = std::string(SHERLOCK_DATA_DIR) + "/robosherlock-sample";
  ASSERT_TRUE(std::filesystem::exists(folder)) << "sample data missing: " << folder;
  auto frame = LoadRoboSherlockFolder(folder);
  ASSERT_TRUE(frame.ok()) << frame.status();
  Cas cas(std::make_shared<const Frame>(std::move(frame).value()));
  Preprocess(cas);
  RunAnnotator(cas, "HandleDetector");
  // The handles as a person sees them in the image (eyeballed end points, pixels): the left
  // cupboard's bar and the bars along the top edges of the three drawers and of the right one.
  struct Segment {
    Eigen::Vector2d a, b;
  };
  const std::vector<Segment> handles = {{{0, 262}, {108, 390}},
                                        {{108, 296}, {452, 428}},
                                        {{128, 335}, {445, 452}},
                                        {{158, 370}, {430, 470}},
                                        {{495, 420}, {520, 470}}};
  std::set<size_t> hit;
  int off = 0;
  for (const Hypothesis* h : Handles(cas)) {
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (int32_t i : h->pixels()) c += Eigen::Vector2d(i % 640, i / 640);
    c /= static_cast<double>(h->pixels().size());
    size_t nearest = 0;
    double best = 1e9;
    for (size_t k = 0; k < handles.size(); ++k) {
      const Eigen::Vector2d ab = handles[k].b - handles[k].a;
      const double t = std::clamp((c - handles[k].a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const double d = (handles[k].a + t * ab - c).norm();
      if (d < best) best = d, nearest = k;
    }
    std::printf("sample: handle hypothesis of %zu px at (%.0f, %.0f), %.0f px from handle %zu\n",
                h->pixels().size(), c.x(), c.y(), best, nearest);
    if (best <= 20) {
      hit.insert(nearest);
    } else {
      ++off;
    }
  }
  // Found now: the cupboard's bar and the left end of one drawer's bar; the other drawers'
  // metal bars keep too little depth for a protrusion (the figure as a floor).
  EXPECT_GE(hit.size(), 2u);
  EXPECT_EQ(off, 0);
}

}  // namespace
}  // namespace sherlock
