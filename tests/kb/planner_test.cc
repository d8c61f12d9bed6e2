#include "kb/planning/planner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "annotators/register.h"
#include "engine/pipeline/pipeline.h"
#include "engine/query/parser.h"

namespace sherlock::kb {
namespace {

using ::testing::HasSubstr;
using ::testing::IsSupersetOf;

const KnowledgeBase& Kb() {
  static const KnowledgeBase* kb = [] {
    auto loaded = KnowledgeBase::Load(&BuiltinRegistry());
    EXPECT_TRUE(loaded.ok()) << loaded.status();
    return new KnowledgeBase(std::move(loaded).value());
  }();
  return *kb;
}

RobotDescription Robot(const std::string& file) {
  auto robot = LoadRobotDescription(SHERLOCK_SOURCE_DIR "/config/robots/" + file);
  EXPECT_TRUE(robot.ok()) << robot.status();
  return robot.ok() ? *robot : RobotDescription{};
}

Result<Plan> PlanFor(const std::string& text, const std::string& robot = "pr2.yaml",
                     const PipelineSpec& continuous = {"empty", {}},
                     const BelievedObjects* beliefs = nullptr) {
  auto q = query::Parse(text);
  EXPECT_TRUE(q.ok()) << q.status();
  if (!q.ok()) return q.status();
  Planner planner(BuiltinRegistry(), Kb(), Robot(robot));
  return planner.PlanQuery(*q, continuous, beliefs);
}

// Every step's inputs are produced by an earlier step or by the frame.
void ExpectDependenciesRespected(const Plan& plan) {
  std::vector<const AnnotatorDescriptor*> steps;
  for (const auto& name : plan.AnnotatorNames()) steps.push_back(BuiltinRegistry().Find(name));
  for (size_t i = 0; i < steps.size(); ++i) {
    const std::vector<const AnnotatorDescriptor*> earlier(steps.begin(), steps.begin() + i);
    const std::vector<const AnnotatorDescriptor*> later(steps.begin() + i + 1, steps.end());
    EXPECT_EQ(MissingInput(BuiltinRegistry(), earlier, *steps[i], later), "");
  }
}

size_t IndexOf(const Plan& plan, const std::string& name) {
  const auto names = plan.AnnotatorNames();
  return std::find(names.begin(), names.end(), name) - names.begin();
}

// The paper's example: color, shape and location from an empty continuous pipeline.
TEST(PlannerTest, PaperExampleColorShapeLocation) {
  auto plan = PlanFor("(detect (an object (color red) (shape round) (location 'counter_top')))");
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_THAT(plan->AnnotatorNames(),
              IsSupersetOf({"SupportPlanes", "OrganizedClusters", "OrganizedNormals", "Shape",
                            "Color", "Location"}));
  ExpectDependenciesRespected(*plan);
  EXPECT_LT(IndexOf(*plan, "OrganizedNormals"), IndexOf(*plan, "SupportPlanes"));
  EXPECT_LT(IndexOf(*plan, "SupportPlanes"), IndexOf(*plan, "OrganizedClusters"));
  EXPECT_LT(IndexOf(*plan, "OrganizedClusters"), IndexOf(*plan, "Color"));
  EXPECT_LT(IndexOf(*plan, "OrganizedClusters"), IndexOf(*plan, "Shape"));
  // Nothing that was not needed: no blur score, no camera motion, no region filter.
  EXPECT_EQ(plan->steps.size(), 8u) << plan->Format();
  EXPECT_EQ(plan->steps[IndexOf(*plan, "Color")].reason, "asked for: (color red)");
  EXPECT_THAT(plan->steps[IndexOf(*plan, "OrganizedNormals")].reason, HasSubstr("prerequisite of"));
}

TEST(PlannerTest, DeterministicForTheSameInputs) {
  const std::string q = "(detect (an object (color red) (shape round) (location 'counter_top')))";
  auto a = PlanFor(q), b = PlanFor(q);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->Format(), b->Format());
}

TEST(PlannerTest, ColorOnlyRobotAskingForShapeIsRefused) {
  auto plan = PlanFor("(detect (an object (shape round)))", "color-only.yaml");
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_EQ(plan.status().message(),
            "Shape needs the robot capability 'depth', which robot 'color-only' lacks (asked for: "
            "(shape round))");
}

TEST(PlannerTest, LogoIsRefusedByName) {
  auto plan = PlanFor("(detect (an object (logo Mondamin)))");
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.status().message(),
            "no annotator produces Logo, so (logo Mondamin) cannot be perceived (asked for: "
            "(logo Mondamin)); only Goggles would perceive it: Goggles (a web service: text, "
            "logos, barcodes) is out of scope: Sherlock calls no web services");
}

