#include "engine/recording/frame_codec.h"

#include <bit>
#include <cstring>

namespace sherlock::internal {
namespace {

static_assert(std::endian::native == std::endian::little,
              "recordings store raw little-endian images; add byte swapping for this platform");

void EncodePose(const Eigen::Isometry3d& X, recording_pb::Pose* out) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) out->add_rows(X.matrix()(r, c));
  }
}

Result<Eigen::Isometry3d> DecodePose(const recording_pb::Pose& in, const std::string& where) {
  if (in.rows_size() != 12) {
    return DataLoss(where + ": a pose has " + std::to_string(in.rows_size()) + " numbers, not 12");
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) X.matrix()(r, c) = in.rows(4 * r + c);
  }
  return X;
}

void EncodeAnnotation(const Annotation& a, recording_pb::Annotation* out) {
  out->set_type_name(std::string(a.type_name()));
  out->set_source(a.source);
  out->set_confidence(a.confidence);
  for (const auto& [name, value] : a.Fields()) {
    recording_pb::Field* f = out->add_fields();
    f->set_name(name);
    recording_pb::FieldValue* v = f->mutable_value();
    if (const auto* d = std::get_if<double>(&value)) {
      v->set_number(*d);
    } else if (const auto* s = std::get_if<std::string>(&value)) {
      v->set_text(*s);
    } else if (const auto* l = std::get_if<std::vector<double>>(&value)) {
      for (double x : *l) v->mutable_numbers()->add_values(x);
    } else if (const auto* m = std::get_if<std::map<std::string, double>>(&value)) {
      auto* named = v->mutable_named_numbers();
      for (const auto& [k, x] : *m) {
        auto* e = named->add_entries();
        e->set_name(k);
        e->set_value(x);
      }
    }
  }
}

RecordedAnnotation DecodeAnnotation(const recording_pb::Annotation& in) {
  RecordedAnnotation a{in.type_name(), in.source(), in.confidence(), {}};
  for (const auto& f : in.fields()) {
    const auto& v = f.value();
    switch (v.value_case()) {
      case recording_pb::FieldValue::kNumber:
        a.fields.emplace_back(f.name(), v.number());
        break;
      case recording_pb::FieldValue::kText:
        a.fields.emplace_back(f.name(), v.text());
        break;
      case recording_pb::FieldValue::kNumbers:
        a.fields.emplace_back(f.name(), std::vector<double>(v.numbers().values().begin(),
                                                            v.numbers().values().end()));
        break;
      case recording_pb::FieldValue::kNamedNumbers: {
        std::map<std::string, double> m;
        for (const auto& e : v.named_numbers().entries()) m[e.name()] = e.value();
        a.fields.emplace_back(f.name(), std::move(m));
        break;
      }
      case recording_pb::FieldValue::VALUE_NOT_SET:
        a.fields.emplace_back(f.name(), std::string());
        break;
    }
  }
  return a;
}

template <typename T>
std::string Bytes(const std::vector<T>& pixels) {
  return std::string(reinterpret_cast<const char*>(pixels.data()), pixels.size() * sizeof(T));
}

template <typename T>
Status Unpack(const std::string& bytes, int width, int height, const std::string& where,
              const char* what, Image<T>* out) {
  const size_t expected = static_cast<size_t>(width) * height * sizeof(T);
  if (bytes.size() != expected) {
    return DataLoss(where + ": " + what + " has " + std::to_string(bytes.size()) +
                    " bytes, expected " + std::to_string(expected) + " for " +
                    std::to_string(width) + "x" + std::to_string(height));
  }
  *out = Image<T>(width, height);
  std::memcpy(out->data(), bytes.data(), expected);
  return Status::Ok();
}

}  // namespace

