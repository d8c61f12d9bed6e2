#include "engine/annotator/registry.h"

#include <gtest/gtest.h>

#include "test_annotators.h"

namespace sherlock {
namespace {

using testing::TestRegistry;

TEST(RegistryTest, ListsDescriptorsWithoutConstructingAnything) {
  const Registry& registry = TestRegistry();
  const int before = testing::constructions;
  std::vector<std::string> names;
  for (const auto* d : registry.Descriptors()) names.push_back(d->name);
  EXPECT_EQ(names, (std::vector<std::string>{"BarrierX", "BarrierY", "FrameLevel", "Generator",
                                             "MarkerX", "MarkerY", "NeedsX", "Sleeper",
                                             "SleepingGenerator", "Thrower"}));
  EXPECT_EQ(testing::constructions, before);
}

TEST(RegistryTest, BuildsByNameWithDefaultsAndGivenParameters) {
  auto built = TestRegistry().Build("FrameLevel", {{"scale", int64_t{2}}});
  ASSERT_TRUE(built.ok()) << built.status();
  auto params = TestRegistry().ResolveParameters("FrameLevel", {{"scale", int64_t{2}}});
  ASSERT_TRUE(params.ok());
  EXPECT_DOUBLE_EQ(params->GetDouble("scale"), 2.0);  // an int where a double is asked
  EXPECT_EQ(params->GetString("label"), "a");         // the default
}

TEST(RegistryTest, RejectsUnknownAnnotatorsByName) {
  auto built = TestRegistry().Build("Nope");
  ASSERT_FALSE(built.ok());
  EXPECT_EQ(built.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(built.status().message(), "unknown annotator 'Nope'");
}

TEST(RegistryTest, RejectsUnknownParametersByName) {
  auto built = TestRegistry().Build("FrameLevel", {{"scael", 1.0}});
  ASSERT_FALSE(built.ok());
  EXPECT_EQ(built.status().message(),
            "annotator 'FrameLevel' has no parameter 'scael' (it takes: scale, label)");
  built = TestRegistry().Build("MarkerX", {{"x", 1.0}});
  EXPECT_EQ(built.status().message(), "annotator 'MarkerX' has no parameter 'x' (it takes none)");
}

TEST(RegistryTest, RejectsParametersOfTheWrongType) {
  auto built = TestRegistry().Build("FrameLevel", {{"scale", std::string("big")}});
  ASSERT_FALSE(built.ok());
  EXPECT_EQ(built.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(built.status().message(),
            "parameter 'scale' of 'FrameLevel' must be of type double, got 'big'");
  built = TestRegistry().Build("Generator", {{"count", 2.5}});
  EXPECT_EQ(built.status().message(),
            "parameter 'count' of 'Generator' must be of type int, got '2.5'");
}

}  // namespace
}  // namespace sherlock
