#pragma once
// Checkpoint and restart of dem-solve (docs/robustness.md).
//
// A checkpoint is a snapshot file (snapshot.hpp) holding the solver's whole
// state (Solver::save_state) plus what the run loop needs to continue as if
// it had never stopped: the history text so far and the last good snapshot
// (written if the run later turns unstable). It is `RUN_DIR/checkpoint.dsnap`,
// written atomically, replaced by every newer checkpoint and removed when the
// run finishes, so a finished run's files do not depend on when (in wall time)
// checkpoints happened. Records on top of the solver's:
//
//   checkpoint_format  text   "dem2d-checkpoint"
//   checkpoint_version i64[1] 1
//   config_hash        text   hash of the run's resolved config.yaml
//   history_csv        text   history.csv as it stood at this step
//   last_good_snapshot text   bytes of the last good snapshot
//
// Signals: SIGINT and SIGTERM only set a flag (async-signal-safe); the run
// loop polls it at the next step boundary, writes a checkpoint and exits with
// ExitCode::interrupted.
#include "libdem/io/snapshot.hpp"
#include "libdem/solver/solver.hpp"

#include <string>

namespace dem {

inline constexpr const char* kCheckpointFormat = "dem2d-checkpoint";
inline constexpr std::int64_t kCheckpointVersion = 1;
inline constexpr const char* kCheckpointFile = "checkpoint.dsnap";

// What the run loop keeps besides the solver state.
struct RunProgress {
  std::string history_csv;
  std::string last_good_snapshot;
};

// Adds the checkpoint records to `snap`, which already holds the provenance
// and the solver's state.
void put_checkpoint_records(Snapshot& snap, const std::string& config_hash, const RunProgress& progress);

// Reads `path`, checks that it is a checkpoint of this run (format, version,
// config hash), that every floating-point state record is finite and that the
// stored last good snapshot is itself a valid snapshot, then restores the
// solver from it. Throws FileFormatError naming the file.
RunProgress read_checkpoint(const std::string& path, const std::string& config_hash, Solver& solver);
// The same on bytes already in memory (tests, fuzzing).
RunProgress decode_checkpoint(const std::string& bytes, const std::string& file, const std::string& config_hash,
                              Solver& solver);

// SIGINT / SIGTERM → a flag. Installing is idempotent.
void install_stop_signal_handlers();
// 0 if no stop was requested, else the signal number.
int stop_signal();
// Forget a request (tests).
void clear_stop_signal();

} // namespace dem