TEST(PlannerTest, ValueOutsideEveryDomainIsRefused) {
  auto plan = PlanFor("(detect (an object (shape pyramid)))");
  ASSERT_FALSE(plan.ok());
  // Every shape expert's domain is named, so the user sees what can be asked instead.
  EXPECT_THAT(plan.status().message(), HasSubstr("no annotator can tell (shape pyramid): "));
  EXPECT_THAT(plan.status().message(), HasSubstr("FootprintShape gives box, round, flat"));
  EXPECT_THAT(plan.status().message(), HasSubstr("; Shape gives box, round, flat"));
}

TEST(PlannerTest, ContinuousPipelineAlreadyServesColor) {
  auto continuous = LoadPipelineSpec(SHERLOCK_SOURCE_DIR "/config/pipelines/continuous.yaml");
  ASSERT_TRUE(continuous.ok()) << continuous.status();
  auto plan = PlanFor("(detect (an object (color red)))", "pr2.yaml", *continuous);
  ASSERT_TRUE(plan.ok()) << plan.status();
  ASSERT_EQ(plan->steps.size(), continuous->steps.size());
  for (size_t i = 0; i < plan->steps.size(); ++i) {
    EXPECT_EQ(plan->steps[i].annotator, continuous->steps[i].annotator);
    EXPECT_TRUE(plan->steps[i].from_continuous);
  }
  // The continuous steps keep their parameters.
  const PipelineSpec spec = plan->ToPipelineSpec("planned");
  EXPECT_EQ(spec.steps[IndexOf(*plan, "Location")].params.count("map"), 1u);
}

TEST(PlannerTest, ObjectDrivenPlanningExpandsTheClass) {
  auto plan = PlanFor("(detect (an object (class 'KnusperHonig')))");
  ASSERT_TRUE(plan.ok()) << plan.status();
  // KnusperHonig is a green box of medium size: colour, shape and size (Geometry) are perceived.
  EXPECT_THAT(plan->AnnotatorNames(), IsSupersetOf({"Color", "Shape", "Geometry"}));
  EXPECT_THAT(plan->steps[IndexOf(*plan, "Color")].reason,
              HasSubstr("visual property (color green) of KnusperHonig"));
  ExpectDependenciesRespected(*plan);
}

TEST(PlannerTest, TypeExpansionNotesWhatCannotBePerceived) {
  auto plan = PlanFor("(detect (an object (type 'Food')))");
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_THAT(plan->AnnotatorNames(), IsSupersetOf({"Color", "Shape", "Geometry"}));
  // MondaminPancakeMix's logo cannot be perceived yet: a note, not a refusal.
  EXPECT_THAT(plan->Format(), HasSubstr("not perceived: visual property (logo Mondamin)"));
}

TEST(PlannerTest, DescriptionTypeIsAClass) {
  auto plan = PlanFor("(detect (a cup))");
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_THAT(plan->AnnotatorNames(), IsSupersetOf({"Shape"}));
  EXPECT_THAT(plan->Format(), HasSubstr("(shape cylinder) is perceived as round"));
  auto unknown = PlanFor("(detect (a teapot))");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.status().message(), "the object type: no class 'teapot' in the knowledge base");
}

