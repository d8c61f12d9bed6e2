// sherlock-analyze (`sherlock analyze`): runs a pipeline in-process (no daemon) on one input and
// prints the hypotheses as JSON; optionally writes a label PNG and an annotated image.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>
#include <vector>

#include "annotators/register.h"
#include "engine/cas/views.h"
#include "engine/pipeline/executor.h"
#include "engine/sources/open_source.h"
#include "server/common/input.h"
#include "server/common/paths.h"

namespace {

using json = nlohmann::ordered_json;
using namespace sherlock;

json FieldJson(const FieldValue& value) {
  return std::visit([](const auto& v) { return json(v); }, value);
}

// The best (highest-confidence) annotation of each type, as {type: {source, confidence, fields}}.
json AnnotationsJson(const AnnotationSlots& slots) {
  std::map<std::string, const Annotation*> best;
  for (const auto& a : slots.All()) {
    const Annotation*& b = best[std::string(a->type_name())];
    if (b == nullptr || a->confidence > b->confidence) b = a.get();
  }
  json out = json::object();
  for (const auto& [type, a] : best) {
    json entry = {{"source", a->source}, {"confidence", a->confidence}};
    for (const auto& [name, value] : a->Fields()) entry[name] = FieldJson(value);
    out[type] = std::move(entry);
  }
  return out;
}

// The words a person wants beside an outline: every text field of every annotation
// ("green", "box", "medium", ...), in type order.
std::string MainWords(const AnnotationSlots& slots) {
  std::string words;
  std::map<std::string, std::string> by_type;
  for (const auto& a : slots.All()) {
    for (const auto& [name, value] : a->Fields()) {
      if (const auto* s = std::get_if<std::string>(&value); s != nullptr && !s->empty()) {
        std::string& w = by_type[std::string(a->type_name())];
        if (w.find(*s) == std::string::npos) w += (w.empty() ? "" : " ") + *s;
      }
    }
  }
  for (const auto& [type, w] : by_type) words += (words.empty() ? "" : " ") + w;
  return words;
}

json HypothesisJson(const Hypothesis& h, int k, const OrganizedCloud* cloud) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int points = 0;
  if (cloud != nullptr) {
    for (int32_t p : h.pixels()) {
      const Eigen::Vector3f& q = cloud->points_C[static_cast<size_t>(p)];
      if (OrganizedCloud::Valid(q)) sum += q.cast<double>(), ++points;
    }
  }
  const Eigen::Vector3d c = points > 0 ? Eigen::Vector3d(sum / points) : Eigen::Vector3d::Zero();
  const Roi& r = h.roi();
  return {{"id", k},
          {"centroid", points > 0 ? json{c.x(), c.y(), c.z()} : json(nullptr)},
          {"points", points},
          {"pixels", h.pixels().size()},
          {"roi", {r.x, r.y, r.width, r.height}},
          {"annotations", AnnotationsJson(h.annotations())}};
}

Status WriteLabels(const Cas& cas, const std::string& path) {
  const Intrinsics& k = cas.frame().intrinsics;
  cv::Mat labels(k.height, k.width, CV_16UC1, cv::Scalar(0));
  int id = 0;
  for (const Hypothesis& h : cas.hypotheses()) {
    ++id;
    for (int32_t p : h.pixels()) labels.at<uint16_t>(p / k.width, p % k.width) = id;
  }
  if (!cv::imwrite(path, labels)) return Unavailable("cannot write label image '" + path + "'");
  return Status::Ok();
}

Status WriteAnnotatedImage(const Cas& cas, const std::string& path) {
  const Frame& f = cas.frame();
  const int w = f.intrinsics.width, h = f.intrinsics.height;
  cv::Mat bgr(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
  if (!f.rgb.empty()) {
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const Rgb8 c = f.rgb.at(x, y);
        bgr.at<cv::Vec3b>(y, x) = {c.b, c.g, c.r};
      }
    }
  }
  static const cv::Scalar kPalette[] = {{0, 0, 255},   {0, 200, 0},   {255, 80, 0},
                                        {0, 200, 255}, {255, 0, 255}, {255, 255, 0}};
  int id = 0;
  for (const Hypothesis& hyp : cas.hypotheses()) {
    ++id;
    const cv::Scalar colour = kPalette[(id - 1) % 6];
    cv::Mat mask(h, w, CV_8UC1, cv::Scalar(0));
    for (int32_t p : hyp.pixels()) mask.at<uint8_t>(p / w, p % w) = 255;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    cv::drawContours(bgr, contours, -1, colour, 2);
    const std::string text = std::to_string(id) + " " + MainWords(hyp.annotations());
    const cv::Point at(hyp.roi().x, std::max(12, hyp.roi().y - 4));
    cv::putText(bgr, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 3);
    cv::putText(bgr, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1);
  }
  if (!cv::imwrite(path, bgr)) return Unavailable("cannot write image '" + path + "'");
  return Status::Ok();
}

