// Received Query samples that cannot be served safely: the service turns each sample into work
// through QueryFromWire (fuzzed by tests/fuzz/query_sample_fuzz.cc). A client id that is a DDS
// partition pattern ("*") must not get an answer writer: its answers would reach every client.

#include <gtest/gtest.h>

#include <cstring>
#include <thread>

#include "../integration/daemon_process.h"
#include "client/dds/participant.h"
#include "client/dds/topics.h"
#include "client/dds/wire_text.h"
#include "server/service/query_service.h"
#include "server/service/query_wire.h"
#include "sherlock.h"  // generated from idl/sherlock.idl

namespace sherlock {
namespace {

using namespace std::chrono_literals;

sherlock_wire_Query WireQuery(const std::string& client_id, uint64_t query_id,
                              uint16_t version = sherlock_wire_kProtocolVersion) {
  sherlock_wire_Query q{};
  q.protocol_version = version;
  dds::CopyText(q.client_id, client_id);
  q.query_id = query_id;
  dds::CopyText(q.text, "(detect (an object))");
  return q;
}

TEST(QueryFromWire, ServesRefusesOrDropsBySample) {
  const auto now = std::chrono::steady_clock::now();
  const QuerySample ok = QueryFromWire(WireQuery("host-12-0-0000abcd", 4), 2000, now);
  EXPECT_EQ(ok.verdict, QuerySampleVerdict::kServe);
  EXPECT_EQ(ok.query.query_id, 4u);
  EXPECT_EQ(ok.query.deadline, now + 2000ms);  // the default when the sample gives none

  const QuerySample old = QueryFromWire(WireQuery("c", 5, 0), 2000, now);
  EXPECT_EQ(old.verdict, QuerySampleVerdict::kRefuse);
  EXPECT_EQ(old.why.message(), "protocol version 0 is not supported; this sherlockd speaks 1");

  for (const char* id : {"", "*", "sherlock?", "a[bc]", "two words", "a/b"}) {
    const QuerySample bad = QueryFromWire(WireQuery(id, 6), 2000, now);
    EXPECT_EQ(bad.verdict, QuerySampleVerdict::kDrop) << "'" << id << "'";
    EXPECT_EQ(bad.why.message(), "query 6: client id is empty or not of [A-Za-z0-9._-]");
  }
}

// Waits up to `limit` for `n` samples on `reader`; returns how many came.
int TakeAnswers(dds_entity_t reader, int n, std::chrono::milliseconds limit) {
  int got = 0;
  const auto give_up = std::chrono::steady_clock::now() + limit;
  while (got < n && std::chrono::steady_clock::now() < give_up) {
    void* samples[8] = {nullptr};
    dds_sample_info_t infos[8];
    const dds_return_t k = dds_take(reader, samples, infos, 8, 8);
    for (dds_return_t i = 0; i < k; ++i) got += infos[i].valid_data ? 1 : 0;
    if (k > 0) dds_return_loan(reader, samples, k);
    std::this_thread::sleep_for(20ms);
  }
  return got;
}

// Echoes one object per query.
class OneObjectHandler final : public QueryHandler {
 public:
  void Handle(const IncomingQuery&, AnswerSink& sink) override {
    AnswerObjectData o;
    o.id = "obj-1";
    sink.Send(o);
    sink.Finish(Status::Ok());
  }
};

TEST(QuerySampleTest, AClientIdThatIsAPartitionPatternGetsNoAnswerInOtherClientsPartitions) {
  const uint32_t domain = static_cast<uint32_t>(testing::TestDomain());
  OneObjectHandler handler;
  QueryServiceOptions options;
  options.domain_id = domain;
  auto service = QueryService::Create(options, &handler);
  ASSERT_TRUE(service.ok()) << service.status();

  // A raw participant: a Query writer, and Answer readers in a victim's and its own partition.
  auto p = dds::CreateParticipant(domain);
  ASSERT_TRUE(p.ok()) << p.status();
  auto qt = dds::CreateTopic(p->get(), &sherlock_wire_Query_desc, dds::kQueryTopic);
  auto at = dds::CreateTopic(p->get(), &sherlock_wire_Answer_desc, dds::kAnswerTopic);
  ASSERT_TRUE(qt.ok() && at.ok());
  auto writer = dds::CreateWriter(p->get(), qt->get(), dds::TopicKind::kQuery);
  auto victim = dds::CreateReader(p->get(), at->get(), dds::TopicKind::kAnswer,
                                  dds::ClientPartition("victim"));
  auto own = dds::CreateReader(p->get(), at->get(), dds::TopicKind::kAnswer,
                               dds::ClientPartition("prober"));
  ASSERT_TRUE(writer.ok() && victim.ok() && own.ok());
  const auto matched_limit = std::chrono::steady_clock::now() + 20s;
  dds_publication_matched_status_t st{};
  while (st.current_count == 0 && std::chrono::steady_clock::now() < matched_limit) {
    dds_get_publication_matched_status(writer->get(), &st);
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_GT(st.current_count, 0u) << "the service's query reader never matched";

  // The control: a valid id is answered in its own partition (object + final answer).
  const auto prober = WireQuery("prober", 1);
  ASSERT_EQ(dds_write(writer->get(), &prober), 0);
  EXPECT_EQ(TakeAnswers(own->get(), 2, 20s), 2);

  // "*" would name a writer partition matching every "sherlock.client.<id>": nothing may come.
  const auto wildcard = WireQuery("*", 2);
  ASSERT_EQ(dds_write(writer->get(), &wildcard), 0);
  const auto pattern = WireQuery("vic?im", 3);
  ASSERT_EQ(dds_write(writer->get(), &pattern), 0);
  EXPECT_EQ(TakeAnswers(victim->get(), 1, 3s), 0);
  EXPECT_EQ(TakeAnswers(own->get(), 1, 100ms), 0);
  // The prober's and the victim's (made when their answer readers were discovered), none for
  // the patterns.
  EXPECT_EQ((*service)->stats().client_writers, 2u);

  // The service goes on serving.
  const auto again = WireQuery("prober", 4);
  ASSERT_EQ(dds_write(writer->get(), &again), 0);
  EXPECT_EQ(TakeAnswers(own->get(), 2, 20s), 2);
  EXPECT_EQ((*service)->stats().received, 4u);
}

}  // namespace
}  // namespace sherlock
