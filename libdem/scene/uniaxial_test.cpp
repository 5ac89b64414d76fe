#include "libdem/scene/uniaxial_test.hpp"

#include "libdem/core/error.hpp"
#include "libdem/solver/solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dem {

using config::Range;

namespace {
constexpr EnumName<Platen> kPlatenNames[] = {
    {"unrestricted", Platen::unrestricted}, {"restricted", Platen::restricted}, {"friction", Platen::friction}};
std::string platen_name(Platen p) { return std::string(name_of(kPlatenNames, p)); }
} // namespace

void declare_uniaxial_config(config::Schema& s, UniaxialConfig& c) {
  s.boolean("uniaxial.enabled", &c.enabled,
            "uniaxial tension/compression test of a plate (paper §4.4): adds the groups 'bottom' and 'top' and the "
            "strain, stress and gauge columns of history.csv");
  s.choice("uniaxial.load", &c.load, {{"tension", UniaxialLoad::tension}, {"compression", UniaxialLoad::compression}},
           "direction of the load");
  s.choice(
      "uniaxial.drive", &c.drive, {{"symmetric", UniaxialDrive::symmetric}, {"one_sided", UniaxialDrive::one_sided}},
      "symmetric: top and bottom rows move apart/together at half the velocity each; one_sided: the top row moves, "
      "the bottom row is held in y");
  s.choice(
      "uniaxial.platen", &c.platen, kPlatenNames,
      "unrestricted: boundary particles free sideways and in rotation (teflon/brush platens); restricted: sideways "
      "motion and rotation fixed (high-friction platens); friction: in between, Coulomb friction "
      "uniaxial.platen_friction of the platen on each boundary particle (rotation free)");
  s.choice(
      "uniaxial.platen_rotation", &c.platen_rotation,
      {{"fixed", PlatenRotation::fixed}, {"free", PlatenRotation::free}},
      "fixed: each boundary row moves as a whole without turning (the paper's strain-driven rows: non-rotating "
      "platens); free: hinged platens that turn freely about the row's mass centre, so they transmit no moment "
      "(history.csv gains rotation_top, rotation_bottom); needs platen restricted (glued: the row's particles turn with "
      "the platen)");
  s.real("uniaxial.platen_friction", &c.platen_friction, "1",
         "platen = friction: Coulomb coefficient mu between platen and boundary particles, |F_x| <= mu |N| with N the "
         "platen's normal force on the particle (0: unrestricted, large: restricted)",
         Range::at_least(0));
  s.real("uniaxial.platen_stiffness", &c.platen_stiffness, "N/m^2",
         "platen = friction: stick stiffness of the platen per unit particle diameter (k_s = this x d), much stiffer "
         "than a bond so that sticking holds the particle nearly as a restricted platen does",
         Range::greater_than(0));
  s.real("uniaxial.strain_rate", &c.strain_rate, "1/s",
         "final nominal strain rate (magnitude); the row velocity is this times the specimen height",
         Range::at_least(0));
  s.real("uniaxial.ramp_time", &c.ramp_time, "s",
         "the row velocity rises linearly from 0 to its final value over this time (paper's ref. [33])",
         Range::at_least(0));
  s.real("uniaxial.row_depth", &c.row_depth, "m",
         "boundary row: particles with a vertex within this distance of the top/bottom side (0: touching it)",
         Range::at_least(0));
  s.real("uniaxial.stop_strain", &c.stop_strain, "1",
         "stop at this nominal strain (positive in tension, negative in compression; 0: off)");
  s.real("uniaxial.stop_stress_fraction", &c.stop_stress_fraction, "1",
         "stop once the stress has fallen below this fraction of its peak after the peak (0: off)",
         Range{0.0, 1.0, false, true});
  s.real("uniaxial.gauge_length", &c.gauge_length, "m", "virtual extensometer length l_me (paper: 5 cm)",
         Range::greater_than(0));
  s.real("uniaxial.gauge_spacing", &c.gauge_spacing, "m",
         "distance between the starts of successive gauges (0: a quarter of the gauge length)", Range::at_least(0));
  s.integer("uniaxial.gauge_columns", &c.gauge_columns,
            "the gauges are also recorded in this many equal columns across the width (col<c>_gauge_<k>), so that an "
            "inclined crack is held column by column; 0: round(width / gauge_length), 1: full-width gauges only",
            Range::at_least(0));
}

