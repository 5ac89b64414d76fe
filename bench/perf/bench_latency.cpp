// Load-to-use latency of this machine by working-set size (docs/performance.md, session 7):
// which caches does the bond stage's per-step working set (≈ 4–7 MB on the §5 sample) fall
// out of? One pointer chase per size through a random cyclic permutation of 64-byte lines
// (each load's address is the previous load's value, so neither the out-of-order core nor the
// prefetchers can run ahead), timed over 2e7 loads after one warm-up lap; best of 3.
//   bench_latency [MAX_MB]        (default 64)
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <vector>

namespace {

constexpr std::size_t kLine = 64 / sizeof(std::size_t); // slots per cache line

// next[kLine·i] holds the slot of the line that follows line i in one random cycle
// through all lines (Sattolo's shuffle of the visiting order, seeded: the same cycle
// on every run).
std::vector<std::size_t> random_cycle(std::size_t lines) {
  std::vector<std::size_t> order(lines);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::mt19937_64 rng(12345);
  for (std::size_t i = lines - 1; i > 0; --i) {
    std::uniform_int_distribution<std::size_t> pick(0, i - 1);
    std::swap(order[i], order[pick(rng)]);
  }
  std::vector<std::size_t> next(lines * kLine, 0);
  for (std::size_t i = 0; i < lines; ++i) next[order[i] * kLine] = order[(i + 1) % lines] * kLine;
  return next;
}

} // namespace

int main(int argc, char** argv) {
  const double max_mb = argc > 1 ? std::atof(argv[1]) : 64.0;
  std::printf("KB,ns_per_load\n");
  std::size_t sink = 0;
  for (std::size_t kb = 32; static_cast<double>(kb) <= 1024.0 * max_mb; kb *= 2) {
    const std::size_t lines = kb * 1024 / 64;
    const std::vector<std::size_t> next = random_cycle(lines);
    std::size_t p = 0;
    for (std::size_t i = 0; i < lines; ++i) p = next[p]; // warm-up lap
    constexpr std::size_t kLoads = 20'000'000;
    double best = 1e30;
    for (int rep = 0; rep < 3; ++rep) {
      const auto t0 = std::chrono::steady_clock::now();
      for (std::size_t i = 0; i < kLoads; ++i) p = next[p];
      const auto t1 = std::chrono::steady_clock::now();
      best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / kLoads);
    }
    sink += p;
    std::printf("%zu,%.1f\n", kb, best);
  }
  std::fprintf(stderr, "sink %zu\n", sink); // keeps the chases from being optimised away
  return 0;
}
