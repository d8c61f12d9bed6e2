#include "engine/belief/belief_state.h"

#include <gtest/gtest.h>

#include <random>

namespace sherlock {
namespace {

constexpr int64_t kSecond = 1'000'000'000;

// A histogram with all its weight in one bin: distinct bins look nothing alike.
std::vector<double> OneBin(int bin) {
  std::vector<double> h(kFallbackHistogramBins, 0.0);
  h[bin] = 1.0;
  return h;
}

Observation Obs(int id, Eigen::Vector3d p_W, int bin, double size_m = 0.1) {
  Observation o;
  o.hypothesis_id = id;
  o.position_W = p_W;
  o.extent_m = Eigen::Vector3d::Constant(size_m);
  o.histogram = OneBin(bin);
  return o;
}

// A camera 1.5 m in front of the origin looking at it along +y (world z up).
CameraView ViewAt(int64_t stamp_ns, double look_x = 0.0) {
  CameraView view;
  Eigen::Matrix3d R_WC;
  R_WC.col(0) = Eigen::Vector3d::UnitX();   // camera x right
  R_WC.col(1) = -Eigen::Vector3d::UnitZ();  // camera y down
  R_WC.col(2) = Eigen::Vector3d::UnitY();   // camera z forward
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = R_WC;
  X_WC.translation() = Eigen::Vector3d(look_x, -1.5, 0.0);
  view.X_WC = X_WC;
  view.stamp_ns = stamp_ns;
  return view;
}

std::unique_ptr<BeliefState> Make(BeliefStateOptions options = {}) {
  auto state = BeliefState::Open(std::move(options));
  EXPECT_TRUE(state.ok()) << state.status();
  return std::move(*state);
}

TEST(BeliefState, KeepsIdsOfObjectsSeenAgainWithNoise) {
  auto state = Make();
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  const Eigen::Vector3d a(0.0, 0.0, 0.0), b(0.3, 0.1, 0.0);
  for (int frame = 0; frame < 10; ++frame) {
    auto jitter = [&] { return Eigen::Vector3d(noise(rng), noise(rng), noise(rng)); };
    state->Integrate({Obs(0, a + jitter(), 3), Obs(1, b + jitter(), 40)}, ViewAt(frame * kSecond));
  }
  auto snapshot = state->Snapshot();
  ASSERT_EQ(snapshot->objects().size(), 2u);
  EXPECT_EQ(snapshot->CountConfirmed(), 2);
  EXPECT_EQ(snapshot->Confirmed()[0]->id, "obj-1");
  EXPECT_EQ(snapshot->Confirmed()[1]->id, "obj-2");
  EXPECT_NEAR((snapshot->Find("obj-1")->position_W - a).norm(), 0.0, 0.02);
  EXPECT_EQ(snapshot->Find("obj-1")->observations, 10);
}

TEST(BeliefState, TentativeObjectsNeedConfirmationAndAreForgotten) {
  auto state = Make();
  state->Integrate({Obs(0, {0, 0, 0}, 3)}, ViewAt(0));
  EXPECT_EQ(state->Snapshot()->CountConfirmed(), 0);
  EXPECT_EQ(state->Snapshot()->objects().size(), 1u);
  // In view twice more and not seen: a spurious hypothesis, forgotten.
  state->Integrate({}, ViewAt(kSecond));
  UpdateReport report = state->Integrate({}, ViewAt(2 * kSecond));
  EXPECT_EQ(report.forgotten, 1);
  EXPECT_TRUE(state->Snapshot()->objects().empty());
}

TEST(BeliefState, ObjectsOutOfViewKeepStateAndAreNotDuplicated) {
  auto state = Make();
  for (int f = 0; f < 3; ++f) state->Integrate({Obs(0, {0, 0, 0}, 3)}, ViewAt(f * kSecond));
  // The camera turns away (looks 5 m to the side): the object is outside the frustum.
  for (int f = 3; f < 20; ++f) {
    UpdateReport report = state->Integrate({}, ViewAt(f * kSecond, 5.0));
    EXPECT_EQ(report.missed, 0);
  }
  const auto away = state->Snapshot()->Find("obj-1");
  ASSERT_NE(away, nullptr);
  EXPECT_FALSE(away->disappeared);
  // Back in view a little shifted (the time decay widened the gate): the same object.
  UpdateReport back = state->Integrate({Obs(0, {0.15, 0, 0}, 3)}, ViewAt(20 * kSecond));
  EXPECT_EQ(back.created, 0);
  ASSERT_EQ(back.assignments.size(), 1u);
  EXPECT_EQ(back.assignments[0].second, "obj-1");
}

TEST(BeliefState, MissingObjectsInViewAreMarkedDisappeared) {
  auto state = Make();
  for (int f = 0; f < 3; ++f) state->Integrate({Obs(0, {0, 0, 0}, 3)}, ViewAt(f * kSecond));
  UpdateReport report;
  for (int f = 3; f < 6; ++f) report = state->Integrate({}, ViewAt(f * kSecond));
  EXPECT_EQ(report.disappeared, 1);
  const auto object = state->Snapshot()->Find("obj-1");
  ASSERT_NE(object, nullptr);
  EXPECT_TRUE(object->disappeared);
  EXPECT_EQ(state->Snapshot()->CountConfirmed(false), 0);
}

TEST(BeliefState, OccludedObjectsAreNotMissed) {
  auto state = Make();
  for (int f = 0; f < 3; ++f) state->Integrate({Obs(0, {0, 0, 0}, 3)}, ViewAt(f * kSecond));
  DepthImage depth(640, 480);
  for (int i = 0; i < 640 * 480; ++i) depth.data()[i] = 0.5f;  // a wall 0.5 m before the camera
  for (int f = 3; f < 10; ++f) {
    CameraView view = ViewAt(f * kSecond);
    view.depth_m = &depth;
    EXPECT_EQ(state->Integrate({}, view).missed, 0);
  }
  EXPECT_FALSE(state->Snapshot()->Find("obj-1")->disappeared);
}

// An object behind a nearer one: the nearer one hides its centre but not its top. Once it is
// gone, the empty space above the front object must count as a miss (judged at the centre alone,
// it stayed "hidden" for ever and a picked back-row object was never marked disappeared).
TEST(BeliefState, AnObjectWhoseTopShowsOverANearerOneIsMissedWhenGone) {
  auto state = Make();
  for (int f = 0; f < 3; ++f) state->Integrate({Obs(0, {0, 0, 0}, 3)}, ViewAt(f * kSecond));
  CameraView view = ViewAt(3 * kSecond);
  // Rows from just above the object's centre down: a nearer object at 1.0 m; above: the far wall.
  const int centre_row =
      static_cast<int>(view.intrinsics.Project(Eigen::Vector3f(0.0f, 0.0f, 1.5f)).y());
  const int top_row = static_cast<int>(
      view.intrinsics.Project(Eigen::Vector3f(0.0f, -0.05f, 1.5f)).y());  // camera y is down
  ASSERT_LT(top_row, centre_row - 6);
  DepthImage depth(view.intrinsics.width, view.intrinsics.height);
  for (int v = 0; v < depth.height(); ++v) {
    for (int u = 0; u < depth.width(); ++u) {
      depth.data()[static_cast<size_t>(v) * depth.width() + u] = v > centre_row - 4 ? 1.0f : 3.0f;
    }
  }
  UpdateReport report;
  for (int f = 3; f < 6; ++f) {
    view = ViewAt(f * kSecond);
    view.depth_m = &depth;
    report = state->Integrate({}, view);
    EXPECT_EQ(report.missed, 1) << "frame " << f;
  }
  EXPECT_EQ(report.disappeared, 1);
  EXPECT_TRUE(state->Snapshot()->Find("obj-1")->disappeared);
}

TEST(BeliefState, PickedAndPlacedObjectKeepsItsId) {
  auto state = Make();
  for (int f = 0; f < 4; ++f) {
    state->Integrate({Obs(0, {0, 0, 0}, 3), Obs(1, {0.4, 0, 0}, 40)}, ViewAt(f * kSecond));
  }
  // Picked: gone for a few frames; placed 0.5 m to the left.
  for (int f = 4; f < 8; ++f) state->Integrate({Obs(1, {0.4, 0, 0}, 40)}, ViewAt(f * kSecond));
  UpdateReport placed =
      state->Integrate({Obs(0, {-0.5, 0, 0}, 3), Obs(1, {0.4, 0, 0}, 40)}, ViewAt(8 * kSecond));
  EXPECT_EQ(placed.created, 0);
  EXPECT_EQ(placed.reidentified, 1);
  const auto moved = state->Snapshot()->Find("obj-1");
  EXPECT_FALSE(moved->disappeared);
  EXPECT_NEAR(moved->position_W.x(), -0.5, 1e-9);
  EXPECT_EQ(state->Snapshot()->CountConfirmed(), 2);
}

// A picked-and-placed object keeps what inspect measured of it before it was moved.
TEST(BeliefState, APickedAndPlacedObjectKeepsItsInspectedValues) {
  auto state = Make();
  for (int f = 0; f < 4; ++f) {
    state->Integrate({Obs(0, {0, 0, 0}, 3), Obs(1, {0.4, 0, 0}, 40)}, ViewAt(f * kSecond));
  }
  const InspectedAttribute opening{"(center 0 0 0.1) (normal 0 0 1) (radius 0.04)", 0.8,
                                   "ContainerOpening", 3 * kSecond, Eigen::Vector3d::Zero()};
  state->AddInspected("obj-1", {{"opening", opening}});
  for (int f = 4; f < 8; ++f) state->Integrate({Obs(1, {0.4, 0, 0}, 40)}, ViewAt(f * kSecond));
  EXPECT_TRUE(state->Snapshot()->Find("obj-1")->disappeared);
  state->Integrate({Obs(0, {-0.5, 0, 0}, 3), Obs(1, {0.4, 0, 0}, 40)}, ViewAt(8 * kSecond));
  const auto moved = state->Snapshot()->Find("obj-1");
  ASSERT_FALSE(moved->disappeared);
  ASSERT_EQ(moved->inspected.count("opening"), 1u);
  EXPECT_EQ(moved->inspected.at("opening"), opening);
}

TEST(BeliefState, AMovedObjectIsReidentifiedInTheSameFrame) {
  auto state = Make();
  for (int f = 0; f < 4; ++f) state->Integrate({Obs(0, {0, 0, 0}, 3)}, ViewAt(f * kSecond));
  UpdateReport moved = state->Integrate({Obs(0, {0.5, 0, 0}, 3)}, ViewAt(4 * kSecond));
  EXPECT_EQ(moved.reidentified, 1);
  EXPECT_EQ(moved.created, 0);
}

TEST(BeliefState, DifferentLookingObjectAtAVanishedPlaceIsNew) {
  auto state = Make();
  for (int f = 0; f < 4; ++f) state->Integrate({Obs(0, {0, 0, 0}, 3)}, ViewAt(f * kSecond));
  UpdateReport other = state->Integrate({Obs(0, {0.5, 0, 0}, 50, 0.3)}, ViewAt(4 * kSecond));
  EXPECT_EQ(other.reidentified, 0);
  EXPECT_EQ(other.created, 1);
}

// A picked object seen at its new place before its old place was seen empty: once the old
// place has been seen empty long enough, the new object gives its id back to the old one.
// `delay_s` is how long after it was last seen at the old place it shows up at the new one.
std::vector<std::string> IdsAfterAMoveSeenEarly(int delay_s) {
  auto state = Make();
  for (int f = 0; f < 4; ++f) state->Integrate({Obs(0, {0, 0, 0}, 3)}, ViewAt(f * kSecond));
  const int start = 3 + delay_s;
  // The camera looks elsewhere (the old place unseen) while the object is seen at (0.5, 0, 0).
  for (int f = start; f < start + 3; ++f) {
    state->Integrate({Obs(0, {0.5, 0, 0}, 3)}, ViewAt(f * kSecond, 5.0));
  }
  for (int f = start + 3; f < start + 7; ++f) {
    state->Integrate({Obs(0, {0.5, 0, 0}, 3)}, ViewAt(f * kSecond));
  }
  std::vector<std::string> ids;
  for (const auto& object : state->Snapshot()->Confirmed()) {
    ids.push_back(object->id +
                  (object->disappeared
                       ? " gone"
                       : " at " + std::to_string(object->position_W.x()).substr(0, 3)));
  }
  return ids;
}

TEST(BeliefState, AMovedObjectSeenBeforeItsOldPlaceWasEmptyKeepsItsId) {
  EXPECT_EQ(IdsAfterAMoveSeenEarly(1), std::vector<std::string>({"obj-1 at 0.5"}));
  // Seen at the new place long after it vanished (beyond reappear_window_s): another object.
  EXPECT_EQ(IdsAfterAMoveSeenEarly(5), std::vector<std::string>({"obj-1 gone", "obj-2 at 0.5"}));
}

TEST(BeliefState, SnapshotsAreImmutable) {
  auto state = Make();
  state->Integrate({Obs(0, {0, 0, 0}, 3)}, ViewAt(0));
  auto before = state->Snapshot();
  state->Integrate({Obs(0, {0.05, 0, 0}, 3)}, ViewAt(kSecond));
  auto after = state->Snapshot();
  EXPECT_EQ(before->objects()[0]->observations, 1);
  EXPECT_EQ(after->objects()[0]->observations, 2);
  EXPECT_LT(before->version(), after->version());
}

TEST(BeliefState, RegionOfInterestDropsObservationsOutsideActiveRegions) {
  BeliefStateOptions options;
  const auto box = [](std::string name, Eigen::Vector3d min_W, Eigen::Vector3d max_W) {
    MapRegion region;
    region.name = std::move(name);
    region.min_W = min_W;
    region.max_W = max_W;
    return region;
  };
  options.regions = {box("source", {-0.2, -0.2, -0.2}, {0.2, 0.2, 0.2}),
                     box("destination", {0.8, -0.2, -0.2}, {1.2, 0.2, 0.2})};
  auto state = Make(options);
  EXPECT_FALSE(state->SetActiveRegions({"nowhere"}).ok());
  ASSERT_TRUE(state->SetActiveRegions({"source"}).ok());
  UpdateReport report = state->Integrate(
      {Obs(0, {0, 0, 0}, 3), Obs(1, {1, 0, 0}, 40), Obs(2, {3, 0, 0}, 9)}, ViewAt(0));
  EXPECT_EQ(report.outside_region, 2);
  ASSERT_EQ(state->Snapshot()->objects().size(), 1u);
  EXPECT_EQ(state->Snapshot()->objects()[0]->region, "source");
  // Every region again: the destination's object is taken, the one outside the map is not.
  ASSERT_TRUE(state->SetActiveRegions({}).ok());
  report = state->Integrate({Obs(1, {1, 0, 0}, 40), Obs(2, {3, 0, 0}, 9)}, ViewAt(kSecond));
  EXPECT_EQ(report.outside_region, 1);
  EXPECT_EQ(report.created, 1);
}

}  // namespace
}  // namespace sherlock
