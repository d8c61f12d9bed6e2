// Benchmarks of the frame sources, each against a baseline in the same run; after the run the
// median time of each and the ratios are printed.
//   frames_in_bench --benchmark_repetitions=5
//   render:    the synthetic renderer (with and without the Kinect model) against a naive ray
//              caster that tests every primitive at every pixel, and against the 50 ms budget;
//   pcd:       LoadPcdFrame on a binary_compressed mOSD scene against PCL's bare loadPCDFile;
//   recording: RecordingReader::Next against reading the same bytes from the file.

#include <benchmark/benchmark.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "engine/recording/recording_reader.h"
#include "engine/recording/recording_writer.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/renderer.h"
#include "engine/sources/pcd_file.h"

namespace sherlock {
namespace {

const std::string kPcd = std::string(SHERLOCK_DATA_DIR) + "/mosd-learn/learn0.pcd";
constexpr int kRecordedFrames = 10;

std::map<std::string, std::vector<double>>& Medians() {
  static std::map<std::string, std::vector<double>> m;
  return m;
}

// Times `body` per iteration (milliseconds) under `name` for the summary.
template <typename F>
void Timed(benchmark::State& state, const std::string& name, F body) {
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    body();
    Medians()[name].push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
  }
}

const Scene& Breakfast() {
  static const Scene scene = *LoadBuiltinScene("breakfast");
  return scene;
}

void BM_RenderVgaWithKinectModel(benchmark::State& state) {
  const Scene& scene = Breakfast();
  const Eigen::Isometry3d X_WC = scene.DefaultCameraPose();
  uint64_t seed = 1;
  Timed(state, "render",
        [&] { benchmark::DoNotOptimize(SceneRenderer::Render(scene, X_WC, ++seed)); });
}
BENCHMARK(BM_RenderVgaWithKinectModel)->Unit(benchmark::kMillisecond);

void BM_RenderVgaClean(benchmark::State& state) {
  const Scene& scene = Breakfast();
  const std::vector<Primitive> primitives = scene.Primitives();
  const Eigen::Isometry3f X_WC = scene.DefaultCameraPose().cast<float>();
  Timed(state, "render clean", [&] {
    benchmark::DoNotOptimize(SceneRenderer::RenderClean(primitives, X_WC, scene.intrinsics));
  });
}
BENCHMARK(BM_RenderVgaClean)->Unit(benchmark::kMillisecond);

// Baseline: every primitive tested at every pixel, nearest hit kept (depth only).
void BM_NaiveRayCastBaseline(benchmark::State& state) {
  const Scene& scene = Breakfast();
  const std::vector<Primitive> primitives = scene.Primitives();
  const Eigen::Isometry3f X_WC = scene.DefaultCameraPose().cast<float>();
  const Intrinsics& k = scene.intrinsics;
  std::vector<Eigen::Isometry3f> X_PC;
  for (const Primitive& p : primitives) X_PC.push_back(p.X_WP.inverse() * X_WC);
  std::vector<float> depth(static_cast<size_t>(k.width) * k.height);
  Timed(state, "naive ray cast", [&] {
    for (int v = 0; v < k.height; ++v) {
      for (int u = 0; u < k.width; ++u) {
        const Eigen::Vector3f d_C(static_cast<float>((u - k.cx) / k.fx),
                                  static_cast<float>((v - k.cy) / k.fy), 1.0f);
        float best = std::numeric_limits<float>::infinity();
        RayHit hit;
        for (size_t i = 0; i < primitives.size(); ++i) {
          if (IntersectRay(primitives[i], X_PC[i].translation(), X_PC[i].linear() * d_C, 0.05f,
                           &hit)) {
            best = std::min(best, hit.t);
          }
        }
        depth[static_cast<size_t>(v) * k.width + u] = best;
      }
    }
    benchmark::DoNotOptimize(depth.data());
  });
}
BENCHMARK(BM_NaiveRayCastBaseline)->Unit(benchmark::kMillisecond);

void BM_LoadCompressedPcd(benchmark::State& state) {
  Timed(state, "pcd LoadPcdFrame", [&] {
    auto frame = LoadPcdFrame(kPcd);
    if (!frame.ok()) state.SkipWithError(frame.status().ToString().c_str());
    benchmark::DoNotOptimize(frame);
  });
}
BENCHMARK(BM_LoadCompressedPcd)->Unit(benchmark::kMillisecond);

void BM_PclLoadPcdBaseline(benchmark::State& state) {
  Timed(state, "pcd pcl::io::loadPCDFile", [&] {
    pcl::PointCloud<pcl::PointXYZRGBA> cloud;
    if (pcl::io::loadPCDFile(kPcd, cloud) != 0) state.SkipWithError("cannot read the PCD");
    benchmark::DoNotOptimize(cloud.points.data());
  });
}
BENCHMARK(BM_PclLoadPcdBaseline)->Unit(benchmark::kMillisecond);

// Where the time of LoadPcdFrame goes: PCL's reader alone, without the conversion to a Frame.
void BM_PclReadBlobOnly(benchmark::State& state) {
  Timed(state, "pcd PCDReader::read blob", [&] {
    pcl::PCLPointCloud2 blob;
    pcl::PCDReader reader;
    if (reader.read(kPcd, blob) < 0) state.SkipWithError("cannot read the PCD");
    benchmark::DoNotOptimize(blob.data.data());
  });
}
BENCHMARK(BM_PclReadBlobOnly)->Unit(benchmark::kMillisecond);

const std::string& RecordingPath() {
  static const std::string path = [] {
    const std::string p = (std::filesystem::temp_directory_path() /
                           ("frames-in-bench-" + std::to_string(::getpid()) + ".rec"))
                              .string();
    auto writer = RecordingWriter::Create(p);
    const Scene& scene = Breakfast();
    for (int i = 0; i < kRecordedFrames; ++i) {
      Frame f = SceneRenderer::Render(scene, scene.DefaultCameraPose(), i);
      f.stamp_ns = i * 100'000'000LL;
      (void)(*writer)->Write(f);
    }
    return p;
  }();
  return path;
}

void BM_ReadRecording(benchmark::State& state) {
  const std::string& path = RecordingPath();
  Timed(state, "recording read 10 frames", [&] {
    auto reader = RecordingReader::Open(path);
    for (int i = 0; i < kRecordedFrames; ++i) benchmark::DoNotOptimize((*reader)->Next());
  });
}
BENCHMARK(BM_ReadRecording)->Unit(benchmark::kMillisecond);

void BM_ReadRecordingBytesBaseline(benchmark::State& state) {
  const std::string& path = RecordingPath();
  std::vector<char> buffer(std::filesystem::file_size(path));
  Timed(state, "recording raw bytes", [&] {
    std::ifstream in(path, std::ios::binary);
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    benchmark::DoNotOptimize(buffer.data());
  });
}
BENCHMARK(BM_ReadRecordingBytesBaseline)->Unit(benchmark::kMillisecond);

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace
}  // namespace sherlock

