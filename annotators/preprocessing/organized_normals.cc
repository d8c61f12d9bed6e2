#include "annotators/preprocessing/organized_normals.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "engine/cas/views.h"

namespace sherlock {
namespace {

// The filters below run over rows of four pixels at a time with GCC/Clang vector extensions
// (SSE2 on x86-64, NEON on arm64, plain code elsewhere), as the shipped build has no -march and
// -O2 does not vectorise these loops by itself. Every lane does exactly the scalar arithmetic of
// the per-pixel formula, in the same order, so the normals are bit for bit those of a scalar loop.
typedef float F4 __attribute__((vector_size(16)));
typedef int32_t I4 __attribute__((vector_size(16)));
constexpr int kLanes = 4;

F4 Load(const float* p) {
  F4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
void Store(float* p, F4 v) { std::memcpy(p, &v, sizeof v); }
F4 Splat(float x) { return F4{x, x, x, x}; }
F4 Abs(F4 v) { return std::bit_cast<F4>(std::bit_cast<I4>(v) & 0x7fffffff); }
// Lanes of `a` where `mask` is set, zero elsewhere.
F4 Masked(I4 mask, F4 a) { return std::bit_cast<F4>(mask & std::bit_cast<I4>(a)); }
// Lanes of `a` where `mask` is set, of `b` elsewhere.
F4 Select(I4 mask, F4 a, F4 b) {
  return std::bit_cast<F4>((mask & std::bit_cast<I4>(a)) | (~mask & std::bit_cast<I4>(b)));
}
// Exact square root per lane (Eigen's packet sqrt is an approximation under EIGEN_FAST_MATH).
#if defined(__SSE2__)
F4 Sqrt(F4 v) { return _mm_sqrt_ps(v); }
#else
// Inputs are finite and >= 0 here, so std::sqrt takes no errno path.
F4 Sqrt(F4 v) { return F4{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])}; }
#endif

const float kNan = std::numeric_limits<float>::quiet_NaN();

// Storage of the planes, kept per thread and reused from frame to frame: allocating the ~15 MB
// of a VGA frame's planes anew each time cost thousands of page faults per frame, more time
// than the filters themselves when two workers fault at once.
constexpr int kPlaneCount = 11;
float* ScratchStorage(int slot, size_t size) {
  thread_local std::vector<float> storage[kPlaneCount];
  if (storage[slot].size() < size) storage[slot].resize(size);
  return storage[slot].data();
}

// One float per pixel with a margin around the image (and a row length rounded up to whole
// vectors), so a filter reads neighbours up to `pad` pixels away without bounds checks. Depth
// planes are filled with NaN: a NaN depth fails every continuity test, which is how the window
// is clipped at the border. Other planes are only read where a depth passed (zero elsewhere).
// Only what lies outside `written` is filled: the caller writes every pixel of that rectangle
// before reading the plane (filling all of the 11 planes cost 14 MB of stores per VGA frame).
struct Rect {
  int x0, y0, x1, y1;  // [x0, x1) x [y0, y1), image coordinates
};
class Plane {
 public:
  Plane(int slot, int w, int h, int pad, int min_width, float fill, Rect written)
      : pad_(pad),
        stride_((std::max(w, min_width) + kLanes - 1) / kLanes * kLanes + 2 * pad),
        data_(ScratchStorage(slot, static_cast<size_t>(stride_) * (h + 2 * pad))) {
    if (written.x1 <= written.x0 || written.y1 <= written.y0) written = {0, 0, 0, 0};
    for (int y = -pad; y < h + pad; ++y) {
      float* row = Row(y);
      if (y < written.y0 || y >= written.y1) {
        std::fill(row - pad, row - pad + stride_, fill);
      } else {
        std::fill(row - pad, row + written.x0, fill);
        std::fill(row + written.x1, row - pad + stride_, fill);
      }
    }
  }
  float* Row(int y) { return data_ + static_cast<size_t>(y + pad_) * stride_ + pad_; }
  int stride() const { return stride_; }

