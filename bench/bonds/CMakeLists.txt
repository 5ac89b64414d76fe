# Interface-bond update throughput (docs/bonds.md, "Benchmark").
add_executable(bench_bonds bench_bonds.cpp)
target_link_libraries(bench_bonds PRIVATE dem dem_warnings)
# The bond stage of a real scene (from a snapshot), CPU time (docs/bonds.md).
add_executable(bench_bonds_replay bench_bonds_replay.cpp)
target_link_libraries(bench_bonds_replay PRIVATE dem dem_warnings)
