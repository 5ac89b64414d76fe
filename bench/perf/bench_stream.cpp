// Memory throughput of this machine for working sets of 1 … 64 MB (docs/performance.md,
// session 6): how long would the bond stage take if it were bound by the bytes it moves?
// For each size, the best of 50 passes of a read-modify-write sweep a[i] = a[i]·c over
// one array (every byte read and written once), as GB/s counting both directions.
//   bench_stream [MAX_MB]        (default 64)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  const std::size_t max_mb = argc > 1 ? static_cast<std::size_t>(std::atol(argv[1])) : 64;
  std::printf("MB,read_write_GB_per_s,us_per_pass\n");
  double checksum = 0.0;
  for (std::size_t mb = 1; mb <= max_mb; mb *= 2) {
    std::vector<double> a(mb * 1024 * 1024 / sizeof(double), 1.0);
    double best = 1e30;
    for (int pass = 0; pass < 50; ++pass) {
      const auto t0 = std::chrono::steady_clock::now();
      for (double& v : a) v *= 1.0000001;
      const auto t1 = std::chrono::steady_clock::now();
      best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
    }
    checksum += a[a.size() / 2];
    std::printf("%zu,%.1f,%.0f\n", mb, 2.0 * static_cast<double>(mb) / 1024.0 / best, best * 1e6);
  }
  std::fprintf(stderr, "checksum %.6f\n", checksum); // keeps the sweeps from being optimised away
  return 0;
}
