#include "kb/matching/matcher.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/query/parser.h"

namespace sherlock::kb {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

const KnowledgeBase& Kb() {
  static const KnowledgeBase* kb = [] {
    auto loaded = KnowledgeBase::Load(nullptr);
    EXPECT_TRUE(loaded.ok()) << loaded.status();
    return new KnowledgeBase(std::move(loaded).value());
  }();
  return *kb;
}

CandidateObject Object(const std::string& id, const std::string& cls, Eigen::Vector3d p_W,
                       Eigen::Vector3d extent_m) {
  CandidateObject o;
  o.id = id;
  o.class_name = cls;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.translation() = p_W;
  o.X_WO = X_WO;
  o.extent_m = extent_m;
  return o;
}

// A kitchen belief state: the RoboSherlock counter (top at z = 0.9 m), an oven with knobs, pots.
std::vector<CandidateObject> Kitchen() {
  std::vector<CandidateObject> w;
  auto cereal = Object("kh", "KnusperHonig", {1.0, 0.3, 1.0125}, {0.076, 0.155, 0.225});
  cereal.symbols = {{"color", {{"green", 0.7}, {"white", 0.3}}},
                    {"shape", {{"box", 0.9}}},
                    {"size", {{"medium", 1.0}}}};
  cereal.region = "counter_top";
  cereal.region_category = "table-top";
  w.push_back(cereal);
  auto plate = Object("plate-1", "WhitePlate", {1.0, 0.0, 0.91}, {0.27, 0.27, 0.02});
  plate.symbols = {{"color", {{"white", 0.9}}}, {"shape", {{"flat", 0.8}}}};
  plate.region = "counter_top";
  w.push_back(plate);
  auto bowl = Object("bowl-1", "WhiteBowl", {1.0, 0.0, 0.955}, {0.16, 0.16, 0.07});
  bowl.symbols = {{"color", {{"white", 0.9}}}, {"shape", {{"round", 0.7}}}};
  bowl.quantities = {{"capacity", 0.0008}};
  bowl.contains = {"spoon-1"};
  w.push_back(bowl);
  auto spoon = Object("spoon-1", "BlueSpoon", {1.0, 0.02, 0.95}, {0.15, 0.03, 0.01});
  spoon.symbols = {{"color", {{"blue", 0.8}}}};
  w.push_back(spoon);
  auto cup = Object("cup-1", "RedMug", {0.8, -0.3, 0.95}, {0.08, 0.08, 0.1});
  cup.symbols = {{"color", {{"red", 0.9}}}, {"shape", {{"cylinder", 0.6}}}};
  w.push_back(cup);
  // Seen from the robot at the origin, the glass stands in front of the cup.
  auto glass = Object("glass-1", "Glass", {0.6, -0.22, 0.95}, {0.07, 0.07, 0.12});
  w.push_back(glass);
  auto pot_small = Object("pot-1", "Pot", {1.5, 1.0, 0.95}, {0.2, 0.2, 0.12});
  pot_small.quantities = {{"capacity", 0.0015}};
  w.push_back(pot_small);
  auto pot_empty = Object("pot-2", "Pot", {1.5, 1.3, 0.95}, {0.25, 0.25, 0.15});
  pot_empty.quantities = {{"capacity", 0.003}};
  w.push_back(pot_empty);
  auto pot_full = Object("pot-3", "Pot", {1.5, 1.6, 0.95}, {0.3, 0.3, 0.2});
  pot_full.quantities = {{"capacity", 0.005}};
  pot_full.contains = {"spoon-2"};
  w.push_back(pot_full);
  w.push_back(Object("spoon-2", "Spoon", {1.5, 1.6, 1.0}, {0.15, 0.03, 0.01}));
  w.push_back(Object("oven-01", "Oven", {2.0, 0.0, 0.45}, {0.6, 0.6, 0.9}));
  w.push_back(Object("oven-02", "Oven", {2.0, 1.0, 0.45}, {0.6, 0.6, 0.9}));
  auto knob1 = Object("knob-1", "TurningKnob", {1.68, 0.1, 0.8}, {0.04, 0.04, 0.03});
  knob1.part_of = "oven-01";
  w.push_back(knob1);
  auto knob2 = Object("knob-2", "TurningKnob", {1.68, 1.1, 0.8}, {0.04, 0.04, 0.03});
  knob2.part_of = "oven-02";
  w.push_back(knob2);
  return w;
}

Result<MatchResult> MatchQuery(const std::string& text, const KnowledgeBase& kb = Kb(),
                               const std::vector<CandidateObject>& world = Kitchen()) {
  auto q = query::Parse(text);
  EXPECT_TRUE(q.ok()) << q.status();
  if (!q.ok()) return q.status();
  const auto& detect = std::get<query::DetectQuery>(q->body);
  return Matcher(kb).Match(detect.description, world);
}

std::vector<std::string> Ids(const Result<MatchResult>& r) {
  std::vector<std::string> ids;
  EXPECT_TRUE(r.ok()) << r.status();
  if (r.ok()) {
    for (const auto& m : r->matches) ids.push_back(m.id);
  }
  return ids;
}

TEST(MatcherTest, SymbolsAsAnnotatedWithConfidences) {
  auto r = MatchQuery("(detect (an object (color green) (shape box)))");
  ASSERT_THAT(Ids(r), ElementsAre("kh"));
  EXPECT_NEAR(r->matches[0].confidence, 0.7 * 0.9 * 1.0, 1e-9);  // colour, shape, class
  // A second colour with a large enough share counts too.
  EXPECT_THAT(Ids(MatchQuery("(detect (an object (color white) (size medium)))")),
              ElementsAre("kh"));
}

TEST(MatcherTest, CylinderIsRound) {
  EXPECT_THAT(Ids(MatchQuery("(detect (an object (shape round)))")),
              ElementsAre("bowl-1", "cup-1"));
  EXPECT_THAT(Ids(MatchQuery("(detect (an object (shape cylinder)))")), ElementsAre("cup-1"));
}

TEST(MatcherTest, TypeAndClassThroughTheReasoner) {
  EXPECT_THAT(Ids(MatchQuery("(detect (an object (type 'Food')))")), ElementsAre("kh"));
  EXPECT_THAT(Ids(MatchQuery("(detect (an object (type 'Box')))")), ElementsAre("kh"));
  EXPECT_THAT(Ids(MatchQuery("(detect (an object (class 'KnusperHonig')))")), ElementsAre("kh"));
  EXPECT_THAT(Ids(MatchQuery("(detect (a cutlery))")), ElementsAre("spoon-1", "spoon-2"));
  EXPECT_THAT(Ids(MatchQuery("(detect (an object (type 'Food') (color red)))")), ElementsAre());
  auto unknown = MatchQuery("(detect (an object (type 'Teapot')))");
  EXPECT_EQ(unknown.status().message(), "no class 'Teapot' in the knowledge base");
}

// The cereal box is Food only because the ontology says KnusperHonig is a Cereal: without that
// axiom the same object no longer answers (type 'Food').
TEST(MatcherTest, FoodNeedsTheAxiom) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(SHERLOCK_BINARY_DIR) / "matcher_test_ontologies";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& entry : fs::directory_iterator(ProjectOntologyDir())) {
    fs::copy_file(entry.path(), dir / entry.path().filename());
  }
  std::ifstream in(dir / "scenarios.ttl");
  std::stringstream text;
  text << in.rdbuf();
  std::string scenarios = text.str();
  const std::string axiom = "rdfs:subClassOf :CerealBox , :Cereal , :Product ;";
  ASSERT_NE(scenarios.find(axiom), std::string::npos);
  scenarios.replace(scenarios.find(axiom), axiom.size(), "rdfs:subClassOf :CerealBox , :Product ;");
  std::ofstream(dir / "scenarios.ttl") << scenarios;
  auto ontology = LoadOntologyDir(dir.string());
  ASSERT_TRUE(ontology.ok()) << ontology.status();
  const KnowledgeBase without(std::move(ontology).value());
  EXPECT_THAT(Ids(MatchQuery("(detect (an object (type 'Food')))", without)), ElementsAre());
  EXPECT_THAT(Ids(MatchQuery("(detect (an object (type 'Box')))", without)), ElementsAre("kh"));
}

