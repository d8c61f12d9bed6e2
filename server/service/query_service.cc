#include "server/service/query_service.h"

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

#include "client/dds/dds_status.h"
#include "client/dds/participant.h"
#include "client/dds/thread_slice.h"
#include "client/dds/topics.h"
#include "server/service/client_writers.h"
#include "server/service/dds_answer_sink.h"
#include "server/service/query_wire.h"
#include "sherlock.h"  // generated from idl/sherlock.idl

namespace sherlock {
namespace {

using Clock = std::chrono::steady_clock;

// Raises the calling thread's nice value by `increment` (Linux: PRIO_PROCESS with a thread id is
// that thread alone). Relative, so that a daemon started with nice keeps its workers below itself.
void LowerThreadPriority(int increment) {
  if (increment <= 0) return;
  const auto tid = static_cast<id_t>(syscall(SYS_gettid));
  errno = 0;
  const int now = getpriority(PRIO_PROCESS, tid);
  if (errno != 0) return;
  if (setpriority(PRIO_PROCESS, tid, std::min(19, now + increment)) != 0) {
    std::fprintf(stderr, "sherlockd: could not lower a query worker's priority (errno %d)\n",
                 errno);
  }
}

// SCHED_IDLE for the calling thread: on a CPU that a normal thread wants it runs only when that
// thread waits. Unprivileged; a thread cannot leave it without CAP_SYS_NICE, hence the workers
// made for it (QueryServiceOptions::loop_share).
void RunWhenIdle() {
  sched_param param{};
  param.sched_priority = 0;
  const int err = pthread_setschedparam(pthread_self(), SCHED_IDLE, &param);
  if (err != 0) {
    std::fprintf(stderr, "sherlockd: could not give a query worker SCHED_IDLE (errno %d)\n", err);
  }
}

struct Job {
  IncomingQuery query;
  dds_instance_handle_t publication = 0;
};

}  // namespace

struct QueryService::Impl {
  QueryServiceOptions options;
  QueryHandler* handler = nullptr;
  dds::Entity participant, query_topic, answer_topic;
  dds::Endpoint query_reader;
  dds::Entity waitset, guard;
  dds::Entity subscriptions, subscriptions_condition;  // discovered readers, for ClientWriters
  std::unique_ptr<ClientWriters> writers;

  std::mutex mu;
  std::condition_variable cv;       // the normal workers'
  std::condition_variable idle_cv;  // the SCHED_IDLE workers', while the loop is late
  std::deque<Job> queue;
  std::deque<std::pair<Job, Status>> refusals;  // answered by Listen(), never on a DDS thread
  bool stopping = false;
  std::thread listener;
  std::vector<std::thread> workers;

  std::atomic<uint64_t> received{0}, answered{0}, busy{0}, unmatched{0}, dropped{0};
  std::atomic<uint64_t> answered_yielding{0};
  // TakeQueries' samples (a listener callback, and once from Create).
  static constexpr int kTakeBatch = 32;
  std::mutex take_mu;
  std::vector<sherlock_wire_Query> take_buffer =
      std::vector<sherlock_wire_Query>(static_cast<size_t>(kTakeBatch));

