#include "server/service/query_service.h"

#include <gtest/gtest.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <functional>
#include <future>
#include <latch>
#include <mutex>
#include <thread>

#include "sherlock/client.h"
#include "tests/server/in_process_dds.h"

namespace sherlock {
namespace {

using namespace std::chrono_literals;

uint32_t TestDomain() { return testing::TestDomainIn(100, 100); }

// Answers with `count` objects named after the query, then ok (or `final` if set).
class EchoHandler final : public QueryHandler {
 public:
  std::function<void(const IncomingQuery&, AnswerSink&)> body;
  void Handle(const IncomingQuery& q, AnswerSink& sink) override { body(q, sink); }
};

void Echo(const IncomingQuery& q, AnswerSink& sink, int count) {
  for (int i = 0; i < count; ++i) {
    AnswerObjectData o;
    o.id = "obj-" + std::to_string(i);
    o.class_name = "Cup";
    o.confidence = 1.0 - 0.1 * i;
    o.pose_world = std::vector<double>{1, 2, 3, 0, 0, 0, 1};
    o.annotations = {{"echo.text", q.text, 1.0}, {"echo.client", q.client_id, 1.0}};
    if (!sink.Send(o)) return;
  }
  sink.Finish(Status::Ok());
}

struct Service {
  EchoHandler handler;
  std::unique_ptr<QueryService> service;
  explicit Service(QueryServiceOptions options = {}) {
    options.domain_id = TestDomain();
    auto s = QueryService::Create(options, &handler);
    EXPECT_TRUE(s.ok()) << s.status();
    service = std::move(s).value();
  }
};

std::unique_ptr<client::Client> Connect() {
  client::ClientOptions options;
  options.domain_id = TestDomain();
  auto c = client::Client::Connect(options);
  EXPECT_TRUE(c.ok()) << c.error().message;
  return c.ok() ? std::move(c.value()) : nullptr;
}

TEST(QueryServiceTest, StreamsEveryObjectThenTheFinalAnswer) {
  Service s;
  s.handler.body = [](const IncomingQuery& q, AnswerSink& sink) { Echo(q, sink, 3); };
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  const client::QueryResult r = c->Query("(detect (an object))", 5s);
  ASSERT_TRUE(r.ok()) << r.status_message;
  ASSERT_EQ(r.objects.size(), 3u);
  EXPECT_EQ(r.objects[0].id, "obj-0");
  EXPECT_EQ(r.objects[2].id, "obj-2");
  EXPECT_EQ(r.objects[1].class_name, "Cup");
  ASSERT_TRUE(r.objects[0].pose_world.has_value());
  EXPECT_EQ(r.objects[0].pose_world->z, 3.0);
  EXPECT_EQ(r.objects[0].Value("echo.text"), "(detect (an object))");
  EXPECT_EQ(r.objects[0].Value("echo.client"), c->client_id());
}

TEST(QueryServiceTest, ErrorsReachTheClientWithTheirCodeAndMessage) {
  Service s;
  s.handler.body = [](const IncomingQuery&, AnswerSink& sink) {
    sink.Finish(InvalidArgument("line 1, column 2: found 'x', expected a verb"));
  };
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  const client::QueryResult r = c->Query("(x)", 5s);
  EXPECT_EQ(r.status_code, static_cast<int>(StatusCode::kInvalidArgument));
  EXPECT_EQ(r.status_message, "line 1, column 2: found 'x', expected a verb");
  EXPECT_TRUE(r.objects.empty());
}

TEST(QueryServiceTest, AFullQueueAnswersBusyAndKeepsServing) {
  QueryServiceOptions options;
  options.workers = 1;
  options.max_queued = 2;
  Service s(options);
  std::mutex mu;
  std::condition_variable cv;
  bool release = false;
  s.handler.body = [&](const IncomingQuery& q, AnswerSink& sink) {
    std::unique_lock lock(mu);
    cv.wait_for(lock, 10s, [&] { return release; });
    Echo(q, sink, 1);
  };
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  std::atomic<int> busy{0}, ok{0};
  std::latch done(10);
  for (int i = 0; i < 10; ++i) {
    if (i == 1) {  // the first query occupies the only worker before the rest arrive
      const auto until = std::chrono::steady_clock::now() + 5s;
      while (s.service->stats().queued > 0 || s.service->stats().received == 0) {
        if (std::chrono::steady_clock::now() > until) break;
        std::this_thread::sleep_for(1ms);
      }
    }
    c->QueryAsync(
        "(detect (an object))", nullptr,
        [&](const client::QueryResult& r) {
          if (r.status_code == static_cast<int>(StatusCode::kResourceExhausted)) {
            EXPECT_EQ(r.status_message, "busy: 2 queries are waiting; try again later");
            ++busy;
          } else if (r.ok()) {
            ++ok;
          }
          done.count_down();
        },
        10s);
  }
  // One query runs, two wait: the other seven must be refused without waiting for a worker.
  const auto give_up = std::chrono::steady_clock::now() + 5s;
  while (busy < 7 && std::chrono::steady_clock::now() < give_up) std::this_thread::sleep_for(5ms);
  EXPECT_EQ(busy, 7);
  {
    std::lock_guard lock(mu);
    release = true;
  }
  cv.notify_all();
  done.wait();
  EXPECT_EQ(ok, 3);
  EXPECT_EQ(s.service->stats().busy, 7u);
  EXPECT_TRUE(c->Query("(detect (an object))", 5s).ok());
}

TEST(QueryServiceTest, TwentyClientsAtOnceEachGetOnlyTheirOwnAnswers) {
  Service s;
  s.handler.body = [](const IncomingQuery& q, AnswerSink& sink) { Echo(q, sink, 2); };
  std::vector<std::thread> threads;
  std::atomic<int> good{0};
  for (int i = 0; i < 20; ++i) {
    threads.emplace_back([&, i] {
      auto c = Connect();
      if (c == nullptr) return;
      for (int k = 0; k < 5; ++k) {
        const std::string text = "(detect (an object (id " + std::to_string(i * 100 + k) + ")))";
        const client::QueryResult r = c->Query(text, 10s);
        if (r.ok() && r.objects.size() == 2 && r.objects[1].Value("echo.text") == text &&
            r.objects[0].Value("echo.client") == c->client_id()) {
          ++good;
        }
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(good, 100);
}

TEST(QueryServiceTest, AClientThatDisappearsMidStreamStopsItsAnswer) {
  Service s;
  std::atomic<int> sent{0};
  std::atomic<bool> send_failed{false};
  s.handler.body = [&](const IncomingQuery&, AnswerSink& sink) {
    for (int i = 0; i < 2000; ++i) {
      AnswerObjectData o;
      o.id = "obj-" + std::to_string(i);
      if (!sink.Send(o)) {
        send_failed = true;
        break;
      }
      ++sent;
      std::this_thread::sleep_for(2ms);
    }
    sink.Finish(Status::Ok());
  };
  // The client goes away mid-stream, once its first answer is in. A query whose requester the
  // service did not see in time is dropped unanswered (the documented request/reply race; rare,
  // seen under heavy load): that is not what this test is about, so it asks again, at most
  // three times, and never waits without a bound.
  bool streaming = false;
  std::string why;
  for (int attempt = 0; attempt < 3 && !streaming; ++attempt) {
    auto c = Connect();
    ASSERT_NE(c, nullptr);
    auto first = std::make_shared<std::promise<std::string>>();
    auto once = std::make_shared<std::once_flag>();
    const auto tell = [first, once](std::string what) {
      std::call_once(*once, [&] { first->set_value(std::move(what)); });
    };
    auto arrived = first->get_future();
    c->QueryAsync(
        "(detect (an object))", [tell](const client::ObjectAnswer&) { tell(""); },
        [tell](const client::QueryResult& r) {
          tell("finished without an object: status " + std::to_string(r.status_code) + " " +
               r.status_message);
        },
        10s);
    ASSERT_EQ(arrived.wait_for(15s), std::future_status::ready) << "no answer within 15 s";
    why = arrived.get();
    streaming = why.empty();
  }  // the client goes away here, mid-stream
  ASSERT_TRUE(streaming) << why;
  const auto give_up = std::chrono::steady_clock::now() + 5s;
  while (!send_failed && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_TRUE(send_failed);
  EXPECT_LT(sent, 2000);
  // The service is unhurt: a new client is served.
  s.handler.body = [](const IncomingQuery& q, AnswerSink& sink) { Echo(q, sink, 1); };
  auto c2 = Connect();
  ASSERT_NE(c2, nullptr);
  EXPECT_TRUE(c2->Query("(detect (an object))", 5s).ok());
}

// The loop-keeps-its-rate policy (issue 8): query workers run below the daemon's own priority,
// by the configured increment, relative to whatever nice value the daemon was started with.
TEST(QueryServiceTest, WorkersRunNicedRelativeToTheDaemon) {
  const int own = getpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)));
  QueryServiceOptions options;
  options.worker_nice = 3;
  Service s(options);
  std::atomic<int> seen{-100};
  s.handler.body = [&](const IncomingQuery& q, AnswerSink& sink) {
    seen = getpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)));
    Echo(q, sink, 0);
  };
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  ASSERT_TRUE(c->Query("(detect (an object))", 5s).ok());
  EXPECT_EQ(seen.load(), std::min(19, own + 3));
}

// The policy of LoopShare, wired: while the loop is late the SCHED_IDLE workers answer, and the
// normal ones again once it kept its calm periods.
TEST(QueryServiceTest, WhileTheLoopIsLateTheIdleClassWorkersAnswer) {
  LoopShare share(2);
  QueryServiceOptions options;
  options.loop_share = &share;
  Service s(options);
  std::atomic<int> policy{-1};
  s.handler.body = [&](const IncomingQuery& q, AnswerSink& sink) {
    policy = sched_getscheduler(0);
    Echo(q, sink, 0);
  };
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  ASSERT_TRUE(c->Query("(detect (an object))", 5s).ok());
  EXPECT_EQ(policy.load(), SCHED_OTHER);
  EXPECT_EQ(s.service->stats().answered_yielding, 0u);

  share.ReportPeriod(1.5, LoopShare::kFloodBusyWorkers + 1);
  ASSERT_TRUE(c->Query("(detect (an object))", 5s).ok());
  EXPECT_EQ(policy.load(), SCHED_IDLE);
  EXPECT_EQ(s.service->stats().answered_yielding, 1u);

  share.ReportPeriod(0.5, 0);
  share.ReportPeriod(0.5, 0);
  ASSERT_TRUE(c->Query("(detect (an object))", 5s).ok());
  EXPECT_EQ(policy.load(), SCHED_OTHER);
  EXPECT_EQ(s.service->stats().answered_yielding, 1u);
}

TEST(QueryServiceTest, ConnectWithoutADaemonFailsClearly) {
  client::ClientOptions options;
  options.domain_id = TestDomain();
  options.discovery_timeout = 200ms;
  auto c = client::Client::Connect(options);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().message,
            "no sherlockd found on DDS domain " + std::to_string(TestDomain()) + " within 200 ms");
}

TEST(QueryServiceTest, OversizedQueriesAreRefusedByTheClient) {
  Service s;
  s.handler.body = [](const IncomingQuery& q, AnswerSink& sink) { Echo(q, sink, 1); };
  auto c = Connect();
  ASSERT_NE(c, nullptr);
  const client::QueryResult r = c->Query(std::string(9000, '('), 1s);
  EXPECT_EQ(r.status_code, static_cast<int>(StatusCode::kInvalidArgument));
  EXPECT_EQ(r.status_message, "query is 9000 bytes; at most 8192 are allowed");
}

}  // namespace
}  // namespace sherlock
