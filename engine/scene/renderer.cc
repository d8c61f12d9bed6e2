#include "engine/scene/renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace sherlock {
namespace {

constexpr float kNearM = 0.05f;
constexpr float kSpecularCos = 0.92f;  // within about 23 degrees of the view ray
constexpr int kDarkMaxChannel = 60;
constexpr float kMixedDepthM = 0.03f;

struct PixelBox {
  int u0 = 0, v0 = 0, u1 = -1, v1 = -1;  // inclusive
  float z_min_m = 0;                     // no point of the primitive is nearer
};

// The pixels a primitive can cover: its bounding box clipped by the near plane (corners in front
// of it, and where its edges cross it), projected. Empty when the box lies behind the plane.
// Clipping matters: floors and walls reach behind the camera but cover only part of the image.
PixelBox ScreenBox(const Primitive& p, const Eigen::Isometry3f& X_CP, const Intrinsics& k) {
  Eigen::Vector3f corners_C[8];
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3f corner_P((c & 1 ? 1 : -1) * p.half_extent_m.x(),
                                   (c & 2 ? 1 : -1) * p.half_extent_m.y(),
                                   (c & 4 ? 1 : -1) * p.half_extent_m.z());
    corners_C[c] = X_CP * corner_P;
  }
  float u_min = 1e9f, u_max = -1e9f, v_min = 1e9f, v_max = -1e9f;
  bool any = false;
  float z_min = 1e9f;
  const auto add = [&](const Eigen::Vector3f& p_C) {
    z_min = std::min(z_min, p_C.z());
    const Eigen::Vector2f uv = k.Project(p_C);
    u_min = std::min(u_min, uv.x());
    u_max = std::max(u_max, uv.x());
    v_min = std::min(v_min, uv.y());
    v_max = std::max(v_max, uv.y());
    any = true;
  };
  for (int c = 0; c < 8; ++c) {
    if (corners_C[c].z() >= kNearM) add(corners_C[c]);
    for (int bit : {1, 2, 4}) {
      if ((c & bit) != 0) continue;
      const Eigen::Vector3f& a = corners_C[c];
      const Eigen::Vector3f& b = corners_C[c | bit];
      if ((a.z() < kNearM) != (b.z() < kNearM)) {
        const float s = (kNearM - a.z()) / (b.z() - a.z());
        Eigen::Vector3f q = a + s * (b - a);
        q.z() = kNearM;
        add(q);
      }
    }
  }
  PixelBox box;  // empty
  if (!any) return box;
  box.z_min_m = z_min;
  u_min = std::max(u_min, -1.0f), v_min = std::max(v_min, -1.0f);
  u_max = std::min(u_max, static_cast<float>(k.width)),
  v_max = std::min(v_max, static_cast<float>(k.height));
  box.u0 = std::max(0, static_cast<int>(std::floor(u_min)) - 1);
  box.v0 = std::max(0, static_cast<int>(std::floor(v_min)) - 1);
  box.u1 = std::min(k.width - 1, static_cast<int>(std::ceil(u_max)) + 1);
  box.v1 = std::min(k.height - 1, static_cast<int>(std::ceil(v_max)) + 1);
  return box;
}

uint32_t Hash32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  return x ^ (x >> 16);
}

Rgb8 Albedo(const Primitive& p, const Eigen::Vector3f& p_P) {
  if (p.texture != Texture::kBarcode) return p.albedo;
  // Bars 1.5 mm wide over the middle 80% of the tag's length, a pattern fixed by the label.
  const float hx = p.half_extent_m.x();
  if (std::abs(p_P.x()) > 0.8f * hx || std::abs(p_P.z()) > 0.6f * p.half_extent_m.z()) {
    return p.albedo;
  }
  const auto bar = static_cast<uint32_t>((p_P.x() + hx) / 0.0015f);
  return (Hash32(bar * 2654435761U + p.label) & 1) != 0 ? Rgb8{20, 20, 20} : p.albedo;
}

uint8_t Scale(uint8_t v, float s) {
  return static_cast<uint8_t>(std::clamp(static_cast<float>(v) * s + 0.5f, 0.0f, 255.0f));
}

