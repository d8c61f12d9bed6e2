// The default continuous pipeline (config/pipelines/continuous.yaml) from Frame to annotated Cas
// against the textbook PCL table-top pipeline, over the 45 mOSD learn frames (VGA, full
// resolution), in the same run. Each iteration runs both on the next frame; after the run the
// median time per frame of each, their ratio and the median of the per-frame ratios are printed.
//
//   continuous_pipeline_bench   (4 s of frame pairs; the benchmark sets its own minimum time)
//   SHERLOCK_BENCH_SEQUENTIAL=1 continuous_pipeline_bench   (annotators one at a time)
//   SHERLOCK_BENCH_ITERATIONS=5 valgrind --tool=callgrind continuous_pipeline_bench
//     (that many frames and iterations of each pipeline instead of a minimum time: instruction
//     counts per annotator that do not depend on the machine's load)
//   SHERLOCK_BENCH_DIGEST=1 continuous_pipeline_bench
//     (no timing: runs each frame once and prints a digest of its support planes, hypotheses and
//     their annotations, so that a speed change can be shown to leave them bit-identical)

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "annotators/register.h"
#include "engine/cas/annotations.h"
#include "engine/cas/views.h"
#include "engine/pipeline/executor.h"
#include "engine/sources/pcd_file.h"
#include "tests/benchmarks/textbook_pcl_pipeline.h"

namespace sherlock {
namespace {

std::vector<std::shared_ptr<const Frame>>& Frames() {
  static std::vector<std::shared_ptr<const Frame>> frames;
  return frames;
}
std::map<std::string, std::vector<double>>& PerFrameMs() {
  static std::map<std::string, std::vector<double>> times;
  return times;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Both pipelines on each frame, one after the other, their order swapped from frame to frame:
// on a shared machine the speed drifts over seconds, and two benchmarks run one after the other
// (2 s each) saw different machines, their ratio off by up to 40% between runs. Paired on the
// same frame within a few milliseconds, the two see the same machine.
void BM_ContinuousAgainstTextbook(benchmark::State& state) {
  auto spec =
      LoadPipelineSpec(std::string(SHERLOCK_SOURCE_DIR) + "/config/pipelines/continuous.yaml");
  if (!spec.ok()) return state.SkipWithError(spec.status().ToString().c_str());
  auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
  if (!pipeline.ok()) return state.SkipWithError(pipeline.status().ToString().c_str());
  Executor executor;
  ExecutionOptions options;
  options.parallel = std::getenv("SHERLOCK_BENCH_SEQUENTIAL") == nullptr;
  size_t next = 0, hypotheses = 0, clusters = 0;
  auto& ours = PerFrameMs()["continuous"];
  auto& textbook = PerFrameMs()["textbook"];
  auto& ratios = PerFrameMs()["ratio"];
  auto ms_since = [](std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
  };
  for (auto _ : state) {
    const std::shared_ptr<const Frame>& frame = Frames()[next % Frames().size()];
    double ours_ms = 0.0, textbook_ms = 0.0;
    for (int turn = 0; turn < 2; ++turn) {
      const auto start = std::chrono::steady_clock::now();
      if ((turn + next) % 2 == 0) {
        Cas cas(frame);
        const FrameReport report = executor.Run(*pipeline, cas, options);
        benchmark::DoNotOptimize(cas.hypotheses().data());
        ours_ms = ms_since(start);
        if (!report.ok()) return state.SkipWithError(report.FirstError().ToString().c_str());
        for (const StepReport& step : report.steps)
          PerFrameMs()["  " + step.annotator].push_back(step.duration_ms);
        hypotheses += cas.hypotheses().size();
      } else {
        const auto result = bench::RunTextbookPclPipeline(*frame);
        benchmark::DoNotOptimize(result.data());
        textbook_ms = ms_since(start);
        clusters += result.size();
      }
    }
    ours.push_back(ours_ms);
    textbook.push_back(textbook_ms);
    ratios.push_back(textbook_ms / ours_ms);
    ++next;
  }
  state.counters["hyps/frame"] = static_cast<double>(hypotheses) / static_cast<double>(next);
  state.counters["clusters/frame"] = static_cast<double>(clusters) / static_cast<double>(next);
}

// FNV-1a over the bytes of trivially copyable values.
class Digest {
 public:
  template <typename T>
  void Add(const T& value) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(&value);
    for (size_t i = 0; i < sizeof(T); ++i) hash_ = (hash_ ^ bytes[i]) * 1099511628211ull;
  }
  template <typename T>
  void AddAll(const std::vector<T>& values) {
    Add(values.size());
    for (const T& v : values) Add(v);
  }
  void AddText(const std::string& text) {
    Add(text.size());
    for (char c : text) Add(c);
  }
  uint64_t value() const { return hash_; }

 private:
  uint64_t hash_ = 14695981039346656037ull;
};

// The normals, every support plane (normal, offset, hull, inliers) and every hypothesis (pixels,
// centroid, colour shares and histogram, box, size and shape with their scores) of each frame,
// hashed; prints one line per frame and the
// digest of all.
int PrintDigests() {
  auto spec =
      LoadPipelineSpec(std::string(SHERLOCK_SOURCE_DIR) + "/config/pipelines/continuous.yaml");
  if (!spec.ok()) return std::fprintf(stderr, "%s\n", spec.status().ToString().c_str()), 1;
  auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
  if (!pipeline.ok()) return std::fprintf(stderr, "%s\n", pipeline.status().ToString().c_str()), 1;
  Executor executor;
  Digest all;
  for (size_t f = 0; f < Frames().size(); ++f) {
    Cas cas(Frames()[f]);
    const FrameReport report = executor.Run(*pipeline, cas, ExecutionOptions{});
    if (!report.ok()) {
      return std::fprintf(stderr, "frame %zu: %s\n", f, report.FirstError().ToString().c_str()), 1;
    }
    Digest frame;
    frame.AddAll(cas.View<NormalMap>(kNormalsView)->normals_C);
    const auto planes = cas.View<SupportPlanes>(kPlanesView);
    size_t inliers = 0;
    for (const SupportPlane& plane : planes->planes) {
      frame.Add(plane.normal_C);
      frame.Add(plane.offset_m);
      frame.AddAll(plane.hull_uv_m);
      frame.AddAll(plane.inlier_pixels);
      inliers += plane.inlier_pixels.size();
    }
    size_t pixels = 0;
    for (const Hypothesis& hyp : cas.hypotheses()) {
      frame.AddAll(hyp.pixels());
      pixels += hyp.pixels().size();
      if (const Cluster* cluster = hyp.Get<Cluster>()) {
        frame.Add(cluster->centroid_C);
        frame.Add(cluster->support_index);
      }
      if (const SemanticColor* color = hyp.Get<SemanticColor>()) {
        for (const auto& [word, share] : color->shares) frame.Add(share);
        frame.Add(color->confidence);
      }
      if (const ColorHistogram* histogram = hyp.Get<ColorHistogram>())
        frame.AddAll(histogram->bins);
      if (const Geometry* geometry = hyp.Get<Geometry>()) {
        frame.Add(geometry->center_C);
        frame.Add(geometry->orientation_C.coeffs());
        frame.Add(geometry->extent_m);
      }
      if (const SemanticSize* size = hyp.Get<SemanticSize>()) {
        frame.AddText(size->size);
        for (const auto& [word, share] : size->scores) frame.AddText(word), frame.Add(share);
      }
      if (const Shape* shape = hyp.Get<Shape>()) {
        frame.AddText(shape->shape);
        for (const auto& [word, score] : shape->scores) frame.AddText(word), frame.Add(score);
        frame.Add(shape->confidence);
      }
    }
    std::printf("frame %2zu: %zu planes (%zu inliers), %zu hypotheses (%zu px), digest %016llx\n",
                f, planes->planes.size(), inliers, cas.hypotheses().size(), pixels,
                static_cast<unsigned long long>(frame.value()));
    all.Add(frame.value());
  }
  std::printf("digest of all %zu frames: %016llx\n", Frames().size(),
              static_cast<unsigned long long>(all.value()));
  return 0;
}

// SHERLOCK_BENCH_ITERATIONS, or 0 when unset: run for a minimum time.
int FixedIterations() {
  const char* v = std::getenv("SHERLOCK_BENCH_ITERATIONS");
  return v == nullptr ? 0 : std::max(1, std::atoi(v));
}

void Register(const char* name, void (*run)(benchmark::State&)) {
  auto* b = benchmark::RegisterBenchmark(name, run)->Unit(benchmark::kMillisecond);
  if (FixedIterations() > 0) {
    b->Iterations(FixedIterations());
  } else {
    b->MinTime(4.0);
  }
}

}  // namespace
}  // namespace sherlock

