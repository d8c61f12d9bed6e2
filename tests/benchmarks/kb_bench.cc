// The knowledge base's speed targets, each against a baseline in the same run:
//   load a generated OWL file of 10,000 classes     < 1 s     (baseline: raptor2's parse alone)
//   one subsumption check after load                 < 100 ns  (baseline: walking up the
//                                                               direct superclasses)
//   planning a query                                 < 1 ms    (baseline: parsing it)
//   parse plus match of a detect against 1,000 objects < 100 us (baseline: a hand-written loop
//                                                               comparing colour words)
// After the run the median CPU time of each and the ratios are printed (CPU time, because the
// build machine is shared and wall time there includes waiting for a core). Seeded randomness
// only.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <random>

#include "annotators/register.h"
#include "engine/query/parser.h"
#include "kb/knowledge_base.h"
#include "kb/matching/matcher.h"
#include "kb/ontology/owl_loader.h"
#include "kb/ontology/rdf_reader.h"
#include "kb/planning/planner.h"

namespace {

using namespace sherlock;
using namespace sherlock::kb;

constexpr int kClasses = 10000;

// A class tree of 10,000 classes in Turtle (each below a random earlier one, every tenth with a
// second parent and a visual restriction), written once.
const std::string& GeneratedOntology() {
  static const std::string path = [] {
    const std::string file = "/tmp/sherlock_kb_bench_10k.ttl";
    std::ofstream out(file);
    out << "@prefix : <http://example.org/generated#> .\n"
           "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
           "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
           "<http://example.org/generated> a owl:Ontology .\n"
           ":hasVisualProperty a owl:ObjectProperty .\n"
           ":C0 a owl:Class .\n";
    std::mt19937 rng(42);
    for (int i = 1; i < kClasses; ++i) {
      std::uniform_int_distribution<int> parent(std::max(0, i - 200), i - 1);
      out << ":C" << i << " a owl:Class ; rdfs:label \"class " << i << "\" ; rdfs:subClassOf :C"
          << parent(rng);
      if (i % 10 == 0) {
        out << " , :C" << parent(rng) << " ;\n  rdfs:subClassOf [ a owl:Restriction ; "
            << "owl:onProperty :hasVisualProperty ; owl:someValuesFrom :C" << parent(rng) << " ]";
      }
      out << " .\n";
    }
    return file;
  }();
  return path;
}

const Ontology& Loaded() {
  static const Ontology* o = new Ontology(LoadOntology({GeneratedOntology()}).value());
  return *o;
}

const KnowledgeBase& Kb() {
  static const KnowledgeBase* kb =
      new KnowledgeBase(KnowledgeBase::Load(&BuiltinRegistry()).value());
  return *kb;
}

void BM_Load10kClasses(benchmark::State& state) {
  for (auto _ : state) {
    auto o = LoadOntology({GeneratedOntology()});
    if (!o.ok() || !o->warnings().empty()) state.SkipWithError("load failed");
    benchmark::DoNotOptimize(o);
  }
}
BENCHMARK(BM_Load10kClasses)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Baseline_RaptorParse10kClasses(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(ReadRdfFile(GeneratedOntology(), 0));
}
BENCHMARK(BM_Baseline_RaptorParse10kClasses)->Unit(benchmark::kMillisecond)->Iterations(3);

std::vector<std::pair<ClassId, ClassId>> RandomPairs() {
  std::mt19937 rng(7);
  std::uniform_int_distribution<ClassId> id(1, kClasses);
  std::vector<std::pair<ClassId, ClassId>> pairs(4096);
  for (auto& p : pairs) p = {id(rng), id(rng) / 8};  // supers skewed towards the top
  return pairs;
}

void BM_SubsumptionCheck(benchmark::State& state) {
  const Ontology& o = Loaded();
  const auto pairs = RandomPairs();
  size_t i = 0, yes = 0;
  for (auto _ : state) {
    const auto& [sub, super] = pairs[i++ & 4095];
    yes += o.IsSubClassOf(sub, super);
  }
  benchmark::DoNotOptimize(yes);
}
BENCHMARK(BM_SubsumptionCheck)->Unit(benchmark::kNanosecond);

// Depth-first search up the direct superclasses, as a reasoner without a closure would.
bool WalkUp(const Ontology& o, ClassId sub, ClassId super, std::vector<char>& seen) {
  std::fill(seen.begin(), seen.end(), 0);
  std::vector<ClassId> stack{sub};
  while (!stack.empty()) {
    const ClassId c = stack.back();
    stack.pop_back();
    if (c == super) return true;
    if (seen[c]) continue;
    seen[c] = 1;
    for (ClassId s : o.Class(c).direct_supers) stack.push_back(s);
  }
  return false;
}

void BM_Baseline_SubsumptionByWalkingUp(benchmark::State& state) {
  const Ontology& o = Loaded();
  const auto pairs = RandomPairs();
  std::vector<char> seen(o.class_count());
  size_t i = 0, yes = 0;
  for (auto _ : state) {
    const auto& [sub, super] = pairs[i++ & 4095];
    yes += WalkUp(o, sub, super, seen);
  }
  benchmark::DoNotOptimize(yes);
}
BENCHMARK(BM_Baseline_SubsumptionByWalkingUp)->Unit(benchmark::kNanosecond);

const char kPlanQuery[] =
    "(detect (an object (color red) (shape round) (location 'counter_top') (type 'Food')))";

void BM_PlanQuery(benchmark::State& state) {
  const Planner planner(BuiltinRegistry(), Kb(),
                        RobotDescription{"pr2", {"depth", "color", "localization"}});
  const PipelineSpec empty{"empty", {}};
  for (auto _ : state) {
    auto q = query::Parse(kPlanQuery);
    auto plan = planner.PlanQuery(*q, empty);
    if (!plan.ok()) state.SkipWithError(plan.status().message().c_str());
    benchmark::DoNotOptimize(plan);
  }
}
BENCHMARK(BM_PlanQuery)->Unit(benchmark::kMicrosecond);

void BM_Baseline_ParseQuery(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(query::Parse(kPlanQuery));
}
BENCHMARK(BM_Baseline_ParseQuery)->Unit(benchmark::kMicrosecond);

std::vector<CandidateObject> Objects() {
  static const char* kClassNames[] = {"KnusperHonig", "WhitePlate",        "RedMug",
                                      "Pot",          "BlueSpoon",         "JuiceCarton",
                                      "Bowl",         "MondaminPancakeMix"};
  static const char* kColors[] = {"green", "white", "red", "blue", "yellow", "black"};
  static const char* kShapes[] = {"box", "round", "flat", "cylinder"};
  std::mt19937 rng(11);
  std::vector<CandidateObject> out(1000);
  for (size_t i = 0; i < out.size(); ++i) {
    CandidateObject& o = out[i];
    o.id = "obj-" + std::to_string(i);
    o.class_name = kClassNames[rng() % 8];
    o.symbols["color"] = {{kColors[rng() % 6], 0.8}, {kColors[rng() % 6], 0.2}};
    o.symbols["shape"] = {{kShapes[rng() % 4], 0.9}};
    o.quantities["capacity"] = 0.0001 * static_cast<double>(rng() % 50);
  }
  return out;
}

const char kDetect[] =
    "(detect (an object (type 'Food') (color green) (shape box) (capacity (>= 0.5 l))))";

void BM_ParseAndMatch1000(benchmark::State& state) {
  const Matcher matcher(Kb());
  const auto objects = Objects();
  size_t found = 0;
  for (auto _ : state) {
    auto q = query::Parse(kDetect);
    auto r = matcher.Match(std::get<query::DetectQuery>(q->body).description, objects);
    found = r->matches.size();
    benchmark::DoNotOptimize(r);
  }
  state.counters["matches"] = static_cast<double>(found);
}
BENCHMARK(BM_ParseAndMatch1000)->Unit(benchmark::kMicrosecond);

void BM_Baseline_HandWrittenColorFilter1000(benchmark::State& state) {
  const auto objects = Objects();
  for (auto _ : state) {
    size_t n = 0;
    for (const auto& o : objects) {
      const ScoredValue* c = o.Best("color");
      n += c != nullptr && c->value == "green";
    }
    benchmark::DoNotOptimize(n);
  }
}
BENCHMARK(BM_Baseline_HandWrittenColorFilter1000)->Unit(benchmark::kMicrosecond);

// Keeps the real time per iteration of every run, in nanoseconds, for the ratios.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.iterations == 0) continue;
      ns_[run.run_name.function_name].push_back(run.GetAdjustedCPUTime() * ToNs(run.time_unit));
    }
  }
  double Median(const std::string& name) const {
    auto it = ns_.find(name);
    if (it == ns_.end() || it->second.empty()) return 0;
    auto v = it->second;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  }

 private:
  static double ToNs(benchmark::TimeUnit unit) {
    switch (unit) {
      case benchmark::kSecond:
        return 1e9;
      case benchmark::kMillisecond:
        return 1e6;
      case benchmark::kMicrosecond:
        return 1e3;
      default:
        return 1;
    }
  }
  std::map<std::string, std::vector<double>> ns_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto line = [&](const char* what, const char* name, const char* baseline, double target_ns,
                        const char* unit, double scale) {
    const double t = reporter.Median(name), b = reporter.Median(baseline);
    if (t == 0) return;
    std::printf("%-38s %10.3f %s (target < %g %s: %s), %.3gx the baseline %s\n", what, t / scale,
                unit, target_ns / scale, unit, t < target_ns ? "met" : "MISSED",
                b > 0 ? t / b : 0.0, baseline);
  };
  std::printf("\nmedian CPU times (CPU, not wall: this machine is shared):\n");
  line("load 10,000 classes", "BM_Load10kClasses", "BM_Baseline_RaptorParse10kClasses", 1e9, "ms",
       1e6);
  line("subsumption check", "BM_SubsumptionCheck", "BM_Baseline_SubsumptionByWalkingUp", 100, "ns",
       1);
  line("plan a query (parse + plan)", "BM_PlanQuery", "BM_Baseline_ParseQuery", 1e6, "us", 1e3);
  line("parse + match against 1,000 objects", "BM_ParseAndMatch1000",
       "BM_Baseline_HandWrittenColorFilter1000", 1e5, "us", 1e3);
  return 0;
}
