#pragma once
// The checks the run loop makes at every history row (docs/solver.md,
// docs/time-to-solution.md):
//   - the energy ledger: a balance error beyond stability.energy_tolerance of
//     the energy put in and taken out is reported once on stderr (and in
//     status.txt at the end), or stops the run as unstable
//     (stability.energy_action = stop);
//   - the quasi-static regime: once past the loading ramp, while the scene is
//     loaded quasi-statically, a fluctuating kinetic energy above
//     quasi_static.kinetic_limit of the stored elastic energy means the run
//     has left its regime: said once (stderr, history.csv, status.txt) or the
//     run stops (quasi_static.action = stop).
#include "libdem/scene/scene_config.hpp"
#include "libdem/scene/uniaxial_test.hpp"
#include "libdem/solver/solver.hpp"

#include <string>

namespace dem {

// |error| / scale of the energy ledger (infinite for a non-zero error at
// zero scale, NaN for a NaN error).
double energy_balance_relative(double error, double scale);

// The line status.txt adds when a finished run's energy balance error is
// more than `tolerance` of `scale` (Solver::energy_scale): the run is not to
// be trusted (time step too large for the scene, or a mechanism). Empty when
// within the tolerance or when the tolerance is 0.
std::string energy_balance_warning(double error, double scale, double tolerance);

// What a check says at a history row.
struct CheckVerdict {
  enum class Kind { none, warn, stop } kind = Kind::none;
  std::string message; // warn: the text to report; stop: why the run stops
};

class LedgerCheck {
public:
  explicit LedgerCheck(const SceneConfig& cfg) : tolerance_(cfg.energy_tolerance), action_(cfg.energy_action) {}
  // At the history row of `step`; `final_row`: the last row of the run (the
  // end of the run reports it in status.txt instead). Warns once.
  CheckVerdict at_row(const Solver& s, std::size_t step, bool final_row);

private:
  double tolerance_ = 0.0;
  LimitAction action_ = LimitAction::warn;
  bool warned_ = false;
};

class QuasiStaticCheck {
public:
  explicit QuasiStaticCheck(const SceneConfig& cfg);
  // At the history row of `step` (uniaxial: the test's monitor, or null).
  // Speaks once; the warning text ends with a newline.
  CheckVerdict at_row(const Solver& s, const UniaxialMonitor* uniaxial, std::size_t step);
  // A restarted run: the warning it gave before its checkpoint, found in its history.
  void resume(const std::string& history_text);
  // The warning once given ("" before), for status.txt.
  const std::string& warning() const { return warning_; }

private:
  bool enabled_ = false;
  double limit_ = 0.0, check_from_ = 0.0;
  LimitAction action_ = LimitAction::warn;
  std::string warning_;
};

} // namespace dem
