#pragma once

#include <cstddef>  // image.h uses size_t
#include <cstdint>
#include <vector>

#include "engine/frame/image.h"

namespace sherlock {

/// Per-pixel facts the renderer hands to the sensor model.
enum PixelFlag : uint8_t {
  kPixelDark = 1,         // a dark albedo: the projected pattern is too weak to match
  kPixelSpecular = 2,     // a shiny surface facing the camera: the pattern is washed out
  kPixelTransparent = 4,  // inside the outline of a transparent object
  kPixelMixed = 8,        // motion blur mixed surfaces at different depths
  kPixelShiny = 16,       // a shiny surface: it mirrors most of the pattern away
};

/// A Kinect-like (structured light) depth sensor. Noise is added to the disparity, which makes
/// the depth noise grow with the square of the depth: sigma_z = z^2 / (baseline * f) * sigma_d
/// (about 1.6 mm at 1 m and 10 mm at 2.5 m with the defaults), then the disparity is quantised
/// to 1/8 pixel as the device does. Every field documents its default.
struct KinectModel {
  double baseline_focal_m_px = 0.075 * 580.0;  // baseline times focal length. Default 43.5.
  double disparity_sigma_px = 0.07;            // Default 0.07 px.
  double disparity_step_px = 0.125;            // Default 1/8 px; 0 turns quantisation off.
  double min_range_m = 0.45;                   // Default 0.45 m: nearer is invalid.
  double max_range_m = 4.5;                    // Default 4.5 m: farther is invalid.
  double dark_dropout = 0.7;                   // Default: 70% of dark pixels have no depth.
  double shiny_dropout = 0.6;                  // Default: 60% of shiny pixels have no depth.
  /// A pixel whose 4-neighbour is nearer by more than max(edge_jump_m, edge_jump_rel * z) lies
  /// in the shadow of a depth edge and has no depth. Defaults 0.03 m and 4%.
  double edge_jump_m = 0.03;
  double edge_jump_rel = 0.04;
  int rgb_noise = 3;  // Default: uniform noise of +-3 on each colour channel.
};

/// Turns a clean render into what the sensor would see, in place: depth noise, quantisation and
/// invalid pixels (NaN) from `flags` (PixelFlag bits per pixel), and colour noise. `clean_depth`
/// is the noiseless depth (metres, NaN where nothing was hit). Deterministic in `seed`.
/// REQUIRES: all images have the same size, flags.size() == depth->size().
void ApplyKinectModel(const KinectModel& model, uint64_t seed, const DepthImage& clean_depth,
                      const std::vector<uint8_t>& flags, DepthImage* depth_m, RgbImage* rgb);

}  // namespace sherlock
