// `sherlock annotators` and `sherlock snapshot` over DDS: the daemon publishes its registry and
// draws its latest frame; the CLI (which links only the client library) prints and writes them.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <set>
#include <thread>

#include "annotators/register.h"
#include "daemon_process.h"
#include "engine/pipeline/pipeline_spec.h"
#include "engine/recording/recording_writer.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/sources/episode_source.h"
#include "test_client.h"

namespace sherlock {
namespace {

using namespace std::chrono_literals;
using testing::BinaryPath;
using testing::ChildProcess;
using testing::RunCommand;
using testing::TestDomain;
using testing::WriteConfig;

// A fresh file name under /tmp ending in `suffix`.
std::string TempPath(const char* prefix, const char* suffix) {
  std::string pattern = std::string("/tmp/") + prefix + "-XXXXXX" + suffix;
  close(mkstemps(pattern.data(), static_cast<int>(std::strlen(suffix))));
  return pattern;
}

TEST(AnnotatorsCommandTest, PrintsTheDaemonsRegistryWithEveryDescriptor) {
  const int domain = TestDomain();
  // A Frame-topic daemon with no frames: the registry is there before anything is perceived.
  ChildProcess daemon({BinaryPath("sherlockd"), "--config",
                       WriteConfig("source: {type: dds}\nrate_hz: 2\n"), "--domain",
                       std::to_string(domain)});
  auto c = testing::Connect(domain);
  ASSERT_NE(c, nullptr) << daemon.Output();

  std::string out;
  ASSERT_EQ(RunCommand({BinaryPath("sherlock"), "annotators", "--json", "--domain",
                        std::to_string(domain)},
                       out),
            0)
      << out;
  const nlohmann::json j = nlohmann::json::parse(out);
  auto spec = LoadPipelineSpec(SHERLOCK_SOURCE_DIR "/config/pipelines/continuous.yaml");
  ASSERT_TRUE(spec.ok()) << spec.status();
  EXPECT_EQ(j["continuous_pipeline"], spec->name);
  std::set<std::string> continuous;
  for (const StepSpec& step : spec->steps) continuous.insert(step.annotator);

  std::map<std::string, nlohmann::json> listed;
  for (const auto& a : j["annotators"]) listed[a["name"]] = a;
  const auto descriptors = BuiltinRegistry().Descriptors();
  EXPECT_EQ(listed.size(), descriptors.size());
  int experts = 0;
  for (const AnnotatorDescriptor* d : descriptors) {
    ASSERT_EQ(listed.count(d->name), 1u) << d->name << " missing from " << out;
    const nlohmann::json& a = listed[d->name];
    EXPECT_EQ(a["kind"], std::string(AnnotatorKindName(d->kind))) << d->name;
    EXPECT_EQ(a["continuous"], continuous.count(d->name) > 0) << d->name;
    experts += continuous.count(d->name) > 0 ? 0 : 1;
    EXPECT_EQ(a["input_views"].get<std::vector<std::string>>(), d->input_views) << d->name;
    EXPECT_EQ(a["input_annotations"].get<std::vector<std::string>>(), d->input_annotations)
        << d->name;
    EXPECT_EQ(a["capabilities"].get<std::vector<std::string>>(), d->capabilities) << d->name;
    ASSERT_EQ(a["outputs"].size(), d->outputs.size()) << d->name;
    for (size_t i = 0; i < d->outputs.size(); ++i) {
      EXPECT_EQ(a["outputs"][i]["type"], d->outputs[i].type) << d->name;
      EXPECT_EQ(a["outputs"][i]["is_view"], d->outputs[i].is_view) << d->name;
      EXPECT_EQ(a["outputs"][i]["domain"].get<std::vector<std::string>>(), d->outputs[i].domain)
          << d->name << " " << d->outputs[i].type;
    }
    ASSERT_EQ(a["parameters"].size(), d->parameters.size()) << d->name;
    for (size_t i = 0; i < d->parameters.size(); ++i) {
      EXPECT_EQ(a["parameters"][i]["name"], d->parameters[i].name) << d->name;
      EXPECT_EQ(a["parameters"][i]["default"],
                ParameterValueToString(d->parameters[i].default_value))
          << d->name;
    }
    EXPECT_DOUBLE_EQ(a["cost_ms"].get<double>(), d->cost_ms) << d->name;
  }
  EXPECT_GT(experts, 0) << "every annotator is continuous: no expert to plan";

  // The table: a header, one line per annotator, and a summary naming the pipeline.
  ASSERT_EQ(
      RunCommand({BinaryPath("sherlock"), "annotators", "--domain", std::to_string(domain)}, out),
      0)
      << out;
  EXPECT_EQ(out.rfind("annotator ", 0), 0u) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), static_cast<long>(descriptors.size()) + 2)
      << out;
  EXPECT_NE(out.find(std::to_string(descriptors.size()) + " annotators, " +
                     std::to_string(descriptors.size() - experts) +
                     " in the continuous pipeline '" + spec->name + "'"),
            std::string::npos)
      << out;
  const AnnotatorDescriptor* shape = BuiltinRegistry().Find("Shape");
  if (shape == nullptr) shape = descriptors.front();
  for (const auto& o : shape->outputs) {
    if (o.domain.empty()) continue;
    std::string domain_text;
    for (const auto& v : o.domain) domain_text += (domain_text.empty() ? "" : ",") + v;
    EXPECT_NE(out.find(o.type + " {" + domain_text + "}"), std::string::npos) << out;
  }