std::string DefaultPipeline() {
  return std::filesystem::exists(PipelinePath("continuous")) ? "continuous" : "preprocessing";
}

// The input's frame; a scene ("scene:<name>") rendered with `seed` when one is given.
Result<std::shared_ptr<const Frame>> InputFrame(const std::string& input, int frame_index,
                                                const std::optional<uint64_t>& seed) {
  if (!seed) return LoadInputFrame(input, frame_index);
  if (input.rfind("scene:", 0) != 0) {
    return InvalidArgument("--seed is for scene:<name> inputs, not '" + input + "'");
  }
  return LoadOneFrame(input, seed);
}

int Fail(const Status& status) {
  std::fprintf(stderr, "sherlock analyze: %s\n", status.ToString().c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Run a pipeline in-process on one input and print its hypotheses"};
  app.name("sherlock analyze");
  std::string input, pipeline_name = DefaultPipeline(), labels_path, image_path;
  int frame_index = 0;
  std::optional<uint64_t> seed;
  bool as_json = false;
  app.add_option("input", input,
                 "a .pcd file, a RoboSherlock or TUM folder, a .rec recording, or scene:<name> "
                 "(breakfast, chemistry-lab, supermarket-shelf)")
      ->required();
  app.add_option("--pipeline", pipeline_name, "pipeline name in config/pipelines, or a file")
      ->capture_default_str();
  app.add_option("--frame", frame_index, "frame of a recording or TUM sequence, from 0")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--seed", seed,
                 "with scene:<name>: the render seed (default the scene's own), as `sherlock "
                 "evaluate --synthetic --seeds` renders it");
  app.add_flag("--json", as_json, "print JSON (the default and only format)");
  app.add_option("--labels", labels_path, "write a 16-bit label PNG: 0 none, k = hypothesis k");
  app.add_option("--image", image_path, "write the RGB image with each hypothesis outlined");
  CLI11_PARSE(app, argc, argv);

  auto spec = LoadPipelineSpec(PipelinePath(pipeline_name));
  if (!spec.ok()) return Fail(spec.status());
  auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
  if (!pipeline.ok()) return Fail(pipeline.status());
  auto frame = InputFrame(input, frame_index, seed);
  if (!frame.ok()) return Fail(frame.status());
  if (const std::string why = FrameInconsistency(**frame); !why.empty()) {
    return Fail(InvalidArgument("input '" + input + "': " + why));
  }

  Cas cas(*frame);
  Executor executor;
  const FrameReport report = executor.Run(*pipeline, cas, ExecutionOptions{});
  if (!report.ok()) return Fail(report.FirstError());

  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  json out;
  out["input"] = input;
  out["pipeline"] = pipeline->name();
  out["hypotheses"] = json::array();
  int k = 0;
  for (const Hypothesis& h : cas.hypotheses()) {
    out["hypotheses"].push_back(HypothesisJson(h, ++k, cloud.get()));
  }
  out["scene"] = AnnotationsJson(cas.scene());
  json timings = json::object();
  for (const StepReport& s : report.steps) timings[s.annotator] = s.duration_ms;
  timings["total"] = report.total_ms;
  out["timings_ms"] = std::move(timings);
  std::printf("%s\n", out.dump(2).c_str());

  if (!labels_path.empty()) {
    if (Status s = WriteLabels(cas, labels_path); !s.ok()) return Fail(s);
  }
  if (!image_path.empty()) {
    if (Status s = WriteAnnotatedImage(cas, image_path); !s.ok()) return Fail(s);
  }
  return 0;
}
