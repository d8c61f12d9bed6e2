#include "sherlock/frame_publisher.h"

#include <atomic>

#include "client/dds/dds_status.h"
#include "client/dds/entity.h"
#include "client/dds/frame_checks.h"
#include "client/dds/participant.h"
#include "client/dds/topics.h"
#include "client/dds/wire_text.h"
#include "sherlock.h"  // generated from idl/sherlock.idl

namespace sherlock::client {
namespace {

constexpr std::uint32_t kMaxWidth = 640, kMaxHeight = 480;  // the bounds of idl/sherlock.idl

Error Invalid(const std::string& message) {
  return Error{static_cast<int>(StatusCode::kInvalidArgument), "frame: " + message};
}

Error ToError(const Status& s) { return Error{static_cast<int>(s.code()), s.message()}; }

}  // namespace

struct FramePublisher::Impl {
  dds::Entity participant;
  dds::Entity topic;
  dds::Endpoint writer;
  std::atomic<std::uint64_t> sent{0};
};

FramePublisher::FramePublisher(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FramePublisher::~FramePublisher() { impl_->participant.Reset(); }

Expected<std::unique_ptr<FramePublisher>> FramePublisher::Create(const ClientOptions& options) {
  auto impl = std::make_unique<Impl>();
  const uint32_t domain = options.domain_id.value_or(dds::DomainFromEnvironment(0));
  const std::string xml =
      options.dds_config_xml.empty() ? dds::LargeSampleConfigXml() : options.dds_config_xml;
  auto participant = dds::CreateParticipant(domain, xml);
  if (!participant.ok()) return ToError(participant.status());
  impl->participant = std::move(participant).value();
  auto topic =
      dds::CreateTopic(impl->participant.get(), &sherlock_wire_Frame_desc, dds::kFrameTopic);
  if (!topic.ok()) return ToError(topic.status());
  impl->topic = std::move(topic).value();
  auto writer =
      dds::CreateWriter(impl->participant.get(), impl->topic.get(), dds::TopicKind::kFrame);
  if (!writer.ok()) return ToError(writer.status());
  impl->writer = std::move(writer).value();
  return std::unique_ptr<FramePublisher>(new FramePublisher(std::move(impl)));
}

Expected<std::uint64_t> FramePublisher::Publish(const CameraFrame& f) {
  if (f.width == 0 || f.height == 0 || f.width > kMaxWidth || f.height > kMaxHeight) {
    return Invalid("size " + std::to_string(f.width) + "x" + std::to_string(f.height) +
                   " must be between 1x1 and 640x480");
  }
  const size_t pixels = static_cast<size_t>(f.width) * f.height;
  if (f.rgb.size() != 3 * pixels) {
    return Invalid("rgb has " + std::to_string(f.rgb.size()) + " bytes; width*height*3 is " +
                   std::to_string(3 * pixels));
  }
  if (f.depth_mm.size() != pixels) {
    return Invalid("depth_mm has " + std::to_string(f.depth_mm.size()) +
                   " values; width*height is " + std::to_string(pixels));
  }
  if (const std::string problem = dds::IntrinsicsProblem(f.fx, f.fy, f.cx, f.cy);
      !problem.empty()) {
    return Invalid(problem);
  }
  if (f.camera_pose_world) {
    const Pose& p = *f.camera_pose_world;
    if (const std::string problem = dds::PoseProblem(p.x, p.y, p.z, p.qx, p.qy, p.qz, p.qw);
        !problem.empty()) {
      return Invalid(problem);
    }
  }
  auto w = std::make_unique<sherlock_wire_Frame>();
  w->protocol_version = sherlock_wire_kProtocolVersion;
  dds::CopyText(w->sensor_id, f.sensor_id);
  w->stamp_ns = f.stamp_ns;
  w->width = f.width;
  w->height = f.height;
  w->fx = f.fx;
  w->fy = f.fy;
  w->cx = f.cx;
  w->cy = f.cy;
  w->has_pose = f.camera_pose_world.has_value();
  if (f.camera_pose_world) {
    const Pose& p = *f.camera_pose_world;
    w->camera_pose_world = {p.x, p.y, p.z, p.qx, p.qy, p.qz, p.qw};
  }
  // The wire sample borrows the caller's buffers: dds_write serializes before returning.
  w->rgb._maximum = w->rgb._length = static_cast<uint32_t>(f.rgb.size());
  w->rgb._buffer = const_cast<uint8_t*>(f.rgb.data());
  w->rgb._release = false;
  w->depth_mm._maximum = w->depth_mm._length = static_cast<uint32_t>(pixels);
  w->depth_mm._buffer = const_cast<uint16_t*>(f.depth_mm.data());
  w->depth_mm._release = false;
  const Status s = dds::FromDds(dds_write(impl_->writer.get(), w.get()), "send frame");
  if (!s.ok()) return ToError(s);
  return ++impl_->sent;
}

bool FramePublisher::WaitForSubscriber(std::chrono::milliseconds timeout) {
  const dds_entity_t writer = impl_->writer.get();
  dds_set_status_mask(writer, DDS_PUBLICATION_MATCHED_STATUS);
  dds::Entity ws(dds_create_waitset(impl_->participant.get()));
  dds_waitset_attach(ws.get(), writer, 0);
  const auto give_up = std::chrono::steady_clock::now() + timeout;
  while (true) {
    dds_publication_matched_status_t st{};
    dds_get_publication_matched_status(writer, &st);
    if (st.current_count > 0) return true;
    const auto left = give_up - std::chrono::steady_clock::now();
    if (left <= std::chrono::steady_clock::duration::zero()) return false;
    dds_waitset_wait(ws.get(), nullptr, 0,
                     std::chrono::duration_cast<std::chrono::nanoseconds>(left).count());
  }
}

}  // namespace sherlock::client
