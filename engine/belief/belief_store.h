#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/base/result.h"
#include "engine/belief/belief_object.h"

namespace sherlock {

/// What a BeliefStore found on disk when it opened.
struct RecoveredBelief {
  std::vector<BeliefObject> objects;
  uint64_t next_id = 1;
  int log_records = 0;  // records replayed on top of the snapshot
  /// Empty when all was well; otherwise what was wrong and what was done ("log.bin: bad checksum
  /// of the record at byte 4120: cut 77 bytes, kept 12 records").
  std::string report;
};

/// Durable storage of the belief state in a folder: snapshot.pb (Protobuf SnapshotProto, replaced
/// by atomic rename) and log.bin (append-only LogRecordProto records, each with its length and
/// CRC-32). Changes are buffered by Put/Erase and made durable by Sync (write + fdatasync): a
/// process killed at any moment restarts with everything synced. A torn or corrupt tail of the
/// log is cut when the store opens and reported, never fatal.
/// Thread-safety: none; one owner.
class BeliefStore {
 public:
  /// Opens (creating the folder and files when missing) and recovers what they hold.
  static Result<std::unique_ptr<BeliefStore>> Open(const std::string& dir,
                                                   RecoveredBelief* recovered);
  ~BeliefStore();

  /// Buffers a new or changed object.
  void Put(const BeliefObject& object, uint64_t next_id);
  /// Buffers the removal of an object.
  void Erase(const std::string& id, uint64_t next_id);
  /// Appends the buffered records to the log and fsyncs it.
  Status Sync();
  /// Writes `objects` as the new snapshot (temp file, fsync, rename, fsync of the folder) and
  /// empties the log. Buffered records are synced first.
  Status Compact(const std::vector<std::shared_ptr<const BeliefObject>>& objects, uint64_t next_id);
  /// Records in the log since the last snapshot.
  int64_t log_records() const { return log_records_; }

  const std::string& dir() const { return dir_; }

 private:
  BeliefStore(std::string dir, int log_fd, uint64_t next_seq, int64_t log_records);

  std::string dir_;
  int log_fd_ = -1;
  uint64_t next_seq_ = 1;
  int64_t log_records_ = 0;
  std::string pending_;  // framed records not yet written
};

}  // namespace sherlock