  // Whether the SCHED_IDLE workers (true) or the normal ones answer now.
  bool IdleWorkersServe() const {
    return options.loop_share != nullptr && options.loop_share->yielding();
  }
  void TakeQueries();
  void Listen();
  void Work(bool idle);
  // Answers `job` with `status` and no objects, without the handler (busy, bad version, ...).
  void Refuse(const Job& job, const Status& status);
  void Answer(const Job& job);
};

void QueryService::Impl::Refuse(const Job& job, const Status& status) {
  auto w = writers->Get(job.query.client_id);
  if (!w.ok()) return;
  const bool matched = writers->WaitForRequester(**w, job.publication,
                                                 Clock::now() + std::chrono::milliseconds(200));
  if (!matched) ++unmatched;
  DdsAnswerSink sink(*w, job.query, matched);
  sink.Finish(status);
}

void QueryService::Impl::Answer(const Job& job) {
  auto w = writers->Get(job.query.client_id);
  if (!w.ok()) return;
  const bool matched = writers->WaitForRequester(
      **w, job.publication, Clock::now() + std::chrono::milliseconds(options.match_timeout_ms));
  if (!matched) ++unmatched;
  DdsAnswerSink sink(*w, job.query, matched);
  if (!matched) return;  // the client never showed its answer reader: nobody to answer
  if (Clock::now() > job.query.deadline) {
    sink.Finish(DeadlineExceeded("the query's deadline passed while it waited for a worker"));
  } else {
    handler->Handle(job.query, sink);
  }
  ++answered;
}

// On DDS's receive thread, as each query arrives (a DDS listener): the query reaches an idle
// worker without a further thread's wake-up on its way. Nothing here blocks: refusals (which wait
// for the client's reader) are handed to Listen(). Takes into take_buffer rather than a loan:
// returning a loan zeroes the whole loan (32 Query samples of 8 KiB each), which was 30% of this
// thread's time under a flood (perf, dds_return_loan -> memset); a Query holds no pointers, so
// the buffer needs neither freeing nor clearing between takes.
void QueryService::Impl::TakeQueries() {
  std::lock_guard take_lock(take_mu);
  void* samples[kTakeBatch];
  for (int i = 0; i < kTakeBatch; ++i) samples[i] = &take_buffer[static_cast<size_t>(i)];
  dds_sample_info_t infos[kTakeBatch];
  bool refused = false;
  while (true) {
    const dds_return_t n = dds_take(query_reader.get(), samples, infos, kTakeBatch, kTakeBatch);
    if (n <= 0) break;
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto& q = *static_cast<const sherlock_wire_Query*>(samples[i]);
      ++received;
      QuerySample sample = QueryFromWire(q, options.default_deadline_ms, Clock::now());
      // An older peer's appendable Query may lack the fields after its own: their defaults.
      take_buffer[static_cast<size_t>(i)].deadline_ms = 0;
      Job job;
      job.query = std::move(sample.query);
      job.publication = infos[i].publication_handle;
      if (sample.verdict == QuerySampleVerdict::kDrop) {
        if (dropped++ % 100 == 0) {
          std::fprintf(stderr, "sherlockd: query dropped: %s\n", sample.why.message().c_str());
        }
        continue;
      }
      std::lock_guard lock(mu);
      if (stopping) continue;  // the destructor answers nothing more
      if (sample.verdict == QuerySampleVerdict::kRefuse) {
        refusals.push_back({std::move(job), sample.why});
        refused = true;
      } else if (queue.size() >= options.max_queued) {
        ++busy;
        refusals.push_back(
            {std::move(job), ResourceExhausted("busy: " + std::to_string(options.max_queued) +
                                               " queries are waiting; try again later")});
        refused = true;
      } else {
        queue.push_back(std::move(job));
        (IdleWorkersServe() ? idle_cv : cv).notify_one();
      }
    }
  }
  if (refused) dds_set_guardcondition(guard.get(), true);
}

void QueryService::Impl::Listen() {
  auto last_gc = Clock::now();
  while (true) {
    dds_waitset_wait(waitset.get(), nullptr, 0, DDS_MSECS(100));
    dds_set_guardcondition(guard.get(), false);
    std::deque<std::pair<Job, Status>> refuse;
    {
      std::lock_guard lock(mu);
      if (stopping) return;
      refuse.swap(refusals);
    }
    for (const auto& [job, why] : refuse) Refuse(job, why);
    writers->MakeForDiscoveredReaders(subscriptions.get());
    if (Clock::now() - last_gc > std::chrono::seconds(5)) {
      writers->DropIdle(std::chrono::seconds(10));
      last_gc = Clock::now();
    }
  }
}

void QueryService::Impl::Work(bool idle) {
  if (idle) {
    RunWhenIdle();
  } else {
    LowerThreadPriority(options.worker_nice);
  }
  pthread_setname_np(pthread_self(), idle ? "sh-query-idle" : "sh-query");
  std::condition_variable& mine = idle ? idle_cv : cv;
  std::condition_variable& other = idle ? cv : idle_cv;
  while (true) {
    Job job;
    {
      std::unique_lock lock(mu);
      while (!stopping) {
        if (!queue.empty()) {
          if (IdleWorkersServe() == idle) break;
          // The loop's lateness changed: the other workers serve now (they may all be asleep).
          other.notify_one();
        }
        mine.wait(lock);
      }
      if (queue.empty()) return;  // stopping, and nothing left
      job = std::move(queue.front());
      queue.pop_front();
      if (stopping) {
        lock.unlock();
        Refuse(job, Cancelled("sherlockd is shutting down"));
        continue;
      }
    }
    if (idle) ++answered_yielding;  // before the answer: a client may read stats() once it has it
    const auto started = Clock::now();
    Answer(job);
    if (options.loop_share != nullptr) options.loop_share->AddBusy(Clock::now() - started);
  }
}