TEST(PlannerTest, KnownContainerRestrictsTheGenerators) {
  CandidateObject rack;
  rack.id = "rack-1";
  rack.class_name = "TubeRack";
  CandidateObject plate;
  plate.id = "plate-1";
  plate.class_name = "WhitePlate";
  VectorBelievedObjects beliefs({rack, plate});
  auto tubes = PlanFor("(detect (a centrifuge-tube))", "pr2.yaml", {"empty", {}}, &beliefs);
  ASSERT_TRUE(tubes.ok()) << tubes.status();
  ASSERT_LT(IndexOf(*tubes, "OrganizedClusters"), tubes->steps.size()) << tubes->Format();
  const PlannedStep& clusters = tubes->steps[IndexOf(*tubes, "OrganizedClusters")];
  ASSERT_EQ(clusters.regions.size(), 1u);
  EXPECT_EQ(clusters.regions[0].object_id, "rack-1");
  EXPECT_EQ(clusters.regions[0].relation, "in");
  EXPECT_EQ(clusters.regions[0].because, "Tube isFoundIn TubeRack");
  // The same mechanism for cutlery on plates; nothing for objects without such knowledge.
  auto spoons = PlanFor("(detect (a spoon))", "pr2.yaml", {"empty", {}}, &beliefs);
  ASSERT_TRUE(spoons.ok()) << spoons.status();
  // Spoons are flat: the image-space generator is planned, and it is the one restricted.
  ASSERT_LT(IndexOf(*spoons, "FlatObjects"), spoons->steps.size()) << spoons->Format();
  const auto& spoon_regions = spoons->steps[IndexOf(*spoons, "FlatObjects")].regions;
  ASSERT_EQ(spoon_regions.size(), 1u);
  EXPECT_EQ(spoon_regions[0].object_id, "plate-1");
  EXPECT_EQ(spoon_regions[0].because, "Cutlery isFoundOn Plate");
  auto cups = PlanFor("(detect (a cup))", "pr2.yaml", {"empty", {}}, &beliefs);
  ASSERT_TRUE(cups.ok());
  ASSERT_LT(IndexOf(*cups, "OrganizedClusters"), cups->steps.size()) << cups->Format();
  EXPECT_TRUE(cups->steps[IndexOf(*cups, "OrganizedClusters")].regions.empty());
}

// The region is the believed object's box, which the planned run searches (region_search.h);
// the plan shows it under the generator it widens.
TEST(PlannerTest, TheRegionIsTheBelievedObjectsBox) {
  CandidateObject rack;
  rack.id = "obj-4";
  rack.class_name = "TubeRack";
  rack.X_WO = Eigen::Isometry3d(Eigen::Translation3d(0.05, 0.40, 0.93));
  rack.extent_m = {0.22, 0.06, 0.05};
  VectorBelievedObjects beliefs({rack});
  auto tubes = PlanFor("(detect (an object (type 'Tube')))", "pr2.yaml", {"empty", {}}, &beliefs);
  ASSERT_TRUE(tubes.ok()) << tubes.status();
  const PlannedStep& clusters = tubes->steps[IndexOf(*tubes, "OrganizedClusters")];
  ASSERT_EQ(clusters.regions.size(), 1u) << tubes->Format();
  ASSERT_TRUE(clusters.regions[0].X_WO.has_value());
  EXPECT_TRUE(clusters.regions[0].X_WO->isApprox(*rack.X_WO));
  EXPECT_EQ(clusters.regions[0].extent_m, rack.extent_m);
  EXPECT_THAT(tubes->Format(),
              HasSubstr("4. OrganizedClusters  (prerequisite of Geometry: Cluster)\n"
                        "     also in #obj-4 (Tube isFoundIn TubeRack), box at 0.05 0.40 0.93 m, "
                        "0.22 x 0.06 x 0.05 m\n"));
  // A cached plan searches where the rack is: moving it by 2 cm changes the key, the jitter of
  // a few millimetres of a standing object's belief does not.
  auto query = query::Parse("(detect (an object (type 'Tube')))");
  ASSERT_TRUE(query.ok());
  const std::string key = Planner::BeliefKey(*query, {rack});
  CandidateObject jittered = rack;
  jittered.X_WO->translation() += Eigen::Vector3d(0.002, -0.002, 0.001);
  EXPECT_EQ(Planner::BeliefKey(*query, {jittered}), key);
  CandidateObject moved = rack;
  moved.X_WO->translation().x() += 0.02;
  EXPECT_NE(Planner::BeliefKey(*query, {moved}), key);
}

