#pragma once
// Uniaxial tension and compression of plates (paper §4.4; docs/uniaxial.md).
//
// Loading: the particles of the top and bottom boundary rows are driven in y
// by a velocity that rises linearly from 0 to its final value over
// `ramp_time` and then stays constant (the paper's strain-driven format after
// its ref. [33]); symmetric (both rows move, each with half the relative
// velocity) or one-sided (the top row moves, the bottom row is held in y).
// Platens: unrestricted (boundary particles free to move sideways and to
// rotate: teflon/brush platens) or restricted (sideways motion and rotation
// fixed: high-friction platens). The rows are ordinary solver groups named
// "bottom" and "top" (kinematics.hpp), so their reactions, work and
// displacements come out of the solver as for any group.
//
// Measurements (UniaxialMonitor, one history row at a time), tension
// positive, compression negative:
//   strain  = (Δy_top − Δy_bottom)/L0, Δy the mean displacement of a row,
//             L0 the initial specimen height (bounding box of all particles);
//   stress_top = −R_y,top/W, stress_bottom = R_y,bottom/W, R the sum of the
//             interaction forces on the row (N/m), W the specimen width; the
//             stress is their mean (Pa: per unit thickness);
//   gauge_k = ū_y(y1) − ū_y(y0): virtual extensometer of length l_me between
//             two lines y0 < y1 = y0 + l_me; ū_y(y) is the mean y displacement
//             of the particles whose initial centre lies within half a mean
//             particle diameter of the line (the extensometer averages over
//             the width). Gauges start half a band above the bottom and are
//             shifted by `gauge_spacing` up to half a band below the top;
//   E_measured = the initial slope of stress over nominal strain: least
//             squares through the origin over the rows written before any
//             bond yields or breaks;
//   gauge_k_inelastic = gauge_k − stress·l_me/E_k, E_k the same initial
//             slope of stress over the gauge's own strain gauge_k/l_me (the
//             rigid boundary rows make the local strain differ from the
//             nominal one, so each gauge gets its own modulus);
//   dw_rows = Δy_top − Δy_bottom: the §5 crack width from the top and bottom
//             particle rows;
//   col<c>_gauge_k (and _inelastic): the same gauges restricted to column c
//             of `gauge_columns` equal columns across the width (particle
//             centres with x in the column), each with its own initial slope:
//             an inclined or stepped crack is held column by column by some
//             gauge even when no full-width gauge holds all of it (the
//             analysis picks per column the gauge holding its crack segment
//             and averages over the columns, docs/uniaxial.md).
// The monitor's running state (peak, initial-slope sums) goes into the
// checkpoint (save_state/load_state), so a restarted run continues exactly.
#include "libdem/core/config.hpp"
#include "libdem/solver/kinematics.hpp"
#include "libdem/io/snapshot.hpp"

#include <span>
#include <string>
#include <vector>