// A recogniser names the cereal box's kind (CerealBox) but not its brand: a green box of medium
// size recognised as a CerealBox is a KnusperHonig by its looks, and so Food; a red one is not.
TEST(MatcherTest, ARecognisedClassIsRefinedByTheVisualPropertiesOfItsSubclasses) {
  auto green = Object("box-g", "CerealBox", {0.0, 0.4, 0.96}, {0.155, 0.076, 0.225});
  green.symbols = {
      {"color", {{"green", 0.8}}}, {"shape", {{"box", 0.9}}}, {"size", {{"medium", 1.0}}}};
  auto red = green;
  red.id = "box-r";
  red.symbols["color"] = {{"red", 0.8}};
  auto small = green;
  small.id = "box-s";
  small.symbols["size"] = {{"small", 1.0}};
  const std::vector<CandidateObject> world = {green, red, small};
  EXPECT_THAT(Ids(MatchQuery("(detect (an object (class 'KnusperHonig')))", Kb(), world)),
              ElementsAre("box-g"));
  EXPECT_THAT(Ids(MatchQuery("(detect (an object (type 'Food')))", Kb(), world)),
              ElementsAre("box-g"));
  EXPECT_THAT(Ids(MatchQuery("(detect (an object (type 'CerealBox')))", Kb(), world)),
              ElementsAre("box-g", "box-r", "box-s"));
  auto r = MatchQuery("(detect (an object (type 'Food')))", Kb(), world);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->matches.size(), 1u);
  EXPECT_EQ(r->matches[0].checks[0].had, "CerealBox, a KnusperHonig by its looks");
}

