#pragma once

#include <dds/dds.h>

#include <string>

#include "client/dds/entity.h"
#include "engine/base/result.h"

namespace sherlock::dds {

/// Topic names of the wire contract (idl/sherlock.idl).
inline constexpr char kQueryTopic[] = "sherlock_query";
inline constexpr char kAnswerTopic[] = "sherlock_answer";
inline constexpr char kWorldTopic[] = "sherlock_world";
inline constexpr char kStatusTopic[] = "sherlock_status";
inline constexpr char kFrameTopic[] = "sherlock_frame";
inline constexpr char kAnnotatorsTopic[] = "sherlock_annotators";
inline constexpr char kSnapshotRequestTopic[] = "sherlock_snapshot_request";
inline constexpr char kSnapshotTopic[] = "sherlock_snapshot";

/// Quality of service per topic:
/// - kQuery, kAnswer: reliable, volatile, keep-last 256 (keyless: see DDS-NOTES.md on key leaks).
/// - kWorld: reliable, transient-local, keep-last 1 per slot: a late subscriber sees the world.
/// - kStatus: reliable, transient-local, keep-last 1.
/// - kFrame: reliable, keep-last 1: a slow daemon takes the newest frame, never a backlog.
/// The annotator registry travels as kStatus (transient-local, one sample, written at start-up);
/// snapshot requests as kQuery and snapshots as kAnswer, in the asking client's partition.
enum class TopicKind { kQuery, kAnswer, kWorld, kStatus, kFrame };

/// Answers for a client travel in a partition of their own, so that no client receives another's.
std::string ClientPartition(const std::string& client_id);

/// A reader or writer with the subscriber or publisher made for its partition (if any).
struct Endpoint {
  Entity container;  // declared first: destroyed after the endpoint itself
  Entity entity;
  dds_entity_t get() const { return entity.get(); }
};

Result<Entity> CreateTopic(dds_entity_t participant, const dds_topic_descriptor_t* descriptor,
                           const char* name);
/// A reader (or writer) on `topic` with the QoS of `kind`, in `partition` when it is not empty
/// (its own subscriber or publisher is made for it and deleted with it).
Result<Endpoint> CreateReader(dds_entity_t participant, dds_entity_t topic, TopicKind kind,
                              const std::string& partition = "");
Result<Endpoint> CreateWriter(dds_entity_t participant, dds_entity_t topic, TopicKind kind,
                              const std::string& partition = "");

}  // namespace sherlock::dds