// BeliefKey holds what a plan can read of the beliefs: a classified object appearing or going
// changes it (and the plan), an unclassified one or a changed colour does not.
TEST(PlannerTest, BeliefKeyChangesExactlyWithWhatThePlanReads) {
  CandidateObject rack;
  rack.id = "rack-1";
  rack.class_name = "TubeRack";
  CandidateObject blob;
  blob.id = "obj-7";
  blob.symbols["color"] = {{"red", 0.9}};
  auto tubes = query::Parse("(detect (a centrifuge-tube))");
  ASSERT_TRUE(tubes.ok());
  const std::string with_rack = Planner::BeliefKey(*tubes, {rack, blob});
  const std::string without = Planner::BeliefKey(*tubes, {blob});
  EXPECT_NE(with_rack, without);
  blob.symbols["color"] = {{"blue", 0.8}};
  EXPECT_EQ(Planner::BeliefKey(*tubes, {rack, blob}), with_rack);
  EXPECT_EQ(Planner::BeliefKey(*tubes, {rack}), with_rack);
  // The plans differ as the keys do: the rack restricts the clusters.
  VectorBelievedObjects racked({rack});
  VectorBelievedObjects bare({blob});
  auto a = PlanFor("(detect (a centrifuge-tube))", "pr2.yaml", {"empty", {}}, &racked);
  auto b = PlanFor("(detect (a centrifuge-tube))", "pr2.yaml", {"empty", {}}, &bare);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->steps[IndexOf(*a, "OrganizedClusters")].regions.size(), 1u);
  EXPECT_TRUE(b->steps[IndexOf(*b, "OrganizedClusters")].regions.empty());
  // An inspect reads the inspected object's class and shapes, nothing of the others.
  CandidateObject cup;
  cup.id = "obj-3";
  cup.class_name = "Cup";
  cup.symbols["shape"] = {{"round", 0.9}};
  auto inspect = query::Parse("(inspect #obj-3 :volume)");
  ASSERT_TRUE(inspect.ok());
  const std::string cup_key = Planner::BeliefKey(*inspect, {rack, cup});
  EXPECT_EQ(Planner::BeliefKey(*inspect, {cup}), cup_key);
  cup.symbols["shape"] = {{"box", 0.6}, {"round", 0.4}};
  EXPECT_NE(Planner::BeliefKey(*inspect, {cup}), cup_key);
  cup.symbols["shape"] = {{"round", 0.9}};
  cup.class_name = "Bowl";
  EXPECT_NE(Planner::BeliefKey(*inspect, {cup}), cup_key);
}

// Two annotators that need each other's output.
struct CycleA final : Annotator {
  static const AnnotatorDescriptor& Descriptor() {
    static const AnnotatorDescriptor d{
        .name = "CycleA", .input_annotations = {"B"}, .outputs = {{"A", false, {}}}};
    return d;
  }
  explicit CycleA(const ParameterMap&) {}
  Status Process(Cas&, const RunContext&) override { return Status::Ok(); }
};
struct CycleB final : Annotator {
  static const AnnotatorDescriptor& Descriptor() {
    static const AnnotatorDescriptor d{.name = "CycleB",
                                       .input_annotations = {"A"},
                                       .outputs = {{"B", false, {}}, {"Shape", false, {}}}};
    return d;
  }
  explicit CycleB(const ParameterMap&) {}
  Status Process(Cas&, const RunContext&) override { return Status::Ok(); }
};

TEST(PlannerTest, CycleIsRefused) {
  Registry registry;
  registry.Register<CycleA>();
  registry.Register<CycleB>();
  Planner planner(registry, Kb(), Robot("pr2.yaml"));
  auto q = query::Parse("(detect (an object (shape box)))");
  ASSERT_TRUE(q.ok());
  auto plan = planner.PlanQuery(*q, {"empty", {}});
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.status().message(), "the prerequisites form a cycle: CycleB -> CycleA -> CycleB");
}

// FlatObjects (image-space segmentation) is specialised for flat things: it is planned for
// cutlery and (shape flat), and general 3D clusters for everything else.
TEST(PlannerTest, SpecialisedGeneratorOnlyForItsSpeciality) {
  auto flat = PlanFor("(detect (an object (shape flat)))");
  ASSERT_TRUE(flat.ok()) << flat.status();
  EXPECT_THAT(flat->AnnotatorNames(), ::testing::Contains("FlatObjects"));
  EXPECT_THAT(flat->AnnotatorNames(), ::testing::Not(::testing::Contains("OrganizedClusters")));
  auto knife = PlanFor("(detect (a knife))");
  ASSERT_TRUE(knife.ok()) << knife.status();
  EXPECT_THAT(knife->AnnotatorNames(), ::testing::Contains("FlatObjects"));
  auto round = PlanFor("(detect (an object (shape round)))");
  ASSERT_TRUE(round.ok()) << round.status();
  EXPECT_THAT(round->AnnotatorNames(), ::testing::Contains("OrganizedClusters"));
  EXPECT_THAT(round->AnnotatorNames(), ::testing::Not(::testing::Contains("FlatObjects")));
}

TEST(PlannerTest, InspectKeywords) {
  auto plan = PlanFor("(inspect #obj-1 :pose)");
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_THAT(plan->AnnotatorNames(), IsSupersetOf({"Geometry"}));
}

}  // namespace
}  // namespace sherlock::kb