void validate_uniaxial_config(const config::Schema& s, const UniaxialConfig& c, double end_time,
                              const std::vector<GroupConfig>& user_groups) {
  if (!c.enabled) return;
  if (!(c.strain_rate > 0.0)) s.fail("uniaxial.strain_rate", "must be positive for a uniaxial test");
  if (c.ramp_time > end_time)
    s.fail("uniaxial.ramp_time", "the ramp (" + std::to_string(c.ramp_time) + " s) is longer than the run (time.end = " +
                                     std::to_string(end_time) + " s)");
  const double sign = c.load == UniaxialLoad::tension ? 1.0 : -1.0;
  if (c.stop_strain * sign < 0.0)
    s.fail("uniaxial.stop_strain", std::string("has the wrong sign for ") + (sign > 0 ? "tension" : "compression") +
                                       " (" + (sign > 0 ? "must be positive" : "must be negative") + ")");
  if (c.platen == Platen::friction && !(c.platen_friction > 0.0))
    s.fail("uniaxial.platen_friction", "must be positive for platen = friction (0 is the unrestricted platen)");
  if (c.platen != Platen::friction && c.platen_friction > 0.0)
    s.fail("uniaxial.platen_friction",
           std::string("is set but uniaxial.platen is '") + platen_name(c.platen) + "' (use platen: friction)");
  // Turning platens at both ends leave the specimen free to turn as a rigid
  // body unless the rows are held sideways. Friction holds them only up to
  // μ|N|, which vanishes at the start and after the failure: measured on the
  // 40 × 20 cm tension plate with μ = 0.05, two of five specimens turned by
  // 0.04 rad as a whole and one's energy balance error grew exponentially to
  // 3 % of the work (docs/uniaxial.md). So only glued rows may turn.
  if (c.platen_rotation == PlatenRotation::free && c.platen != Platen::restricted)
    s.fail("uniaxial.platen_rotation",
           std::string("free (hinged platens) needs the rows held sideways: platen restricted (glued); with ") +
               platen_name(c.platen) + " rows the specimen could turn as a rigid body");
  for (const GroupConfig& g : user_groups)
    if (g.name == "top" || g.name == "bottom")
      s.fail("groups", "group name '" + g.name + "' is taken by the uniaxial test's boundary rows");
}

