// sherlock-replay (`sherlock replay FILE`): plays a recording onto the Frame topic, as a camera
// driver would publish it, so that a daemon with `source: {type: dds}` perceives it.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>

#include "client/dds/participant.h"
#include "client/dds/topics.h"
#include "engine/recording/replay_source.h"
#include "server/daemon/frame_wire.h"

int main(int argc, char** argv) {
  using namespace sherlock;
  CLI::App app{"Play a recording onto the Frame topic (for a daemon with source type dds)"};
  app.name("sherlock replay");
  std::string path;
  double speed = 1.0, rate_hz = 0.0;
  bool loop = false;
  int domain = -1, wait_ms = 5000;
  app.add_option("file", path, "the recording (sherlock record, engine/recording)")->required();
  app.add_option("--speed", speed, "1: at the recorded pace; 2: twice as fast; 0: at once")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--rate", rate_hz, "frames per second instead of the recorded pace (0: off)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--loop", loop, "start again after the last frame, until Ctrl-C");
  app.add_option("--domain", domain, "DDS domain (default: $SHERLOCK_DDS_DOMAIN or 0)");
  app.add_option("--wait-ms", wait_ms, "how long to wait for a daemon's frame reader")
      ->capture_default_str();
  bool progress = false;
  app.add_flag("--progress", progress,
               "a progress line a second on stderr (default: when stderr is a terminal)");
  CLI11_PARSE(app, argc, argv);
  progress = progress || ::isatty(STDERR_FILENO) == 1;

  ReplayOptions options;
  options.speed = speed;
  options.rate_hz = rate_hz;
  options.loop = loop;
  auto source = ReplaySource::Open(path, options);
  if (!source.ok()) {
    std::fprintf(stderr, "sherlock replay: %s\n", source.status().ToString().c_str());
    return 2;
  }
  const uint32_t d = domain >= 0 ? static_cast<uint32_t>(domain) : dds::DomainFromEnvironment(0);
  auto participant = dds::CreateParticipant(d, dds::LargeSampleConfigXml());
  if (!participant.ok()) {
    std::fprintf(stderr, "sherlock replay: %s\n", participant.status().ToString().c_str());
    return 3;
  }
  auto topic = dds::CreateTopic(participant->get(), &sherlock_wire_Frame_desc, dds::kFrameTopic);
  auto writer = topic.ok()
                    ? dds::CreateWriter(participant->get(), topic->get(), dds::TopicKind::kFrame)
                    : Result<dds::Endpoint>(topic.status());
  if (!writer.ok()) {
    std::fprintf(stderr, "sherlock replay: %s\n", writer.status().ToString().c_str());
    return 3;
  }
  // Frames written before a reader matched are lost (volatile): wait for the daemon first.
  dds_set_status_mask(writer->get(), DDS_PUBLICATION_MATCHED_STATUS);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(wait_ms);
  while (true) {
    dds_publication_matched_status_t st{};
    dds_get_publication_matched_status(writer->get(), &st);
    if (st.current_count > 0) break;
    if (std::chrono::steady_clock::now() > give_up) {
      std::fprintf(stderr,
                   "sherlock replay: no frame reader (sherlockd with source type dds) on "
                   "DDS domain %u within %d ms\n",
                   d, wait_ms);
      return 3;
    }
    dds_sleepfor(DDS_MSECS(10));  // polling a status; nothing to wait on without a waitset
  }
  int64_t sent = 0;
  auto last_progress = std::chrono::steady_clock::now();
  while (true) {
    auto frame = (*source)->Next();
    if (!frame.ok()) {
      if (frame.status().code() == StatusCode::kOutOfRange) break;
      std::fprintf(stderr, "sherlock replay: %s\n", frame.status().ToString().c_str());
      return 2;
    }
    // Stamped now, as a camera driver stamps its frames: the daemon's filters and the belief
    // state's time decay read the stamps as the time of the observation.
    Frame live = **frame;
    live.stamp_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::system_clock::now().time_since_epoch())
                        .count();
    auto wire = FrameToWire(live);
    if (!wire.ok()) {
      std::fprintf(stderr, "sherlock replay: frame %lld: %s\n", static_cast<long long>(sent),
                   wire.status().ToString().c_str());
      return 2;
    }
    if (dds_write(writer->get(), &(*wire)->frame) < 0) {
      std::fprintf(stderr, "sherlock replay: writing frame %lld failed\n",
                   static_cast<long long>(sent));
      return 3;
    }
    ++sent;
    if (progress && std::chrono::steady_clock::now() - last_progress > std::chrono::seconds(1)) {
      std::fprintf(stderr, "sherlock replay: %lld frames sent\n", static_cast<long long>(sent));
      last_progress = std::chrono::steady_clock::now();
    }
  }
  std::fprintf(stderr, "sherlock replay: %lld frames sent from %s\n", static_cast<long long>(sent),
               path.c_str());
  return 0;
}
