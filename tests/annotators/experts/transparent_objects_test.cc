// TransparentObjects after the continuous pipeline: the breakfast scene's glass (render seeds
// never used while building it) and the real RoboSherlock sample's drinking glass.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "annotators/register.h"
#include "engine/cas/annotations.h"
#include "engine/pipeline/executor.h"
#include "engine/pipeline/pipeline.h"
#include "engine/sources/png_pair.h"
#include "tests/annotators/experts/expert_scene.h"

namespace sherlock {
namespace {

std::vector<const Hypothesis*> Transparent(const Cas& cas) {
  std::vector<const Hypothesis*> out;
  for (const Hypothesis& h : cas.hypotheses()) {
    const Detection* d = h.Get<Detection>();
    if (d != nullptr && d->name == "transparent") out.push_back(&h);
  }
  return out;
}

TEST(TransparentObjects, BreakfastGlass) {
  const PipelineSpec spec = testing::ContinuousPlus({"TransparentObjects"});
  for (uint64_t seed : {4301u, 4302u, 4303u}) {
    auto cas = testing::RunOnScene("breakfast", seed, spec);
    ASSERT_NE(cas, nullptr);
    int glasses = 0, others = 0;
    for (const Hypothesis* h : Transparent(*cas)) {
      const GroundTruthObject* o = testing::TruthOf(*cas, testing::MajorityLabel(*cas, *h));
      std::printf("seed %llu: transparent region of %zu px at (%d, %d) on %s\n",
                  static_cast<unsigned long long>(seed), h->pixels().size(), h->roi().x, h->roi().y,
                  o ? o->class_name.c_str() : "nothing");
      if (o != nullptr && o->class_name == "DrinkingGlass") {
        ++glasses;
        // Its foot is where the glass stands.
        const Eigen::Vector3d foot_W = *cas->frame().X_WC * h->Get<Cluster>()->centroid_C;
        EXPECT_LT((foot_W.head<2>() - o->X_WO.translation().head<2>()).norm(), 0.05);
      } else {
        ++others;
      }
    }
    EXPECT_EQ(glasses, 1) << "seed " << seed;
    EXPECT_EQ(others, 0) << "seed " << seed;
  }
}

TEST(TransparentObjects, RoboSherlockSampleGlass) {
  const std::string folder = std::string(SHERLOCK_DATA_DIR) + "/robosherlock-sample";
  ASSERT_TRUE(std::filesystem::exists(folder)) << "sample data missing: " << folder;
  auto frame = LoadRoboSherlockFolder(folder);
  ASSERT_TRUE(frame.ok()) << frame.status();
  auto pipeline =
      Pipeline::Build(BuiltinRegistry(), testing::ContinuousPlus({"TransparentObjects"}));
  ASSERT_TRUE(pipeline.ok()) << pipeline.status();
  Cas cas(std::make_shared<const Frame>(std::move(frame).value()));
  Executor executor;
  ASSERT_TRUE(executor.Run(*pipeline, cas).ok());
  int on_glass = 0, off = 0;
  for (const Hypothesis* h : Transparent(cas)) {
    const Roi& r = h->roi();
    const int cx = r.x + r.width / 2, cy = r.y + r.height / 2;
    // The glass stands at about (408..460, 170..240) in the image.
    const bool glass = cx >= 400 && cx <= 465 && cy >= 165 && cy <= 245;
    std::printf("sample: transparent region of %zu px, roi (%d, %d) %dx%d%s\n", h->pixels().size(),
                r.x, r.y, r.width, r.height, glass ? " (the glass)" : "");
    glass ? ++on_glass : ++off;
  }
  EXPECT_EQ(on_glass, 1);
  EXPECT_EQ(off, 0);
}

}  // namespace
}  // namespace sherlock
