// Client::ReadAnnotators: reads the daemon's transient-local annotator registry.

#include <algorithm>

#include "client/dds/topics.h"
#include "client/src/client_impl.h"

namespace sherlock::client {
namespace {

template <typename Seq>
std::vector<std::string> Strings(const Seq& seq) {
  std::vector<std::string> out;
  for (uint32_t i = 0; i < seq._length; ++i) out.emplace_back(seq._buffer[i]);
  return out;
}

AnnotatorInfo FromWire(const sherlock_wire_AnnotatorInfo& w) {
  AnnotatorInfo a;
  a.name = w.name;
  a.doc = w.doc;
  a.kind = w.kind;
  a.continuous = w.continuous;
  a.per_hypothesis = w.per_hypothesis;
  a.input_views = Strings(w.input_views);
  a.input_annotations = Strings(w.input_annotations);
  for (uint32_t i = 0; i < w.outputs._length; ++i) {
    const auto& o = w.outputs._buffer[i];
    a.outputs.push_back({o.type, o.is_view, Strings(o.domain)});
  }
  a.capabilities = Strings(w.capabilities);
  for (uint32_t i = 0; i < w.parameters._length; ++i) {
    const auto& p = w.parameters._buffer[i];
    a.parameters.push_back({p.name, p.type, p.default_value, p.doc});
  }
  a.cost_ms = w.cost_ms;
  return a;
}

Error ToError(const Status& s) { return Error{static_cast<int>(s.code()), s.message()}; }

}  // namespace

Expected<AnnotatorCatalog> Client::ReadAnnotators(std::chrono::milliseconds timeout) {
  const dds_entity_t p = impl_->participant.get();
  auto topic = dds::CreateTopic(p, &sherlock_wire_AnnotatorRegistry_desc, dds::kAnnotatorsTopic);
  if (!topic.ok()) return ToError(topic.status());
  auto reader = dds::CreateReader(p, topic->get(), dds::TopicKind::kStatus);
  if (!reader.ok()) return ToError(reader.status());
  dds::Entity waitset(dds_create_waitset(p));
  dds::Entity condition(dds_create_readcondition(reader->get(), DDS_ANY_STATE));
  dds_waitset_attach(waitset.get(), condition.get(), 0);
  const auto give_up = std::chrono::steady_clock::now() + timeout;
  while (true) {
    void* samples[1] = {nullptr};
    dds_sample_info_t info;
    const dds_return_t n = dds_take(reader->get(), samples, &info, 1, 1);
    if (n > 0 && info.valid_data) {
      const auto& r = *static_cast<const sherlock_wire_AnnotatorRegistry*>(samples[0]);
      AnnotatorCatalog catalog;
      catalog.continuous_pipeline = r.continuous_pipeline;
      for (uint32_t i = 0; i < r.annotators._length; ++i) {
        catalog.annotators.push_back(FromWire(r.annotators._buffer[i]));
      }
      const uint16_t version = r.protocol_version;
      dds_return_loan(reader->get(), samples, n);
      if (version != sherlock_wire_kProtocolVersion) {
        return Error{static_cast<int>(StatusCode::kFailedPrecondition),
                     "sherlockd speaks protocol version " + std::to_string(version) +
                         "; this client speaks " + std::to_string(sherlock_wire_kProtocolVersion)};
      }
      std::sort(catalog.annotators.begin(), catalog.annotators.end(),
                [](const AnnotatorInfo& a, const AnnotatorInfo& b) { return a.name < b.name; });
      return catalog;
    }
    if (n > 0) dds_return_loan(reader->get(), samples, n);
    const auto left = give_up - std::chrono::steady_clock::now();
    if (left <= std::chrono::steady_clock::duration::zero()) {
      return Error{
          static_cast<int>(StatusCode::kDeadlineExceeded),
          "no annotator registry from sherlockd within " + std::to_string(timeout.count()) + " ms"};
    }
    dds_waitset_wait(waitset.get(), nullptr, 0,
                     std::chrono::duration_cast<std::chrono::nanoseconds>(left).count());
  }
}

}  // namespace sherlock::client