int main(int argc, char** argv) {
  using namespace sherlock;
  const std::string folder = std::string(SHERLOCK_DATA_DIR) + "/mosd-learn";
  const int frames = FixedIterations() > 0 ? std::min(45, FixedIterations()) : 45;
  for (int i = 0; i < frames; ++i) {
    auto frame = LoadPcdFrame(folder + "/learn" + std::to_string(i) + ".pcd");
    if (!frame.ok()) {
      std::fprintf(stderr, "continuous_pipeline_bench: %s\n", frame.status().ToString().c_str());
      return 1;
    }
    Frames().push_back(std::make_shared<const Frame>(std::move(frame).value()));
  }
  if (std::getenv("SHERLOCK_BENCH_DIGEST") != nullptr) return PrintDigests();
  Register("BM_ContinuousAgainstTextbook", BM_ContinuousAgainstTextbook);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("\nmedian per frame of each step of the continuous pipeline (ms):\n");
  for (const auto& [name, times] : PerFrameMs()) {
    if (name.rfind("  ", 0) == 0) std::printf("%-28s %8.3f\n", name.c_str(), Median(times));
  }
  const double ours = Median(PerFrameMs()["continuous"]);
  const double textbook = Median(PerFrameMs()["textbook"]);
  std::printf(
      "\nmedian per mOSD frame: continuous %.2f ms, textbook PCL %.2f ms, "
      "textbook / continuous = %.2fx (median of the per-frame ratios %.2fx)\n",
      ours, textbook, ours > 0 ? textbook / ours : 0.0, Median(PerFrameMs()["ratio"]));
  return 0;
}
