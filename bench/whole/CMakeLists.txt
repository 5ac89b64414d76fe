# A whole strain-driven test timed in segments (start, before and after the
# peak): issue 9 §5's steps-per-second targets in the real test's own states.
add_executable(bench_whole bench_whole.cpp)
target_link_libraries(bench_whole PRIVATE dem dem_warnings)