SpecimenBox specimen_box(const Particles& p) {
  SpecimenBox b{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (std::size_t i = 0; i < p.count; ++i) {
    b.xmin = std::min(b.xmin, p.box[4 * i]), b.ymin = std::min(b.ymin, p.box[4 * i + 1]);
    b.xmax = std::max(b.xmax, p.box[4 * i + 2]), b.ymax = std::max(b.ymax, p.box[4 * i + 3]);
  }
  return b;
}

std::vector<GroupConfig> uniaxial_groups(const UniaxialConfig& c, double height) {
  const double sign = c.load == UniaxialLoad::tension ? 1.0 : -1.0;
  const double v = c.strain_rate * height; // relative velocity of the rows
  const bool symmetric = c.drive == UniaxialDrive::symmetric;
  std::vector<GroupConfig> out(2);
  for (int k = 0; k < 2; ++k) {
    GroupConfig& g = out[static_cast<std::size_t>(k)];
    const bool top = k == 1;
    g.name = top ? "top" : "bottom";
    g.select = GroupSelect::side;
    g.side = top ? SpecimenSide::top : SpecimenSide::bottom;
    g.side_depth = c.row_depth;
    const double vy = (top ? 1.0 : -1.0) * sign * (symmetric ? 0.5 * v : (top ? v : 0.0));
    if (!top && !symmetric) {
      g.y.mode = DofMode::fixed;
    } else {
      g.y.mode = DofMode::velocity;
      g.y.velocity = vy;
      g.y.ramp_time = c.ramp_time;
    }
    if (c.platen == Platen::restricted) g.x.mode = g.rotation.mode = DofMode::fixed;
    if (c.platen == Platen::friction) g.platen_friction = c.platen_friction, g.platen_stiffness = c.platen_stiffness;
    g.platen_hinge = c.platen_rotation == PlatenRotation::free;
  }
  return out;
}

UniaxialMonitor::UniaxialMonitor(const UniaxialConfig& c, const Solver& s, const config::Schema& schema)
    : cfg_(c), sign_(c.load == UniaxialLoad::tension ? 1.0 : -1.0), box_(specimen_box(s.particles())) {
  const auto& groups = s.groups();
  bool found_top = false, found_bottom = false;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (groups[g].name == "top") top_ = g, found_top = true;
    if (groups[g].name == "bottom") bottom_ = g, found_bottom = true;
  }
  if (!found_top || !found_bottom) schema.fail("uniaxial.enabled", "the boundary groups 'top' and 'bottom' are missing");
  const std::size_t n = s.particle_count();
  const auto pos = s.position();
  y_ref_.assign(pos.begin() + static_cast<std::ptrdiff_t>(n), pos.begin() + static_cast<std::ptrdiff_t>(2 * n));
  double mean_d = 0.0;
  for (double d : s.particles().diameter) mean_d += d;
  mean_d /= static_cast<double>(std::max<std::size_t>(n, 1));
  const double half_band = 0.5 * mean_d;
  const double lo = box_.ymin + half_band, hi = box_.ymax - half_band;
  const double l = c.gauge_length;
  if (l > hi - lo)
    schema.fail("uniaxial.gauge_length", "the gauge (" + std::to_string(l) + " m) is longer than the specimen allows (" +
                                             std::to_string(hi - lo) + " m: height " + std::to_string(box_.height()) +
                                             " m less a particle diameter)");
  const double spacing = c.gauge_spacing > 0.0 ? c.gauge_spacing : 0.25 * l;
  // Columns across the width: by default about as wide as the gauge is long
  // (a laboratory's gauges at a series of positions across the width). The
  // default count is lowered, down to a single full-width set, until every
  // gauge end has particles (coarse meshes with short gauges); a count given
  // in the config is kept, and an empty gauge end is an error.
  const bool auto_columns = c.gauge_columns <= 0;
  std::size_t columns = auto_columns ? static_cast<std::size_t>(std::max(1.0, std::round(box_.width() / l)))
                                     : static_cast<std::size_t>(c.gauge_columns);
  for (;; --columns) {
    const std::string empty = place_gauges(columns, lo, hi, l, spacing, half_band, pos, n);
    if (empty.empty()) break;
    if (!auto_columns || columns <= 1)
      schema.fail(columns_ >= 2 && empty.find("column") != std::string::npos ? "uniaxial.gauge_columns"
                                                                              : "uniaxial.gauge_length",
                  empty);
  }
  elong_.assign(gauges_.size(), 0.0);
  gauge_se_.assign(gauges_.size(), 0.0);
  gauge_ee_.assign(gauges_.size(), 0.0);
}

std::string UniaxialMonitor::place_gauges(std::size_t columns, double lo, double hi, double l, double spacing,
                                          double half_band, std::span<const double> pos, std::size_t n) {
  columns_ = columns;
  bands_.clear();
  gauges_.clear();
  const double column_width = box_.width() / static_cast<double>(columns_);
  // Band (y, column) holds the particles whose initial centre lies within
  // half a band of the line y (and in the column; column 0: the whole
  // width). Gauge ends need not fall on a common grid when l is not a
  // multiple of the spacing, so each end gets its own band; equal ends share.
  struct BandKey {
    double y;
    std::size_t column;
  };
  std::vector<BandKey> band_keys;
  auto band_of = [&](double y, std::size_t column) {
    for (std::size_t b = 0; b < band_keys.size(); ++b)
      if (band_keys[b].column == column && std::abs(band_keys[b].y - y) < 1e-12) return b;
    band_keys.push_back({y, column});
    // Column c ≥ 1 spans [x0, x0 + width) (the last one also takes x = xmax).
    const double x0 = column > 0 ? box_.xmin + static_cast<double>(column - 1) * column_width : box_.xmin;
    std::vector<std::uint32_t> members;
    for (std::size_t i = 0; i < n; ++i) {
      if (std::abs(y_ref_[i] - y) > half_band) continue;
      if (column > 0 && (pos[i] < x0 || (pos[i] >= x0 + column_width && column < columns_))) continue;
      members.push_back(static_cast<std::uint32_t>(i));
    }
    bands_.push_back(std::move(members));
    return band_keys.size() - 1;
  };
  std::vector<double> starts;
  for (std::size_t k = 0;; ++k) {
    const double y0 = lo + static_cast<double>(k) * spacing;
    if (y0 + l > hi + 1e-12) break;
    starts.push_back(y0);
  }
  width_gauges_ = starts.size();
  const std::size_t column_sets = columns_ >= 2 ? columns_ : 0;
  for (std::size_t column = 0; column <= column_sets; ++column)
    for (std::size_t k = 0; k < starts.size(); ++k) {
      const double y0 = starts[k];
      Gauge g{y0, y0 + l, band_of(y0, column), band_of(y0 + l, column)};
      if (bands_[g.lower].empty() || bands_[g.upper].empty())
        return "gauge " + std::to_string(k) + (column == 0 ? "" : " of column " + std::to_string(column - 1)) +
               " ends where there are no particles" + (column == 0 ? "" : " (fewer, wider columns)");
      gauges_.push_back(g);
    }
  return {};
}

