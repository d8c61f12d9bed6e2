# Benchmarks (SHERLOCK_BUILD_BENCHMARKS=ON). Run one with repetitions and read the medians, e.g.
#   query_parse_bench --benchmark_repetitions=20 --benchmark_report_aggregates_only=true
find_package(benchmark REQUIRED)

add_executable(query_parse_bench query_parse_bench.cc
               ${PROJECT_SOURCE_DIR}/tests/engine/query/paper_examples.cc)
target_link_libraries(query_parse_bench PRIVATE sherlock::query benchmark::benchmark)
