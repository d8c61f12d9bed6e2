#include "engine/pipeline/pipeline_spec.h"

#include <gtest/gtest.h>

namespace sherlock {
namespace {

TEST(PipelineSpecTest, ParsesBareNamesAndParameterMaps) {
  auto spec = ParsePipelineSpec(
      "name: demo\n"
      "annotators:\n"
      "  - Generator\n"
      "  - name: FrameLevel\n"
      "    params: {scale: 2.5, label: 'b', on: true, n: 3}\n",
      "demo.yaml");
  ASSERT_TRUE(spec.ok()) << spec.status();
  EXPECT_EQ(spec->name, "demo");
  ASSERT_EQ(spec->steps.size(), 2u);
  EXPECT_EQ(spec->steps[0].annotator, "Generator");
  EXPECT_TRUE(spec->steps[0].params.empty());
  const auto& p = spec->steps[1].params;
  EXPECT_EQ(std::get<double>(p.at("scale")), 2.5);
  EXPECT_EQ(std::get<std::string>(p.at("label")), "b");
  EXPECT_EQ(std::get<bool>(p.at("on")), true);
  EXPECT_EQ(std::get<int64_t>(p.at("n")), 3);
}

TEST(PipelineSpecTest, ErrorsNameTheFileAndPosition) {
  auto spec = ParsePipelineSpec("name: x\nannotators: [a, {name: b, parms: {}}]\n", "p.yaml");
  ASSERT_FALSE(spec.ok());
  EXPECT_EQ(spec.status().message(),
            "p.yaml:2:27: unknown key 'parms' in step 'b' (expected name, params)");
  spec = ParsePipelineSpec("name: x\nannotators: {a: 1}\n", "p.yaml");
  EXPECT_EQ(spec.status().message(), "p.yaml: 'annotators' must be a list of annotators");
  spec = ParsePipelineSpec("annotators: []\n", "p.yaml");
  EXPECT_EQ(spec.status().message(), "p.yaml: missing key 'name'");
  spec = ParsePipelineSpec("name: [unclosed\n", "p.yaml");
  EXPECT_EQ(spec.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(spec.status().message().rfind("p.yaml:", 0), 0u) << spec.status();
}

TEST(PipelineSpecTest, MissingFileIsNamed) {
  auto spec = LoadPipelineSpec("/nonexistent/p.yaml");
  EXPECT_EQ(spec.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(spec.status().message(), "cannot open pipeline file '/nonexistent/p.yaml'");
}

TEST(PipelineSpecTest, TheShippedPipelinesParse) {
  for (const char* name : {"preprocessing"}) {
    auto spec =
        LoadPipelineSpec(std::string(SHERLOCK_SOURCE_DIR) + "/config/pipelines/" + name + ".yaml");
    EXPECT_TRUE(spec.ok()) << spec.status();
  }
}

}  // namespace
}  // namespace sherlock
