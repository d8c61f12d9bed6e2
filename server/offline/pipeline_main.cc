// sherlock-pipeline (`sherlock pipeline`): runs a pipeline in-process on one frame, several times,
// and prints the median time of each annotator.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <map>
#include <vector>

#include "annotators/register.h"
#include "engine/cas/views.h"
#include "engine/pipeline/executor.h"
#include "server/common/input.h"
#include "server/common/paths.h"

namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sherlock;
  CLI::App app{"Run a pipeline in-process on one frame and print per-annotator times"};
  app.name("sherlock pipeline");
  std::string pipeline_name = "preprocessing";
  std::string input = DataDir() + "/robosherlock-sample";
  int repeats = 10;
  bool sequential = false;
  app.add_option("--pipeline", pipeline_name, "pipeline name in config/pipelines, or a file")
      ->capture_default_str();
  app.add_option("--input", input, "input frame: a RoboSherlock-style folder")
      ->capture_default_str();
  app.add_option("--repeat", repeats, "runs on the frame, for median times")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_flag("--sequential", sequential, "run annotators one at a time");
  CLI11_PARSE(app, argc, argv);

  auto spec = LoadPipelineSpec(PipelinePath(pipeline_name));
  if (!spec.ok()) {
    std::fprintf(stderr, "sherlock pipeline: %s\n", spec.status().ToString().c_str());
    return 2;
  }
  auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
  if (!pipeline.ok()) {
    std::fprintf(stderr, "sherlock pipeline: %s\n", pipeline.status().ToString().c_str());
    return 2;
  }
  auto frame = LoadInputFrame(input);
  if (!frame.ok()) {
    std::fprintf(stderr, "sherlock pipeline: %s\n", frame.status().ToString().c_str());
    return 2;
  }
  std::printf("pipeline '%s' (%zu annotators) on %s, %d runs\n", pipeline->name().c_str(),
              pipeline->steps().size(), (*frame)->sensor_id.c_str(), repeats);

  Executor executor;
  ExecutionOptions options;
  options.parallel = !sequential;
  std::map<std::string, std::vector<double>> times;
  std::vector<double> totals;
  for (int i = 0; i < repeats; ++i) {
    Cas cas(*frame);
    const FrameReport report = executor.Run(*pipeline, cas, options);
    if (!report.ok()) {
      std::fprintf(stderr, "sherlock pipeline: %s\n", report.FirstError().ToString().c_str());
      return 1;
    }
    for (const auto& s : report.steps) times[s.annotator].push_back(s.duration_ms);
    totals.push_back(report.total_ms);
    if (i == 0) {
      size_t valid = 0;
      const auto cloud = cas.View<OrganizedCloud>(kCloudView);
      for (const auto& p : cloud->points_C) valid += OrganizedCloud::Valid(p) ? 1 : 0;
      std::printf("cloud: %dx%d, %zu valid points; hypotheses: %zu\n", cloud->width, cloud->height,
                  valid, cas.hypotheses().size());
    }
  }
  std::printf("%-32s %12s\n", "annotator", "median ms");
  for (const auto& step : pipeline->steps()) {
    std::printf("%-32s %12.3f\n", step.descriptor->name.c_str(),
                Median(times[step.descriptor->name]));
  }
  std::printf("%-32s %12.3f\n", "frame total", Median(totals));
  return 0;
}
