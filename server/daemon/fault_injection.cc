#include "server/daemon/fault_injection.h"

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

namespace sherlock {
namespace {

class FaultInjection : public Annotator {
 public:
  explicit FaultInjection(const ParameterMap& params)
      : trigger_(params.GetString("trigger")),
        mode_(params.GetString("mode")),
        overrun_ms_(static_cast<int>(params.GetInt("overrun_ms"))) {}

  static const AnnotatorDescriptor& Descriptor() {
    static const AnnotatorDescriptor descriptor = [] {
      AnnotatorDescriptor d;
      d.name = "FaultInjection";
      d.doc = "test only (sherlockd --enable-test-faults): crashes, hangs or overruns on a trigger";
      d.kind = AnnotatorKind::kAnnotator;
      d.per_hypothesis = false;
      d.cost_ms = 0.01;
      d.parameters = {
          {"trigger", ParameterType::kString, std::string(), "file whose appearance fires it"},
          {"mode", ParameterType::kString, std::string("segfault"), "segfault, hang or overrun"},
          {"overrun_ms", ParameterType::kInt, int64_t{1000}, "sleep of mode overrun"},
      };
      return d;
    }();
    return descriptor;
  }

  Status Process(Cas&, const RunContext&) override {
    std::error_code ignored;
    if (trigger_.empty() || !std::filesystem::remove(trigger_, ignored)) return Status::Ok();
    std::fprintf(stderr, "FaultInjection: %s now\n", mode_.c_str());
    if (mode_ == "segfault") {
      std::raise(SIGSEGV);  // the same signal a wild pointer gives, without undefined behaviour
    } else if (mode_ == "hang") {
      while (true) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    } else if (mode_ == "overrun") {
      std::this_thread::sleep_for(std::chrono::milliseconds(overrun_ms_));
      std::ofstream(trigger_).flush();  // fires again next frame: a repeated overrun
    }
    return Status::Ok();
  }

 private:
  std::string trigger_;
  std::string mode_;
  int overrun_ms_;
};

}  // namespace

void RegisterFaultInjection(Registry& registry) { registry.Register<FaultInjection>(); }

}  // namespace sherlock
