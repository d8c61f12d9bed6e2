#include "engine/belief/belief_store.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>

#include "engine/belief/proto/belief.pb.h"

namespace sherlock {
namespace {

constexpr char kSnapshotFile[] = "snapshot.pb";
constexpr char kLogFile[] = "log.bin";
constexpr size_t kHeaderBytes = 8;
// A record larger than this is taken for a corrupt length field.
constexpr uint32_t kMaxRecordBytes = 64u << 20;

std::string Errno(const std::string& what) { return what + ": " + std::strerror(errno); }

uint32_t Crc32(const std::string& bytes) {
  return static_cast<uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

void PutU32(std::string* out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
uint32_t GetU32(const char* p) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(static_cast<uint8_t>(p[i])) << (8 * i);
  return v;
}

void ToProto(const BeliefObject& o, belief::BeliefObjectProto* p) {
  p->set_id(o.id);
  for (int i = 0; i < 3; ++i) p->add_position_w(o.position_W[i]);
  for (int i = 0; i < 3; ++i) p->add_extent_m(o.extent_m[i]);
  for (double bin : o.histogram) p->add_histogram(bin);
  for (const auto& [type, attribute] : o.attributes) {
    auto* a = p->add_attributes();
    a->set_type(type);
    a->set_value(attribute.value);
    a->set_confidence(attribute.confidence);
    for (const auto& [word, evidence] : attribute.log_evidence) {
      (*a->mutable_log_evidence())[word] = evidence;
    }
  }
  p->set_region(o.region);
  p->set_first_seen_ns(o.first_seen_ns);
  p->set_last_seen_ns(o.last_seen_ns);
  p->set_observations(o.observations);
  p->set_misses(o.misses);
  p->set_confirmed(o.confirmed);
  p->set_disappeared(o.disappeared);
  for (const auto& [keyword, inspected] : o.inspected) {
    auto* i = p->add_inspected();
    i->set_keyword(keyword);
    i->set_value(inspected.value);
    i->set_confidence(inspected.confidence);
    i->set_measured_by(inspected.measured_by);
    i->set_stamp_ns(inspected.stamp_ns);
    for (int k = 0; k < 3; ++k) i->add_object_position_w(inspected.object_position_W[k]);
  }
}

BeliefObject FromProto(const belief::BeliefObjectProto& p) {
  BeliefObject o;
  o.id = p.id();
  for (int i = 0; i < 3 && i < p.position_w_size(); ++i) o.position_W[i] = p.position_w(i);
  for (int i = 0; i < 3 && i < p.extent_m_size(); ++i) o.extent_m[i] = p.extent_m(i);
  o.histogram.assign(p.histogram().begin(), p.histogram().end());
  for (const auto& a : p.attributes()) {
    FusedAttribute& attribute = o.attributes[a.type()];
    attribute.value = a.value();
    attribute.confidence = a.confidence();
    for (const auto& [word, evidence] : a.log_evidence()) attribute.log_evidence[word] = evidence;
  }
  o.region = p.region();
  o.first_seen_ns = p.first_seen_ns();
  o.last_seen_ns = p.last_seen_ns();
  o.observations = p.observations();
  o.misses = p.misses();
  o.confirmed = p.confirmed();
  o.disappeared = p.disappeared();
  for (const auto& i : p.inspected()) {
    InspectedAttribute& a = o.inspected[i.keyword()];
    a = {i.value(), i.confidence(), i.measured_by(), i.stamp_ns()};
    for (int k = 0; k < 3 && k < i.object_position_w_size(); ++k)
      a.object_position_W[k] = i.object_position_w(k);
  }
  return o;
}

Status SyncFolder(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return Unavailable(Errno(dir + ": open folder"));
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) return Unavailable(Errno(dir + ": fsync folder"));
  return Status::Ok();
}

Status WriteAll(int fd, const std::string& bytes, const std::string& path) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return Unavailable(Errno(path + ": write"));
    }
    done += static_cast<size_t>(n);
  }
  return Status::Ok();
}

Result<std::string> ReadAll(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) {
    if (errno == ENOENT) return NotFound(path + ": missing");
    return Unavailable(Errno(path + ": open"));
  }
  std::string out;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ::close(fd);
      return Unavailable(Errno(path + ": read"));
    }
    if (n == 0) break;
    out.append(buffer, static_cast<size_t>(n));
  }
  ::close(fd);
  return out;
}

}  // namespace

BeliefStore::BeliefStore(std::string dir, int log_fd, uint64_t next_seq, int64_t log_records)
    : dir_(std::move(dir)), log_fd_(log_fd), next_seq_(next_seq), log_records_(log_records) {}

BeliefStore::~BeliefStore() {
  if (log_fd_ >= 0) ::close(log_fd_);
}

