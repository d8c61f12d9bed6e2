#pragma once

// The private state of sherlock::client::Client, shared by the library's .cc files.

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <thread>

#include "client/dds/entity.h"
#include "client/dds/topics.h"
#include "sherlock.h"  // generated from idl/sherlock.idl
#include "sherlock/client.h"

namespace sherlock::client {

/// A query waiting for its final answer.
struct Pending {
  std::function<void(const ObjectAnswer&)> on_object;
  std::function<void(const QueryResult&)> on_done;
  QueryResult result;
  std::chrono::steady_clock::time_point deadline;
  std::chrono::milliseconds timeout{0};
};

struct Client::Impl {
  std::string client_id;
  dds::Entity participant;
  dds::Entity query_topic, answer_topic;
  dds::Endpoint query_writer, answer_reader;
  dds::Entity waitset, guard, read_condition;
  std::thread reader_thread;
  std::atomic<bool> stopping{false};
  std::atomic<uint64_t> next_query_id{1};
  std::mutex mu;
  std::map<uint64_t, Pending> pending;  // by query id

  void ReadLoop();
  void Deliver(const sherlock_wire_Answer& answer);
  void ExpireOverdue();
};

}  // namespace sherlock::client
