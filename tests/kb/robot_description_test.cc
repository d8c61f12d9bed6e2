#include "kb/robot/robot_description.h"

#include <gtest/gtest.h>

namespace sherlock {
namespace {

TEST(RobotDescriptionTest, TheShippedRobotsLoad) {
  auto pr2 = LoadRobotDescription(std::string(SHERLOCK_SOURCE_DIR) + "/config/robots/pr2.yaml");
  ASSERT_TRUE(pr2.ok()) << pr2.status();
  EXPECT_EQ(pr2->name, "pr2");
  EXPECT_TRUE(pr2->Has("depth"));
  EXPECT_TRUE(pr2->Has("color"));
  auto mono =
      LoadRobotDescription(std::string(SHERLOCK_SOURCE_DIR) + "/config/robots/color-only.yaml");
  ASSERT_TRUE(mono.ok()) << mono.status();
  EXPECT_FALSE(mono->Has("depth"));
}

TEST(RobotDescriptionTest, BadFilesAreNamed) {
  EXPECT_EQ(
      ParseRobotDescription("name: r\ncapabilities: [depth, xray]\n", "r.yaml").status().message(),
      "r.yaml:2: unknown capability 'xray' (known: color, depth, localization)");
  EXPECT_EQ(ParseRobotDescription("capabilities: []\n", "r.yaml").status().message(),
            "r.yaml: a robot description needs a 'name'");
  EXPECT_EQ(ParseRobotDescription("name: r\n", "r.yaml").status().message(),
            "r.yaml: 'capabilities' must be a list (e.g. [depth, color])");
  EXPECT_EQ(LoadRobotDescription("/no/such.yaml").status().code(), StatusCode::kNotFound);
}

}  // namespace
}  // namespace sherlock
