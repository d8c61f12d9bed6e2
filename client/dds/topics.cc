#include "client/dds/topics.h"

#include <memory>

#include "client/dds/dds_status.h"

namespace sherlock::dds {
namespace {

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

QosPtr MakeQos(TopicKind kind) {
  QosPtr q(dds_create_qos());
  dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  switch (kind) {
    case TopicKind::kQuery:
    case TopicKind::kAnswer:
      dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
      dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 256);
      break;
    case TopicKind::kWorld:
    case TopicKind::kStatus:
      dds_qset_durability(q.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 1);
      break;
    case TopicKind::kFrame:
      dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
      dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 1);
      break;
  }
  return q;
}

QosPtr PartitionQos(const std::string& partition) {
  QosPtr q(dds_create_qos());
  const char* names[] = {partition.c_str()};
  dds_qset_partition(q.get(), 1, names);
  return q;
}

}  // namespace

std::string ClientPartition(const std::string& client_id) { return "sherlock.client." + client_id; }

Result<Entity> CreateTopic(dds_entity_t participant, const dds_topic_descriptor_t* descriptor,
                           const char* name) {
  const dds_entity_t t = dds_create_topic(participant, descriptor, name, nullptr, nullptr);
  if (t < 0) return FromDds(t, std::string("create topic ") + name);
  return Entity(t);
}

Result<Endpoint> CreateReader(dds_entity_t participant, dds_entity_t topic, TopicKind kind,
                              const std::string& partition) {
  Endpoint e;
  dds_entity_t parent = participant;
  if (!partition.empty()) {
    parent = dds_create_subscriber(participant, PartitionQos(partition).get(), nullptr);
    if (parent < 0) return FromDds(parent, "create subscriber for partition " + partition);
    e.container = Entity(parent);
  }
  const dds_entity_t r = dds_create_reader(parent, topic, MakeQos(kind).get(), nullptr);
  if (r < 0) return FromDds(r, "create reader");
  e.entity = Entity(r);
  return e;
}

Result<Endpoint> CreateWriter(dds_entity_t participant, dds_entity_t topic, TopicKind kind,
                              const std::string& partition) {
  Endpoint e;
  dds_entity_t parent = participant;
  if (!partition.empty()) {
    parent = dds_create_publisher(participant, PartitionQos(partition).get(), nullptr);
    if (parent < 0) return FromDds(parent, "create publisher for partition " + partition);
    e.container = Entity(parent);
  }
  const dds_entity_t w = dds_create_writer(parent, topic, MakeQos(kind).get(), nullptr);
  if (w < 0) return FromDds(w, "create writer");
  e.entity = Entity(w);
  return e;
}

}  // namespace sherlock::dds