int main(int argc, char** argv) {
  using sherlock::Median;
  using sherlock::Medians;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("\nmedian ms per iteration:\n");
  for (const auto& [name, times] : Medians()) {
    std::printf("  %-28s %9.3f\n", name.c_str(), Median(times));
  }
  const auto ratio = [](const char* what, const std::string& a, const std::string& b) {
    const double ma = Median(Medians()[a]), mb = Median(Medians()[b]);
    if (ma > 0 && mb > 0) std::printf("  %-44s %8.2fx\n", what, mb / ma);
  };
  std::printf("ratios (how many times faster than the baseline):\n");
  ratio("render clean vs naive ray cast", "render clean", "naive ray cast");
  if (const double m = Median(Medians()["render"]); m > 0) {
    std::printf("  %-44s %8.2fx\n", "render with Kinect model vs 50 ms budget", 50.0 / m);
  }
  ratio("LoadPcdFrame vs bare PCL load (< 1: our overhead)", "pcd LoadPcdFrame",
        "pcd pcl::io::loadPCDFile");
  ratio("LoadPcdFrame vs PCL's blob reader alone", "pcd LoadPcdFrame", "pcd PCDReader::read blob");
  ratio("recording read vs raw bytes (< 1: decode cost)", "recording read 10 frames",
        "recording raw bytes");
  std::filesystem::remove(sherlock::RecordingPath());
  return 0;
}
