# Benchmarks (SHERLOCK_BUILD_BENCHMARKS=ON). Run one with repetitions and read the medians, e.g.
#   query_parse_bench --benchmark_repetitions=20 --benchmark_report_aggregates_only=true
find_package(benchmark REQUIRED)

add_executable(query_parse_bench query_parse_bench.cc
               ${PROJECT_SOURCE_DIR}/tests/engine/query/paper_examples.cc)
target_link_libraries(query_parse_bench PRIVATE sherlock::query benchmark::benchmark)

# The continuous pipeline against the textbook PCL table-top pipeline on the mOSD frames:
#   continuous_pipeline_bench   (prints both medians per frame and their ratio at the end)
find_package(PCL 1.13 REQUIRED COMPONENTS common filters segmentation sample_consensus surface
                                          search kdtree)
add_executable(continuous_pipeline_bench continuous_pipeline_bench.cc textbook_pcl_pipeline.cc)
sherlock_warnings(continuous_pipeline_bench)
target_include_directories(continuous_pipeline_bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(continuous_pipeline_bench PRIVATE sherlock::annotators benchmark::benchmark
                      pcl_common pcl_filters pcl_segmentation pcl_sample_consensus pcl_surface
                      pcl_search pcl_kdtree)
target_compile_definitions(continuous_pipeline_bench PRIVATE
  SHERLOCK_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data" SHERLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Frame sources against same-run baselines (renderer vs naive ray casting and the 50 ms budget,
# PCD loading vs bare PCL, recording reading vs raw bytes):
#   frames_in_bench --benchmark_repetitions=5
add_executable(frames_in_bench frames_in_bench.cc)
sherlock_warnings(frames_in_bench)
target_include_directories(frames_in_bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(frames_in_bench PRIVATE sherlock::engine benchmark::benchmark pcl_common
                                              pcl_io)
target_compile_definitions(frames_in_bench PRIVATE
  SHERLOCK_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

# The belief state's consumers for 50 hypotheses against 10,000 objects (target < 2 ms), against
# a scan of every object in the same run:
#   belief_consumers_bench --benchmark_repetitions=5
add_executable(belief_consumers_bench belief_consumers_bench.cc)
sherlock_warnings(belief_consumers_bench)
target_link_libraries(belief_consumers_bench PRIVATE sherlock::belief benchmark::benchmark)

# The second colour and shape experts' cost per frame (25-object paper episode) next to Color and
# Shape in the same run:
#   second_experts_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
add_executable(second_experts_bench second_experts_bench.cc)
sherlock_warnings(second_experts_bench)
target_link_libraries(second_experts_bench PRIVATE sherlock::belief sherlock::annotators
                                                   benchmark::benchmark)
target_compile_definitions(second_experts_bench PRIVATE SHERLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The knowledge base: loading 10,000 classes, subsumption, planning, parse + match of 1,000
# objects, each against a same-run baseline; medians and ratios printed at the end:
#   kb_bench --benchmark_repetitions=5
add_executable(kb_bench kb_bench.cc)
sherlock_warnings(kb_bench)
target_link_libraries(kb_bench PRIVATE sherlock::kb sherlock::annotators benchmark::benchmark)

# sherlockd's acceptance figures against same-run baselines (ddsperf round trip, /bin/true start):
# detect latency, one-shot CLI, 8-client throughput, RSS at 30 Hz VGA:
#   service_bench [latency] [cli] [throughput] [rss]
add_executable(service_bench service_bench.cc)
sherlock_warnings(service_bench)
target_link_libraries(service_bench PRIVATE sherlock::client sherlock::dds Threads::Threads)
target_compile_definitions(service_bench PRIVATE SHERLOCK_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(service_bench sherlockd sherlock)

# Soak: continuous pipeline + steady query load; RSS, loop rate and query latency per minute:
#   soak_bench [--minutes 3] [--sample-s 60] [--qps 5]     an hour: --minutes 60
add_executable(soak_bench soak_bench.cc)
sherlock_warnings(soak_bench)
target_link_libraries(soak_bench PRIVATE sherlock::client Threads::Threads)
target_compile_definitions(soak_bench PRIVATE SHERLOCK_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(soak_bench sherlockd)

# Each task-specific expert's cost per hypothesis next to the Geometry annotator (same run):
#   experts_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
add_executable(experts_bench experts_bench.cc)
sherlock_warnings(experts_bench)
target_link_libraries(experts_bench PRIVATE sherlock::annotators benchmark::benchmark)
target_compile_definitions(experts_bench PRIVATE SHERLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