namespace dem {

class Solver;

enum class UniaxialLoad { tension, compression };
// symmetric: both rows move; one_sided: the top row moves, the bottom row is held in y.
enum class UniaxialDrive { symmetric, one_sided };
enum class Platen { unrestricted, restricted, friction };
// fixed: the rows do not turn (paper); free: hinged platens.
enum class PlatenRotation { fixed, free };

struct UniaxialConfig {
  bool enabled = false;
  UniaxialLoad load = UniaxialLoad::tension;
  UniaxialDrive drive = UniaxialDrive::symmetric;
  Platen platen = Platen::unrestricted;
  PlatenRotation platen_rotation = PlatenRotation::fixed;
  double strain_rate = 0.0;            // 1/s, magnitude of the final nominal strain rate
  double ramp_time = 0.0;              // s
  double row_depth = 0.0;              // m: boundary-row selection depth (group side_depth)
  double stop_strain = 0.0;            // signed target strain, 0: off
  double stop_stress_fraction = 0.0;   // stop once |σ| < this × |σ_peak| after the peak, 0: off
  double gauge_length = 0.05;          // l_me, m (paper: 5 cm)
  double gauge_spacing = 0.0;          // m between gauge starts, 0: l_me/4
  long long gauge_columns = 0;         // columns across the width, 0: round(W/l_me), 1: full width only
  double platen_friction = 0.0;        // μ of the platen (platen = friction)
  double platen_stiffness = 1.0e11;    // N/m² × particle diameter: stick stiffness of the platen (friction)
};

void declare_uniaxial_config(config::Schema& s, UniaxialConfig& c);
// Checks that need only the config (stop strain sign, ramp against the run).
void validate_uniaxial_config(const config::Schema& s, const UniaxialConfig& c, double end_time,
                              const std::vector<GroupConfig>& user_groups);

// Specimen extent from the particles' bounding boxes.
struct SpecimenBox {
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
};
SpecimenBox specimen_box(const Particles& p);

// The "bottom" and "top" group configs of the test for a specimen of height
// L0 (velocity = strain_rate·L0 between the rows).
std::vector<GroupConfig> uniaxial_groups(const UniaxialConfig& c, double height);

class UniaxialMonitor {
public:
  // `solver` must not have stepped yet (its positions are the reference).
  // Throws ConfigError via `schema` for a gauge longer than the specimen.
  UniaxialMonitor(const UniaxialConfig& c, const Solver& solver, const config::Schema& schema);

  // '# gauge_<k>: y0 = ..., y1 = ...' lines (each ending in '\n').
  std::string header_comments() const;
  // ",strain [1],stress [Pa],..." to append to the history header.
  std::string columns() const;
  // The matching values (",..."), and updates the peak and modulus.
  std::string row(const Solver& solver);
  // Non-empty once a stop condition holds (after row()).
  const std::string& stop_reason() const { return stop_reason_; }

  double strain() const { return strain_; }
  double stress() const { return stress_; }
  double peak_stress() const { return peak_; }
  double modulus() const { return modulus_; }
  std::size_t gauge_count() const { return gauges_.size(); }
  double gauge_y0(std::size_t k) const { return gauges_[k].y0; }
  double gauge_elongation(std::size_t k) const { return elong_[k]; }
  std::size_t column_count() const { return columns_; }

  // The running state (peak, initial-slope sums, elastic phase) as snapshot
  // records "uniaxial_*" of a checkpoint; load_state restores it exactly and
  // throws FileFormatError naming `file` if the records are missing or do not
  // fit this test's gauges.
  void save_state(Snapshot& snap) const;
  void load_state(const Snapshot& snap, const std::string& file);

private:
  // Gauges 0 … G−1 span the width; with C ≥ 2 columns, gauge c·G + k (c = 1 … C)
  // is gauge k restricted to column c − 1.
  struct Gauge {
    double y0 = 0, y1 = 0;
    std::size_t lower = 0, upper = 0; // indices into bands_
  };
  double band_mean_dy(std::size_t b, const Solver& s) const;
  // Builds the bands and gauges for `columns` columns (1: full width only);
  // returns "" or what is wrong (a gauge end without particles).
  std::string place_gauges(std::size_t columns, double lo, double hi, double l, double spacing, double half_band,
                           std::span<const double> pos, std::size_t n);

  UniaxialConfig cfg_;
  double sign_ = 1.0; // +1 tension, −1 compression
  SpecimenBox box_;
  std::size_t top_ = 0, bottom_ = 0; // group indices
  std::vector<double> y_ref_;        // initial centre y of every particle
  std::vector<std::vector<std::uint32_t>> bands_;
  std::vector<Gauge> gauges_;      // full-width gauges, then the column gauges
  std::size_t width_gauges_ = 0;    // G
  std::size_t columns_ = 1;         // C (1: no column gauges)
  std::vector<double> elong_;
  double strain_ = 0, stress_ = 0, stress_top_ = 0, stress_bottom_ = 0;
  double peak_ = 0, peak_strain_ = 0;
  double fit_se_ = 0, fit_ee_ = 0, modulus_ = 0;
  std::vector<double> gauge_se_, gauge_ee_; // per-gauge initial-slope sums
  bool elastic_phase_ = true;
  std::string stop_reason_;
};

} // namespace dem
