#include "engine/recording/recording_reader.h"

#include <fcntl.h>
#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl.h>
#include <google/protobuf/util/delimited_message_util.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "engine/recording/frame_codec.h"

namespace sherlock {

struct RecordingReader::File {
  int fd = -1;
  int64_t size_bytes = 0;  // of the whole file, to tell its end from a damaged length prefix
  std::unique_ptr<google::protobuf::io::FileInputStream> stream;
  ~File() {
    stream.reset();
    if (fd >= 0) ::close(fd);
  }
};

RecordingReader::RecordingReader(std::string path, std::unique_ptr<File> file)
    : path_(std::move(path)), file_(std::move(file)) {}

RecordingReader::~RecordingReader() = default;

Result<std::unique_ptr<RecordingReader>> RecordingReader::Open(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    return NotFound("recording '" + path + "' not found");
  }
  auto file = std::make_unique<File>();
  file->fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (file->fd < 0) return NotFound("cannot open recording '" + path + "'");
  struct stat st {};
  if (::fstat(file->fd, &st) == 0) file->size_bytes = st.st_size;
  file->stream = std::make_unique<google::protobuf::io::FileInputStream>(file->fd);
  std::unique_ptr<RecordingReader> reader(new RecordingReader(path, std::move(file)));
  SHERLOCK_RETURN_IF_ERROR(reader->ReadHeader());
  return reader;
}

Status RecordingReader::ReadHeader() {
  recording_pb::RecordingHeader header;
  bool clean_eof = false;
  google::protobuf::io::CodedInputStream input(file_->stream.get());
  if (!google::protobuf::util::ParseDelimitedFromCodedStream(&header, &input, &clean_eof) ||
      header.magic() != "sherlock-recording") {
    return DataLoss("'" + path_ + "' is not a Sherlock recording (no valid header)");
  }
  if (header.format_version() != 1) {
    return Unimplemented("recording '" + path_ + "' has format version " +
                         std::to_string(header.format_version()) + "; this build reads 1");
  }
  description_ = header.description();
  return Status::Ok();
}

Result<RecordedFrame> RecordingReader::Next() {
  if (damaged_) return damage_;
  recording_pb::Frame message;
  bool clean_eof = false;
  bool parsed;
  {
    // A fresh coded stream per message: it backs up its unread buffer into the file stream when
    // it goes, and its byte limits never accumulate over a long recording.
    google::protobuf::io::CodedInputStream input(file_->stream.get());
    parsed = google::protobuf::util::ParseDelimitedFromCodedStream(&message, &input, &clean_eof);
  }
  const std::string where = "recording '" + path_ + "': frame " + std::to_string(next_index_);
  if (!parsed) {
    // The parser also calls a length prefix it cannot read a clean end; only the file's true
    // end is one.
    if (clean_eof && file_->stream->ByteCount() >= file_->size_bytes) {
      return OutOfRange("recording '" + path_ + "' ended after " + std::to_string(next_index_) +
                        " frames");
    }
    damaged_ = true;
    damage_ = DataLoss(where + " is truncated or corrupt (" + std::to_string(next_index_) +
                       " whole frames before it)");
    return damage_;
  }
  Result<RecordedFrame> frame = internal::DecodeFrame(message, where);
  if (!frame.ok()) {
    damaged_ = true;
    damage_ = frame.status();
    return damage_;
  }
  ++next_index_;
  return frame;
}

Status RecordingReader::Rewind() {
  file_->stream.reset();
  if (::lseek(file_->fd, 0, SEEK_SET) != 0) {  // ByteCount() restarts with the new stream
    return Unavailable("cannot rewind recording '" + path_ + "'");
  }
  file_->stream = std::make_unique<google::protobuf::io::FileInputStream>(file_->fd);
  next_index_ = 0;
  damaged_ = false;
  return ReadHeader();
}

}  // namespace sherlock
