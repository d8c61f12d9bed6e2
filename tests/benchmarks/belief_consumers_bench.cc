// The belief state's consumers (region of interest, identity resolution, merging, snapshot) for
// 50 hypotheses against a belief state of 10,000 objects; the target is under 2 ms per frame.
// Baseline in the same run: the candidate search done by scanning every object instead of the
// spatial grid. Prints the ratio at the end.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <random>

#include "engine/belief/belief_state.h"

namespace sherlock {
namespace {

constexpr int kObjects = 10000;
constexpr int kHypotheses = 50;
constexpr double kSpacing_m = 0.5;  // objects on a 100 x 100 grid

double g_grid_ns = 0, g_scan_ns = 0;

std::vector<double> Histogram(int bin) {
  std::vector<double> h(kFallbackHistogramBins, 0.0);
  h[bin % kFallbackHistogramBins] = 1.0;
  return h;
}

Observation ObservationOf(int index, double jitter_m) {
  Observation o;
  o.hypothesis_id = index;
  o.position_W = {(index % 100) * kSpacing_m + jitter_m, (index / 100) * kSpacing_m, 0.8};
  o.extent_m = Eigen::Vector3d::Constant(0.1);
  o.histogram = Histogram(index);
  o.votes = {{"SemanticColor", "ColorAnnotator", "red", 0.9},
             {"Shape", "ShapeAnnotator", "box", 0.8}};
  return o;
}

// A camera above the middle of the grid looking down at the 50 objects it sees.
CameraView ViewOver(int64_t stamp_ns) {
  CameraView view;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // z down
  X_WC.translation() = Eigen::Vector3d(25.0, 25.0, 2.5);
  view.X_WC = X_WC;
  view.stamp_ns = stamp_ns;
  return view;
}

std::unique_ptr<BeliefState> FullState() {
  BeliefStateOptions options;
  options.identity.confirm_after = 1;
  auto opened = BeliefState::Open(options);
  std::unique_ptr<BeliefState> state = std::move(*opened);
  CameraView far;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.translation() = Eigen::Vector3d(1e6, 1e6, 0);
  far.X_WC = X_WC;
  for (int start = 0; start < kObjects; start += 500) {
    std::vector<Observation> batch;
    for (int i = start; i < start + 500; ++i) batch.push_back(ObservationOf(i, 0.0));
    state->Integrate(std::move(batch), far);
  }
  return state;
}

// The 50 hypotheses of one frame: the objects around the grid's middle, jittered.
std::vector<Observation> Frame(std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Observation> out;
  for (int k = 0; k < kHypotheses; ++k) {
    const int row = 50 + k / 10 - 2, column = 50 + k % 10 - 5;
    out.push_back(ObservationOf(row * 100 + column, noise(rng)));
  }
  return out;
}

void BM_ConsumersWithGrid(benchmark::State& s) {
  auto state = FullState();
  std::mt19937 rng(1);
  int64_t stamp = 0;
  for (auto _ : s) {
    auto frame = Frame(rng);
    UpdateReport report = state->Integrate(std::move(frame), ViewOver(stamp += 100'000'000));
    if (report.matched != kHypotheses) s.SkipWithError("hypotheses were not matched");
    benchmark::DoNotOptimize(state->Snapshot());
  }
  s.counters["objects"] = static_cast<double>(state->Snapshot()->objects().size());
}
BENCHMARK(BM_ConsumersWithGrid)->Unit(benchmark::kMillisecond);

// Baseline: the same distances computed against every object of the snapshot.
void BM_CandidateSearchByScan(benchmark::State& s) {
  auto state = FullState();
  std::mt19937 rng(1);
  for (auto _ : s) {
    auto frame = Frame(rng);
    auto snapshot = state->Snapshot();
    int matched = 0;
    for (const Observation& obs : frame) {
      double best = 1e9;
      for (const auto& object : snapshot->objects()) {
        const double d = (object->position_W - obs.position_W).norm();
        if (d < 0.12)
          best = std::min(best, d + HistogramDistance(obs.histogram, object->histogram));
      }
      matched += best < 1e9;
    }
    benchmark::DoNotOptimize(matched);
  }
}
BENCHMARK(BM_CandidateSearchByScan)->Unit(benchmark::kMillisecond);

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration) continue;
      const double ns = run.GetAdjustedRealTime() * 1e6;  // ms -> ns
      if (run.benchmark_name().find("Grid") != std::string::npos) g_grid_ns = ns;
      if (run.benchmark_name().find("Scan") != std::string::npos) g_scan_ns = ns;
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace
}  // namespace sherlock

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  sherlock::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  if (sherlock::g_grid_ns > 0 && sherlock::g_scan_ns > 0) {
    std::printf(
        "consumers, 50 hypotheses x 10000 objects: %.3f ms per frame (target < 2 ms: %s); "
        "the scan baseline's candidate search alone takes %.2fx as long\n",
        sherlock::g_grid_ns * 1e-6, sherlock::g_grid_ns * 1e-6 < 2.0 ? "met" : "MISSED",
        sherlock::g_scan_ns / sherlock::g_grid_ns);
  }
  return 0;
}
