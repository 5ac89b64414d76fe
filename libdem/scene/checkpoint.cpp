#include "libdem/scene/checkpoint.hpp"

#include "libdem/core/error.hpp"
#include "libdem/core/output.hpp"

#include <cmath>
#include <cstdio>
#include <csignal>
#include <signal.h>

namespace dem {
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

// The solver records whose values must be finite for the state to be usable
// (a NaN position would otherwise only show up as an "unstable" stop later).
bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

} // namespace

void put_checkpoint_records(Snapshot& snap, const std::string& config_hash, const RunProgress& progress) {
  snap.put_text("checkpoint_format", kCheckpointFormat);
  snap.put("checkpoint_version", std::vector<std::int64_t>{kCheckpointVersion});
  snap.put_text("config_hash", config_hash);
  snap.put_text("history_csv", progress.history_csv);
  snap.put_text("last_good_snapshot", progress.last_good_snapshot);
}

RunProgress decode_checkpoint(const std::string& bytes, const std::string& file, const std::string& config_hash,
                              Solver& solver) {
  const Snapshot snap = Snapshot::decode(bytes, file);
  if (!snap.has("checkpoint_format") || snap.text("checkpoint_format") != kCheckpointFormat)
    throw FileFormatError(file, "not a dem2d checkpoint (a snapshot without the checkpoint records)");
  const auto& version = snap.i64("checkpoint_version", 1);
  if (version[0] != kCheckpointVersion)
    throw FileFormatError(file, "checkpoint format version " + std::to_string(version[0]) +
                                    " is not supported (this tool reads version " + std::to_string(kCheckpointVersion) +
                                    ")");
  if (snap.text("config_hash") != config_hash)
    throw FileFormatError(file, "checkpoint belongs to another config (hash " + snap.text("config_hash") +
                                    ", the run directory's config.yaml has " + config_hash + ")");
  const std::size_t n3 = 3 * solver.particle_count();
  for (int k = 0;; ++k) {
    const std::string name = "derivative_" + std::to_string(k);
    if (!snap.has(name)) break;
    if (!all_finite(snap.f64(name, n3))) throw FileFormatError(file, "checkpoint record '" + name + "' is not finite");
  }
  for (const char* name : {"time", "reference_pose", "interaction_force", "pair_spring", "energy"})
    if (!all_finite(snap.f64(name))) throw FileFormatError(file, std::string("checkpoint record '") + name + "' is not finite");
  RunProgress progress;
  progress.history_csv = snap.text("history_csv");
  progress.last_good_snapshot = snap.text("last_good_snapshot");
  if (progress.history_csv.empty() || progress.history_csv.back() != '\n')
    throw FileFormatError(file, "checkpoint history is empty or cut in the middle of a row");
  (void)Snapshot::decode(progress.last_good_snapshot, file + " (last good snapshot)");
  // The run continues with its config's time step (the config hash pins it,
  // but a checkpoint can be edited and re-checksummed).
  const double dt = snap.f64("time", 3)[1], dt_config = solver.time_step();
  if (!(std::abs(dt - dt_config) <= 1e-12 * dt_config)) {
    char why[160];
    std::snprintf(why, sizeof why, "snapshot time step %.6g s differs from the config's %.6g s", dt, dt_config);
    throw FileFormatError(file, why);
  }
  solver.load_state(snap);
  return progress;
}

RunProgress read_checkpoint(const std::string& path, const std::string& config_hash, Solver& solver) {
  return decode_checkpoint(read_file(path), path, config_hash, solver);
}

void install_stop_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0; // no SA_RESTART needed: the loop does no blocking calls
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int stop_signal() { return static_cast<int>(g_stop_signal); }
void clear_stop_signal() { g_stop_signal = 0; }

} // namespace dem
