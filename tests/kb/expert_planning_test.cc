// Inspect planning and the experts' knowledge (kb/ontologies/expert_knowledge.ttl): each query
// gets exactly the experts it needs, chosen from the class of the believed object and the
// attributes asked; out-of-scope experts are refused by name. Also through `sherlock plan`.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "annotators/register.h"
#include "engine/pipeline/pipeline.h"
#include "engine/query/parser.h"
#include "kb/planning/planner.h"
#include "tests/integration/daemon_process.h"

namespace sherlock::kb {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::Not;

const std::vector<std::string> kExperts = {
    "SacModelFitter",     "ContainerOpening", "HandleDetector",  "BoxGraspPoints",
    "TransparentObjects", "ShelfFloors",      "ShelfSeparators", "ShelfLabelStrips",
    "FacingCount",        "CapDetector",      "CupHandle"};

const KnowledgeBase& Kb() {
  static const KnowledgeBase* kb = [] {
    auto loaded = KnowledgeBase::Load(&BuiltinRegistry());
    EXPECT_TRUE(loaded.ok()) << loaded.status();
    return new KnowledgeBase(std::move(loaded).value());
  }();
  return *kb;
}

PipelineSpec Continuous() {
  auto spec = LoadPipelineSpec(SHERLOCK_SOURCE_DIR "/config/pipelines/continuous.yaml");
  EXPECT_TRUE(spec.ok()) << spec.status();
  return spec.ok() ? *spec : PipelineSpec{};
}

Result<Plan> PlanFor(const std::string& text, std::vector<CandidateObject> objects = {}) {
  auto q = query::Parse(text);
  EXPECT_TRUE(q.ok()) << q.status();
  if (!q.ok()) return q.status();
  auto robot = LoadRobotDescription(SHERLOCK_SOURCE_DIR "/config/robots/pr2.yaml");
  EXPECT_TRUE(robot.ok()) << robot.status();
  Planner planner(BuiltinRegistry(), Kb(), *robot);
  const VectorBelievedObjects beliefs(std::move(objects));
  return planner.PlanQuery(*q, Continuous(), &beliefs);
}

CandidateObject Object(const std::string& id, const std::string& cls,
                       const std::string& shape = "") {
  CandidateObject c;
  c.id = id;
  c.class_name = cls;
  if (!shape.empty()) c.symbols["shape"] = {{shape, 1.0}};
  return c;
}

// The experts (of kExperts) a plan runs, in plan order.
std::vector<std::string> ExpertsIn(const Plan& plan) {
  std::vector<std::string> out;
  for (const std::string& name : plan.AnnotatorNames()) {
    if (std::find(kExperts.begin(), kExperts.end(), name) != kExperts.end()) out.push_back(name);
  }
  return out;
}

using Names = std::vector<std::string>;

TEST(ExpertPlanning, ContinuousQueriesRunNoExperts) {
  for (const char* q : {"(detect (an object (color red)))", "(detect (an object (shape round)))",
                        "(detect (an object (type 'Food')))", "(inspect #cup-1 :pose)"}) {
    auto plan = PlanFor(q, {Object("cup-1", "Cup")});
    ASSERT_TRUE(plan.ok()) << q << ": " << plan.status();
    EXPECT_EQ(ExpertsIn(*plan), Names{}) << q;
  }
}

TEST(ExpertPlanning, CapacityPlansTheCylinderFitter) {
  auto plan = PlanFor("(detect (an object (capacity (>= 2 l))))");
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_EQ(ExpertsIn(*plan), Names{"SacModelFitter"});
}

TEST(ExpertPlanning, VolumeOfACylindricalContainer) {
  // A bottle is a container whose class is cylindrical: the cylinder fitter.
  auto bottle = PlanFor("(inspect #b-1 :volume)", {Object("b-1", "Bottle")});
  ASSERT_TRUE(bottle.ok()) << bottle.status();
  EXPECT_EQ(ExpertsIn(*bottle), Names{"SacModelFitter"});
  EXPECT_THAT(bottle->Format(), HasSubstr("inspect :volume of #b-1 (Bottle is a Container, its "
                                          "class's shape is cylinder)"));
  // A pot has no shape in the knowledge base; perceived as a cylinder it qualifies too.
  auto pot = PlanFor("(inspect #p-1 :volume)", {Object("p-1", "Pot", "cylinder")});
  ASSERT_TRUE(pot.ok()) << pot.status();
  EXPECT_EQ(ExpertsIn(*pot), Names{"SacModelFitter"});
  // A cereal box's volume is its bounding box's: no fitter, and the plan says why.
  auto box = PlanFor("(inspect #c-1 :volume)", {Object("c-1", "KnusperHonig")});
  ASSERT_TRUE(box.ok()) << box.status();
  EXPECT_EQ(ExpertsIn(*box), Names{});
  EXPECT_THAT(box->Format(), HasSubstr("SacModelFitter not planned"));
}

TEST(ExpertPlanning, OpeningOfAContainer) {
  auto plan = PlanFor("(inspect #b-1 :opening)", {Object("b-1", "ReagentBottle")});
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_EQ(ExpertsIn(*plan), (Names{"SacModelFitter", "ContainerOpening"}));
}

TEST(ExpertPlanning, GraspPointsByClass) {
  // A cup's handle is a protrusion off its cylinder: the fitter, then the cup-handle expert.
  auto cup = PlanFor("(inspect #cup-1 :grasp-points)", {Object("cup-1", "Mug")});
  ASSERT_TRUE(cup.ok()) << cup.status();
  EXPECT_EQ(ExpertsIn(*cup), (Names{"SacModelFitter", "CupHandle"}));
  auto box = PlanFor("(inspect #box-1 :grasp-points)", {Object("box-1", "CerealBox")});
  ASSERT_TRUE(box.ok()) << box.status();
  EXPECT_EQ(ExpertsIn(*box), Names{"BoxGraspPoints"});
  // Pose and grasp points of a cup together: still only the cup's handle.
  auto both = PlanFor("(inspect #cup-1 :pose :grasp-points)", {Object("cup-1", "Cup")});
  ASSERT_TRUE(both.ok()) << both.status();
  EXPECT_EQ(ExpertsIn(*both), (Names{"SacModelFitter", "CupHandle"}));
  // A drawer is opened by the handle on its front.
  auto drawer = PlanFor("(inspect #d-1 :grasp-points)", {Object("d-1", "Drawer")});
  ASSERT_TRUE(drawer.ok()) << drawer.status();
  EXPECT_EQ(ExpertsIn(*drawer), Names{"HandleDetector"});
}

TEST(ExpertPlanning, HandlesByType) {
  auto plan = PlanFor("(detect (an object (type 'Handle') (part-of (an object (type 'Drawer')))))");
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_EQ(ExpertsIn(*plan), Names{"HandleDetector"});
  EXPECT_THAT(plan->Format(), HasSubstr("HandleDetector recognises Handle"));
}

// The continuous pipeline's 3D clusters do not see a knife lying flat, though its Shape would
// describe one: a query for flat things (itself, or through the class's visual properties) adds
// the generator made for them beside it.
TEST(ExpertPlanning, AGeneratorMadeForWhatIsAskedIsPlannedBesideTheContinuousOnes) {
  for (const char* q :
       {"(detect (an object (type 'Knife')))", "(detect (an object (type 'Cutlery')))",
        "(detect (an object (shape flat)))"}) {
    auto plan = PlanFor(q);
    ASSERT_TRUE(plan.ok()) << q << ": " << plan.status();
    EXPECT_THAT(plan->AnnotatorNames(), Contains("FlatObjects")) << q;
    EXPECT_THAT(plan->AnnotatorNames(), Contains("OrganizedClusters")) << q;
    EXPECT_THAT(plan->Format(),
                HasSubstr("FlatObjects is made for (shape flat), asked: (shape flat)"))
        << q;
  }
  auto round = PlanFor("(detect (an object (shape round)))");
  ASSERT_TRUE(round.ok()) << round.status();
  EXPECT_THAT(round->AnnotatorNames(), Not(Contains("FlatObjects")));
}

TEST(ExpertPlanning, CapsAndLidsOfContainers) {
  auto cap = PlanFor("(inspect #b-1 :cap)", {Object("b-1", "ReagentBottle")});
  ASSERT_TRUE(cap.ok()) << cap.status();
  EXPECT_EQ(ExpertsIn(*cap), (Names{"SacModelFitter", "CapDetector"}));
  auto lid = PlanFor("(detect (an object (type 'Lid')))");
  ASSERT_TRUE(lid.ok()) << lid.status();
  EXPECT_THAT(ExpertsIn(*lid), Contains("CapDetector"));
  EXPECT_THAT(ExpertsIn(*lid), Not(Contains("HandleDetector")));
}

// A shelf scan's pipeline: each shelf part gets its own expert; all of them for shop items,
// which is config/pipelines/scan-shelf.yaml.
TEST(ExpertPlanning, ShelfScansPlanOnlyTheShelfExperts) {
  const std::vector<std::pair<std::string, Names>> cases = {
      {"ShelfFloor", {"ShelfFloors"}},
      {"Separator", {"ShelfSeparators"}},
      {"Barcode", {"ShelfLabelStrips"}},
      {"ShopItem", {"ShelfFloors", "ShelfSeparators", "ShelfLabelStrips"}}};
  for (const auto& [type, experts] : cases) {
    auto plan = PlanFor("(scan (an object (type '" + type + "')) (command start))");
    ASSERT_TRUE(plan.ok()) << type << ": " << plan.status();
    Names found = ExpertsIn(*plan);
    std::sort(found.begin(), found.end());
    Names want = experts;
    std::sort(want.begin(), want.end());
    EXPECT_EQ(found, want) << type;
  }
  auto plan = PlanFor("(scan (an object (type 'ShopItem')) (command start))");
  ASSERT_TRUE(plan.ok()) << plan.status();
  auto file = LoadPipelineSpec(SHERLOCK_SOURCE_DIR "/config/pipelines/scan-shelf.yaml");
  ASSERT_TRUE(file.ok()) << file.status();
  Names planned = plan->AnnotatorNames(), written;
  for (const StepSpec& step : file->steps) written.push_back(step.annotator);
  std::sort(planned.begin(), planned.end());
  std::sort(written.begin(), written.end());
  EXPECT_EQ(planned, written);
}

// A count of a product of known size in a facing is planned by volume: the expert the knowledge
// base names for counting products (FacingCount), told the facing and the product's size, after
// only the continuous steps that make what it reads. Counts of anything else stay counts of
// believed objects (a detect's plan).
TEST(ExpertPlanning, CountOfAProductInAFacingPlansOnlyFacingCount) {
  auto plan = PlanFor("(count (an object (type 'AN1003') (pose (0.25 0.1 0.9)) (width 7 cm)))");
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_EQ(plan->AnnotatorNames(), (Names{"DepthToCloud", "OrganizedNormals", "FacingCount"}));
  EXPECT_EQ(plan->counting_expert, "FacingCount");
  const PipelineSpec spec = plan->ToPipelineSpec("count");
  ASSERT_EQ(spec.steps.size(), 3u);
  const auto& params = spec.steps[2].params;
  EXPECT_EQ(std::get<double>(params.at("facing_x")), 0.25);
  EXPECT_EQ(std::get<double>(params.at("facing_y")), 0.1);
  EXPECT_EQ(std::get<double>(params.at("facing_z")), 0.9);
  EXPECT_NEAR(std::get<double>(params.at("width_m")), 0.07, 1e-12);
  EXPECT_EQ(std::get<double>(params.at("product_depth_m")), 0.066);  // sk:productDepth of AN1003
  EXPECT_EQ(std::get<double>(params.at("product_height_m")), 0.12);
  EXPECT_EQ(std::get<std::string>(params.at("product_class")), "AN1003");
  EXPECT_THAT(plan->steps[2].reason,
              HasSubstr("count of AN1003 in the facing at (0.250 0.100 0.900), 7.0 cm wide"));
  auto built = Pipeline::Build(BuiltinRegistry(), spec);
  EXPECT_TRUE(built.ok()) << built.status();

  // No region, or a class without a product size: a count of believed objects, no FacingCount.
  for (const char* text : {"(count (an object (type 'AN1003')))",
                           "(count (an object (type 'Cup') (pose (0.2 0.1 0.9)) (width 7 cm)))",
                           "(count (an object (color red) (pose (0.2 0.1 0.9)) (width 7 cm)))"}) {
    auto other = PlanFor(text);
    ASSERT_TRUE(other.ok()) << text << ": " << other.status();
    EXPECT_THAT(other->AnnotatorNames(), Not(Contains("FacingCount"))) << text;
    EXPECT_EQ(other->counting_expert, "") << text;
  }
  auto half = PlanFor("(count (an object (type 'AN1003') (width 7 cm)))");
  ASSERT_FALSE(half.ok());
  EXPECT_EQ(half.status().message(), "count: a region needs both (pose (x y z)) and (width w)");
  auto flat = PlanFor("(count (an object (type 'AN1003') (pose (0.2 0.1)) (width 7 cm)))");
  ASSERT_FALSE(flat.ok());
  EXPECT_EQ(flat.status().message(),
            "count: (pose ...) must be a list of numbers, (pose (x y z)) or (pose (x y z qx qy qz "
            "qw)) in metres");
  // The paper's form: (count (object (detect (an object ((type 'ANXXXX') (pose (x y z qx qy qz
  // qw)) (width 0.05)))))), the width in metres.
  auto paper = PlanFor(
      "(count (object (detect (an object ((type 'AN1003') (pose (0.25 0.1 0.9 0 0 0 1)) "
      "(width 0.072))))))");
  ASSERT_TRUE(paper.ok()) << paper.status();
  EXPECT_EQ(paper->AnnotatorNames(), (Names{"DepthToCloud", "OrganizedNormals", "FacingCount"}));
  EXPECT_EQ(std::get<double>(paper->steps[2].params.at("width_m")), 0.072);
  EXPECT_EQ(std::get<double>(paper->steps[2].params.at("facing_x")), 0.25);
}

TEST(ExpertPlanning, GlassesByType) {
  auto plan = PlanFor("(detect (an object (type 'Glass')))");
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_EQ(ExpertsIn(*plan), Names{"TransparentObjects"});
}

TEST(ExpertPlanning, OutOfScopeExpertsRefusedByName) {
  auto logo = PlanFor("(detect (an object (logo Mondamin)))");
  ASSERT_FALSE(logo.ok());
  EXPECT_THAT(logo.status().message(), HasSubstr("only Goggles would perceive it"));
  auto simtrack = PlanFor("(inspect #cup-1 :cad-model)", {Object("cup-1", "Cup")});
  ASSERT_FALSE(simtrack.ok());
  EXPECT_THAT(simtrack.status().message(), HasSubstr("SimTrack"));
  auto caffe = PlanFor("(detect (an object (descriptor Caffe)))");
  ASSERT_FALSE(caffe.ok());
  EXPECT_EQ(caffe.status().message(),
            "(descriptor Caffe) asks for DeepNetworkFeatures, which Sherlock refuses: "
            "deep-network features (the paper's CaffeAnnotator) are out of scope");
  auto goggles = PlanFor("(detect (an object (text Goggles)))");
  ASSERT_FALSE(goggles.ok());
  EXPECT_THAT(goggles.status().message(), HasSubstr("asks for Goggles"));
}

TEST(ExpertPlanning, Deterministic) {
  const std::vector<CandidateObject> objects = {Object("b-1", "Bottle")};
  auto a = PlanFor("(inspect #b-1 :opening :volume :grasp-points)", objects);
  auto b = PlanFor("(inspect #b-1 :opening :volume :grasp-points)", objects);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->Format(), b->Format());
}

