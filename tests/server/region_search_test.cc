// A planned run searches the region of a believed object besides the whole frame (issue 9):
// on the chemistry lab's default view the tubes the whole-frame clusters join (or drop) are
// found one by one inside the believed rack, and nothing the whole frame found is lost. The
// believed boxes are the scene's ground truth, as the belief state would hold them.

#include "server/daemon/region_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "annotators/register.h"
#include "engine/pipeline/pipeline.h"
#include "engine/query/parser.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/renderer.h"
#include "kb/matching/candidate_from_cas.h"
#include "kb/planning/planner.h"
#include "server/daemon/planned_run.h"

namespace sherlock {
namespace {

const kb::KnowledgeBase& Kb() {
  static const kb::KnowledgeBase* kb = [] {
    auto loaded = kb::KnowledgeBase::Load(&BuiltinRegistry());
    EXPECT_TRUE(loaded.ok()) << loaded.status();
    return new kb::KnowledgeBase(std::move(loaded).value());
  }();
  return *kb;
}

// The continuous pipeline with the classifier, as the scenario tests run sherlockd.
PipelineSpec Classifying() {
  PipelineSpec spec;
  spec.name = "classifying";
  for (const char* name : {"DepthToCloud", "OrganizedNormals", "SupportPlanes", "OrganizedClusters",
                           "Color", "Geometry", "Shape", "VfhDescriptor", "Classifier"}) {
    spec.steps.push_back({name, {}});
  }
  return spec;
}

// One frame of a built-in scene analysed by the continuous pipeline, and its ground truth.
struct AnalysedScene {
  explicit AnalysedScene(const std::string& name, uint64_t seed = 1) {
    auto loaded = LoadBuiltinScene(name);
    EXPECT_TRUE(loaded.ok()) << loaded.status();
    if (!loaded.ok()) return;
    scene = std::move(loaded).value();
    auto frame = std::make_shared<const Frame>(
        SceneRenderer::Render(scene, scene.DefaultCameraPose(), seed));
    latest = std::make_unique<Cas>(frame);
    auto pipeline = Pipeline::Build(BuiltinRegistry(), continuous);
    EXPECT_TRUE(pipeline.ok()) << pipeline.status();
    if (!pipeline.ok()) return;
    const FrameReport report = executor.Run(*pipeline, *latest);
    EXPECT_TRUE(report.ok()) << report.FirstError();
  }

  // The object `id` of the ground truth as the belief state would hold it: class and box.
  kb::CandidateObject Believed(const std::string& id, const std::string& belief_id) {
    kb::CandidateObject o;
    const SceneObject* truth = scene.FindObject(id);
    EXPECT_NE(truth, nullptr) << scene.name << " has no object " << id;
    if (truth == nullptr) return o;
    o.id = belief_id;
    o.class_name = truth->class_name;
    o.X_WO = truth->X_WO;
    o.extent_m = truth->extent_m;
    return o;
  }

  Result<kb::Plan> Plan(const std::string& query, const kb::BelievedObjects* beliefs) {
    auto q = query::Parse(query);
    EXPECT_TRUE(q.ok()) << q.status();
    if (!q.ok()) return q.status();
    auto robot = LoadRobotDescription(SHERLOCK_SOURCE_DIR "/config/robots/pr2.yaml");
    EXPECT_TRUE(robot.ok()) << robot.status();
    kb::Planner planner(BuiltinRegistry(), Kb(), robot.ok() ? *robot : RobotDescription{});
    return planner.PlanQuery(*q, continuous, beliefs);
  }

