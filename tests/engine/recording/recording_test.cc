#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "engine/cas/annotations.h"
#include "engine/cas/cas.h"
#include "engine/recording/recording_reader.h"
#include "engine/recording/recording_writer.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/sources/episode_source.h"

namespace sherlock {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          (name + "-" + std::to_string(::getpid()) + ".rec"))
      .string();
}

std::vector<std::shared_ptr<const Frame>> EpisodeFrames(int n) {
  auto scene = LoadBuiltinScene("breakfast");
  EXPECT_TRUE(scene.ok()) << scene.status();
  EpisodeSource source(*scene);
  std::vector<std::shared_ptr<const Frame>> frames;
  for (int i = 0; i < n; ++i) frames.push_back(*source.Next());
  return frames;
}

bool BitEqual(const DepthImage& a, const DepthImage& b) {
  return a.width() == b.width() && a.height() == b.height() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

void ExpectSameFrame(const Frame& a, const Frame& b) {
  EXPECT_EQ(a.stamp_ns, b.stamp_ns);
  EXPECT_EQ(a.sensor_id, b.sensor_id);
  EXPECT_EQ(a.intrinsics, b.intrinsics);
  EXPECT_TRUE(a.rgb == b.rgb);
  EXPECT_TRUE(BitEqual(a.depth_m, b.depth_m));  // NaN included
  ASSERT_EQ(a.X_WC.has_value(), b.X_WC.has_value());
  if (a.X_WC) {
    EXPECT_EQ(a.X_WC->matrix(), b.X_WC->matrix());
  }
  ASSERT_EQ(a.ground_truth != nullptr, b.ground_truth != nullptr);
  if (!a.ground_truth) return;
  EXPECT_TRUE(a.ground_truth->labels == b.ground_truth->labels);
  ASSERT_EQ(a.ground_truth->objects.size(), b.ground_truth->objects.size());
  for (size_t i = 0; i < a.ground_truth->objects.size(); ++i) {
    const auto& oa = a.ground_truth->objects[i];
    const auto& ob = b.ground_truth->objects[i];
    EXPECT_EQ(oa.label, ob.label);
    EXPECT_EQ(oa.class_name, ob.class_name);
    EXPECT_EQ(oa.color, ob.color);
    EXPECT_EQ(oa.shape, ob.shape);
    EXPECT_EQ(oa.size, ob.size);
    EXPECT_EQ(oa.X_WO.matrix(), ob.X_WO.matrix());
    EXPECT_EQ(oa.extent_m, ob.extent_m);
  }
}

TEST(Recording, RoundTripsExactlyWithAnnotations) {
  const std::string path = TempPath("roundtrip");
  const auto frames = EpisodeFrames(3);
  Frame bare = *frames[0];  // no pose, no ground truth
  bare.X_WC.reset();
  bare.ground_truth.reset();
  bare.stamp_ns = 42;
  Cas cas(frames[1]);
  Hypothesis& h = cas.AddHypothesis({10, 11, 650, 651});
  SemanticColor color;
  color.source = "ColorAnnotator";
  color.confidence = 0.75;
  color.color = "green";
  color.shares = {{"green", 0.8}, {"white", 0.2}};
  h.Add(color);
  ColorHistogram histogram;
  histogram.bins = {0.25, 0.5, 0.25};
  h.Add(histogram);
  BlurScore blur;
  blur.laplacian_variance = 123.5;
  cas.scene().Add(blur);
  {
    auto writer = RecordingWriter::Create(path, "test episode");
    ASSERT_TRUE(writer.ok()) << writer.status();
    ASSERT_TRUE((*writer)->Write(*frames[0]).ok());
    ASSERT_TRUE((*writer)->Write(*frames[1], &cas).ok());
    ASSERT_TRUE((*writer)->Write(*frames[2]).ok());
    ASSERT_TRUE((*writer)->Write(bare).ok());
    EXPECT_EQ((*writer)->frames_written(), 4);
    ASSERT_TRUE((*writer)->Close().ok());
    EXPECT_EQ((*writer)->Write(bare).code(), StatusCode::kFailedPrecondition);
  }
  auto reader = RecordingReader::Open(path);
  ASSERT_TRUE(reader.ok()) << reader.status();
  EXPECT_EQ((*reader)->description(), "test episode");
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = 0; i < 4; ++i) {
      auto rec = (*reader)->Next();
      ASSERT_TRUE(rec.ok()) << rec.status();
      ExpectSameFrame(*rec->frame, i < 3 ? *frames[i] : bare);
      if (i == 1) {
        ASSERT_EQ(rec->hypotheses.size(), 1u);
        const RecordedHypothesis& rh = rec->hypotheses[0];
        EXPECT_EQ(rh.pixels, (std::vector<int32_t>{10, 11, 650, 651}));
        EXPECT_EQ(rh.roi, h.roi());
        ASSERT_EQ(rh.annotations.size(), 2u);
        EXPECT_EQ(rh.annotations[0],
                  (RecordedAnnotation{"SemanticColor", "ColorAnnotator", 0.75, color.Fields()}));
        EXPECT_EQ(rh.annotations[1],
                  (RecordedAnnotation{"ColorHistogram", "", 1.0, histogram.Fields()}));
        ASSERT_EQ(rec->scene_annotations.size(), 1u);
        EXPECT_EQ(rec->scene_annotations[0].type_name, "BlurScore");
        EXPECT_EQ(rec->scene_annotations[0].fields, blur.Fields());
      } else {
        EXPECT_TRUE(rec->hypotheses.empty());
      }
    }
    EXPECT_EQ((*reader)->Next().status(),
              OutOfRange("recording '" + path + "' ended after 4 frames"));
    ASSERT_TRUE((*reader)->Rewind().ok());
  }
  std::filesystem::remove(path);
}

