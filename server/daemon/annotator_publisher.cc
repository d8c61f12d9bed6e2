#include "server/daemon/annotator_publisher.h"

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "client/dds/dds_status.h"
#include "client/dds/wire_text.h"
#include "sherlock.h"  // generated from idl/sherlock.idl

namespace sherlock {
namespace {

// The registry sample, its sequences allocated with dds_alloc so that one dds_sample_free
// releases everything.
struct RegistrySample {
  sherlock_wire_AnnotatorRegistry sample{};
  ~RegistrySample() {
    dds_sample_free(&sample, &sherlock_wire_AnnotatorRegistry_desc, DDS_FREE_CONTENTS);
  }
};

// Fills a sequence of bounded strings (char[N] elements), cut at the sequence's bound.
template <typename Seq, size_t N>
void FillStrings(Seq& seq, const std::vector<std::string>& values, size_t bound) {
  const size_t n = std::min(values.size(), bound);
  seq._maximum = seq._length = static_cast<uint32_t>(n);
  seq._release = true;
  seq._buffer = n == 0 ? nullptr : static_cast<char(*)[N]>(dds_alloc(n * sizeof(char[N])));
  for (size_t i = 0; i < n; ++i) dds::CopyText(seq._buffer[i], values[i]);
}

template <typename T>
T* AllocArray(size_t n) {
  return n == 0 ? nullptr : static_cast<T*>(dds_alloc(n * sizeof(T)));  // dds_alloc zeroes
}

void FillInfo(sherlock_wire_AnnotatorInfo& w, const AnnotatorDescriptor& d, bool continuous) {
  dds::CopyText(w.name, d.name);
  dds::CopyText(w.doc, d.doc);
  dds::CopyText(w.kind, AnnotatorKindName(d.kind));
  w.continuous = continuous;
  w.per_hypothesis = d.per_hypothesis;
  w.cost_ms = d.cost_ms;
  FillStrings<dds_sequence_string64, 65>(w.input_views, d.input_views, 32);
  FillStrings<dds_sequence_string64, 65>(w.input_annotations, d.input_annotations, 32);
  FillStrings<dds_sequence_string32, 33>(w.capabilities, d.capabilities, 16);
  const size_t outputs = std::min<size_t>(d.outputs.size(), 32);
  w.outputs._maximum = w.outputs._length = static_cast<uint32_t>(outputs);
  w.outputs._release = true;
  w.outputs._buffer = AllocArray<sherlock_wire_AnnotatorOutput>(outputs);
  for (size_t i = 0; i < outputs; ++i) {
    sherlock_wire_AnnotatorOutput& o = w.outputs._buffer[i];
    dds::CopyText(o.type, d.outputs[i].type);
    o.is_view = d.outputs[i].is_view;
    FillStrings<dds_sequence_string64, 65>(o.domain, d.outputs[i].domain, 64);
  }
  const size_t parameters = std::min<size_t>(d.parameters.size(), 64);
  w.parameters._maximum = w.parameters._length = static_cast<uint32_t>(parameters);
  w.parameters._release = true;
  w.parameters._buffer = AllocArray<sherlock_wire_AnnotatorParameter>(parameters);
  for (size_t i = 0; i < parameters; ++i) {
    sherlock_wire_AnnotatorParameter& p = w.parameters._buffer[i];
    const ParameterSpec& spec = d.parameters[i];
    dds::CopyText(p.name, spec.name);
    dds::CopyText(p.type, ParameterTypeName(spec.type));
    dds::CopyText(p.default_value, ParameterValueToString(spec.default_value));
    dds::CopyText(p.doc, spec.doc);
  }
}

}  // namespace

Result<std::unique_ptr<AnnotatorPublisher>> AnnotatorPublisher::Create(
    int participant, const Registry& registry, const PipelineSpec& continuous) {
  std::unique_ptr<AnnotatorPublisher> p(new AnnotatorPublisher());
  SHERLOCK_ASSIGN_OR_RETURN(
      p->topic_,
      dds::CreateTopic(participant, &sherlock_wire_AnnotatorRegistry_desc, dds::kAnnotatorsTopic));
  SHERLOCK_ASSIGN_OR_RETURN(
      p->writer_, dds::CreateWriter(participant, p->topic_.get(), dds::TopicKind::kStatus));
  std::set<std::string> in_loop;
  for (const StepSpec& step : continuous.steps) in_loop.insert(step.annotator);
  const std::vector<const AnnotatorDescriptor*> descriptors = registry.Descriptors();
  const size_t n = std::min<size_t>(descriptors.size(), 256);
  if (n < descriptors.size()) {
    return InvalidArgument("the registry has " + std::to_string(descriptors.size()) +
                           " annotators; the annotators topic carries at most 256");
  }
  RegistrySample s;
  s.sample.protocol_version = sherlock_wire_kProtocolVersion;
  dds::CopyText(s.sample.continuous_pipeline, continuous.name);
  s.sample.annotators._maximum = s.sample.annotators._length = static_cast<uint32_t>(n);
  s.sample.annotators._release = true;
  s.sample.annotators._buffer = AllocArray<sherlock_wire_AnnotatorInfo>(n);
  for (size_t i = 0; i < n; ++i) {
    FillInfo(s.sample.annotators._buffer[i], *descriptors[i],
             in_loop.count(descriptors[i]->name) > 0);
  }
  const dds_return_t rc = dds_write(p->writer_.get(), &s.sample);
  if (rc < 0) return dds::FromDds(rc, "write the annotator registry");
  return p;
}

}  // namespace sherlock