double UniaxialMonitor::band_mean_dy(std::size_t b, const Solver& s) const {
  const std::size_t n = s.particle_count();
  const auto pos = s.position();
  double sum = 0.0;
  for (std::uint32_t i : bands_[b]) sum += pos[n + i] - y_ref_[i];
  return sum / static_cast<double>(bands_[b].size());
}

std::string UniaxialMonitor::header_comments() const {
  std::string out;
  char buf[160];
  std::snprintf(buf, sizeof buf, "# uniaxial %s: width W = %.6g m, height L0 = %.6g m, gauge length l_me = %.6g m\n",
                cfg_.load == UniaxialLoad::tension ? "tension" : "compression", box_.width(), box_.height(),
                cfg_.gauge_length);
  out += buf;
  for (std::size_t k = 0; k < width_gauges_; ++k) {
    std::snprintf(buf, sizeof buf, "# gauge_%zu: y0 = %.6g m, y1 = %.6g m\n", k, gauges_[k].y0, gauges_[k].y1);
    out += buf;
  }
  if (columns_ >= 2) {
    const double w = box_.width() / static_cast<double>(columns_);
    for (std::size_t c = 0; c < columns_; ++c) {
      std::snprintf(buf, sizeof buf, "# col%zu: x0 = %.6g m, x1 = %.6g m (col%zu_gauge_<k>: gauge_<k> in this column)\n",
                    c, box_.xmin + static_cast<double>(c) * w, box_.xmin + static_cast<double>(c + 1) * w, c);
      out += buf;
    }
  }
  return out;
}

std::string UniaxialMonitor::columns() const {
  std::string out = ",strain [1],stress [Pa],stress_top [Pa],stress_bottom [Pa],E_measured [Pa],dw_rows [m]";
  // Full-width gauges first (the names dem-post reads), then the columns.
  // (appends only: GCC 12 warns falsely about "," + std::string under -O2.)
  auto add = [&](std::size_t g, const char* suffix) {
    out += ',';
    if (g >= width_gauges_) out.append("col").append(std::to_string(g / width_gauges_ - 1)).append("_");
    out.append("gauge_").append(std::to_string(g % width_gauges_)).append(suffix);
  };
  for (std::size_t g = 0; g < width_gauges_; ++g) add(g, " [m]");
  for (std::size_t g = 0; g < width_gauges_; ++g) add(g, "_inelastic [m]");
  for (std::size_t g = width_gauges_; g < gauges_.size(); ++g) add(g, " [m]");
  for (std::size_t g = width_gauges_; g < gauges_.size(); ++g) add(g, "_inelastic [m]");
  if (cfg_.platen_rotation == PlatenRotation::free) out += ",rotation_top [rad],rotation_bottom [rad]";
  return out;
}

