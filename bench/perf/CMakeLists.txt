# Performance benchmarks of issue 9 (not timed tests): bench_perf prints CSV
# rows; results for this machine are kept in bench/perf/results.csv.
add_executable(bench_perf bench_perf.cpp)
target_link_libraries(bench_perf PRIVATE dem dem_warnings)
# Memory throughput by working-set size (docs/performance.md, session 6).
add_executable(bench_stream bench_stream.cpp)
target_link_libraries(bench_stream PRIVATE dem_warnings)
# Load-to-use latency by working-set size (docs/performance.md, session 7).
add_executable(bench_latency bench_latency.cpp)
target_link_libraries(bench_latency PRIVATE dem_warnings)
