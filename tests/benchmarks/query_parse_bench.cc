// Parsing the paper's queries (the table tests/engine/query/paper_examples.cc), one benchmark per
// query, plus printing their canonical form. Read the medians:
//   query_parse_bench --benchmark_repetitions=20 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "engine/query/parser.h"
#include "engine/query/printer.h"
#include "tests/engine/query/examples.h"

namespace {

using sherlock::query::Parse;
using sherlock::query::Print;
using sherlock::query::Query;

void ParseQuery(benchmark::State& state, const std::string& text) {
  for (auto _ : state) {
    auto query = Parse(text);
    benchmark::DoNotOptimize(query);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

void PrintQuery(benchmark::State& state, const Query& query) {
  for (auto _ : state) {
    std::string text = Print(query);
    benchmark::DoNotOptimize(text);
  }
}

}  // namespace

int main(int argc, char** argv) {
  for (const auto& example : sherlock::query::testing::PaperExamples()) {
    const auto parsed = Parse(example.text);
    if (!parsed.ok()) std::abort();  // the tests say every paper query parses
    benchmark::RegisterBenchmark(("Parse/" + example.name).c_str(), ParseQuery, example.text);
    benchmark::RegisterBenchmark(("Print/" + example.name).c_str(), PrintQuery, *parsed);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
