#include "client/src/answer_conversion.h"

namespace sherlock::client::internal {
namespace {

std::vector<Annotation> Convert(const dds_sequence_sherlock_wire_AnnotationValue& seq) {
  std::vector<Annotation> out;
  out.reserve(seq._length);
  for (uint32_t i = 0; i < seq._length; ++i) {
    out.push_back({seq._buffer[i].name, seq._buffer[i].value, seq._buffer[i].confidence});
  }
  return out;
}

}  // namespace

ObjectAnswer FromWire(const sherlock_wire_AnswerObject& o) {
  ObjectAnswer a;
  a.id = o.id;
  a.class_name = o.class_name;
  a.confidence = o.confidence;
  if (o.has_pose) {
    const auto& p = o.pose_world;
    a.pose_world = Pose{p.x, p.y, p.z, p.qx, p.qy, p.qz, p.qw};
  }
  a.annotations = Convert(o.annotations);
  a.inspected = Convert(o.inspected);
  return a;
}

}  // namespace sherlock::client::internal
