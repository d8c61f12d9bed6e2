#pragma once

// Reading the one sample a daemon keeps on a transient-local topic (Status, the annotator
// registry): shared by Client::ReadHealth and Client::ReadAnnotators.

#include <chrono>
#include <string>

#include "client/dds/dds_status.h"
#include "client/dds/entity.h"
#include "client/dds/topics.h"
#include "sherlock/client.h"

namespace sherlock::client {

/// Takes the first valid sample of `topic_name` within `timeout` and returns `convert(sample)`
/// (an Expected<T>), called while the sample is still loaned. `what` names the sample in the
/// timeout error ("no <what> from sherlockd within N ms").
template <typename Wire, typename Convert>
auto TakeFirstSample(dds_entity_t participant, const dds_topic_descriptor_t* descriptor,
                     const char* topic_name, std::chrono::milliseconds timeout,
                     const std::string& what, Convert convert) -> decltype(convert(Wire{})) {
  auto topic = dds::CreateTopic(participant, descriptor, topic_name);
  if (!topic.ok()) return Error{static_cast<int>(topic.status().code()), topic.status().message()};
  auto reader = dds::CreateReader(participant, topic->get(), dds::TopicKind::kStatus);
  if (!reader.ok()) {
    return Error{static_cast<int>(reader.status().code()), reader.status().message()};
  }
  dds::Entity waitset(dds_create_waitset(participant));
  dds::Entity condition(dds_create_readcondition(reader->get(), DDS_ANY_STATE));
  dds_waitset_attach(waitset.get(), condition.get(), 0);
  const auto give_up = std::chrono::steady_clock::now() + timeout;
  while (true) {
    void* samples[1] = {nullptr};
    dds_sample_info_t info;
    const dds_return_t n = dds_take(reader->get(), samples, &info, 1, 1);
    if (n > 0 && info.valid_data) {
      auto result = convert(*static_cast<const Wire*>(samples[0]));
      dds_return_loan(reader->get(), samples, n);
      return result;
    }
    if (n > 0) dds_return_loan(reader->get(), samples, n);
    const auto left = give_up - std::chrono::steady_clock::now();
    if (left <= std::chrono::steady_clock::duration::zero()) {
      return Error{
          static_cast<int>(StatusCode::kDeadlineExceeded),
          "no " + what + " from sherlockd within " + std::to_string(timeout.count()) + " ms"};
    }
    dds_waitset_wait(waitset.get(), nullptr, 0,
                     std::chrono::duration_cast<std::chrono::nanoseconds>(left).count());
  }
}

}  // namespace sherlock::client
