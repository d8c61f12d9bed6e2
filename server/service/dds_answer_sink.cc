#include "server/service/dds_answer_sink.h"

#include <vector>

#include "client/dds/wire_text.h"
#include "sherlock.h"  // generated from idl/sherlock.idl

namespace sherlock {
namespace {

// Keeps the buffers a wire AnswerObject points into alive until it is written.
struct WireObject {
  std::vector<sherlock_wire_AnnotationValue> annotations, inspected;
  sherlock_wire_AnswerObject object{};
};

void FillAnnotations(const std::vector<AnswerAnnotation>& in, size_t bound,
                     std::vector<sherlock_wire_AnnotationValue>& out,
                     dds_sequence_sherlock_wire_AnnotationValue& seq) {
  const size_t n = std::min(in.size(), bound);
  out.resize(n);
  for (size_t i = 0; i < n; ++i) {
    dds::CopyText(out[i].name, in[i].name);
    dds::CopyText(out[i].value, in[i].value);
    out[i].confidence = in[i].confidence;
  }
  seq._maximum = seq._length = static_cast<uint32_t>(n);
  seq._buffer = out.data();
  seq._release = false;
}

void StampFreshness(const AnswerFreshness& f, sherlock_wire_Answer& answer) {
  answer.frame_age_s = f.frame_age_s;
  answer.stale = f.stale;
  dds::CopyText(answer.source_state, f.source_state);
}

}  // namespace

DdsAnswerSink::DdsAnswerSink(std::shared_ptr<ClientWriter> writer, const IncomingQuery& query,
                             bool reader_matched)
    : writer_(std::move(writer)),
      client_id_(query.client_id),
      query_id_(query.query_id),
      reader_matched_(reader_matched) {}

DdsAnswerSink::~DdsAnswerSink() {
  if (!finished_) Finish(Internal("the query handler returned without a final answer"));
}

bool DdsAnswerSink::ClientPresent() const {
  if (!reader_matched_) return false;
  dds_publication_matched_status_t st{};
  dds_get_publication_matched_status(writer_->writer.get(), &st);
  return st.current_count > 0;
}

bool DdsAnswerSink::Send(const AnswerObjectData& object) {
  if (finished_ || !ClientPresent()) return false;
  auto wire = std::make_unique<WireObject>();
  sherlock_wire_AnswerObject& o = wire->object;
  dds::CopyText(o.id, object.id);
  dds::CopyText(o.class_name, object.class_name);
  o.confidence = object.confidence;
  o.has_pose = object.pose_world.has_value() && object.pose_world->size() == 7;
  if (o.has_pose) {
    const auto& p = *object.pose_world;
    o.pose_world = {p[0], p[1], p[2], p[3], p[4], p[5], p[6]};
  }
  FillAnnotations(object.annotations, 256, wire->annotations, o.annotations);
  FillAnnotations(object.inspected, 64, wire->inspected, o.inspected);
  sherlock_wire_Answer answer{};
  answer.protocol_version = sherlock_wire_kProtocolVersion;
  dds::CopyText(answer.client_id, client_id_);
  answer.query_id = query_id_;
  answer.sequence_number = sequence_;
  answer.final_answer = false;
  answer.object._maximum = answer.object._length = 1;
  answer.object._buffer = &o;
  answer.object._release = false;
  StampFreshness(freshness_, answer);
  if (dds_write(writer_->writer.get(), &answer) < 0) return false;
  ++sequence_;
  return true;
}

void DdsAnswerSink::Finish(const Status& status) {
  if (finished_) return;
  finished_ = true;
  if (!reader_matched_) return;  // nobody to tell; counted by the service
  auto answer = std::make_unique<sherlock_wire_Answer>();
  answer->protocol_version = sherlock_wire_kProtocolVersion;
  dds::CopyText(answer->client_id, client_id_);
  answer->query_id = query_id_;
  answer->sequence_number = sequence_;
  answer->final_answer = true;
  answer->status_code = static_cast<int32_t>(status.code());
  dds::CopyText(answer->status_message, status.message());
  answer->object = {};
  StampFreshness(freshness_, *answer);
  dds_write(writer_->writer.get(), answer.get());
}

}  // namespace sherlock