// `sherlock plan` prints the plan: each query shows only the experts it needs.
TEST(ExpertPlanning, SherlockPlanShowsOnlyTheExpertsNeeded) {
  struct Case {
    std::vector<std::string> args;
    Names experts;
  };
  const std::vector<Case> cases = {
      {{"(detect (an object (color green)))"}, {}},
      {{"(detect (an object (capacity (>= 2 l))))"}, {"SacModelFitter"}},
      {{"(inspect #cup-1 :grasp-points)", "--object", "cup-1=Cup"},
       {"SacModelFitter", "CupHandle"}},
      {{"(inspect #b-1 :cap)", "--object", "b-1=Bottle"}, {"SacModelFitter", "CapDetector"}},
      {{"(scan (an object (type 'ShelfFloor')) (command start))"}, {"ShelfFloors"}},
      {{"(scan (an object (type 'ShopItem')) (command start))"},
       {"ShelfFloors", "ShelfSeparators", "ShelfLabelStrips"}},
      {{"(inspect #box-1 :grasp-points)", "--object", "box-1=CerealBox"}, {"BoxGraspPoints"}},
      {{"(inspect #b-1 :opening)", "--object", "b-1=Bottle"},
       {"SacModelFitter", "ContainerOpening"}},
      {{"(detect (an object (type 'Handle')))"}, {"HandleDetector"}},
      {{"(detect (an object (type 'Glass')))"}, {"TransparentObjects"}},
      {{"(count (an object (type 'AN1003') (pose (0.2 0.1 0.9)) (width 7 cm)))"}, {"FacingCount"}},
      {{"(count (an object (color red)))"}, {}},
  };
  for (const Case& c : cases) {
    std::vector<std::string> argv = {testing::BinaryPath("sherlock"), "plan"};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    std::string out;
    ASSERT_EQ(testing::RunCommand(argv, out), 0) << c.args[0] << "\n" << out;
    for (const std::string& expert : kExperts) {
      const bool wanted = std::find(c.experts.begin(), c.experts.end(), expert) != c.experts.end();
      // Steps print as "  N. Name  (reason)".
      EXPECT_EQ(out.find(". " + expert + " ") != std::string::npos, wanted)
          << c.args[0] << ": " << expert << "\n"
          << out;
    }
  }
  std::string out;
  EXPECT_EQ(
      testing::RunCommand(
          {testing::BinaryPath("sherlock"), "plan", "(detect (an object (logo Mondamin)))"}, out),
      1);
  EXPECT_THAT(out, HasSubstr("Goggles"));
}

}  // namespace
}  // namespace sherlock::kb
