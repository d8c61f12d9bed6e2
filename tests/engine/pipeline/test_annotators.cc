#include "test_annotators.h"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "engine/cas/cas.h"

namespace sherlock::testing {

std::atomic<int> constructions{0};
std::atomic<bool> sleeper_was_stopped{false};
std::atomic<bool> sleeper_returns_at_once{false};
std::atomic<int> sleeper_starts{0};

namespace {

struct Barrier {
  std::mutex mu;
  std::condition_variable cv;
  int arrived = 0;
} barrier;

class Generator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor() {
    static const AnnotatorDescriptor d{
        .name = "Generator",
        .kind = AnnotatorKind::kHypothesisGenerator,
        .parameters = {{"count", ParameterType::kInt, int64_t{3}, "hypotheses to add"}}};
    return d;
  }
  explicit Generator(const ParameterMap& p) : count_(p.GetInt("count")) { ++constructions; }
  Status Process(Cas& cas, const RunContext&) override {
    for (int64_t i = 0; i < count_; ++i) cas.AddHypothesis({static_cast<int32_t>(i)});
    return Status::Ok();
  }

 private:
  int64_t count_;
};

template <typename Mark>
class Marker final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor() {
    static const AnnotatorDescriptor d{
        .name = std::string("Marker") + (std::is_same_v<Mark, MarkX> ? "X" : "Y"),
        .outputs = {{std::string(Mark::kTypeName), false, {}}}};
    return d;
  }
  explicit Marker(const ParameterMap&) { ++constructions; }
  Status Process(Cas& cas, const RunContext&) override {
    for (auto& h : cas.hypotheses()) {
      Mark m;
      m.by = Descriptor().name + "#" + std::to_string(h.id());
      h.Add(m);
    }
    return Status::Ok();
  }
};

class NeedsX final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor() {
    static const AnnotatorDescriptor d{.name = "NeedsX",
                                       .input_annotations = {"TestMarkX"},
                                       .outputs = {{"TestMarkY", false, {}}}};
    return d;
  }
  explicit NeedsX(const ParameterMap&) { ++constructions; }
  Status Process(Cas& cas, const RunContext&) override {
    for (auto& h : cas.hypotheses()) {
      if (h.Get<MarkX>() == nullptr) return Internal("NeedsX ran before TestMarkX was there");
      MarkY m;
      m.by = "NeedsX";
      h.Add(m);
    }
    return Status::Ok();
  }
};

class Thrower final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor() {
    static const AnnotatorDescriptor d{.name = "Thrower", .outputs = {{"TestMarkY", false, {}}}};
    return d;
  }
  explicit Thrower(const ParameterMap&) { ++constructions; }
  Status Process(Cas&, const RunContext&) override { throw std::runtime_error("boom"); }
};

// Sleeps 10 s unless told to stop (or sleeper_returns_at_once): what Sleeper and
// SleepingGenerator do.
Status SleepUntilStopped(const RunContext& context, const std::string& name) {
  sleeper_was_stopped = false;
  ++sleeper_starts;
  if (sleeper_returns_at_once) return Status::Ok();
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < give_up) {
    if (context.stop.stop_requested()) {
      sleeper_was_stopped = true;
      return Cancelled(name + ": told to stop");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return Status::Ok();
}

class Sleeper final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor() {
    static const AnnotatorDescriptor d{.name = "Sleeper", .per_hypothesis = false};
    return d;
  }
  explicit Sleeper(const ParameterMap&) { ++constructions; }
  Status Process(Cas&, const RunContext& context) override {
    return SleepUntilStopped(context, "Sleeper");
  }
};

// A hypothesis generator that adds one hypothesis, then sleeps as Sleeper does: one cut short
// leaves a frame with fewer hypotheses than there are objects.
class SleepingGenerator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor() {
    static const AnnotatorDescriptor d{.name = "SleepingGenerator",
                                       .kind = AnnotatorKind::kHypothesisGenerator};
    return d;
  }
  explicit SleepingGenerator(const ParameterMap&) { ++constructions; }
  Status Process(Cas& cas, const RunContext& context) override {
    cas.AddHypothesis({0});
    return SleepUntilStopped(context, "SleepingGenerator");
  }
};

template <int kRole>
class BarrierAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor() {
    static const AnnotatorDescriptor d{.name = kRole == 0 ? "BarrierX" : "BarrierY",
                                       .per_hypothesis = false};
    return d;
  }
  explicit BarrierAnnotator(const ParameterMap&) { ++constructions; }
  Status Process(Cas&, const RunContext&) override {
    std::unique_lock lock(barrier.mu);
    ++barrier.arrived;
    barrier.cv.notify_all();
    if (!barrier.cv.wait_for(lock, std::chrono::seconds(5), [] { return barrier.arrived >= 2; })) {
      return DeadlineExceeded(Descriptor().name + ": the other annotator never arrived");
    }
    return Status::Ok();
  }
};

class FrameLevel final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor() {
    static const AnnotatorDescriptor d{
        .name = "FrameLevel",
        .per_hypothesis = false,
        .outputs = {{"test_view", true, {}}},
        .parameters = {{"scale", ParameterType::kDouble, 1.0, "x"},
                       {"label", ParameterType::kString, std::string("a"), "y"}}};
    return d;
  }
  explicit FrameLevel(const ParameterMap& p) : scale_(p.GetDouble("scale")) { ++constructions; }
  Status Process(Cas& cas, const RunContext&) override {
    cas.SetView<double>("test_view", std::make_shared<const double>(scale_));
    return Status::Ok();
  }

 private:
  double scale_;
};

}  // namespace

void ResetBarrier() {
  std::lock_guard lock(barrier.mu);
  barrier.arrived = 0;
}

const Registry& TestRegistry() {
  static const Registry* const registry = [] {
    TypeSystem::Global().RegisterAnnotation({"TestMarkX", "test", {{"by", "string", "", ""}}});
    TypeSystem::Global().RegisterAnnotation({"TestMarkY", "test", {{"by", "string", "", ""}}});
    TypeSystem::Global().RegisterView({"test_view", "test", false, nullptr});
    auto* r = new Registry();
    r->Register<Generator>();
    r->Register<Marker<MarkX>>();
    r->Register<Marker<MarkY>>();
    r->Register<NeedsX>();
    r->Register<Thrower>();
    r->Register<Sleeper>();
    r->Register<SleepingGenerator>();
    r->Register<BarrierAnnotator<0>>();
    r->Register<BarrierAnnotator<1>>();
    r->Register<FrameLevel>();
    return r;
  }();
  return *registry;
}

}  // namespace sherlock::testing