std::string UniaxialMonitor::row(const Solver& s) {
  const double dw = s.mean_displacement(top_)[1] - s.mean_displacement(bottom_)[1];
  strain_ = dw / box_.height();
  stress_top_ = -s.reaction(top_)[1] / box_.width();
  stress_bottom_ = s.reaction(bottom_)[1] / box_.width();
  stress_ = 0.5 * (stress_top_ + stress_bottom_);
  for (std::size_t k = 0; k < gauges_.size(); ++k)
    elong_[k] = band_mean_dy(gauges_[k].upper, s) - band_mean_dy(gauges_[k].lower, s);

  // Initial slope: least squares through the origin over the rows before the
  // first bond leaves the elastic range (all rows if there are no bonds).
  const BondCensus census = s.bonds() ? s.bonds()->census() : BondCensus{};
  if (census.yielding > 0 || census.broken > 0) elastic_phase_ = false;
  if (elastic_phase_ && strain_ * sign_ > 0.0) {
    fit_se_ += stress_ * strain_;
    fit_ee_ += strain_ * strain_;
    modulus_ = fit_se_ / fit_ee_;
    // Each gauge's own initial slope σ over its strain e_k/l_me: the rigid
    // boundary rows make the nominal strain differ from the local one, and
    // the elastic part of a gauge must vanish exactly while all is elastic.
    for (std::size_t k = 0; k < gauges_.size(); ++k) {
      const double e = elong_[k] / cfg_.gauge_length;
      gauge_se_[k] += stress_ * e;
      gauge_ee_[k] += e * e;
    }
  }

  // Peak and stop conditions (the peak is the extreme in the load direction).
  if (stress_ * sign_ > peak_ * sign_) peak_ = stress_, peak_strain_ = strain_;
  if (stop_reason_.empty()) {
    if (cfg_.stop_strain != 0.0 && strain_ * sign_ >= cfg_.stop_strain * sign_)
      stop_reason_ = "completed: reached uniaxial.stop_strain";
    // "After the peak": past the ramp (start-up waves) and, with bonds, once
    // some bond has detached, so an early dip of the start-up cannot stop it.
    else if (cfg_.stop_stress_fraction > 0.0 && peak_ * sign_ > 0.0 && strain_ * sign_ > peak_strain_ * sign_ &&
             s.time() > cfg_.ramp_time && (!s.bonds() || census.broken > 0) &&
             stress_ * sign_ < cfg_.stop_stress_fraction * peak_ * sign_)
      stop_reason_ = "completed: stress fell below uniaxial.stop_stress_fraction of its peak";
  }

  char buf[32];
  auto fmt = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.10e", v);
    return std::string(buf);
  };
  std::string out = fmt(strain_) + fmt(stress_) + fmt(stress_top_) + fmt(stress_bottom_) + fmt(modulus_) + fmt(dw);
  auto inelastic = [&](std::size_t k) {
    const double modulus = gauge_ee_[k] > 0.0 ? gauge_se_[k] / gauge_ee_[k] : 0.0;
    const double elastic = modulus > 0.0 ? stress_ * cfg_.gauge_length / modulus : 0.0;
    return elong_[k] - elastic;
  };
  // In the order of columns(): full width (elongation, inelastic), then columns.
  for (std::size_t k = 0; k < width_gauges_; ++k) out += fmt(elong_[k]);
  for (std::size_t k = 0; k < width_gauges_; ++k) out += fmt(inelastic(k));
  for (std::size_t k = width_gauges_; k < gauges_.size(); ++k) out += fmt(elong_[k]);
  for (std::size_t k = width_gauges_; k < gauges_.size(); ++k) out += fmt(inelastic(k));
  if (cfg_.platen_rotation == PlatenRotation::free)
    out += fmt(s.groups()[top_].hinged_platen ? s.groups()[top_].hinged_platen->angle : 0.0) +
           fmt(s.groups()[bottom_].hinged_platen ? s.groups()[bottom_].hinged_platen->angle : 0.0);
  return out;
}

// Records of the running state. The sums are stored as they are (not the
// moduli), so the continued fit adds to exactly the same numbers.
void UniaxialMonitor::save_state(Snapshot& snap) const {
  snap.put("uniaxial_monitor", std::vector<double>{peak_, peak_strain_, fit_se_, fit_ee_, modulus_,
                                                   elastic_phase_ ? 1.0 : 0.0});
  snap.put("uniaxial_gauge_se", gauge_se_);
  snap.put("uniaxial_gauge_ee", gauge_ee_);
}

void UniaxialMonitor::load_state(const Snapshot& snap, const std::string& file) {
  for (const char* name : {"uniaxial_monitor", "uniaxial_gauge_se", "uniaxial_gauge_ee"})
    if (!snap.has(name))
      throw FileFormatError(file, std::string("checkpoint has no record '") + name +
                                      "' (the uniaxial monitor's state; written by an older dem-solve?)");
  const auto& m = snap.f64("uniaxial_monitor", 6);
  const auto& se = snap.f64("uniaxial_gauge_se", gauges_.size());
  const auto& ee = snap.f64("uniaxial_gauge_ee", gauges_.size());
  for (const auto* v : {&m, &se, &ee})
    for (double x : *v)
      if (!std::isfinite(x)) throw FileFormatError(file, "checkpoint record of the uniaxial monitor is not finite");
  peak_ = m[0], peak_strain_ = m[1], fit_se_ = m[2], fit_ee_ = m[3], modulus_ = m[4];
  elastic_phase_ = m[5] != 0.0;
  gauge_se_ = se;
  gauge_ee_ = ee;
}

} // namespace dem
