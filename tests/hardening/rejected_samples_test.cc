// Samples DDS itself rejects leave sherlockd unhurt: a Query whose text and client id exceed the
// wire's bounds, and a Frame whose buffers do, written through looser copies of the wire types
// (loose_wire.idl) that match the daemon's readers. Cyclone drops them before the daemon sees
// them; the daemon goes on serving, and a frame within the bounds still reaches its loop.
// This binary links no Sherlock DDS code: the loose types share the real ones' symbol names.

#include <dds/dds.h>
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "../integration/daemon_process.h"
#include "loose_wire.h"  // generated from tests/hardening/loose_wire.idl

namespace sherlock {
namespace {

using namespace std::chrono_literals;
using testing::BinaryPath;
using testing::ChildProcess;
using testing::RunCommand;

// A writer of `desc` on `topic_name`, reliable like the daemon's readers, once matched.
dds_entity_t MatchedWriter(dds_entity_t participant, const dds_topic_descriptor_t* desc,
                           const char* topic_name) {
  const dds_entity_t topic = dds_create_topic(participant, desc, topic_name, nullptr, nullptr);
  EXPECT_GT(topic, 0) << dds_strretcode(topic);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  const dds_entity_t writer = dds_create_writer(participant, topic, qos, nullptr);
  dds_delete_qos(qos);
  EXPECT_GT(writer, 0) << dds_strretcode(writer);
  dds_publication_matched_status_t st{};
  const auto give_up = std::chrono::steady_clock::now() + 30s;
  while (st.current_count == 0 && std::chrono::steady_clock::now() < give_up) {
    dds_get_publication_matched_status(writer, &st);
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_GT(st.current_count, 0u) << topic_name << ": the daemon's reader never matched";
  return writer;
}

std::string Status(int domain) {
  std::string out;
  RunCommand({BinaryPath("sherlock"), "status", "--domain", std::to_string(domain)}, out, 30000);
  return out;
}

TEST(RejectedSamplesTest, OversizedQueriesAndFramesAreDroppedByDdsAndTheDaemonServesOn) {
  const int domain = testing::TestDomain();
  ChildProcess daemon({BinaryPath("sherlockd"), "--config",
                       testing::WriteConfig("source: {type: dds}\nrate_hz: 2\n"), "--domain",
                       std::to_string(domain)});
  const std::string config =
      "file://" + std::string(SHERLOCK_SOURCE_DIR) + "/config/dds/loopback.xml";
  const dds_entity_t dom = dds_create_domain(static_cast<dds_domainid_t>(domain), config.c_str());
  ASSERT_GT(dom, 0) << dds_strretcode(dom);
  const dds_entity_t participant =
      dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
  ASSERT_GT(participant, 0) << dds_strretcode(participant);

  // A query of 20,000 characters (the bound is 8,192) from a client id of 200 (64).
  const dds_entity_t queries =
      MatchedWriter(participant, &sherlock_wire_Query_desc, "sherlock_query");
  std::string text = "(detect (an object (color " + std::string(20000, 'r') + ")))";
  std::string client(200, 'c');
  sherlock_wire_Query q{};
  q.protocol_version = 1;
  q.client_id = client.data();
  q.query_id = 1;
  q.text = text.data();
  for (int i = 0; i < 20; ++i) ASSERT_EQ(dds_write(queries, &q), 0);

  // A 640x480 frame whose rgb has 1,000,000 bytes (the bound is 921,600) and depth 400,000
  // values (307,200).
  const dds_entity_t frames =
      MatchedWriter(participant, &sherlock_wire_Frame_desc, "sherlock_frame");
  std::vector<uint8_t> rgb(1000000, 128);
  std::vector<uint16_t> depth(400000, 1000);
  std::string sensor = "head_kinect";
  sherlock_wire_Frame f{};
  f.protocol_version = 1;
  f.sensor_id = sensor.data();
  f.width = 640;
  f.height = 480;
  f.fx = f.fy = 525;
  f.cx = 319.5;
  f.cy = 239.5;
  f.camera_pose_world.qw = 1;
  f.rgb = {static_cast<uint32_t>(rgb.size()), static_cast<uint32_t>(rgb.size()), rgb.data(), false};
  f.depth_mm = {static_cast<uint32_t>(depth.size()), static_cast<uint32_t>(depth.size()),
                depth.data(), false};
  for (int i = 0; i < 3; ++i) ASSERT_EQ(dds_write(frames, &f), 0);
  std::this_thread::sleep_for(2s);

  // The daemon never saw them: it serves, and its source still waits for a first frame.
  ASSERT_TRUE(daemon.running());
  std::string out;
  // Served: Unavailable (exit 3), because no frame has been analysed yet.
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "query", "--domain", std::to_string(domain),
                        "(detect (an object))"},
                       out, 30000),
            3)
      << out;
  EXPECT_NE(out.find("no frame has been analysed yet"), std::string::npos) << out;
  const std::string waiting = Status(domain);
  EXPECT_NE(waiting.find("waiting for frames on dds topic"), std::string::npos) << waiting;

  // A frame within the bounds, through the same loose writer, reaches the loop.
  std::vector<uint8_t> small_rgb(4 * 3 * 3, 128);
  std::vector<uint16_t> small_depth(4 * 3, 1000);
  f.width = 4;
  f.height = 3;
  f.cx = 1.5;
  f.cy = 1;
  f.rgb = {static_cast<uint32_t>(small_rgb.size()), static_cast<uint32_t>(small_rgb.size()),
           small_rgb.data(), false};
  f.depth_mm = {static_cast<uint32_t>(small_depth.size()),
                static_cast<uint32_t>(small_depth.size()), small_depth.data(), false};
  std::string seen;
  const auto give_up = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < give_up) {
    ASSERT_EQ(dds_write(frames, &f), 0);
    seen = Status(domain);
    if (seen.find("waiting for frames") == std::string::npos) break;
    std::this_thread::sleep_for(500ms);
  }
  EXPECT_EQ(seen.find("waiting for frames"), std::string::npos) << seen << daemon.Output();
  EXPECT_TRUE(daemon.running());
  dds_delete(participant);
  dds_delete(dom);
}

}  // namespace
}  // namespace sherlock
