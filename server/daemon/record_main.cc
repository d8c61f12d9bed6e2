// sherlock-record (`sherlock record FILE`): records the frames on the Frame topic to a recording
// file (engine/recording) that `sherlock replay` and a daemon's recording source play back.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>

#include "client/dds/participant.h"
#include "client/dds/topics.h"
#include "engine/recording/recording_writer.h"
#include "server/daemon/frame_wire.h"

int main(int argc, char** argv) {
  using namespace sherlock;
  CLI::App app{"Record the frames on the Frame topic to a file, until Ctrl-C or a limit"};
  app.name("sherlock record");
  std::string path;
  int count = 0, domain = -1;
  double duration_s = 0;
  app.add_option("file", path, "the recording to write (replaced if it exists)")->required();
  app.add_option("--count", count, "stop after this many frames (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--duration", duration_s, "stop after this many seconds (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--domain", domain, "DDS domain (default: $SHERLOCK_DDS_DOMAIN or 0)");
  bool progress = false;
  app.add_flag("--progress", progress,
               "a progress line a second on stderr (default: when stderr is a terminal)");
  CLI11_PARSE(app, argc, argv);
  progress = progress || ::isatty(STDERR_FILENO) == 1;

  sigset_t stop_signals;  // blocked before DDS makes threads; polled below
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  auto writer = RecordingWriter::Create(path, "sherlock record of the Frame topic");
  if (!writer.ok()) {
    std::fprintf(stderr, "sherlock record: %s\n", writer.status().ToString().c_str());
    return 2;
  }
  const uint32_t d = domain >= 0 ? static_cast<uint32_t>(domain) : dds::DomainFromEnvironment(0);
  auto participant = dds::CreateParticipant(d, dds::LargeSampleConfigXml());
  if (!participant.ok()) {
    std::fprintf(stderr, "sherlock record: %s\n", participant.status().ToString().c_str());
    return 3;
  }
  auto topic = dds::CreateTopic(participant->get(), &sherlock_wire_Frame_desc, dds::kFrameTopic);
  auto reader = topic.ok()
                    ? dds::CreateReader(participant->get(), topic->get(), dds::TopicKind::kFrame)
                    : Result<dds::Endpoint>(topic.status());
  if (!reader.ok()) {
    std::fprintf(stderr, "sherlock record: %s\n", reader.status().ToString().c_str());
    return 3;
  }
  dds::Entity waitset(dds_create_waitset(participant->get()));
  dds::Entity condition(dds_create_readcondition(reader->get(), DDS_ANY_STATE));
  dds_waitset_attach(waitset.get(), condition.get(), 0);
  const auto start = std::chrono::steady_clock::now();
  auto last_progress = start;
  int written = 0;
  while (count == 0 || written < count) {
    if (duration_s > 0 &&
        std::chrono::steady_clock::now() - start >= std::chrono::duration<double>(duration_s)) {
      break;
    }
    const timespec no_wait{0, 0};
    if (sigtimedwait(&stop_signals, nullptr, &no_wait) > 0) break;
    dds_waitset_wait(waitset.get(), nullptr, 0, DDS_MSECS(100));
    void* samples[1] = {nullptr};
    dds_sample_info_t info;
    while ((count == 0 || written < count) && dds_take(reader->get(), samples, &info, 1, 1) > 0) {
      Status s = Status::Ok();
      if (info.valid_data) {
        auto frame = FrameFromWire(*static_cast<const sherlock_wire_Frame*>(samples[0]));
        s = frame.ok() ? (*writer)->Write(**frame) : frame.status();
        if (s.ok()) ++written;
      }
      dds_return_loan(reader->get(), samples, 1);
      samples[0] = nullptr;
      if (!s.ok())
        std::fprintf(stderr, "sherlock record: frame skipped: %s\n", s.ToString().c_str());
    }
    if (progress && std::chrono::steady_clock::now() - last_progress > std::chrono::seconds(1)) {
      std::fprintf(stderr, "sherlock record: %d frames recorded\n", written);
      last_progress = std::chrono::steady_clock::now();
    }
  }
  const Status closed = (*writer)->Close();
  if (!closed.ok()) {
    std::fprintf(stderr, "sherlock record: %s\n", closed.ToString().c_str());
    return 2;
  }
  std::fprintf(stderr, "sherlock record: %d frames recorded to %s\n", written, path.c_str());
  return 0;
}
