#include "kb/knowledge_base.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace sherlock::kb {
namespace {

using ::testing::ElementsAre;
using ::testing::FieldsAre;

class KnowledgeBaseTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto loaded = KnowledgeBase::Load(nullptr);
    ASSERT_TRUE(loaded.ok()) << loaded.status();
    kb_ = new KnowledgeBase(std::move(loaded).value());
  }
  static ClassId C(std::string_view name) { return kb_->FindClass(name).value(); }
  static std::vector<std::pair<std::string, std::string>> Visual(std::string_view name) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& f : kb_->VisualProperties(C(name))) out.push_back({f.attribute, f.value});
    return out;
  }
  static KnowledgeBase* kb_;
};
KnowledgeBase* KnowledgeBaseTest::kb_ = nullptr;

using P = std::pair<std::string, std::string>;

TEST_F(KnowledgeBaseTest, VisualPropertiesIncludeInheritedOnes) {
  EXPECT_THAT(Visual("KnusperHonig"),
              ElementsAre(P{"color", "green"}, P{"size", "medium"}, P{"shape", "box"}));
  EXPECT_THAT(Visual("MondaminPancakeMix"), ElementsAre(P{"color", "yellow"}, P{"size", "medium"},
                                                        P{"logo", "Mondamin"}, P{"shape", "box"}));
  // The nearest value wins: RedMug's cylinder from Cup, nothing from further up.
  EXPECT_THAT(Visual("RedMug"), ElementsAre(P{"color", "red"}, P{"shape", "cylinder"}));
}

TEST_F(KnowledgeBaseTest, UsualPlaces) {
  const auto tube = kb_->UsualPlaces(C("CentrifugeTube"));
  ASSERT_EQ(tube.size(), 1u);
  EXPECT_EQ(tube[0].relation, "in");
  EXPECT_EQ(tube[0].place, C("TubeRack"));
  std::vector<std::string> spoon;
  for (const auto& p : kb_->UsualPlaces(C("Spoon"))) {
    spoon.push_back(p.relation + " " + kb_->ontology().Class(p.place).local_name);
  }
  EXPECT_THAT(spoon, ::testing::UnorderedElementsAre("in Drawer", "on Plate"));
}

TEST_F(KnowledgeBaseTest, CylinderIsRound) {
  EXPECT_TRUE(kb_->ValueSatisfies("shape", "round", "cylinder"));
  EXPECT_FALSE(kb_->ValueSatisfies("shape", "cylinder", "round"));
  EXPECT_FALSE(kb_->ValueSatisfies("shape", "box", "round"));
  EXPECT_TRUE(kb_->ValueSatisfies("color", "green", "green"));
  EXPECT_EQ(kb_->AppearanceClass("color", "yellow"), C("YellowColor"));
}

TEST_F(KnowledgeBaseTest, SelfAndSubClasses) {
  const auto food = kb_->SelfAndSubClasses(C("Food"));
  EXPECT_TRUE(std::count(food.begin(), food.end(), C("KnusperHonig")));
  EXPECT_TRUE(std::count(food.begin(), food.end(), C("Food")));
  EXPECT_FALSE(std::count(food.begin(), food.end(), C("Plate")));
}

}  // namespace
}  // namespace sherlock::kb
