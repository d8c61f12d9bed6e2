// sherlockd: the Sherlock perception daemon. Owns the continuous pipeline and the world model,
// answers queries over DDS, and publishes its health. Stops cleanly on SIGINT or SIGTERM.

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "annotators/register.h"
#include "server/common/paths.h"
#include "server/daemon/continuous_loop.h"
#include "server/daemon/daemon_config.h"
#include "server/daemon/perception_handler.h"
#include "server/daemon/source_factory.h"
#include "server/service/health_publisher.h"
#include "server/service/query_service.h"

namespace {

int Fail(const sherlock::Status& status) {
  std::fprintf(stderr, "sherlockd: %s\n", status.ToString().c_str());
  return 2;
}

std::string ReadFile(const std::string& path, sherlock::Status& status) {
  std::ifstream in(path);
  if (!in) {
    status = sherlock::NotFound("cannot open DDS config file '" + path + "'");
    return "";
  }
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sherlock;
  CLI::App app{"sherlockd: the Sherlock perception daemon"};
  std::string config_path;
  int domain = -1;
  app.add_option("--config", config_path, "daemon config (YAML); default: every default value");
  app.add_option("--domain", domain, "DDS domain, overriding the config")
      ->check(CLI::Range(0, 229));
  CLI11_PARSE(app, argc, argv);

  // Block the stop signals in every thread; the main thread waits for them.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  auto config =
      config_path.empty() ? ParseDaemonConfig("", "<defaults>") : LoadDaemonConfig(config_path);
  if (!config.ok()) return Fail(config.status());
  if (domain >= 0) config->dds.domain = domain;

  auto spec = LoadPipelineSpec(PipelinePath(config->pipeline));
  if (!spec.ok()) return Fail(spec.status());
  auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
  if (!pipeline.ok()) return Fail(pipeline.status());
  auto source = MakeSource(config->source);
  if (!source.ok()) return Fail(source.status().WithContext("source"));
  const std::string source_name = (*source)->Describe();

  std::string dds_xml;
  if (!config->dds.config_file.empty()) {
    Status s;
    dds_xml = ReadFile(config->dds.config_file, s);
    if (!s.ok()) return Fail(s);
  }

  Executor loop_executor(2);
  ContinuousLoop loop(std::move(source).value(), *pipeline, loop_executor, config->rate_hz,
                      config->annotator_timeout_ms, nullptr);
  PerceptionHandler handler(loop);
  QueryServiceOptions service_options;
  service_options.domain_id = static_cast<uint32_t>(config->dds.domain);
  service_options.dds_config_xml = dds_xml;
  service_options.workers = config->queries.workers;
  service_options.max_queued = static_cast<size_t>(config->queries.max_queued);
  service_options.default_deadline_ms = config->queries.default_deadline_ms;
  auto service = QueryService::Create(service_options, &handler);
  if (!service.ok()) return Fail(service.status());
  auto health = HealthPublisher::Create((*service)->participant(), [&] {
    const LoopStats l = loop.stats();
    const QueryServiceStats q = (*service)->stats();
    HealthReport r;
    r.loop_rate_hz = l.achieved_rate_hz;
    r.target_rate_hz = l.target_rate_hz;
    r.frames_skipped = l.skipped;
    r.queue_depth = q.queued;
    r.source_state = l.source_state;
    r.latest_frame_age_s = l.latest_frame_age_s;
    r.median_ms = l.median_ms;
    return r;
  });
  if (!health.ok()) return Fail(health.status());
  loop.Start();
  std::fprintf(stderr, "sherlockd: serving on DDS domain %d; source %s; pipeline '%s' at %.1f Hz\n",
               config->dds.domain, source_name.c_str(), pipeline->name().c_str(), config->rate_hz);

  int signal = 0;
  sigwait(&stop_signals, &signal);
  std::fprintf(stderr, "sherlockd: %s received, stopping\n",
               signal == SIGINT ? "SIGINT" : "SIGTERM");
  // Order: stop taking queries (those in flight finish or are cancelled), then the loop, then DDS.
  health->reset();
  service->reset();
  loop.Stop();
  std::fprintf(stderr, "sherlockd: stopped\n");
  return 0;
}