Result<std::unique_ptr<BeliefStore>> BeliefStore::Open(const std::string& dir,
                                                       RecoveredBelief* recovered) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Unavailable(dir + ": cannot create the folder: " + ec.message());
  *recovered = RecoveredBelief{};
  std::map<std::string, BeliefObject> objects;
  uint64_t last_seq = 0;
  uint64_t next_id = 1;
  std::vector<std::string> problems;

  const std::string snapshot_path = dir + "/" + kSnapshotFile;
  auto snapshot_bytes = ReadAll(snapshot_path);
  if (snapshot_bytes.ok()) {
    belief::SnapshotProto snapshot;
    if (!snapshot.ParseFromString(*snapshot_bytes)) {
      // Snapshots are only ever renamed into place whole, so this is damage from outside.
      return DataLoss(snapshot_path + ": not a belief snapshot (Protobuf parse failed)");
    }
    last_seq = snapshot.last_seq();
    next_id = snapshot.next_id();
    for (const auto& p : snapshot.objects()) objects[p.id()] = FromProto(p);
  } else if (snapshot_bytes.status().code() != StatusCode::kNotFound) {
    return snapshot_bytes.status();
  }

  const std::string log_path = dir + "/" + kLogFile;
  const int fd = ::open(log_path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return Unavailable(Errno(log_path + ": open"));
  auto log_bytes = ReadAll(log_path);
  if (!log_bytes.ok()) {
    ::close(fd);
    return log_bytes.status();
  }
  const std::string& log = *log_bytes;
  size_t offset = 0;
  int kept = 0;
  uint64_t seq = last_seq;
  std::string tail_problem;
  while (offset < log.size()) {
    if (log.size() - offset < kHeaderBytes) {
      tail_problem = "a torn record header";
      break;
    }
    const uint32_t length = GetU32(log.data() + offset);
    const uint32_t crc = GetU32(log.data() + offset + 4);
    if (length > kMaxRecordBytes || length > log.size() - offset - kHeaderBytes) {
      tail_problem = "a record longer than the file (" + std::to_string(length) + " bytes)";
      break;
    }
    std::string payload = log.substr(offset + kHeaderBytes, length);
    if (Crc32(payload) != crc) {
      tail_problem = "a bad checksum";
      break;
    }
    belief::LogRecordProto record;
    if (!record.ParseFromString(payload)) {
      tail_problem = "a record that does not parse";
      break;
    }
    offset += kHeaderBytes + length;
    ++kept;
    if (record.seq() <= last_seq) continue;  // already folded into the snapshot
    seq = record.seq();
    next_id = std::max(next_id, record.next_id());
    if (record.has_put()) {
      objects[record.put().id()] = FromProto(record.put());
    } else {
      objects.erase(record.erase_id());
    }
    ++recovered->log_records;
  }
  if (!tail_problem.empty()) {
    problems.push_back(log_path + ": " + tail_problem + " at byte " + std::to_string(offset) +
                       ": cut " + std::to_string(log.size() - offset) + " bytes, kept " +
                       std::to_string(kept) + " records");
    if (::ftruncate(fd, static_cast<off_t>(offset)) != 0 || ::fsync(fd) != 0) {
      const Status status = Unavailable(Errno(log_path + ": cutting the corrupt tail"));
      ::close(fd);
      return status;
    }
  }
  for (auto& [id, object] : objects) recovered->objects.push_back(std::move(object));
  recovered->next_id = next_id;
  for (const auto& problem : problems) {
    recovered->report += (recovered->report.empty() ? "" : "; ") + problem;
  }
  return std::unique_ptr<BeliefStore>(new BeliefStore(dir, fd, seq + 1, kept));
}

void BeliefStore::Put(const BeliefObject& object, uint64_t next_id) {
  belief::LogRecordProto record;
  record.set_seq(next_seq_++);
  record.set_next_id(next_id);
  ToProto(object, record.mutable_put());
  const std::string payload = record.SerializeAsString();
  PutU32(&pending_, static_cast<uint32_t>(payload.size()));
  PutU32(&pending_, Crc32(payload));
  pending_ += payload;
}

void BeliefStore::Erase(const std::string& id, uint64_t next_id) {
  belief::LogRecordProto record;
  record.set_seq(next_seq_++);
  record.set_next_id(next_id);
  record.set_erase_id(id);
  const std::string payload = record.SerializeAsString();
  PutU32(&pending_, static_cast<uint32_t>(payload.size()));
  PutU32(&pending_, Crc32(payload));
  pending_ += payload;
}

Status BeliefStore::Sync() {
  if (pending_.empty()) return Status::Ok();
  const std::string log_path = dir_ + "/" + kLogFile;
  SHERLOCK_RETURN_IF_ERROR(WriteAll(log_fd_, pending_, log_path));
  if (::fdatasync(log_fd_) != 0) return Unavailable(Errno(log_path + ": fdatasync"));
  // Count the records written (each Put/Erase framed one).
  size_t offset = 0;
  while (offset + kHeaderBytes <= pending_.size()) {
    offset += kHeaderBytes + GetU32(pending_.data() + offset);
    ++log_records_;
  }
  pending_.clear();
  return Status::Ok();
}

Status BeliefStore::Compact(const std::vector<std::shared_ptr<const BeliefObject>>& objects,
                            uint64_t next_id) {
  SHERLOCK_RETURN_IF_ERROR(Sync());
  belief::SnapshotProto snapshot;
  snapshot.set_last_seq(next_seq_ - 1);
  snapshot.set_next_id(next_id);
  for (const auto& object : objects) ToProto(*object, snapshot.add_objects());
  const std::string path = dir_ + "/" + kSnapshotFile;
  const std::string temp = path + ".tmp";
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return Unavailable(Errno(temp + ": open"));
  Status status = WriteAll(fd, snapshot.SerializeAsString(), temp);
  if (status.ok() && ::fsync(fd) != 0) status = Unavailable(Errno(temp + ": fsync"));
  ::close(fd);
  SHERLOCK_RETURN_IF_ERROR(status);
  if (::rename(temp.c_str(), path.c_str()) != 0) return Unavailable(Errno(path + ": rename"));
  SHERLOCK_RETURN_IF_ERROR(SyncFolder(dir_));
  // The snapshot holds every record so far; a crash before this cut replays nothing twice, as
  // records up to last_seq are skipped.
  const std::string log_path = dir_ + "/" + kLogFile;
  if (::ftruncate(log_fd_, 0) != 0 || ::fsync(log_fd_) != 0) {
    return Unavailable(Errno(log_path + ": truncate after snapshot"));
  }
  log_records_ = 0;
  return Status::Ok();
}

}  // namespace sherlock