TEST(Recording, TruncatedPlaysEveryWholeFrameThenReportsTheDamage) {
  const std::string path = TempPath("truncated");
  const auto frames = EpisodeFrames(5);
  std::vector<std::uintmax_t> ends;
  {
    auto writer = RecordingWriter::Create(path);
    ASSERT_TRUE(writer.ok()) << writer.status();
    for (const auto& f : frames) {
      ASSERT_TRUE((*writer)->Write(*f).ok());
      ends.push_back(std::filesystem::file_size(path));
    }
  }
  // Cut the file in the middle of frame 3.
  std::filesystem::resize_file(path, (ends[2] + ends[3]) / 2);
  auto reader = RecordingReader::Open(path);
  ASSERT_TRUE(reader.ok()) << reader.status();
  for (int i = 0; i < 3; ++i) {
    auto rec = (*reader)->Next();
    ASSERT_TRUE(rec.ok()) << "frame " << i << ": " << rec.status();
    ExpectSameFrame(*rec->frame, *frames[i]);
  }
  const Status damage = DataLoss("recording '" + path +
                                 "': frame 3 is truncated or corrupt (3 whole frames before it)");
  EXPECT_EQ((*reader)->Next().status(), damage);
  EXPECT_EQ((*reader)->Next().status(), damage);  // and stays damaged
  // Cut inside a length prefix's frame body by one byte: the same report for the last frame.
  std::filesystem::resize_file(path, ends[2] - 1);
  auto again = RecordingReader::Open(path);
  ASSERT_TRUE(again.ok());
  for (int i = 0; i < 2; ++i) ASSERT_TRUE((*again)->Next().ok());
  EXPECT_EQ((*again)->Next().status(),
            DataLoss("recording '" + path +
                     "': frame 2 is truncated or corrupt (2 whole frames before it)"));
  std::filesystem::remove(path);
}

TEST(Recording, CorruptFrameIsReported) {
  const std::string path = TempPath("corrupt");
  const auto frames = EpisodeFrames(2);
  std::vector<std::uintmax_t> ends;
  {
    auto writer = RecordingWriter::Create(path);
    ASSERT_TRUE(writer.ok());
    for (const auto& f : frames) {
      ASSERT_TRUE((*writer)->Write(*f).ok());
      ends.push_back(std::filesystem::file_size(path));
    }
  }
  // Garbage over the start of frame 1: its length prefix and first fields.
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(ends[0]));
    const std::string garbage(32, '\xff');
    f.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  auto reader = RecordingReader::Open(path);
  ASSERT_TRUE(reader.ok());
  ASSERT_TRUE((*reader)->Next().ok());
  const Status status = (*reader)->Next().status();
  EXPECT_EQ(status.code(), StatusCode::kDataLoss);
  EXPECT_NE(status.message().find("recording '" + path + "': frame 1"), std::string::npos)
      << status;
  std::filesystem::remove(path);
}

TEST(Recording, OpenErrorsNameTheFile) {
  const std::string path = TempPath("notarecording");
  EXPECT_EQ(RecordingReader::Open(path).status(), NotFound("recording '" + path + "' not found"));
  std::ofstream(path) << "hello, this is not a recording";
  EXPECT_EQ(RecordingReader::Open(path).status(),
            DataLoss("'" + path + "' is not a Sherlock recording (no valid header)"));
  std::filesystem::remove(path);
  EXPECT_EQ(RecordingWriter::Create("/nonexistent/dir/x.rec").status(),
            NotFound("cannot create recording '/nonexistent/dir/x.rec'"));
}

}  // namespace
}  // namespace sherlock