  // One annotator in detail, with its parameters; an unknown one is named.
  const AnnotatorDescriptor* with_parameters = nullptr;
  for (const AnnotatorDescriptor* d : descriptors) {
    if (!d->parameters.empty()) with_parameters = d;
  }
  ASSERT_NE(with_parameters, nullptr);
  ASSERT_EQ(RunCommand({BinaryPath("sherlock"), "annotators", with_parameters->name, "--domain",
                        std::to_string(domain)},
                       out),
            0)
      << out;
  EXPECT_EQ(out.rfind(with_parameters->name + " (", 0), 0u) << out;
  EXPECT_NE(out.find("  param " + with_parameters->parameters[0].name + ": "), std::string::npos)
      << out;
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "annotators", "NoSuchAnnotator", "--domain",
                        std::to_string(domain)},
                       out),
            2);
  EXPECT_NE(out.find("sherlockd has no annotator 'NoSuchAnnotator'"), std::string::npos) << out;
}

TEST(AnnotatorsCommandTest, WithoutADaemonItSaysSoAndShowsProgress) {
  std::string out;
  // Nobody on this domain: discovery gives up after the timeout (over a second: progress).
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "annotators", "--progress", "--timeout-ms", "2500",
                        "--domain", std::to_string(TestDomain())},
                       out),
            3);
  EXPECT_NE(out.find("sherlock annotators: waiting for the annotator registry... 1 s"),
            std::string::npos)
      << out;
  // Without --progress and off a terminal, only the error.
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "annotators", "--timeout-ms", "1500", "--domain",
                        std::to_string(TestDomain())},
                       out),
            3);
  EXPECT_EQ(out.find("waiting for"), std::string::npos) << out;
}

// The ground truth's bounding box of each object label in a rendered frame.
std::map<uint16_t, cv::Rect> ObjectBoxes(const Frame& f) {
  std::map<uint16_t, cv::Rect> boxes;
  const LabelImage& labels = f.ground_truth->labels;
  for (int y = 0; y < labels.height(); ++y) {
    for (int x = 0; x < labels.width(); ++x) {
      const uint16_t l = labels.at(x, y);
      if (l == 0) continue;
      auto [it, added] = boxes.try_emplace(l, x, y, 1, 1);
      if (!added) it->second |= cv::Rect(x, y, 1, 1);
    }
  }
  return boxes;
}

