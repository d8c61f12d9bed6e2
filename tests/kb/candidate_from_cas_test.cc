#include "kb/matching/candidate_from_cas.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/cas/annotations.h"
#include "engine/cas/cas.h"

namespace sherlock::kb {
namespace {

// A small frame whose camera sits 1 m above the world origin looking down (camera z = world -z).
std::shared_ptr<const Frame> FrameLookingDown(bool with_pose) {
  auto f = std::make_shared<Frame>();
  f->intrinsics = {100.0, 100.0, 3.5, 2.5, 8, 6};
  f->rgb = RgbImage(8, 6, {10, 20, 30});
  f->depth_m = DepthImage(8, 6, 1.0f);
  if (with_pose) {
    Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
    X_WC.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    X_WC.translation() = Eigen::Vector3d(0.5, 0.0, 1.0);
    f->X_WC = X_WC;
  }
  return f;
}

Geometry BoxAt(const Eigen::Vector3d& center_C) {
  Geometry g;
  g.center_C = center_C;
  g.extent_m = Eigen::Vector3d(0.06, 0.20, 0.30);
  g.volume_m3 = 0.06 * 0.20 * 0.30;
  return g;
}

TEST(CandidatesFromCasTest, EveryAnnotationBecomesWhatTheMatcherReads) {
  Cas cas(FrameLookingDown(true));
  Hypothesis& h = cas.AddHypothesis({1, 2, 3});
  SemanticColor color;
  color.color = "green";
  color.shares = {{"green", 0.6}, {"white", 0.3}, {"black", 0.1}};
  color.confidence = 0.6;
  h.Add(color);
  Shape shape;
  shape.shape = "box";
  shape.scores = {{"box", 0.8}, {"round", 0.15}, {"flat", 0.05}};
  h.Add(shape);
  SemanticSize size;
  size.size = "medium";
  size.confidence = 0.7;
  h.Add(size);
  Classification cls;
  cls.class_name = "KnusperHonig";
  cls.confidence = 0.9;
  h.Add(cls);
  h.Add(BoxAt({0.1, 0.2, 0.8}));
  Location location;
  location.region = "counter_top";
  location.category = "table-top";
  h.Add(location);

  const auto candidates = CandidatesFromCas(cas);
  ASSERT_EQ(candidates.size(), 1u);
  const CandidateObject& c = candidates[0];
  EXPECT_EQ(c.id, "h" + std::to_string(h.id()));
  // Colours best first, with every share: the matcher accepts a secondary colour.
  ASSERT_EQ(c.symbols.at("color").size(), 3u);
  EXPECT_EQ(c.symbols.at("color")[0].value, "green");
  EXPECT_DOUBLE_EQ(c.symbols.at("color")[0].confidence, 0.6);
  EXPECT_EQ(c.symbols.at("color")[1].value, "white");
  EXPECT_EQ(c.symbols.at("color")[2].value, "black");
  EXPECT_EQ(c.Best("shape")->value, "box");
  EXPECT_EQ(c.symbols.at("shape").size(), 3u);
  EXPECT_EQ(c.Best("size")->value, "medium");
  EXPECT_DOUBLE_EQ(c.Best("size")->confidence, 0.7);
  EXPECT_EQ(c.class_name, "KnusperHonig");
  EXPECT_DOUBLE_EQ(c.class_confidence, 0.9);
  // Width is the larger horizontal side, depth the smaller, height the box's z.
  EXPECT_DOUBLE_EQ(c.quantities.at("width"), 0.20);
  EXPECT_DOUBLE_EQ(c.quantities.at("depth"), 0.06);
  EXPECT_DOUBLE_EQ(c.quantities.at("height"), 0.30);
  EXPECT_NEAR(c.quantities.at("volume"), 0.0036, 1e-12);
  EXPECT_EQ(c.region, "counter_top");
  EXPECT_EQ(c.region_category, "table-top");
  // The box centre in the world: camera at (0.5, 0, 1) looking down, so camera (x, y, z) is
  // world (0.5 + x, -y, 1 - z).
  ASSERT_TRUE(c.X_WO.has_value());
  EXPECT_TRUE(c.X_WO->translation().isApprox(Eigen::Vector3d(0.6, -0.2, 0.2), 1e-9))
      << c.X_WO->translation().transpose();
}

TEST(CandidatesFromCasTest, APoseAnnotationWinsOverTheBoxAndNeedsNoCameraPoseInTheWorld) {
  Cas cas(FrameLookingDown(false));
  Hypothesis& h = cas.AddHypothesis({1});
  h.Add(BoxAt({0.1, 0.2, 0.8}));
  Pose pose;
  pose.has_world = true;
  pose.X_WO = Eigen::Isometry3d(Eigen::Translation3d(1.0, 2.0, 0.75));
  h.Add(pose);
  Hypothesis& without_world = cas.AddHypothesis({2});
  without_world.Add(BoxAt({0.1, 0.2, 0.8}));

  const auto candidates = CandidatesFromCas(cas);
  ASSERT_EQ(candidates.size(), 2u);
  ASSERT_TRUE(candidates[0].X_WO.has_value());
  EXPECT_TRUE(candidates[0].X_WO->translation().isApprox(Eigen::Vector3d(1.0, 2.0, 0.75)));
  // Without a camera pose a box in the camera frame gives no world pose, and nothing is invented.
  EXPECT_FALSE(candidates[1].X_WO.has_value());
  EXPECT_TRUE(candidates[1].symbols.empty());
  EXPECT_TRUE(candidates[1].class_name.empty());
}

// Geometry's size of a hypothesis whose top is hidden is a lower bound: its word first, the next
// bigger one with the rest of the share, so that a query for the bigger size still finds it.
TEST(CandidatesFromCasTest, ASizeWithScoresGivesTheMatcherEveryWord) {
  Cas cas(FrameLookingDown(true));
  Hypothesis& h = cas.AddHypothesis({1});
  SemanticSize size;
  size.size = "medium";
  size.scores = {{"big", 0.5}, {"medium", 0.5}};
  size.confidence = 0.5;
  h.Add(size);
  const auto candidates = CandidatesFromCas(cas);
  ASSERT_EQ(candidates.size(), 1u);
  const auto& sizes = candidates[0].symbols.at("size");
  ASSERT_EQ(sizes.size(), 2u);
  EXPECT_EQ(sizes[0].value, "medium");
  EXPECT_EQ(sizes[1].value, "big");
  EXPECT_DOUBLE_EQ(sizes[1].confidence, 0.5);
}

TEST(CandidatesFromCasTest, ABareColourWordWithoutSharesStillCounts) {
  Cas cas(FrameLookingDown(true));
  SemanticColor color;
  color.color = "red";
  color.confidence = 0.55;
  cas.AddHypothesis({1}).Add(color);
  const auto candidates = CandidatesFromCas(cas);
  ASSERT_EQ(candidates.size(), 1u);
  ASSERT_EQ(candidates[0].symbols.at("color").size(), 1u);
  EXPECT_EQ(candidates[0].Best("color")->value, "red");
  EXPECT_DOUBLE_EQ(candidates[0].Best("color")->confidence, 0.55);
  EXPECT_EQ(candidates[0].quantities.count("width"), 0u);
}

// A glass has no depth inside its outline, so no box: it stands where TransparentObjects put its
// foot (the Cluster's centroid).
TEST(CandidatesFromCasTest, WithoutABoxAnObjectIsAtItsClustersCentroid) {
  Cas cas(FrameLookingDown(true));
  Cluster cluster;
  cluster.centroid_C = {0.1, 0.2, 0.8};
  cas.AddHypothesis({1}).Add(cluster);
  const auto candidates = CandidatesFromCas(cas);
  ASSERT_EQ(candidates.size(), 1u);
  ASSERT_TRUE(candidates[0].X_WO.has_value());
  EXPECT_TRUE(candidates[0].X_WO->translation().isApprox(Eigen::Vector3d(0.6, -0.2, 0.2), 1e-9))
      << candidates[0].X_WO->translation().transpose();
}

}  // namespace
}  // namespace sherlock::kb