void CastPrimitive(const Primitive& p, const Eigen::Isometry3f& X_WC, const Intrinsics& k,
                   CleanRender* out) {
  const bool transparent = p.surface == Surface::kTransparent;
  const Eigen::Isometry3f X_PC = p.X_WP.inverse() * X_WC;
  const Eigen::Matrix3f R_PC = X_PC.linear();
  const Eigen::Vector3f o_P = X_PC.translation();
  const Eigen::Matrix3f R_WP = p.X_WP.linear();
  const Eigen::Vector3f light_W = Eigen::Vector3f(0.3f, -0.4f, 1.0f).normalized();
  const PixelBox box = ScreenBox(p, X_PC.inverse(), k);
  const bool dark = std::max({p.albedo.r, p.albedo.g, p.albedo.b}) < kDarkMaxChannel;
  const float inv_fx = static_cast<float>(1.0 / k.fx), inv_fy = static_cast<float>(1.0 / k.fy);
  RayHit hit;
  for (int v = box.v0; v <= box.v1; ++v) {
    const float dy = (static_cast<float>(v) - static_cast<float>(k.cy)) * inv_fy;
    for (int u = box.u0; u <= box.u1; ++u) {
      const size_t i = static_cast<size_t>(v) * k.width + u;
      // Early z: something already drawn is nearer than any point of this primitive.
      if (out->depth_m[i] <= box.z_min_m) continue;
      const Eigen::Vector3f d_C((static_cast<float>(u) - static_cast<float>(k.cx)) * inv_fx, dy,
                                1.0f);
      const Eigen::Vector3f d_P = R_PC * d_C;
      // With d_C.z == 1, the ray parameter is the depth along the camera's z axis.
      if (!IntersectRay(p, o_P, d_P, kNearM, &hit)) continue;
      const float z_old = out->depth_m[i];
      if (z_old == z_old && hit.t >= z_old) continue;
      const Eigen::Vector3f n_W = R_WP * hit.n_P;
      const float shade = 0.85f + 0.15f * std::max(0.0f, n_W.dot(light_W));
      if (transparent) {
        // The background shows through, lighter; depth stays as it is (the sensor model drops it).
        Rgb8& c = out->rgb[i];
        c = {static_cast<uint8_t>((c.r * 3 + 255) / 4), static_cast<uint8_t>((c.g * 3 + 255) / 4),
             static_cast<uint8_t>((c.b * 3 + 255) / 4)};
        out->labels[i] = p.label;
        out->flags[i] |= kPixelTransparent;
        continue;
      }
      const Rgb8 a = Albedo(p, hit.p_P);
      Rgb8 c{Scale(a.r, shade), Scale(a.g, shade), Scale(a.b, shade)};
      uint8_t flags = dark ? kPixelDark : 0;
      if (p.surface == Surface::kShiny) {
        flags |= kPixelShiny;
        const float cos_view = -(R_WP.transpose() * n_W).dot(d_P) / d_P.norm();
        if (cos_view > kSpecularCos) {
          flags |= kPixelSpecular;
          c = {static_cast<uint8_t>((c.r + 255) / 2), static_cast<uint8_t>((c.g + 255) / 2),
               static_cast<uint8_t>((c.b + 255) / 2)};
        }
      }
      out->depth_m[i] = hit.t;
      out->rgb[i] = c;
      out->labels[i] = p.label;
      out->flags[i] = flags;
    }
  }
}

Frame MakeFrame(const Scene& scene, const Eigen::Isometry3d& X_WC, CleanRender render,
                uint64_t seed, const RenderOptions& options) {
  Frame frame;
  frame.intrinsics = scene.intrinsics;
  frame.X_WC = X_WC;
  frame.sensor_id = "scene:" + scene.name;
  if (options.sensor_noise) {
    frame.depth_m = DepthImage(render.depth_m.width(), render.depth_m.height());
    ApplyKinectModel(options.kinect, seed, render.depth_m, render.flags, &frame.depth_m,
                     &render.rgb);
  } else {
    frame.depth_m = std::move(render.depth_m);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (size_t i = 0; i < frame.depth_m.size(); ++i) {
      if ((render.flags[i] & (kPixelTransparent | kPixelMixed)) != 0) frame.depth_m[i] = nan;
    }
  }
  frame.rgb = std::move(render.rgb);
  auto truth = std::make_shared<GroundTruth>();
  truth->labels = std::move(render.labels);
  truth->objects = scene.GroundTruthObjects();
  frame.ground_truth = std::move(truth);
  return frame;
}

}  // namespace

