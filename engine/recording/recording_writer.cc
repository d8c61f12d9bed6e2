#include "engine/recording/recording_writer.h"

#include <google/protobuf/util/delimited_message_util.h>

#include <fstream>

#include "engine/recording/frame_codec.h"

namespace sherlock {

struct RecordingWriter::File {
  std::ofstream out;
};

RecordingWriter::RecordingWriter(std::string path, std::unique_ptr<File> file)
    : path_(std::move(path)), file_(std::move(file)) {}

RecordingWriter::~RecordingWriter() { (void)Close(); }

Result<std::unique_ptr<RecordingWriter>> RecordingWriter::Create(const std::string& path,
                                                                 const std::string& description) {
  auto file = std::make_unique<File>();
  file->out.open(path, std::ios::binary | std::ios::trunc);
  if (!file->out) return NotFound("cannot create recording '" + path + "'");
  recording_pb::RecordingHeader header;
  header.set_magic("sherlock-recording");
  header.set_format_version(1);
  header.set_description(description);
  if (!google::protobuf::util::SerializeDelimitedToOstream(header, &file->out) ||
      !file->out.flush()) {
    return Unavailable("cannot write the header of recording '" + path + "'");
  }
  return std::unique_ptr<RecordingWriter>(new RecordingWriter(path, std::move(file)));
}

Status RecordingWriter::Write(const Frame& frame, const Cas* cas) {
  if (file_ == nullptr) return FailedPrecondition("recording '" + path_ + "' is closed");
  recording_pb::Frame message;
  internal::EncodeFrame(frame, cas, &message);
  if (!google::protobuf::util::SerializeDelimitedToOstream(message, &file_->out) ||
      !file_->out.flush()) {
    return Unavailable("cannot write frame " + std::to_string(frames_written_) + " to recording '" +
                       path_ + "'");
  }
  ++frames_written_;
  return Status::Ok();
}

Status RecordingWriter::Close() {
  if (file_ == nullptr) return Status::Ok();
  file_->out.close();
  const bool ok = !file_->out.fail();
  file_.reset();
  return ok ? Status::Ok() : Unavailable("cannot close recording '" + path_ + "'");
}

}  // namespace sherlock