 private:
  int pad_, stride_;
  float* data_;
};

// The normals of one row from central differences `r` pixels away (one-sided next to a missing
// neighbour or a depth jump), towards the camera; NaN where there is none. z_of gets the depth
// of each pixel that has a normal, NaN elsewhere. Columns r..w-r-1 are written, in whole vectors
// (the last one may overlap the one before: writing a pixel twice gives the same value).
void FirstPassRow(const float* X, const float* Y, const float* Z, int w, int r, int stride,
                  float ratio, float* nx, float* ny, float* nz, float* z_of) {
  const int up = -r * stride, down = r * stride;
  for (int x0 = r; x0 < w - r; x0 += kLanes) {
    const int i = std::min(x0, std::max(r, w - r - kLanes));
    const F4 px = Load(X + i), py = Load(Y + i), pz = Load(Z + i);
    const F4 jump = Splat(ratio) * pz;
    // A missing neighbour (NaN) or missing centre fails the test.
    const I4 lo = Abs(Load(Z + i - r) - pz) < jump, ro = Abs(Load(Z + i + r) - pz) < jump;
    const I4 uo = Abs(Load(Z + i + up) - pz) < jump, dn = Abs(Load(Z + i + down) - pz) < jump;
    const F4 dxx = Select(ro, Load(X + i + r), px) - Select(lo, Load(X + i - r), px);
    const F4 dxy = Select(ro, Load(Y + i + r), py) - Select(lo, Load(Y + i - r), py);
    const F4 dxz = Select(ro, Load(Z + i + r), pz) - Select(lo, Load(Z + i - r), pz);
    const F4 dyx = Select(dn, Load(X + i + down), px) - Select(uo, Load(X + i + up), px);
    const F4 dyy = Select(dn, Load(Y + i + down), py) - Select(uo, Load(Y + i + up), py);
    const F4 dyz = Select(dn, Load(Z + i + down), pz) - Select(uo, Load(Z + i + up), pz);
    // n = dy x dx, as Eigen's cross() computes it.
    F4 n0 = dyy * dxz - dyz * dxy;
    F4 n1 = dyz * dxx - dyx * dxz;
    F4 n2 = dyx * dxy - dyy * dxx;
    const F4 sq = n0 * n0 + (n1 * n1 + n2 * n2);  // Eigen's order: x + (y + z)
    const I4 finite = sq == sq;
    const F4 norm = Sqrt(Select(finite, sq, Splat(0.f)));
    const I4 ok = (lo | ro) & (uo | dn) & finite & (norm > Splat(0.f));
    n0 /= norm;
    n1 /= norm;
    n2 /= norm;
    const F4 side = n0 * px + (n1 * py + n2 * pz);
    const F4 sign = Select(side > Splat(0.f), Splat(-1.f), Splat(1.f));  // towards the camera
    Store(nx + i, Select(ok, n0 * sign, Splat(kNan)));
    Store(ny + i, Select(ok, n1 * sign, Splat(kNan)));
    Store(nz + i, Select(ok, n2 * sign, Splat(kNan)));
    Store(z_of + i, Select(ok, pz, Splat(kNan)));
  }
}

// One row of the box average over `radius` neighbours `step` floats apart (1: along the row;
// the plane's stride: along the column) that have a normal and are depth-continuous with the
// centre, renormalised. Taps are summed in window order, skipped ones adding nothing, as a
// per-pixel loop would; a centre without a normal sums to zero and comes out NaN. When `depth`
// is given, z_out gets the depth of each pixel whose result is a normal (NaN elsewhere), for
// the next pass. kRadius > 0 fixes the radius at compile time so the taps are unrolled.
template <int kRadius>
void BoxRow(const float* nx, const float* ny, const float* nz, const float* z_of, int w, int radius,
            int step, float ratio, float* out_x, float* out_y, float* out_z, const float* depth,
            float* z_out) {
  if constexpr (kRadius > 0) radius = kRadius;
  for (int x = 0; x < w; x += kLanes) {
    const F4 z = Load(z_of + x);
    const F4 jump = Splat(ratio) * z;
    F4 sx = Splat(0.f), sy = Splat(0.f), sz = Splat(0.f);
#pragma GCC unroll 16
    for (int d = -radius; d <= radius; ++d) {
      const int j = x + d * step;
      const I4 near = Abs(Load(z_of + j) - z) < jump;
      sx += Masked(near, Load(nx + j));
      sy += Masked(near, Load(ny + j));
      sz += Masked(near, Load(nz + j));
    }
    const F4 inv = Splat(1.f) / Sqrt(sx * sx + (sy * sy + sz * sz));
    const F4 rz = sz * inv;
    Store(out_x + x, sx * inv);
    Store(out_y + x, sy * inv);
    Store(out_z + x, rz);
    if (depth != nullptr) Store(z_out + x, Select(rz == rz, Load(depth + x), Splat(kNan)));
  }
}

void BoxRow(const float* nx, const float* ny, const float* nz, const float* z_of, int w, int radius,
            int step, float ratio, float* out_x, float* out_y, float* out_z,
            const float* depth = nullptr, float* z_out = nullptr) {
  if (radius == 2) {  // the default
    BoxRow<2>(nx, ny, nz, z_of, w, radius, step, ratio, out_x, out_y, out_z, depth, z_out);
  } else {
    BoxRow<0>(nx, ny, nz, z_of, w, radius, step, ratio, out_x, out_y, out_z, depth, z_out);
  }
}

}  // namespace

const AnnotatorDescriptor& OrganizedNormalsAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "OrganizedNormals",
      .doc = "per-pixel surface normals from image-neighbour differences of the organized cloud",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = false,
      .input_views = {kCloudView},
      .outputs = {{kNormalsView, true, {}}},
      .capabilities = {"depth"},
      .parameters = {{"window", ParameterType::kInt, int64_t{3},
                      "neighbour distance in pixels on each side"},
                     {"max_depth_jump_ratio", ParameterType::kDouble, 0.05,
                      "neighbours whose depth differs by more than this share are not used"},
                     {"smoothing_radius", ParameterType::kInt, int64_t{2},
                      "radius of the separable box average of the normals (0: none), skipping "
                      "neighbours across a depth jump"}},
      .cost_ms = 3.0,
  };
  return d;
}

