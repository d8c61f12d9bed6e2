// Every kind of bad input gets an error naming the file and what is wrong.

#include <gtest/gtest.h>

#include "engine/sources/open_source.h"
#include "engine/sources/pcd_file.h"
#include "engine/sources/png_pair.h"
#include "tests/engine/sources/test_files.h"

namespace sherlock {
namespace {

using testing::TempDir;
using testing::WriteDepthPng;
using testing::WriteRgbPng;
using testing::WriteText;

const char kPcdHeader[] =
    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
    "WIDTH 2\nHEIGHT 2\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n";

TEST(BadInput, MissingPcd) {
  TempDir dir("bad-pcd");
  EXPECT_EQ(LoadPcdFrame(dir / "none.pcd").status(),
            NotFound("PCD file '" + (dir / "none.pcd") + "' not found"));
  EXPECT_EQ(OpenFrameSource(dir / "none.pcd").status(),
            NotFound("input '" + (dir / "none.pcd") + "' not found"));
}

TEST(BadInput, TruncatedAsciiPcd) {
  TempDir dir("bad-pcd");
  WriteText(dir / "short.pcd", std::string(kPcdHeader) + "0 0 1 0\n1 0 1 0\n");
  const Status status = LoadPcdFrame(dir / "short.pcd").status();
  EXPECT_EQ(status.code(), StatusCode::kDataLoss) << status;
  EXPECT_NE(status.message().find(dir / "short.pcd"), std::string::npos) << status;
}

TEST(BadInput, TruncatedCompressedPcd) {
  TempDir dir("bad-pcd");
  const std::string source = std::string(SHERLOCK_DATA_DIR) + "/mosd-learn/learn0.pcd";
  ASSERT_TRUE(std::filesystem::exists(source)) << "missing shared data: " << source;
  std::ifstream in(source, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(dir / "cut.pcd", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_EQ(
      LoadPcdFrame(dir / "cut.pcd").status(),
      DataLoss("'" + (dir / "cut.pcd") + "' is not a readable PCD file (corrupt or truncated)"));
}

// PCL reads keyword lines after DATA as more header: a second COUNT there made its binary reader
// run for half a minute on 16 points (found by pcd_fuzz; the file is its reproducer).
TEST(BadInput, HeaderLinesAfterDataAreRefusedBeforePclReadsThem) {
  const std::string path =
      std::string(SHERLOCK_SOURCE_DIR) + "/tests/fuzz/known/pcd_slow_read_body_binary";
  ASSERT_TRUE(std::filesystem::exists(path)) << "missing reproducer " << path;
  EXPECT_EQ(
      LoadPcdFrame(path).status(),
      DataLoss("'" + path + "' is not a readable PCD file (header: a header line after DATA)"));
  TempDir dir("bad-pcd");
  WriteText(dir / "twice.pcd", std::string(kPcdHeader) + "COUNT 1 1 1 99999999\n0 0 1 0\n");
  EXPECT_EQ(LoadPcdFrame(dir / "twice.pcd").status().code(), StatusCode::kDataLoss);
}

TEST(BadInput, PngOfTheWrongSizeOrType) {
  TempDir dir("bad-png");
  Intrinsics k;  // 640x480
  WriteRgbPng(dir / "rgb.png", 320, 240, 1, 2, 3);
  WriteDepthPng(dir / "depth.png", 640, 480, 1000);
  EXPECT_EQ(
      LoadPngPair(dir / "rgb.png", dir / "depth.png", k).status(),
      InvalidArgument("image sizes do not match the intrinsics (640x480): '" + (dir / "rgb.png") +
                      "' is 320x240, '" + (dir / "depth.png") + "' is 640x480"));
  WriteRgbPng(dir / "rgb.png", 640, 480, 1, 2, 3);
  WriteRgbPng(dir / "depth.png", 640, 480, 1, 2, 3);  // colour where depth should be
  EXPECT_EQ(LoadPngPair(dir / "rgb.png", dir / "depth.png", k).status(),
            InvalidArgument("'" + (dir / "depth.png") +
                            "' is 3-channel 8-bit; a depth image must be 1-channel 16-bit"));
  WriteDepthPng(dir / "rgb16.png", 640, 480, 7);
  EXPECT_EQ(LoadPngPair(dir / "rgb16.png", dir / "depth.png", k).status(),
            InvalidArgument("'" + (dir / "rgb16.png") +
                            "' is 1-channel 16-bit; an rgb image must be 3-channel 8-bit"));
  WriteText(dir / "junk.png", "not a png");
  EXPECT_EQ(LoadPngPair(dir / "junk.png", dir / "depth.png", k).status(),
            DataLoss("'" + (dir / "junk.png") +
                     "' is not a PNG file (it does not begin with the PNG signature)"));
  // The PNG signature, then garbage: libpng's error, not a crash.
  WriteText(dir / "cut.png", std::string("\x89PNG\r\n\x1a\n", 8) + "IHDR garbage");
  EXPECT_EQ(LoadPngPair(dir / "cut.png", dir / "depth.png", k).status(),
            DataLoss("'" + (dir / "cut.png") + "' is not a readable image"));
}

// png_fuzz's finding: a file with "DICM" at byte 128, which OpenCV's content sniffing handed to
// GDCM's DICOM reader, whose assertion aborted the process. It is refused by its first bytes.
TEST(BadInput, AFileThatIsNoPngNeverReachesAnotherFormatsDecoder) {
  const std::string path =
      std::string(SHERLOCK_SOURCE_DIR) + "/tests/fuzz/known/png_dicom_abort.png";
  ASSERT_TRUE(std::filesystem::exists(path)) << "missing reproducer " << path;
  TempDir dir("dicom-png");
  WriteDepthPng(dir / "depth.png", 640, 480, 1000);
  EXPECT_EQ(
      LoadPngPair(path, dir / "depth.png", Intrinsics{}).status(),
      DataLoss("'" + path + "' is not a PNG file (it does not begin with the PNG signature)"));
}

TEST(BadInput, UnknownLayout) {
  TempDir dir("bad-layout");
  WriteText(dir / "notes.txt", "hello");
  EXPECT_EQ(OpenFrameSource(dir / "notes.txt").status(),
            InvalidArgument("input '" + (dir / "notes.txt") +
                            "': unknown layout (expected scene:<name>, a .pcd file, a .rec "
                            "recording, a TUM folder with rgb.txt and depth.txt, or a folder of "
                            "rgb_/depth_ PNG pairs)"));
  // An empty folder is neither TUM nor RoboSherlock.
  EXPECT_EQ(OpenFrameSource(dir.str()).status(),
            NotFound("no rgb_<stamp>.png in '" + dir.str() + "'"));
  EXPECT_EQ(OpenFrameSource("scene:kitchen").status(),
            NotFound("no built-in scene 'kitchen' (known: breakfast, chemistry-lab, "
                     "supermarket-shelf)"));
}

}  // namespace
}  // namespace sherlock