CleanRender SceneRenderer::RenderClean(const std::vector<Primitive>& primitives,
                                       const Eigen::Isometry3f& X_WC,
                                       const Intrinsics& intrinsics) {
  CleanRender out;
  const int w = intrinsics.width, h = intrinsics.height;
  out.rgb = RgbImage(w, h);
  out.depth_m = DepthImage(w, h, std::numeric_limits<float>::quiet_NaN());
  out.labels = LabelImage(w, h);
  out.flags.assign(static_cast<size_t>(w) * h, 0);
  // Nearest centres first, so that the early z test skips much of the walls behind things.
  std::vector<std::pair<float, const Primitive*>> order;
  order.reserve(primitives.size());
  for (const Primitive& p : primitives) {
    if (p.surface == Surface::kTransparent) continue;
    const Eigen::Vector3f p_C = X_WC.inverse() * p.X_WP.translation();
    order.emplace_back(p_C.z(), &p);
  }
  std::sort(order.begin(), order.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [z, p] : order) CastPrimitive(*p, X_WC, intrinsics, &out);
  for (const Primitive& p : primitives) {
    if (p.surface == Surface::kTransparent) CastPrimitive(p, X_WC, intrinsics, &out);
  }
  return out;
}

Frame SceneRenderer::Render(const Scene& scene, const Eigen::Isometry3d& X_WC, uint64_t seed,
                            const RenderOptions& options) {
  CleanRender render = RenderClean(scene.Primitives(), X_WC.cast<float>(), scene.intrinsics);
  return MakeFrame(scene, X_WC, std::move(render), seed, options);
}

Frame SceneRenderer::RenderBlurred(const Scene& scene,
                                   std::span<const Eigen::Isometry3d> X_WC_subframes, uint64_t seed,
                                   const RenderOptions& options) {
  const std::vector<Primitive> primitives = scene.Primitives();
  CleanRender last = RenderClean(primitives, X_WC_subframes.back().cast<float>(), scene.intrinsics);
  if (X_WC_subframes.size() > 1) {
    std::vector<uint32_t> sum(3 * last.rgb.size(), 0);
    const auto accumulate = [&](const RgbImage& rgb) {
      for (size_t i = 0; i < rgb.size(); ++i) {
        sum[3 * i] += rgb[i].r;
        sum[3 * i + 1] += rgb[i].g;
        sum[3 * i + 2] += rgb[i].b;
      }
    };
    accumulate(last.rgb);
    for (size_t s = 0; s + 1 < X_WC_subframes.size(); ++s) {
      const CleanRender sub =
          RenderClean(primitives, X_WC_subframes[s].cast<float>(), scene.intrinsics);
      accumulate(sub.rgb);
      if (s == 0) {
        for (size_t i = 0; i < sub.depth_m.size(); ++i) {
          const float a = sub.depth_m[i], b = last.depth_m[i];
          if ((a == a) != (b == b) || std::abs(a - b) > kMixedDepthM) last.flags[i] |= kPixelMixed;
        }
      }
    }
    const auto n = static_cast<uint32_t>(X_WC_subframes.size());
    for (size_t i = 0; i < last.rgb.size(); ++i) {
      last.rgb[i] = {static_cast<uint8_t>((sum[3 * i] + n / 2) / n),
                     static_cast<uint8_t>((sum[3 * i + 1] + n / 2) / n),
                     static_cast<uint8_t>((sum[3 * i + 2] + n / 2) / n)};
    }
  }
  return MakeFrame(scene, X_WC_subframes.back(), std::move(last), seed, options);
}

}  // namespace sherlock
