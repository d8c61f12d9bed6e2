// `sherlock analyze` as a user runs it: the CLI dispatching to its helper, on a built-in scene.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "daemon_process.h"

namespace sherlock {
namespace {

using testing::BinaryPath;
using testing::RunCommand;

// Width, height and bit depth from a PNG's IHDR chunk.
struct PngHeader {
  uint32_t width = 0, height = 0;
  int bit_depth = 0, color_type = -1;
};
PngHeader ReadPngHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char b[29] = {};
  in.read(reinterpret_cast<char*>(b), sizeof(b));
  PngHeader h;
  if (!in || b[1] != 'P' || b[12] != 'I') return h;
  h.width = (b[16] << 24) | (b[17] << 16) | (b[18] << 8) | b[19];
  h.height = (b[20] << 24) | (b[21] << 16) | (b[22] << 8) | b[23];
  h.bit_depth = b[24];
  h.color_type = b[25];
  return h;
}

TEST(AnalyzeTest, PrintsHypothesesInTheCameraFrameAndWritesLabelsAndImage) {
  const std::string labels = ::testing::TempDir() + "/analyze-labels.png";
  const std::string image = ::testing::TempDir() + "/analyze-image.png";
  std::remove(labels.c_str());
  std::remove(image.c_str());
  std::string out;
  ASSERT_EQ(RunCommand({BinaryPath("sherlock"), "analyze", "scene:breakfast", "--json", "--labels",
                        labels, "--image", image},
                       out, 120000),
            0)
      << out;
  const auto json = nlohmann::json::parse(out.substr(out.find('{')));
  ASSERT_TRUE(json.contains("hypotheses"));
  ASSERT_GE(json["hypotheses"].size(), 4u);  // cereal box, juice carton, cup, plate at least
  for (const auto& h : json["hypotheses"]) {
    ASSERT_EQ(h["centroid"].size(), 3u);
    const double z = h["centroid"][2];
    EXPECT_GT(z, 0.3);  // in front of the camera, metres
    EXPECT_LT(z, 3.0);
    EXPECT_GT(h["points"].get<int>(), 0);
    ASSERT_EQ(h["roi"].size(), 4u);
    EXPECT_TRUE(h["annotations"].contains("SemanticColor")) << h.dump();
  }
  EXPECT_TRUE(json["timings_ms"].contains("OrganizedClusters"));
  const PngHeader l = ReadPngHeader(labels);
  EXPECT_EQ(l.width, 640u);
  EXPECT_EQ(l.height, 480u);
  EXPECT_EQ(l.bit_depth, 16);
  EXPECT_EQ(l.color_type, 0);  // grey
  const PngHeader i = ReadPngHeader(image);
  EXPECT_EQ(i.width, 640u);
  EXPECT_EQ(i.color_type, 2);  // RGB
}

TEST(AnalyzeTest, AMissingInputIsNamed) {
  std::string out;
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "analyze", "/no/such.pcd", "--json"}, out), 2);
  EXPECT_NE(out.find("input '/no/such.pcd' not found"), std::string::npos) << out;
}

// --seed renders a built-in scene as `sherlock evaluate --synthetic --seeds` does: two seeds give
// two noise draws (different centroids), the same seed twice the same answer; on a file it is
// refused by name.
TEST(AnalyzeTest, ASeedRendersTheSceneAsTheEvaluationDoes) {
  auto centroids = [](const std::string& seed) {
    std::string out;
    EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "analyze", "scene:breakfast", "--seed", seed},
                         out, 120000),
              0)
        << out;
    const auto json = nlohmann::json::parse(out.substr(out.find('{')));
    std::string all;
    for (const auto& h : json["hypotheses"]) all += h["centroid"].dump();
    return all;
  };
  const std::string a = centroids("101"), b = centroids("102");
  ASSERT_FALSE(a.empty());
  EXPECT_NE(a, b);
  EXPECT_EQ(a, centroids("101"));
  std::string out;
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "analyze", "/no/such.pcd", "--seed", "3"}, out), 2);
  EXPECT_NE(out.find("--seed is for scene:<name> inputs"), std::string::npos) << out;
}

}  // namespace
}  // namespace sherlock
