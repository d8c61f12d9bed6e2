// The camera-model checks that the client's FramePublisher and sherlockd's FrameFromWire share.

#include "client/dds/frame_checks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sherlock::dds {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(FrameChecks, AKinectLikeCameraPasses) {
  EXPECT_EQ(IntrinsicsProblem(525, 525, 319.5, 239.5), "");
  EXPECT_EQ(IntrinsicsProblem(1, 1e6, -1e6, 1e6), "");  // the bounds themselves are allowed
}

TEST(FrameChecks, NonFiniteOrExtremeIntrinsicsAreRefused) {
  const std::string expected = "fx and fy must be in [1, 1e6] px, cx and cy in [-1e6, 1e6] px";
  for (double bad : {kNaN, kInf, -kInf, 0.0, -525.0, 1e-300, 0.5, 1.0000001e6}) {
    EXPECT_EQ(IntrinsicsProblem(bad, 525, 320, 240), expected) << "fx " << bad;
    EXPECT_EQ(IntrinsicsProblem(525, bad, 320, 240), expected) << "fy " << bad;
  }
  for (double bad : {kNaN, kInf, 1e300, -1.5e6}) {
    EXPECT_EQ(IntrinsicsProblem(525, 525, bad, 240), expected) << "cx " << bad;
    EXPECT_EQ(IntrinsicsProblem(525, 525, 320, bad), expected) << "cy " << bad;
  }
}

TEST(FrameChecks, APoseNeedsAUnitQuaternionAndAFinitePosition) {
  EXPECT_EQ(PoseProblem(0.1, -2, 1.4, 0, 0, 0, 1), "");
  const double h = std::sqrt(0.5);
  EXPECT_EQ(PoseProblem(0, 0, 0, h, 0, 0, h), "");
  EXPECT_EQ(PoseProblem(0, 0, 0, 0, 0, 0, 0),
            "camera_pose_world's quaternion is not of unit length");
  EXPECT_EQ(PoseProblem(0, 0, 0, 0, 0, 0, 1.01),
            "camera_pose_world's quaternion is not of unit length");
  EXPECT_EQ(PoseProblem(0, 0, 0, kNaN, 0, 0, 1),
            "camera_pose_world's quaternion is not of unit length");
  EXPECT_EQ(PoseProblem(kInf, 0, 0, 0, 0, 0, 1), "camera_pose_world's position is not finite");
  EXPECT_EQ(PoseProblem(0, 0, kNaN, 0, 0, 0, 1), "camera_pose_world's position is not finite");
}

}  // namespace
}  // namespace sherlock::dds
