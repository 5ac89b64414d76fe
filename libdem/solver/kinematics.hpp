#pragma once
// Particle groups and their kinematic boundary conditions: a group (chosen
// by id list, region or side of the specimen) is fixed, or moves with a
// prescribed velocity history, per degree of freedom (x, y, θ); or it carries
// an external force. The paper's strain-driven loading (§4.4, after its ref.
// [33]) is a linear ramp of the velocity from 0 to its final value.
#include "libdem/geometry/vec2.hpp"
#include "libdem/solver/particles.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace dem {

// Piecewise-linear velocity v(t) through points (t_k, v_k), constant before
// the first and after the last point; its integral and slope are exact.
class VelocityProfile {
public:
  VelocityProfile() = default;
  VelocityProfile(std::vector<double> t, std::vector<double> v);
  // A ramp from 0 at t = 0 to v_final at t = ramp_time (a step if 0).
  static VelocityProfile ramp(double v_final, double ramp_time);
  double velocity(double time) const;
  double acceleration(double time) const;
  double displacement(double time) const; // ∫_0^time v dt
  double end_time() const { return t_.empty() ? 0.0 : t_.back(); }

private:
  std::vector<double> t_, v_;
};

enum class DofMode : std::uint8_t { free = 0, fixed = 1, velocity = 2 };

// One dof's rule in the scene config.
struct DofRule {
  DofMode mode = DofMode::free;
  double velocity = 0.0;           // final velocity, m/s or rad/s
  double ramp_time = 0.0;          // s, linear rise from 0
  std::vector<double> history;     // t0, v0, t1, v1, … (overrides velocity/ramp_time)
};

// How a group chooses its particles.
enum class GroupSelect { ids, region, side, all };
enum class SpecimenSide { top, bottom, left, right };

// A group as written in the scene config (`groups:` list item).
struct GroupConfig {
  std::string name = "group";
  GroupSelect select = GroupSelect::side;
  std::vector<double> ids;         // particle ids (integers)
  std::vector<double> region;      // xmin, ymin, xmax, ymax: centres inside
  SpecimenSide side = SpecimenSide::bottom;
  double side_depth = 0.0;         // m; a vertex within this of the side (0: touching it)
  DofRule x, y, rotation;
  std::vector<double> force{0.0, 0.0, 0.0}; // total external force fx, fy (N/m) and moment (N) on the group
  double force_ramp_time = 0.0;    // s: the force rises linearly from 0 over this time
  // Platen friction on the members' free x dof (uniaxial test, platen =
  // friction; not a `groups:` key): Coulomb coefficient μ (0: none) and the
  // stick stiffness per unit particle diameter (N/m²).
  double platen_friction = 0.0;
  double platen_stiffness = 0.0;
  // Hinged platen (uniaxial.platen_rotation = free; not a `groups:` key):
  // the members' prescribed y dofs follow a rigid line that turns freely.
  bool platen_hinge = false;
};

// A resolved group.
struct Group {
  std::string name;
  std::vector<std::uint32_t> members;
  DofMode mode[3] = {DofMode::free, DofMode::free, DofMode::free};
  VelocityProfile profile[3];
  double force[3] = {0.0, 0.0, 0.0}; // total, shared equally among members
  double force_ramp_time = 0.0;      // s
  // Platen friction (GroupConfig::platen_friction), per member: the stick
  // stiffness k_s (N/m), the lever arm from the centre to the platen face in
  // y (m) and the x position at which the stick spring is relaxed (state,
  // moved by slip; checkpointed by the solver).
  double friction = 0.0;
  std::vector<double> friction_stiffness, friction_arm, friction_anchor;
  // Hinged platen (GroupConfig::platen_hinge): the members are carried by a
  // rigid, massless platen that follows the prescribed y motion at the
  // members' mass centre x_c and turns freely about it, so it transmits no
  // moment (the rotating boundary of a tension test; the paper's rows are
  // non-rotating). Member m's y is then
  //   y_m = y0_m + s(t) + φ·a_m,  a_m = x0_m − x_c  (small rotation),
  // and, the members being glued (x and rotation fixed), θ_m = φ. φ obeys
  // J φ̈ = M with J = Σ (m_m a_m² + I_m) and M = Σ (a_m f_y,m + M_m); Σ m_m a_m = 0
  // by the choice of x_c, so the platen's translation does not enter. The
  // members' x stay as prescribed (the row is one particle thick, so the
  // x shift −φ (y_m − y_c) of a turning row is left out). φ, φ̇, φ̈ are
  // advanced by velocity Verlet (state, checkpointed).
  bool hinge = false;
  std::vector<double> hinge_arm; // a_m per member, m
  double hinge_inertia = 0.0;    // J, kg·m²/m
  double hinge_angle = 0.0, hinge_rate = 0.0, hinge_accel = 0.0; // φ (rad), φ̇, φ̈
  // Fraction of the force applied at time t.
  double force_factor(double t) const { return force_ramp_time > 0.0 && t < force_ramp_time ? t / force_ramp_time : 1.0; }
};

// Selects the members of `cfg` (in index order) and builds its rules.
// Throws ConfigError-like Error(bad_config) with `key` if it selects nothing.
Group resolve_group(const GroupConfig& cfg, const std::string& key, const Particles& p,
                    const std::vector<double>& position);

// Coulomb friction of a platen on the members of `g` (g.friction > 0): a
// stick spring F_x = −k_s·(x − a) limited to |F_x| ≤ μ·|N|, N the support
// force of the platen on the particle in y (from the interaction forces
// `f_int`, the particle's mass and the prescribed y acceleration `a_y`);
// beyond the limit the particle slides and the anchor a follows it. F_x acts
// at the platen face, so it also exerts the moment −arm·F_x. Adds to `f_ext`
// (3N: x, y, θ blocks), so the solver's ledger counts its work as external,
// and the matching accelerations to `acc` (which already hold the rest).
void apply_platen_friction(Group& g, std::size_t n, const double* x, const double* f_int, const double* mass,
                           const double* inv_mass, double a_y, double* f_ext, double* acc);

} // namespace dem