TEST(MatcherTest, Negation) {
  EXPECT_THAT(Ids(MatchQuery("(detect (a container (not (shape round)) (not (type 'Pot'))))")),
              ElementsAre("glass-1", "kh"));  // equal confidence: by id
}

TEST(MatcherTest, LocationAgainstTheMapAndOtherObjects) {
  EXPECT_THAT(Ids(MatchQuery("(detect (an object (location 'counter_top')))")),
              ElementsAre("kh", "plate-1"));
  EXPECT_THAT(Ids(MatchQuery("(detect (an object (location on (category table-top))))")),
              ElementsAre("kh"));
  EXPECT_THAT(Ids(MatchQuery("(detect (a bowl (location on (a plate))))")), ElementsAre("bowl-1"));
  EXPECT_THAT(Ids(MatchQuery("(detect (an object (location in (a bowl))))")),
              ElementsAre("spoon-1"));
  EXPECT_THAT(Ids(MatchQuery("(detect (an object (location in-front-of (a cup))))")),
              ElementsAre("glass-1"));
  EXPECT_THAT(Ids(MatchQuery("(detect (a spoon (location on (a pot))))")), ElementsAre());
}

TEST(MatcherTest, ContainsAndPartOf) {
  EXPECT_THAT(Ids(MatchQuery("(detect (a bowl (contains (a spoon))))")), ElementsAre("bowl-1"));
  EXPECT_THAT(Ids(MatchQuery("(detect (an object (obj-part knob)))")),
              ElementsAre("oven-01", "oven-02"));
  EXPECT_THAT(Ids(MatchQuery("(detect (a knob (part-of (an oven))))")),
              ElementsAre("knob-1", "knob-2"));
}

// The paper's first relational query: an empty container that can hold at least 2 litres.
TEST(MatcherTest, PaperEmptyContainerOfAtLeastTwoLitres) {
  auto r = MatchQuery("(detect (a container (contains nothing) (capacity (>= 2 l))))");
  EXPECT_THAT(Ids(r), ElementsAre("pot-2"));
}

// The paper's second: the pose of the knob on oven-01.
TEST(MatcherTest, PaperPoseOfTheKnobOnTheOven) {
  auto r = MatchQuery("(detect (the knob (part-of #oven-01)))");
  ASSERT_THAT(Ids(r), ElementsAre("knob-1"));
  const auto kitchen = Kitchen();
  const auto& knob = kitchen[r->matches[0].index];
  ASSERT_TRUE(knob.X_WO.has_value());
  EXPECT_TRUE(knob.X_WO->translation().isApprox(Eigen::Vector3d(1.68, 0.1, 0.8)));
}

TEST(MatcherTest, TheWantsExactlyOne) {
  auto r = MatchQuery("(detect (the knob))");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_EQ(r.status().message(),
            "'the' in (the knob) expects exactly one object, found 2: #knob-1 #knob-2");
  auto nested = MatchQuery("(detect (a spoon (location in (the pot))))");
  ASSERT_FALSE(nested.ok());
  EXPECT_THAT(nested.status().message(), HasSubstr("found 3: #pot-1 #pot-2 #pot-3"));
}

TEST(MatcherTest, EmptyResultExplainsItself) {
  auto r = MatchQuery("(detect (an object (color red) (shape box)))");
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_TRUE(r->matches.empty());
  ASSERT_FALSE(r->nearest.empty());
  // The nearest: kh (box but green) and cup-1 (red but a cylinder) fail one check each.
  EXPECT_EQ(r->nearest[0].id, "kh");
  EXPECT_EQ(r->nearest[1].id, "cup-1");
  EXPECT_THAT(r->Explain(), HasSubstr("#kh: color wanted red, had green"));
  EXPECT_THAT(r->Explain(), HasSubstr("#cup-1: shape wanted box, had cylinder"));
}

TEST(MatcherTest, UnitsOfTheWrongDimensionAreAnError) {
  auto r = MatchQuery("(detect (a pot (capacity (>= 2 cm))))");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(r.status().message(), HasSubstr("cm is not a unit of capacity"));
}

}  // namespace
}  // namespace sherlock::kb