OrganizedNormalsAnnotator::OrganizedNormalsAnnotator(const ParameterMap& params)
    : window_(static_cast<int>(params.GetInt("window"))),
      max_depth_jump_ratio_(params.GetDouble("max_depth_jump_ratio")),
      smoothing_radius_(static_cast<int>(params.GetInt("smoothing_radius"))) {}

Status OrganizedNormalsAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  if (cloud == nullptr) return FailedPrecondition("OrganizedNormals: no cloud view");
  if (window_ < 1) return InvalidArgument("OrganizedNormals: window must be at least 1");
  const int w = cloud->width, h = cloud->height, r = window_;
  const int radius = std::max(0, smoothing_radius_);
  const float ratio = static_cast<float>(max_depth_jump_ratio_);
  const int min_width = 2 * r + kLanes;  // room for one vector of the first pass
  const Rect whole{0, 0, w, h};          // the image: written by the copy and by both box passes
  Plane px(0, w, h, radius, min_width, 0.f, whole), py(1, w, h, radius, min_width, 0.f, whole),
      pz(2, w, h, radius, min_width, 0.f, whole);
  // Each pass below writes only its own rows, so bands of rows run on both cores (ParallelFor)
  // and the result is that of one thread. A pass reads rows up to `radius` (or r) away, so it
  // starts only once the pass before it is done.
  constexpr int kBand = 32;  // rows per chunk
  std::atomic<bool> stopped{false};
  auto rows = [&](int from, int to, const auto& row) {
    context.ParallelFor(from, to, kBand, [&](int y0, int y1) {
      if (stopped.load(std::memory_order_relaxed) || context.ShouldStop()) {
        stopped = true;
        return;
      }
      for (int y = y0; y < y1; ++y) row(y);
    });
  };
  rows(0, h, [&](int y) {
    const Eigen::Vector3f* p = cloud->points_C.data() + static_cast<size_t>(y) * w;
    float *X = px.Row(y), *Y = py.Row(y), *Z = pz.Row(y);
    for (int x = 0; x < w; ++x) X[x] = p[x].x(), Y[x] = p[x].y(), Z[x] = p[x].z();
  });
  // Without smoothing these planes are the result: NaN where no normal is made.
  const float unset = radius > 0 ? 0.f : kNan;
  // The first pass writes rows and columns r..size-r-1.
  const Rect inner{r, r, w - r, h - r};
  Plane nx(3, w, h, radius, min_width, unset, inner), ny(4, w, h, radius, min_width, unset, inner),
      nz(5, w, h, radius, min_width, unset, inner);
  Plane z_of(6, w, h, radius, min_width, kNan, inner);
  rows(r, h - r, [&](int y) {
    FirstPassRow(px.Row(y), py.Row(y), pz.Row(y), w, r, px.stride(), ratio, nx.Row(y), ny.Row(y),
                 nz.Row(y), z_of.Row(y));
    // An image narrower than one vector between its borders: undo what landed past them.
    for (int x = std::max(r, w - r); x < r + kLanes; ++x) {
      nx.Row(y)[x] = ny.Row(y)[x] = nz.Row(y)[x] = z_of.Row(y)[x] = kNan;
    }
  });
  if (stopped) return Cancelled("OrganizedNormals: told to stop");
  if (radius > 0) {
    // Along rows into t*, then along columns back into n*. The column pass skips neighbours by
    // the depth of the row pass's valid normals.
    Plane tx(7, w, h, radius, min_width, 0.f, whole), ty(8, w, h, radius, min_width, 0.f, whole),
        tz(9, w, h, radius, min_width, 0.f, whole);
    Plane tz_of(10, w, h, radius, min_width, kNan, whole);
    rows(0, h, [&](int y) {
      BoxRow(nx.Row(y), ny.Row(y), nz.Row(y), z_of.Row(y), w, radius, 1, ratio, tx.Row(y),
             ty.Row(y), tz.Row(y), pz.Row(y), tz_of.Row(y));
    });
    if (stopped) return Cancelled("OrganizedNormals: told to stop");
    rows(0, h, [&](int y) {
      BoxRow(tx.Row(y), ty.Row(y), tz.Row(y), tz_of.Row(y), w, radius, tx.stride(), ratio,
             nx.Row(y), ny.Row(y), nz.Row(y));
    });
  }
  auto normals = std::make_shared<NormalMap>();
  normals->width = w;
  normals->height = h;
  normals->normals_C.resize(static_cast<size_t>(w) * h);
  rows(0, h, [&](int y) {
    Eigen::Vector3f* n = normals->normals_C.data() + static_cast<size_t>(y) * w;
    const float *X = nx.Row(y), *Y = ny.Row(y), *Z = nz.Row(y);
    for (int x = 0; x < w; ++x) n[x] = {X[x], Y[x], Z[x]};
  });
  if (stopped) return Cancelled("OrganizedNormals: told to stop");
  cas.SetView<NormalMap>(kNormalsView, std::move(normals));
  return Status::Ok();
}

}  // namespace sherlock