TEST(SnapshotCommandTest, WritesTheLatestFrameWithItsHypothesesDrawn) {
  // One still view of the breakfast counter, recorded, replayed onto the Frame topic at 2 Hz.
  auto scene = LoadBuiltinScene("breakfast");
  ASSERT_TRUE(scene.ok()) << scene.status();
  EpisodeSource episode(*scene);
  auto frame = episode.Next();
  ASSERT_TRUE(frame.ok()) << frame.status();
  const Frame& raw = **frame;
  const std::string recording = TempPath("sherlock-snapshot-recording", "");
  {
    auto writer = RecordingWriter::Create(recording);
    ASSERT_TRUE(writer.ok()) << writer.status();
    ASSERT_TRUE((*writer)->Write(raw).ok());
  }
  const int domain = TestDomain();
  ChildProcess daemon({BinaryPath("sherlockd"), "--config",
                       WriteConfig("source: {type: dds}\nrate_hz: 2\n"), "--domain",
                       std::to_string(domain)});
  auto c = testing::Connect(domain);
  ASSERT_NE(c, nullptr) << daemon.Output();

  // Before any frame: nothing to draw, exit 1 with the reason.
  const std::string path = TempPath("sherlock-snapshot", ".png");
  std::string out;
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "snapshot", "-o", path, "--domain",
                        std::to_string(domain)},
                       out),
            1)
      << out;
  EXPECT_NE(out.find("has not analysed a frame yet"), std::string::npos) << out;

  ChildProcess replay({BinaryPath("sherlock-replay"), recording, "--rate", "2", "--loop",
                       "--domain", std::to_string(domain), "--wait-ms", "20000"});
  std::optional<client::Snapshot> snapshot;
  const auto give_up = std::chrono::steady_clock::now() + testing::Scaled(60s);
  while (std::chrono::steady_clock::now() < give_up) {
    auto s = c->TakeSnapshot(5s);
    if (s.ok() && s.value().hypotheses > 0) {
      snapshot = std::move(s.value());
      break;
    }
    std::this_thread::sleep_for(500ms);
  }
  ASSERT_TRUE(snapshot.has_value()) << daemon.Output() << replay.Output();
  EXPECT_EQ(snapshot->width, static_cast<uint32_t>(raw.intrinsics.width));
  EXPECT_EQ(snapshot->height, static_cast<uint32_t>(raw.intrinsics.height));

  // The CLI writes the same kind of image to the file.
  ASSERT_EQ(RunCommand({BinaryPath("sherlock"), "snapshot", "-o", path, "--domain",
                        std::to_string(domain)},
                       out),
            0)
      << out;
  EXPECT_EQ(out.rfind("wrote " + path + ": " + std::to_string(raw.intrinsics.width) + "x" +
                          std::to_string(raw.intrinsics.height) + " PNG, ",
                      0),
            0u)
      << out;
  const cv::Mat png = cv::imread(path, cv::IMREAD_COLOR);
  unlink(path.c_str());
  unlink(recording.c_str());
  ASSERT_FALSE(png.empty()) << "not a PNG: " << out;
  ASSERT_EQ(png.cols, raw.intrinsics.width);
  ASSERT_EQ(png.rows, raw.intrinsics.height);

  // Drawn pixels differ from the frame; they lie around the scene's objects (boxes, outlines and
  // labels above them), and most objects have some.
  const auto boxes = ObjectBoxes(raw);
  ASSERT_FALSE(boxes.empty());
  int changed = 0, near_objects = 0;
  std::set<uint16_t> marked;
  for (int y = 0; y < png.rows; ++y) {
    for (int x = 0; x < png.cols; ++x) {
      const cv::Vec3b bgr = png.at<cv::Vec3b>(y, x);
      const Rgb8 rgb = raw.rgb.at(x, y);
      if (bgr[0] == rgb.b && bgr[1] == rgb.g && bgr[2] == rgb.r) continue;
      ++changed;
      bool near = false;
      for (const auto& [label, box] : boxes) {
        // Label text sits up to ~20 px above a box and may run past its right edge.
        const cv::Rect around(box.x - 8, box.y - 24, box.width + 200, box.height + 32);
        if (around.contains({x, y})) {
          near = true;
          marked.insert(label);
        }
      }
      near_objects += near ? 1 : 0;
    }
  }
  EXPECT_GT(changed, 500) << "nothing drawn";
  EXPECT_LT(changed, png.rows * png.cols / 3) << "the frame itself is not in the snapshot";
  EXPECT_GT(near_objects, changed * 9 / 10) << "drawing away from the objects";
  EXPECT_GE(marked.size(), std::min<size_t>(3, boxes.size()));
}

}  // namespace
}  // namespace sherlock
