#pragma once
// Platens, the loading bodies of the uniaxial test (paper §4.4.2; docs/
// uniaxial.md), as their own stage of the step: what they add to the forces
// and accelerations of their group's members after the gather (solver.hpp,
// stage 5), their own state, and their snapshot records. A group has at most
// one of the two kinds (kinematics.cpp refuses both at once).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace dem {

// Coulomb friction of a platen on its members' free x dof (platen =
// friction): per member the stick stiffness k_s (N/m), the lever arm from the
// centre to the platen face in y (m) and the x position at which the stick
// spring is relaxed (state, moved by slip).
struct FrictionPlaten {
  double mu = 0.0; // Coulomb coefficient
  std::vector<double> stiffness, arm, anchor;
};

// A hinged platen (platen_rotation = free): the members are carried by a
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
// advanced by velocity Verlet (state).
struct HingedPlaten {
  std::vector<double> arm; // a_m per member, m
  double inertia = 0.0;    // J, kg·m²/m
  double angle = 0.0, rate = 0.0, accel = 0.0; // φ (rad), φ̇, φ̈
};

// Velocity Verlet, first half: φ_{n+1} = φ + Δt φ̇ + ½Δt² φ̈ before the step's
// forces, with the predicted rate φ̇ + Δt φ̈ for the predictor's velocities.
void predict_hinge(HingedPlaten& h, double dt);

// φ̈ = M/J from the forces just gathered (M = Σ a_m f_y,m, external forces on
// the members included), the members' y accelerations a_y + a_m φ̈ and θ
// accelerations φ̈, and, within a step, φ̇_{n+1} = φ̇_pred + ½Δt (φ̈_{n+1} − φ̈_n)
// (the trapezoid of velocity Verlet). With φ̈ from the same forces the
// platen's support forces have no moment about x_c, so it does no work
// through its rotation. f_int, f_ext, acc: 3N (x, y, θ blocks of n).
void advance_hinge(HingedPlaten& h, std::span<const std::uint32_t> members, std::size_t n, const double* f_int,
                   const double* f_ext, double a_y, double dt, bool within_step, double* acc);

// A stick spring F_x = −k_s·(x − a) limited to |F_x| ≤ μ·|N|, N the support
// force of the platen on the particle in y (from the interaction forces
// `f_int`, the particle's mass and the prescribed y acceleration `a_y`);
// beyond the limit the particle slides and the anchor a follows it. F_x acts
// at the platen face, so it also exerts the moment −arm·F_x. Adds to `f_ext`
// (3N: x, y, θ blocks), so the solver's ledger counts its work as external,
// and the matching accelerations to `acc` (which already hold the rest).
void apply_platen_friction(FrictionPlaten& f, std::span<const std::uint32_t> members, std::size_t n, const double* x,
                           const double* f_int, const double* mass, const double* inv_mass, double a_y, double* f_ext,
                           double* acc);

} // namespace dem
