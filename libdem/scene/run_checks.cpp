#include "libdem/scene/run_checks.hpp"

#include "libdem/scene/load_rate_controller.hpp"

#include <cmath>
#include <cstdio>

namespace dem {

double energy_balance_relative(double error, double scale) {
  return scale > 0.0 ? std::abs(error) / scale : (error != 0.0 ? INFINITY : 0.0); // NaN stays NaN
}

std::string energy_balance_warning(double error, double scale, double tolerance) {
  if (!(tolerance > 0.0)) return {};
  const double relative = energy_balance_relative(error, scale);
  if (relative <= tolerance) return {}; // a NaN error fails this test and is flagged
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "warning: the energy balance is off by %.3g %% of the energy put in and taken out (%.3e of %.3e J/m; "
                "stability.energy_tolerance = %.3g %%): do not trust this run; a smaller time step, or a boundary "
                "condition that leaves a rigid-body motion free, is the usual cause\n",
                100.0 * relative, error, scale, 100.0 * tolerance);
  return buf;
}

CheckVerdict LedgerCheck::at_row(const Solver& s, std::size_t step, bool final_row) {
  if (warned_) return {};
  const double error = s.energy().balance_error(), scale = s.energy_scale();
  const std::string w = energy_balance_warning(error, scale, tolerance_);
  if (w.empty()) return {};
  if (action_ == LimitAction::stop) {
    char why[256];
    std::snprintf(why, sizeof why,
                  "step %zu (t = %.6g s): energy balance off by %.3g %% of the energy put in and taken out "
                  "(stability.energy_tolerance = %.3g %%, energy_action = stop)",
                  step, s.time(), 100.0 * energy_balance_relative(error, scale), 100.0 * tolerance_);
    return {CheckVerdict::Kind::stop, why};
  }
  if (final_row) return {};
  warned_ = true;
  return {CheckVerdict::Kind::warn, w};
}

QuasiStaticCheck::QuasiStaticCheck(const SceneConfig& cfg)
    : enabled_(scene_is_quasi_static(cfg) && cfg.quasi_static_kinetic_limit > 0.0),
      limit_(cfg.quasi_static_kinetic_limit),
      // The check starts after the loading ramp (while the boundary
      // accelerates, the kinetic share of the first rows is large by design).
      check_from_(cfg.uniaxial.enabled ? cfg.uniaxial.ramp_time : 0.0), action_(cfg.quasi_static_action) {}

CheckVerdict QuasiStaticCheck::at_row(const Solver& s, const UniaxialMonitor* uniaxial, std::size_t step) {
  if (!enabled_ || !warning_.empty() || !(s.time() > check_from_)) return {};
  // Where the check applies: the uniaxial test up to its peak (while the
  // stress is within 5 % of its running peak; the breakdown after it is
  // dynamic whatever the rate: the §5 reference reaches a kinetic share of
  // 0.64 there), other scenes while the stored elastic energy is at least half
  // the work put in (loaded, not yet breaking).
  const EnergyLedger& e = s.energy();
  const bool loaded = uniaxial ? std::abs(uniaxial->stress()) >= 0.95 * std::abs(uniaxial->peak_stress())
                               : e.bond_elastic + e.contact_elastic >= 0.5 * std::abs(e.prescribed_work + e.external_work);
  if (!loaded) return {};
  const double share = kinetic_share(s);
  if (!(share > limit_)) return {};
  char why[320];
  std::snprintf(why, sizeof why,
                "step %zu (t = %.6g s): left the quasi-static regime: fluctuating kinetic energy %.3g of the "
                "stored elastic energy (quasi_static.kinetic_limit = %.3g); load more slowly or damp more",
                step, s.time(), share, limit_);
  if (action_ == LimitAction::stop) return {CheckVerdict::Kind::stop, why};
  warning_ = std::string("warning: ") + why + "\n";
  return {CheckVerdict::Kind::warn, warning_};
}

void QuasiStaticCheck::resume(const std::string& history_text) {
  // The check spoke before the checkpoint: its line is in the history.
  if (const auto at = history_text.find("\n# warning: step "); at != std::string::npos)
    warning_ = history_text.substr(at + 3, history_text.find('\n', at + 1) - at - 2);
}

} // namespace dem