Result<std::unique_ptr<QueryService>> QueryService::Create(const QueryServiceOptions& options,
                                                           QueryHandler* handler) {
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->handler = handler;
  // DDS's receive threads (made with the participant), the listener and the workers: a query
  // must not wait for a pipeline thread's slice to end (thread_slice.h).
  const dds::ScopedShortSlices latency_sensitive(dds::kLatencySlice);
  SHERLOCK_ASSIGN_OR_RETURN(impl->participant,
                            dds::CreateParticipant(options.domain_id, options.dds_config_xml));
  const dds_entity_t p = impl->participant.get();
  SHERLOCK_ASSIGN_OR_RETURN(impl->query_topic,
                            dds::CreateTopic(p, &sherlock_wire_Query_desc, dds::kQueryTopic));
  SHERLOCK_ASSIGN_OR_RETURN(impl->answer_topic,
                            dds::CreateTopic(p, &sherlock_wire_Answer_desc, dds::kAnswerTopic));
  SHERLOCK_ASSIGN_OR_RETURN(impl->query_reader,
                            dds::CreateReader(p, impl->query_topic.get(), dds::TopicKind::kQuery));
  impl->writers =
      std::make_unique<ClientWriters>(p, impl->answer_topic.get(), impl->query_reader.get());
  impl->waitset = dds::Entity(dds_create_waitset(p));
  impl->guard = dds::Entity(dds_create_guardcondition(p));
  dds_waitset_attach(impl->waitset.get(), impl->guard.get(), 0);
  impl->subscriptions =
      dds::Entity(dds_create_reader(p, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr));
  if (impl->subscriptions.get() < 0) {
    return dds::FromDds(impl->subscriptions.get(), "create the DCPSSubscription reader");
  }
  impl->subscriptions_condition =
      dds::Entity(dds_create_readcondition(impl->subscriptions.get(), DDS_ANY_STATE));
  dds_waitset_attach(impl->waitset.get(), impl->subscriptions_condition.get(), 2);
  Impl* raw = impl.get();
  // Before the threads start: a failure here returns with nothing to join. Queued queries wait
  // for the workers made below.
  dds_listener_t* on_query = dds_create_listener(raw);
  dds_lset_data_available(on_query,
                          [](dds_entity_t, void* arg) { static_cast<Impl*>(arg)->TakeQueries(); });
  const dds_return_t set = dds_set_listener(impl->query_reader.get(), on_query);
  dds_delete_listener(on_query);
  if (set < 0) return dds::FromDds(set, "set the query reader's listener");
  raw->TakeQueries();  // any query that arrived before the listener was set
  impl->listener = std::thread([raw] { raw->Listen(); });
  for (int i = 0; i < std::max(1, options.workers); ++i) {
    impl->workers.emplace_back([raw] { raw->Work(false); });
    if (options.loop_share != nullptr) impl->workers.emplace_back([raw] { raw->Work(true); });
  }
  return std::unique_ptr<QueryService>(new QueryService(std::move(impl)));
}

QueryService::QueryService(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

QueryService::~QueryService() {
  // Waits for a running callback to end (Cyclone), so none touches the queue after this.
  dds_set_listener(impl_->query_reader.get(), nullptr);
  {
    std::lock_guard lock(impl_->mu);
    impl_->stopping = true;
  }
  dds_set_guardcondition(impl_->guard.get(), true);
  impl_->cv.notify_all();
  impl_->idle_cv.notify_all();
  impl_->listener.join();
  for (auto& w : impl_->workers) w.join();
  impl_->writers.reset();
  impl_->participant.Reset();
}

QueryServiceStats QueryService::stats() const {
  QueryServiceStats s;
  s.received = impl_->received;
  s.answered = impl_->answered;
  s.busy = impl_->busy;
  s.unmatched = impl_->unmatched;
  s.answered_yielding = impl_->answered_yielding;
  {
    std::lock_guard lock(impl_->mu);
    s.queued = impl_->queue.size();
  }
  s.client_writers = impl_->writers->size();
  return s;
}

int QueryService::participant() const { return impl_->participant.get(); }

}  // namespace sherlock