void EncodeFrame(const Frame& frame, const Cas* cas, recording_pb::Frame* out) {
  out->set_stamp_ns(frame.stamp_ns);
  out->set_sensor_id(frame.sensor_id);
  auto* k = out->mutable_intrinsics();
  k->set_fx(frame.intrinsics.fx);
  k->set_fy(frame.intrinsics.fy);
  k->set_cx(frame.intrinsics.cx);
  k->set_cy(frame.intrinsics.cy);
  k->set_width(frame.intrinsics.width);
  k->set_height(frame.intrinsics.height);
  out->set_rgb(Bytes(frame.rgb.pixels()));
  out->set_depth_m(Bytes(frame.depth_m.pixels()));
  if (frame.X_WC) EncodePose(*frame.X_WC, out->mutable_x_wc());
  if (frame.ground_truth) {
    out->set_has_ground_truth(true);
    out->set_labels(Bytes(frame.ground_truth->labels.pixels()));
    for (const GroundTruthObject& o : frame.ground_truth->objects) {
      auto* g = out->add_objects();
      g->set_label(o.label);
      g->set_class_name(o.class_name);
      g->set_color(o.color);
      g->set_shape(o.shape);
      g->set_size(o.size);
      EncodePose(o.X_WO, g->mutable_x_wo());
      for (int i = 0; i < 3; ++i) g->add_extent_m(o.extent_m[i]);
    }
  }
  if (cas == nullptr) return;
  for (const Hypothesis& h : cas->hypotheses()) {
    auto* ph = out->add_hypotheses();
    ph->set_id(h.id());
    for (int32_t p : h.pixels()) ph->add_pixels(p);
    ph->set_roi_x(h.roi().x);
    ph->set_roi_y(h.roi().y);
    ph->set_roi_width(h.roi().width);
    ph->set_roi_height(h.roi().height);
    for (const auto& a : h.annotations().All()) EncodeAnnotation(*a, ph->add_annotations());
  }
  for (const auto& a : cas->scene().All()) EncodeAnnotation(*a, out->add_scene_annotations());
}

Result<RecordedFrame> DecodeFrame(const recording_pb::Frame& in, const std::string& where) {
  auto frame = std::make_shared<Frame>();
  frame->stamp_ns = in.stamp_ns();
  frame->sensor_id = in.sensor_id();
  const auto& k = in.intrinsics();
  frame->intrinsics = {k.fx(), k.fy(), k.cx(), k.cy(), k.width(), k.height()};
  if (k.width() <= 0 || k.height() <= 0 || k.width() > 16384 || k.height() > 16384) {
    return DataLoss(where + ": image size " + std::to_string(k.width()) + "x" +
                    std::to_string(k.height()) + " is not plausible");
  }
  if (!in.rgb().empty()) {
    SHERLOCK_RETURN_IF_ERROR(Unpack(in.rgb(), k.width(), k.height(), where, "rgb", &frame->rgb));
  }
  SHERLOCK_RETURN_IF_ERROR(
      Unpack(in.depth_m(), k.width(), k.height(), where, "depth", &frame->depth_m));
  if (in.has_x_wc()) {
    SHERLOCK_ASSIGN_OR_RETURN(frame->X_WC, DecodePose(in.x_wc(), where));
  }
  if (in.has_ground_truth()) {
    auto truth = std::make_shared<GroundTruth>();
    if (!in.labels().empty()) {
      SHERLOCK_RETURN_IF_ERROR(
          Unpack(in.labels(), k.width(), k.height(), where, "labels", &truth->labels));
    }
    for (const auto& g : in.objects()) {
      GroundTruthObject o;
      o.label = static_cast<uint16_t>(g.label());
      o.class_name = g.class_name();
      o.color = g.color();
      o.shape = g.shape();
      o.size = g.size();
      SHERLOCK_ASSIGN_OR_RETURN(o.X_WO, DecodePose(g.x_wo(), where));
      if (g.extent_m_size() != 3) return DataLoss(where + ": an object extent is not 3 numbers");
      o.extent_m = {g.extent_m(0), g.extent_m(1), g.extent_m(2)};
      truth->objects.push_back(std::move(o));
    }
    frame->ground_truth = std::move(truth);
  }
  RecordedFrame out;
  out.frame = std::move(frame);
  for (const auto& ph : in.hypotheses()) {
    RecordedHypothesis h;
    h.id = ph.id();
    h.pixels.assign(ph.pixels().begin(), ph.pixels().end());
    h.roi = {ph.roi_x(), ph.roi_y(), ph.roi_width(), ph.roi_height()};
    for (const auto& a : ph.annotations()) h.annotations.push_back(DecodeAnnotation(a));
    out.hypotheses.push_back(std::move(h));
  }
  for (const auto& a : in.scene_annotations()) {
    out.scene_annotations.push_back(DecodeAnnotation(a));
  }
  return out;
}

}  // namespace sherlock::internal