  Scene scene;
  PipelineSpec continuous = Classifying();
  Executor executor{2};
  std::unique_ptr<Cas> latest;
};

double Distance(const kb::CandidateObject& c, const SceneObject& truth) {
  return c.X_WO ? (c.X_WO->translation() - truth.X_WO.translation()).norm() : 1e9;
}

// The candidates within `tolerance_m` of `truth`'s centre.
int CandidatesNear(const std::vector<kb::CandidateObject>& candidates, const SceneObject& truth,
                   double tolerance_m) {
  int n = 0;
  for (const auto& c : candidates) n += Distance(c, truth) < tolerance_m ? 1 : 0;
  return n;
}

std::string Describe(const std::vector<kb::CandidateObject>& candidates) {
  std::string out;
  for (const auto& c : candidates) {
    char line[160];
    const Eigen::Vector3d p =
        c.X_WO ? Eigen::Vector3d(c.X_WO->translation()) : Eigen::Vector3d::Zero();
    std::snprintf(line, sizeof line, "\n  %s (%s) at %.3f %.3f %.3f, %.3f x %.3f x %.3f",
                  c.id.c_str(), c.class_name.c_str(), p.x(), p.y(), p.z(), c.extent_m.x(),
                  c.extent_m.y(), c.extent_m.z());
    out += line;
  }
  return out;
}

std::vector<const SceneObject*> Tubes(const Scene& scene) {
  std::vector<const SceneObject*> tubes;
  for (const auto& o : scene.objects) {
    if (o.class_name == "Tube") tubes.push_back(&o);
  }
  return tubes;
}

TEST(RegionSearch, TheTubesInTheBelievedRackAreFoundOneByOne) {
  AnalysedScene lab("chemistry-lab");
  ASSERT_NE(lab.latest, nullptr);
  const std::vector<const SceneObject*> tubes = Tubes(lab.scene);
  ASSERT_EQ(tubes.size(), 5u) << "the chemistry lab's rack holds five tubes";
  kb::VectorBelievedObjects beliefs({lab.Believed("rack", "obj-4")});
  auto plan = lab.Plan("(detect (an object (type 'Tube')))", &beliefs);
  ASSERT_TRUE(plan.ok()) << plan.status();
  ASSERT_TRUE(NeedsExperts(*plan)) << plan->Format();

  auto run =
      RunPlanned(BuiltinRegistry(), lab.executor, *plan, lab.continuous, *lab.latest, "planned");
  ASSERT_TRUE(run.ok()) << run.status();
  EXPECT_TRUE(run->report.ok()) << run->report.FirstError();
  const auto before = kb::CandidatesFromCas(*lab.latest);
  const auto after = kb::CandidatesFromCas(*run->cas);
  int whole_frame_alone = 0;
  for (const SceneObject* tube : tubes) {
    SCOPED_TRACE(tube->id);
    whole_frame_alone += CandidatesNear(before, *tube, 0.015) == 1 ? 1 : 0;
    ASSERT_EQ(CandidatesNear(after, *tube, 0.015), 1) << Describe(after);
    // Measured from the rack's top, where it stands, not from the bench.
    for (const auto& c : after) {
      if (Distance(c, *tube) < 0.015) {
        EXPECT_NEAR(c.extent_m.z(), tube->extent_m.z(), 0.01) << Describe(after);
      }
    }
  }
  EXPECT_LT(whole_frame_alone, 5) << "the whole frame alone found every tube: " << Describe(before);
  // The rack itself is still there.
  const SceneObject* truth = lab.scene.FindObject("rack");
  ASSERT_NE(truth, nullptr);
  EXPECT_EQ(CandidatesNear(after, *truth, 0.02), 1) << Describe(after);
}

// The same general rule says cutlery is found on plates: the plate's region is searched as
// well, and the knife beside the plate is still found (by the whole-frame FlatObjects). Every
// hypothesis of the loop stays unless the region's finds are its parts.
TEST(RegionSearch, ARegionWidensTheSearchAndNeverNarrowsIt) {
  AnalysedScene table("breakfast");
  ASSERT_NE(table.latest, nullptr);
  kb::VectorBelievedObjects beliefs({table.Believed("plate", "obj-5")});
  auto plan = table.Plan("(detect (an object (type 'Cutlery')))", &beliefs);
  ASSERT_TRUE(plan.ok()) << plan.status();
  ASSERT_NE(plan->Format().find("also on #obj-5 (Cutlery isFoundOn Plate), box at 0.05 0.30"),
            std::string::npos)
      << plan->Format();
  auto run = RunPlanned(BuiltinRegistry(), table.executor, *plan, table.continuous, *table.latest,
                        "planned");
  ASSERT_TRUE(run.ok()) << run.status();
  const auto after = kb::CandidatesFromCas(*run->cas);
  const SceneObject* knife = table.scene.FindObject("knife");
  ASSERT_NE(knife, nullptr);
  EXPECT_EQ(CandidatesNear(after, *knife, 0.04), 1) << Describe(after);
  for (const Hypothesis& h : table.latest->hypotheses()) {
    const bool kept = std::any_of(run->cas->hypotheses().begin(), run->cas->hypotheses().end(),
                                  [&](const Hypothesis& r) { return r.pixels() == h.pixels(); });
    EXPECT_TRUE(kept) << "loop hypothesis " << h.id() << " was lost: " << Describe(after);
  }
}

// A believed box where nothing stands finds nothing, and the run keeps the loop's hypotheses.
TEST(RegionSearch, AnEmptyRegionAddsNothing) {
  AnalysedScene lab("chemistry-lab");
  ASSERT_NE(lab.latest, nullptr);
  kb::CandidateObject rack = lab.Believed("rack", "obj-4");
  rack.X_WO->translation() += Eigen::Vector3d(-0.2, -0.25, 0);  // the bench's empty front
  kb::VectorBelievedObjects beliefs({rack});
  auto plan = lab.Plan("(detect (an object (type 'Tube')))", &beliefs);
  ASSERT_TRUE(plan.ok()) << plan.status();
  auto run =
      RunPlanned(BuiltinRegistry(), lab.executor, *plan, lab.continuous, *lab.latest, "planned");
  ASSERT_TRUE(run.ok()) << run.status();
  ASSERT_EQ(run->cas->hypotheses().size(), lab.latest->hypotheses().size())
      << Describe(kb::CandidatesFromCas(*run->cas));
  for (size_t i = 0; i < lab.latest->hypotheses().size(); ++i) {
    EXPECT_EQ(run->cas->hypotheses()[i].pixels(), lab.latest->hypotheses()[i].pixels());
  }
}

// Without a box (`sherlock plan --object rack-1=TubeRack`) the region is shown but cannot be
// searched: the plan is the continuous pipeline's, answered from the belief state.
TEST(RegionSearch, ARegionWithoutABoxIsNotSearched) {
  AnalysedScene lab("chemistry-lab");
  kb::CandidateObject rack = lab.Believed("rack", "obj-4");
  rack.X_WO.reset();
  kb::VectorBelievedObjects beliefs({rack});
  auto plan = lab.Plan("(detect (an object (type 'Tube')))", &beliefs);
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_NE(plan->Format().find("also in #obj-4 (Tube isFoundIn TubeRack)\n"), std::string::npos)
      << plan->Format();
  EXPECT_FALSE(HasRegionToSearch(*plan));
  EXPECT_FALSE(NeedsExperts(*plan));
}

}  // namespace
}  // namespace sherlock
