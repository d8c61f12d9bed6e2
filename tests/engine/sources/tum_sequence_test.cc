#include "engine/sources/tum_sequence.h"

#include <gtest/gtest.h>

#include "tests/engine/sources/test_files.h"

namespace sherlock {
namespace {

using testing::TempDir;
using testing::WriteDepthPng;
using testing::WriteRgbPng;
using testing::WriteText;

Intrinsics Small() {
  Intrinsics k;
  k.width = 8;
  k.height = 6;
  return k;
}

TEST(TumSequence, AssociatesByNearestStampWithScale5000) {
  TempDir dir("tum-ok");
  std::filesystem::create_directories(dir / "rgb");
  std::filesystem::create_directories(dir / "depth");
  WriteText(dir / "rgb.txt",
            "# color images\n# file: 'x.bag'\n# timestamp filename\n"
            "1305031102.175304 rgb/a.png\n1305031102.211214 rgb/b.png\n"
            "1305031103.000000 rgb/c.png\n");
  WriteText(dir / "depth.txt",
            "# depth maps\n1305031102.160407 depth/a.png\n1305031102.226738 depth/b.png\n"
            "1305031102.194330 depth/ab.png\n");
  WriteText(dir / "groundtruth.txt",
            "# timestamp tx ty tz qx qy qz qw\n1305031102.1758 1.0 2.0 3.0 0 0 0 1\n");
  WriteRgbPng(dir / "rgb/a.png", 8, 6, 10, 20, 30);
  WriteRgbPng(dir / "rgb/b.png", 8, 6, 40, 50, 60);
  WriteDepthPng(dir / "depth/a.png", 8, 6, 5000);
  WriteDepthPng(dir / "depth/ab.png", 8, 6, 7500);
  WriteDepthPng(dir / "depth/b.png", 8, 6, 10000);
  ASSERT_TRUE(IsTumFolder(dir.str()));
  auto source = TumSequenceSource::Open(dir.str(), Small());
  ASSERT_TRUE(source.ok()) << source.status();
  // c.png has no depth within 20 ms and is skipped.
  ASSERT_EQ((*source)->entries().size(), 2u);
  EXPECT_EQ((*source)->entries()[0].depth_path, dir / "depth/a.png");  // 15 ms away
  EXPECT_EQ((*source)->entries()[1].depth_path, dir / "depth/b.png");  // 15.5 ms vs 16.9 ms
  auto first = (*source)->Next();
  ASSERT_TRUE(first.ok()) << first.status();
  EXPECT_FLOAT_EQ((*first)->depth_m.at(3, 3), 1.0f);
  EXPECT_EQ((*first)->rgb.at(0, 0), (Rgb8{10, 20, 30}));
  EXPECT_EQ((*first)->stamp_ns, 1305031102175304000LL);
  ASSERT_TRUE((*first)->X_WC.has_value());
  EXPECT_EQ((*first)->X_WC->translation(), Eigen::Vector3d(1, 2, 3));
  auto second = (*source)->Next();
  ASSERT_TRUE(second.ok()) << second.status();
  EXPECT_FLOAT_EQ((*second)->depth_m.at(3, 3), 2.0f);
  EXPECT_FALSE((*second)->X_WC.has_value());
  EXPECT_EQ((*source)->Next().status().code(), StatusCode::kOutOfRange);
}

TEST(TumSequence, ErrorsNameTheFile) {
  TempDir dir("tum-bad");
  EXPECT_EQ(TumSequenceSource::Open(dir / "nope").status().message(),
            "TUM folder '" + (dir / "nope") + "' not found");
  WriteText(dir / "rgb.txt", "1.0 rgb/a.png\n");
  EXPECT_EQ(TumSequenceSource::Open(dir.str()).status().message(),
            "TUM index '" + (dir / "depth.txt") + "' not found");
  WriteText(dir / "depth.txt", "# depth\n1.0\n");
  EXPECT_EQ(TumSequenceSource::Open(dir.str()).status().message(),
            dir / "depth.txt" + ":2: expected a stamp and 1 field(s), got '1.0'");
  WriteText(dir / "depth.txt", "5.0 depth/a.png\n");
  EXPECT_EQ(TumSequenceSource::Open(dir.str()).status().message(),
            "TUM folder '" + dir.str() + "': no colour image has a depth image within 0.020000 s");
  WriteText(dir / "depth.txt", "1.0 depth/a.png\n");
  auto source = TumSequenceSource::Open(dir.str(), Small());
  ASSERT_TRUE(source.ok()) << source.status();
  EXPECT_EQ((*source)->Next().status().message(),
            "rgb image '" + (dir / "rgb/a.png") + "' not found");
}

}  // namespace
}  // namespace sherlock
