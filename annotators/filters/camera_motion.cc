#include "annotators/filters/camera_motion.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {

struct CameraMotionAnnotator::Previous {
  std::optional<Eigen::Isometry3d> X_WC;
  int64_t stamp_ns = 0;
  cv::Mat small_grey;  // CV_32F, 160x120
  double scale = 1.0;  // full-resolution pixels per small pixel
};

const AnnotatorDescriptor& CameraMotionAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "CameraMotion",
      .doc = "camera motion since the previous frame: from poses when known, and image shift",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = false,
      .input_views = {kRgbView},
      .outputs = {{"CameraMotion", false, {}}},
      .capabilities = {"color"},
      .cost_ms = 0.5,
  };
  return d;
}

CameraMotionAnnotator::CameraMotionAnnotator(const ParameterMap& /*params*/) {}
CameraMotionAnnotator::~CameraMotionAnnotator() = default;

Status CameraMotionAnnotator::Process(Cas& cas, const RunContext& /*context*/) {
  const auto rgb = cas.View<RgbImage>(kRgbView);
  if (rgb == nullptr || rgb->empty()) return FailedPrecondition("CameraMotion: no rgb view");
  const cv::Mat colour(rgb->height(), rgb->width(), CV_8UC3, const_cast<Rgb8*>(rgb->data()));
  cv::Mat grey, small;
  cv::cvtColor(colour, grey, cv::COLOR_RGB2GRAY);
  cv::resize(grey, small, cv::Size(160, 120), 0, 0, cv::INTER_AREA);
  small.convertTo(small, CV_32F);
  auto current = std::make_unique<Previous>();
  current->X_WC = cas.frame().X_WC;
  current->stamp_ns = cas.frame().stamp_ns;
  current->small_grey = small;
  current->scale = rgb->width() / 160.0;

  CameraMotion motion;
  motion.source = "CameraMotion";
  std::lock_guard lock(mu_);
  if (previous_ != nullptr) {
    motion.elapsed_s = static_cast<double>(current->stamp_ns - previous_->stamp_ns) * 1e-9;
    if (previous_->X_WC && current->X_WC) {
      const Eigen::Isometry3d X_C0C1 = previous_->X_WC->inverse() * *current->X_WC;
      motion.from_pose = true;
      motion.translation_m = X_C0C1.translation().norm();
      motion.rotation_rad = Eigen::AngleAxisd(X_C0C1.rotation()).angle();
    }
    if (previous_->small_grey.size() == small.size()) {
      const cv::Point2d shift = cv::phaseCorrelate(previous_->small_grey, small);
      motion.image_shift_px = std::hypot(shift.x, shift.y) * current->scale;
    }
  }
  previous_ = std::move(current);
  cas.scene().Add(std::move(motion));
  return Status::Ok();
}

}  // namespace sherlock
