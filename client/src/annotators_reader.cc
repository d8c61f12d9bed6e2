// Client::ReadAnnotators: reads the daemon's transient-local annotator registry.

#include <algorithm>

#include "client/src/client_impl.h"
#include "client/src/first_sample.h"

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

}  // namespace

Expected<AnnotatorCatalog> Client::ReadAnnotators(std::chrono::milliseconds timeout) {
  return TakeFirstSample<sherlock_wire_AnnotatorRegistry>(
      impl_->participant.get(), &sherlock_wire_AnnotatorRegistry_desc, dds::kAnnotatorsTopic,
      timeout, "annotator registry",
      [](const sherlock_wire_AnnotatorRegistry& r) -> Expected<AnnotatorCatalog> {
        if (r.protocol_version != sherlock_wire_kProtocolVersion) {
          return Error{static_cast<int>(StatusCode::kFailedPrecondition),
                       "sherlockd speaks protocol version " + std::to_string(r.protocol_version) +
                           "; this client speaks " +
                           std::to_string(sherlock_wire_kProtocolVersion)};
        }
        AnnotatorCatalog catalog;
        catalog.continuous_pipeline = r.continuous_pipeline;
        for (uint32_t i = 0; i < r.annotators._length; ++i) {
          catalog.annotators.push_back(FromWire(r.annotators._buffer[i]));
        }
        std::sort(catalog.annotators.begin(), catalog.annotators.end(),
                  [](const AnnotatorInfo& a, const AnnotatorInfo& b) { return a.name < b.name; });
        return catalog;
      });
}

}  // namespace sherlock::client
