#pragma once

#include <string>

namespace sherlock::dds {

// The checks on a Frame's camera model that both sides make: the client's FramePublisher refuses
// such a frame before sending it, and sherlockd refuses one that arrives anyway (another writer).
// Each returns an empty string when the values are fine, else what is wrong.

/// Focal lengths in [1, 1e6] px and centres in [-1e6, 1e6] px. An inf focal length or a NaN
/// centre passes a sign test and turns every point of the cloud into NaN or inf downstream, and so
/// does a finite but extreme one (a focal length of 1e-300 px or a centre at 1e300 px overflows
/// the float back-projection; found by frame_sample_fuzz). Real cameras have a few to 1e5 px.
std::string IntrinsicsProblem(double fx, double fy, double cx, double cy);

/// A camera pose with a finite position and a unit quaternion (to 1e-3).
std::string PoseProblem(double x, double y, double z, double qx, double qy, double qz, double qw);

}  // namespace sherlock::dds
