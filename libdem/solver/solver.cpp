#include "libdem/solver/solver.hpp"

#include "libdem/core/error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <ctime>
#include <limits>
#include <omp.h>

namespace dem {
namespace {

// Seconds on the profile clock: wall time (steady clock), or the calling
// thread's CPU time (Solver::set_profile_cpu_time: single-thread benchmarks
// on a shared machine, where the wall time of a stage includes the time the
// thread waited for a core).
double profile_seconds(bool cpu_time) {
  if (cpu_time) {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Adds the seconds since `t0` to `acc` and restarts the clock.
void lap(bool cpu_time, double& t0, double& acc) {
  const double t1 = profile_seconds(cpu_time);
  acc += t1 - t0;
  t0 = t1;
}

} // namespace

double Solver::stability_limit(Scheme s) {
  switch (s) {
  case Scheme::verlet: return 2.0;
  case Scheme::gear4: return 1.41421356;
  case Scheme::gear5:
  case Scheme::gear6: return 0.3130;
  }
  return 0.3130;
}

std::string StageProfile::report() const {
  const double total = predict + broad + narrow + bonds + boundary + correct + energy;
  char buf[1536];
  auto pct = [&](double v) { return total > 0 ? 100.0 * v / total : 0.0; };
  std::snprintf(buf, sizeof buf,
                "profile: %zu steps, %.3f s (%.1f steps/s), %zu broad-phase rebuilds, %zu additions\n"
                "  predict %8.3f s %5.1f %%\n  broad   %8.3f s %5.1f %%\n  narrow  %8.3f s %5.1f %%\n"
                "  bonds   %8.3f s %5.1f %%\n  boundary%8.3f s %5.1f %%\n  correct %8.3f s %5.1f %%\n"
                "  energy  %8.3f s %5.1f %%\n"
                "  work: %zu pair tests, %zu overlap tests, %zu vertex updates, %zu contact-law calls\n",
                steps, total, total > 0 ? static_cast<double>(steps) / total : 0.0, rebuilds, additions, predict, pct(predict),
                broad, pct(broad), narrow, pct(narrow), bonds, pct(bonds), boundary, pct(boundary), correct,
                pct(correct), energy, pct(energy), pair_tests, overlap_tests, rotations, contact_evaluations);
  return buf;
}

Solver::Solver(Particles particles, std::vector<double> position, SolverSettings settings, std::vector<Group> groups,
               std::unique_ptr<BondModel> bonds)
    : n_(particles.count), p_(std::move(particles)), settings_(settings), groups_(std::move(groups)),
      bonds_(std::move(bonds)) {
  const ContactLaw& law = settings_.contact;
  if (!(law.stiffness >= 0.0) || !(law.damping_normal >= 0.0) || !(law.damping_tangential >= 0.0) ||
      !(law.friction >= 0.0) || !(law.tangential_stiffness >= 0.0))
    throw Error(ExitCode::bad_config, "contact: stiffness, damping and friction must be non-negative");
  if (position.size() != 3 * n_) throw Error(ExitCode::internal, "Solver: position has the wrong size");
  values_ = derivative_count(settings_.scheme);
  for (int k = 0; k < 6; ++k) d_[static_cast<std::size_t>(k)].assign(k < values_ ? 3 * n_ : 0, 0.0);
  d_[0] = position;
  x0_ = std::move(position);
  f_int_.assign(3 * n_, 0.0);
  f_ext_.assign(3 * n_, 0.0);
  accel_.assign(3 * n_, 0.0);
  if (settings_.damping.enabled()) {
    const DampingSettings& d = settings_.damping;
    if (!(d.local >= 0.0 && d.local < 1.0) || !(d.viscous >= 0.0) || !std::isfinite(d.viscous))
      throw Error(ExitCode::bad_config, "damping: local must lie in [0, 1) and viscous be non-negative");
    damp_delta_.assign(3 * n_, 0.0);
  }
  prescribed_by_.assign(3 * n_, 0);
  reactions_.assign(groups_.size(), {0.0, 0.0, 0.0});
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const Group& grp = groups_[g];
    for (int c = 0; c < 3; ++c) {
      for (std::uint32_t i : grp.members) {
        const std::size_t dof = static_cast<std::size_t>(c) * n_ + i;
        if (grp.mode[c] == DofMode::free) continue;
        if (prescribed_by_[dof] != 0)
          throw Error(ExitCode::bad_config, "groups: particle " + std::to_string(i) + " is prescribed by both '" +
                                                groups_[prescribed_by_[dof] - 1u].name + "' and '" + grp.name + "'");
        prescribed_by_[dof] = static_cast<std::uint16_t>(g + 1);
      }
    }
  }

  for (const Group& grp : groups_)
    if (grp.force[0] != 0.0 || grp.force[1] != 0.0 || grp.force[2] != 0.0 || grp.friction > 0.0)
      has_external_forces_ = true; // platen friction enters as an external force (kinematics.hpp)
  for (std::size_t k = 0; k < 3 * n_; ++k)
    if (prescribed_by_[k] != 0) prescribed_dofs_.push_back(static_cast<std::uint32_t>(k));
  if (!damp_delta_.empty()) {
    damp_free_.resize(3 * n_);
    damp_mass_.resize(3 * n_);
    for (std::size_t k = 0; k < 3 * n_; ++k) {
      damp_free_[k] = prescribed_by_[k] == 0 ? 1.0 : 0.0;
      damp_mass_[k] = 1.0 / p_.inv_mass[k];
    }
  }

  double mean_d = 0.0;
  for (double d : p_.diameter) mean_d += d;
  mean_d = n_ > 0 ? mean_d / static_cast<double>(n_) : 0.0;
  broad_.set_skin(settings_.skin > 0.0 ? settings_.skin : 0.1 * mean_d);
  scratch_.resize(static_cast<std::size_t>(std::max(1, omp_get_max_threads())));
  if (bonds_) {
    bond_out_.resize(bonds_->size());
    bond_master_.resize(bonds_->size());
    bond_slave_.resize(bonds_->size());
    for (std::size_t b = 0; b < bonds_->size(); ++b) {
      bond_master_[b] = static_cast<std::uint32_t>(bonds_->master(b));
      bond_slave_[b] = static_cast<std::uint32_t>(bonds_->slave(b));
    }
  }
  needs_vertices_.assign(n_, 0);
  refresh_bond_exclusions();

  // Forces and accelerations at t = 0 (the integrators need them).
  impose_kinematics(0.0);
  update_world_vertices(p_, d_[0]);
  broad_phase();
  narrow_phase();
  bond_forces();
  gather_forces(0.0, false); // φ̈ of hinged platens at t = 0, no step taken
  std::copy(accel_.begin(), accel_.end(), d_[2].begin());
  energy_.kinetic0 = energy_.kinetic = kinetic_energy();
  if (bonds_) energy_.bond_elastic0 = energy_.bond_elastic = bonds_->elastic_energy();
  energy_supplied0_ = energy_.kinetic0 + std::max(0.0, energy_.bond_elastic0) + initial_contact_energy_scale();
  account_energy(); // sets this step's powers for the trapezoid rule
  profile_ = {};
  estimate_critical_time_step();
}

double Solver::initial_contact_energy_scale() const {
  // Elastic energy stored in overlaps present at the start, estimated as
  // |f|²/(2k) with the contact's stiffness k = E_p·L/d_c (L the contact-line
  // length): exact for face-on contacts, within ~25 % at corners. It only
  // scales the instability check (the ledger integrates the work itself).
  double e = 0.0;
  for (std::size_t c = 0; c < keys_.size(); ++c) {
    if (!touching_[c]) continue;
    const std::size_t i = key_first(keys_[c]), j = key_second(keys_[c]);
    const double di = p_.diameter[i], dj = p_.diameter[j];
    const double length = std::max(pair_line_[c], 1e-3 * std::min(di, dj));
    const double k = settings_.contact.stiffness * length * (di + dj) / (di * dj);
    if (k > 0.0) e += dot(pair_elastic_[c], pair_elastic_[c]) / (2.0 * k);
  }
  return e;
}

void Solver::set_time_step(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw Error(ExitCode::bad_config, "time step must be positive and finite");
  dt_ = dt;
}

void Solver::set_initial_velocity(std::size_t i, Vec2 v, double omega) {
  if (step_ != 0 || i >= n_) throw Error(ExitCode::internal, "set_initial_velocity: only before the first step");
  d_[1][i] = v.x;
  d_[1][n_ + i] = v.y;
  d_[1][2 * n_ + i] = omega;
  // A prescribed dof keeps its imposed value (as impose_kinematics(0) would
  // set it; group members are in ascending order).
  for (const Group& grp : groups_)
    for (int c = 0; c < 3; ++c)
      if (grp.mode[c] != DofMode::free && std::binary_search(grp.members.begin(), grp.members.end(), static_cast<std::uint32_t>(i)))
        d_[1][static_cast<std::size_t>(c) * n_ + i] = grp.mode[c] == DofMode::velocity ? grp.profile[c].velocity(0.0) : 0.0;
  initial_energy_stale_ = true;
}

void Solver::refresh_initial_energy() const {
  if (!initial_energy_stale_) return;
  initial_energy_stale_ = false;
  energy_.kinetic0 = energy_.kinetic = kinetic_energy();
  energy_supplied0_ = energy_.kinetic0 + std::max(0.0, energy_.bond_elastic0) + initial_contact_energy_scale();
}

DofArrays Solver::dofs() {
  DofArrays s;
  s.dofs = 3 * n_;
  for (std::size_t k = 0; k < 6; ++k) s.d[k] = d_[k].empty() ? nullptr : d_[k].data();
  return s;
}

StepResult Solver::step() {
  refresh_initial_energy();
  const double t_new = time_ + dt_;
  const bool cpu = profile_cpu_time_;
  double t0 = profile_seconds(cpu);
  predict();
  predict_hinges();
  impose_kinematics(t_new);
  lap(cpu, t0, profile_.predict);
  broad_phase();
  lap(cpu, t0, profile_.broad);
  narrow_phase();
  lap(cpu, t0, profile_.narrow);
  bond_forces();
  lap(cpu, t0, profile_.bonds);
  gather_forces(t_new);
  if (settings_.damping.enabled())
    apply_damping(settings_.damping, 3 * n_, damp_free_.data(), d_[1].data(), accel_.data(), damp_delta_.data());
  lap(cpu, t0, profile_.boundary);
  correct();
  impose_kinematics(t_new);
  lap(cpu, t0, profile_.correct);
  time_ = t_new;
  ++step_;
  StepResult r = account_energy();
  lap(cpu, t0, profile_.energy);
  ++profile_.steps;
  return r;
}

void Solver::predict() { integrator_predict(settings_.scheme, dofs(), dt_); }

void Solver::correct() { integrator_correct(settings_.scheme, dofs(), accel_.data(), dt_); }

// Hinged platens (kinematics.hpp), velocity Verlet: φ_{n+1} = φ + Δt φ̇ +
// ½Δt² φ̈ before the step's forces, with the predicted rate φ̇ + Δt φ̈ for the
// predictor's velocities; advance_hinges() completes the rate once φ̈_{n+1}
// is known.
void Solver::predict_hinges() {
  for (Group& grp : groups_) {
    if (!grp.hinge) continue;
    grp.hinge_angle += dt_ * grp.hinge_rate + 0.5 * dt_ * dt_ * grp.hinge_accel;
    grp.hinge_rate += dt_ * grp.hinge_accel;
  }
}

// φ̈ = M/J from the forces just gathered (M = Σ a_m f_y,m, external forces
// on the members included), the members' y accelerations a(t) + a_m φ̈, and,
// within a step, φ̇_{n+1} = φ̇_pred + ½Δt (φ̈_{n+1} − φ̈_n) (the trapezoid of
// velocity Verlet). With φ̈ from the same forces the platen's support forces
// have no moment about x_c, so it does no work through its rotation.
void Solver::advance_hinges(double a_y_of_group_time, Group& grp, bool within_step) {
  double moment = 0.0;
  for (std::size_t m = 0; m < grp.members.size(); ++m) {
    const std::size_t dof = n_ + grp.members[m];
    moment += grp.hinge_arm[m] * (f_int_[dof] + f_ext_[dof]);
    moment += f_int_[dof + n_] + f_ext_[dof + n_]; // the θ dof (glued members turn with the platen)
  }
  const double accel = moment / grp.hinge_inertia;
  if (within_step) grp.hinge_rate += 0.5 * dt_ * (accel - grp.hinge_accel);
  grp.hinge_accel = accel;
  for (std::size_t m = 0; m < grp.members.size(); ++m) {
    accel_[n_ + grp.members[m]] = a_y_of_group_time + grp.hinge_arm[m] * accel;
    accel_[2 * n_ + grp.members[m]] = accel;
  }
}

void Solver::impose_kinematics(double t) {
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const Group& grp = groups_[g];
    for (int c = 0; c < 3; ++c) {
      if (grp.mode[c] == DofMode::free) continue;
      const Drive drive = grp.mode[c] == DofMode::velocity ? drive_at(grp.profile[c], clock_, t) : Drive{};
      const double s = drive.s, v = drive.v, a = drive.a;
      // + the hinged platen's rotation (kinematics.hpp): y by φ·a_m, θ by φ.
      const bool hinged_y = c == 1 && grp.hinge, hinged_theta = c == 2 && grp.hinge;
      for (std::size_t m = 0; m < grp.members.size(); ++m) {
        const std::size_t dof = static_cast<std::size_t>(c) * n_ + grp.members[m];
        const double arm = hinged_y ? grp.hinge_arm[m] : hinged_theta ? 1.0 : 0.0;
        d_[0][dof] = x0_[dof] + s + arm * grp.hinge_angle;
        d_[1][dof] = v + arm * grp.hinge_rate;
        d_[2][dof] = a + arm * grp.hinge_accel;
        for (std::size_t k = 3; k < static_cast<std::size_t>(values_); ++k) d_[k][dof] = 0.0;
      }
    }
  }
}

void Solver::refresh_bond_exclusions() {
  std::vector<std::uint64_t> excluded;
  std::vector<std::uint8_t> has_bond(n_, 0), has_broken(n_, 0);
  if (bonds_) {
    for (std::size_t b = 0; b < bonds_->size(); ++b) {
      const auto i = static_cast<std::uint32_t>(bonds_->master(b));
      const auto j = static_cast<std::uint32_t>(bonds_->slave(b));
      has_bond[i] = has_bond[j] = 1;
      if (bonds_->intact(b)) excluded.push_back(pair_key(i, j));
      else has_broken[i] = has_broken[j] = 1;
    }
  }
  std::sort(excluded.begin(), excluded.end());
  excluded.erase(std::unique(excluded.begin(), excluded.end()), excluded.end());
  std::vector<std::uint8_t> active(n_, 1);
  if (settings_.skip_intact_bonded)
    for (std::size_t i = 0; i < n_; ++i) active[i] = (!has_bond[i] || has_broken[i]) ? 1 : 0;
  if (settings_.contact.stiffness == 0.0) active.assign(n_, 0); // no contact law: nothing to detect
  broad_.set_exclusions(std::move(excluded));
  broad_.set_active(std::move(active));
  bond_intact_.assign(bonds_ ? bonds_->size() : 0, 0);
  for (std::size_t b = 0; b < bond_intact_.size(); ++b) bond_intact_[b] = bonds_->intact(b) ? 1 : 0;
  detached_ends_.clear();
}

void Solver::broad_phase() {
  if (!broad_.any_active()) {
    if (!keys_.empty()) {
      keys_.clear();
      index_pairs();
    }
    return;
  }
  if (broad_.needs_rebuild(p_, d_[0])) {
    broad_.rebuild(p_, d_[0], new_keys_);
    ++profile_.rebuilds;
  } else if (!detached_ends_.empty()) {
    // Bonds detached since the last step: add the pairs of their particles
    // to the list instead of rebuilding it (BroadPhase::add_pairs_of).
    added_keys_.clear();
    broad_.add_pairs_of(p_, detached_ends_, added_keys_);
    std::sort(added_keys_.begin(), added_keys_.end()); // a pair of two listed particles is found twice
    added_keys_.erase(std::unique(added_keys_.begin(), added_keys_.end()), added_keys_.end());
    new_keys_.clear();
    std::set_union(keys_.begin(), keys_.end(), added_keys_.begin(), added_keys_.end(), std::back_inserter(new_keys_));
    ++profile_.additions;
  } else {
    return;
  }
  detached_ends_.clear();
  // Carry the tangential springs (and separating-edge hints) of pairs that
  // stay candidates (both lists are sorted); a pair that left the list was
  // out of contact anyway.
  new_spring_.assign(new_keys_.size(), 0.0);
  new_separator_.assign(new_keys_.size(), -1);
  for (std::size_t a = 0, b = 0; a < keys_.size() && b < new_keys_.size();) {
    if (keys_[a] < new_keys_[b]) ++a;
    else if (new_keys_[b] < keys_[a]) ++b;
    else new_separator_[b] = separator_[a], new_spring_[b++] = spring_[a++];
  }
  keys_.swap(new_keys_);
  spring_.swap(new_spring_);
  separator_.swap(new_separator_);
  pair_force_.resize(keys_.size());
  pair_elastic_.resize(keys_.size());
  pair_point_.resize(keys_.size());
  pair_line_.resize(keys_.size());
  touching_.resize(keys_.size());
  index_pairs();
}

void Solver::index_pairs() {
  // The particles that appear in a candidate pair, ascending.
  for (const std::uint64_t k : keys_) needs_vertices_[key_first(k)] = needs_vertices_[key_second(k)] = 1;
  pair_particles_.clear();
  for (std::size_t i = 0; i < n_; ++i)
    if (needs_vertices_[i]) {
      pair_particles_.push_back(static_cast<std::uint32_t>(i));
      needs_vertices_[i] = 0;
    }
  near_pairs_.reserve(keys_.size());
  near_pairs_.clear();
  rotate_list_.reserve(pair_particles_.size());
}

void Solver::narrow_phase() {
  const std::size_t m = keys_.size();
  near_pairs_.clear();
  if (m == 0) {
    contacts_ = 0;
    return;
  }
  const double* x = d_[0].data();
  const double* v = d_[1].data();
  const double* radius = p_.radius.data();
  // 1. Bounding circles (centres and radii only, no vertices needed): a pair
  // whose circles are apart cannot overlap. The 1e-9 relative margin covers
  // the round-off of the world vertices (placed at |r| ≤ radius up to ulps).
  for (std::size_t c = 0; c < m; ++c) {
    const std::size_t i = key_first(keys_[c]), j = key_second(keys_[c]);
    const double dx = x[j] - x[i], dy = x[n_ + j] - x[n_ + i];
    const double reach = (radius[i] + radius[j]) * (1.0 + 1e-9);
    if (dx * dx + dy * dy >= reach * reach) {
      touching_[c] = 0;
      spring_[c] = 0.0;
      continue;
    }
    near_pairs_.push_back(static_cast<std::uint32_t>(c));
    needs_vertices_[i] = needs_vertices_[j] = 1;
  }
  // 2. World vertices of the particles in near pairs only.
  rotate_list_.clear();
  for (const std::uint32_t i : pair_particles_)
    if (needs_vertices_[i]) {
      rotate_list_.push_back(i);
      needs_vertices_[i] = 0;
    }
  update_world_vertices(p_, d_[0], rotate_list_, settings_.parallel_min_particles);
  profile_.pair_tests += m;
  profile_.overlap_tests += near_pairs_.size();
  profile_.rotations += rotate_list_.size();
  // 3. Box test, separating edge, overlap polygon and contact law, one slot
  // per pair.
  const ContactLaw law = settings_.contact;
  const double dt = dt_;
  const auto count = static_cast<std::ptrdiff_t>(near_pairs_.size());
  const std::uint32_t* near = near_pairs_.data();
  std::size_t touching = 0;
#pragma omp parallel reduction(+ : touching) if (near_pairs_.size() >= settings_.parallel_min_pairs)
  {
    OverlapScratch& scratch = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
    OverlapGeometry g;
#pragma omp for schedule(dynamic, 64)
    for (std::ptrdiff_t cc = 0; cc < count; ++cc) {
      const std::size_t c = near[cc];
      const std::size_t i = key_first(keys_[c]), j = key_second(keys_[c]);
      const double* bi = &p_.box[4 * i];
      const double* bj = &p_.box[4 * j];
      const bool boxes = bi[0] <= bj[2] && bj[0] <= bi[2] && bi[1] <= bj[3] && bj[1] <= bi[3];
      bool apart = !boxes;
      if (!apart) { // separating axis (cached per pair) before the clipping
        const int e = separating_edge(p_.world_vertices(i), p_.world_vertices(j), separator_[c]);
        separator_[c] = static_cast<std::int16_t>(e);
        apart = e >= 0;
      }
      if (apart || !overlap_geometry(p_.world_vertices(i), p_.world_vertices(j), {x[i], x[n_ + i]},
                                     {x[j], x[n_ + j]}, scratch, g)) {
        touching_[c] = 0;
        spring_[c] = 0.0;
        continue;
      }
      PairBodies b;
      b.ci = {x[i], x[n_ + i]};
      b.cj = {x[j], x[n_ + j]};
      b.vi = {v[i], v[n_ + i]};
      b.vj = {v[j], v[n_ + j]};
      b.wi = v[2 * n_ + i];
      b.wj = v[2 * n_ + j];
      b.mi = p_.mass[i];
      b.mj = p_.mass[j];
      b.di = p_.diameter[i];
      b.dj = p_.diameter[j];
      const ContactForce f = contact_force(law, g, b, dt, spring_[c]);
      pair_force_[c] = f.on_j;
      pair_elastic_[c] = f.elastic_on_j;
      pair_point_[c] = g.centroid;
      pair_line_[c] = g.line_length;
      touching_[c] = 1;
      ++touching;
    }
  }
  contacts_ = touching;
  profile_.contact_evaluations += touching;
}

void Solver::bond_forces() {
  if (!bonds_) return;
  PoseView pose{d_[0].data(), d_[0].data() + n_, d_[0].data() + 2 * n_, n_};
  const std::size_t detached = bonds_->update(pose, bond_out_);
  if (detached > 0) detach_bonds();
}

void Solver::detach_bonds() {
  // The bonds that detached in this update: their pairs become contact
  // candidates and their particles active (paper §4.1), added to the list at
  // the next broad phase without a rebuild.
  const bool detection = settings_.contact.stiffness != 0.0; // else nothing is ever detected
  for (std::size_t b = 0; b < bond_intact_.size(); ++b) {
    if (!bond_intact_[b] || bonds_->intact(b)) continue;
    bond_intact_[b] = 0;
    const std::uint32_t i = bond_master_[b], j = bond_slave_[b];
    if (!detection) continue;
    broad_.detach(pair_key(i, j), i, j);
    detached_ends_.push_back(i);
    detached_ends_.push_back(j);
  }
}

void Solver::update_external_forces(double t) {
  std::fill(f_ext_.begin(), f_ext_.end(), 0.0);
  for (const Group& grp : groups_) {
    const double share = grp.force_factor(t) / static_cast<double>(grp.members.size());
    for (int c = 0; c < 3; ++c) {
      if (grp.force[c] == 0.0) continue;
      for (std::uint32_t i : grp.members) f_ext_[static_cast<std::size_t>(c) * n_ + i] += grp.force[c] * share;
    }
  }
}

void Solver::gather_forces(double t, bool within_step) {
  if (has_external_forces_) update_external_forces(t);
  // The interaction forces (contacts in slot order, then bonds in bond order,
  // Eq. 5) scattered onto the particles and turned into accelerations,
  // Eq. (4): M·ẍ = f + g (+ external group forces); terms a scene does not
  // have (f_ext, g) are left out rather than added as zeros. In parallel each
  // thread owns a block of particles and streams through all slots and bonds,
  // adding only to its own particles: every particle receives the same
  // additions in the same order as in the serial pass, so the bits are the
  // same for any thread count (a per-particle gather through index lists was
  // tried first: same bits, but its random reads of the bond forces made it
  // 2× slower once the bond state no longer fits in the cache).
  const double gx = settings_.gravity.x, gy = settings_.gravity.y;
  const int terms = has_external_forces_ ? 2 : (gx != 0.0 || gy != 0.0) ? 1 : 0;
  const double* x = d_[0].data();
  const double* im = p_.inv_mass.data();
  const double* fe = f_ext_.data();
  double* fx = f_int_.data();
  double* fy = fx + n_;
  double* fm = fy + n_;
  double* acc = accel_.data();
  const std::size_t n = n_;
  // Captured by value: the array pointers are then the closure's own copies,
  // which GCC keeps in registers; captured by reference they were reloaded
  // after every store of a force (≈ 10 µs of the 60 at the start of the §5
  // sample). Keeping a master's sums in registers over its run of bonds was
  // also tried: 6 µs faster before the peak, 20–25 µs slower after it (a
  // mispredicted branch per run while the loads miss the cache): not kept.
  const auto scatter = [=, this](std::size_t lo, std::size_t hi) {
    const std::size_t len = hi - lo; // q is owned if q − lo < len (unsigned)
    for (std::size_t i = lo; i < hi; ++i) fx[i] = 0.0, fy[i] = 0.0, fm[i] = 0.0;
    for (const std::uint32_t c : near_pairs_) { // only near pairs can touch, ascending
      if (!touching_[c]) continue;
      const std::size_t i = key_first(keys_[c]), j = key_second(keys_[c]);
      const Vec2 f = pair_force_[c], at = pair_point_[c];
      if (j - lo < len) fx[j] += f.x, fy[j] += f.y, fm[j] += cross(at - Vec2{x[j], x[n + j]}, f);
      if (i - lo < len) fx[i] -= f.x, fy[i] -= f.y, fm[i] -= cross(at - Vec2{x[i], x[n + i]}, f);
    }
    const std::uint32_t* master = bond_master_.data();
    const std::uint32_t* slave = bond_slave_.data();
    const BondForce* out = bond_out_.data();
    const std::size_t bonds = bond_out_.size();
    for (std::size_t b = 0; b < bonds; ++b) {
      const BondForce& f = out[b];
      const std::size_t i = master[b], j = slave[b];
      if (j - lo < len) fx[j] += f.force_on_slave.x, fy[j] += f.force_on_slave.y;
      if (i - lo < len) fx[i] -= f.force_on_slave.x, fy[i] -= f.force_on_slave.y;
      if (i - lo < len) fm[i] += f.moment_on_master;
      if (j - lo < len) fm[j] += f.moment_on_slave;
    }
    for (std::size_t i = lo; i < hi; ++i) {
      if (terms == 2) {
        acc[i] = (fx[i] + fe[i]) * im[i] + gx;
        acc[n + i] = (fy[i] + fe[n + i]) * im[n + i] + gy;
        acc[2 * n + i] = (fm[i] + fe[2 * n + i]) * im[2 * n + i];
      } else if (terms == 1) {
        acc[i] = fx[i] * im[i] + gx;
        acc[n + i] = fy[i] * im[n + i] + gy;
        acc[2 * n + i] = fm[i] * im[2 * n + i];
      } else {
        acc[i] = fx[i] * im[i];
        acc[n + i] = fy[i] * im[n + i];
        acc[2 * n + i] = fm[i] * im[2 * n + i];
      }
    }
  };
  if (n < settings_.parallel_min_gather_particles || omp_get_max_threads() == 1) {
    scatter(0, n);
  } else {
#pragma omp parallel
    {
      const auto me = static_cast<std::size_t>(omp_get_thread_num());
      const auto threads = static_cast<std::size_t>(omp_get_num_threads());
      scatter(n * me / threads, n * (me + 1) / threads);
    }
  }
  // Prescribed dofs follow their velocity history; groups' reactions.
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const Group& grp = groups_[g];
    std::array<double, 3> r{0.0, 0.0, 0.0};
    for (int c = 0; c < 3; ++c) {
      const double a = grp.mode[c] == DofMode::velocity ? drive_at(grp.profile[c], clock_, t).a : 0.0;
      for (std::uint32_t i : grp.members) {
        const std::size_t dof = static_cast<std::size_t>(c) * n_ + i;
        r[static_cast<std::size_t>(c)] += f_int_[dof];
        if (grp.mode[c] != DofMode::free) accel_[dof] = a;
      }
    }
    reactions_[g] = r;
  }
  // Hinged platens (glued rows; a group is never both hinged and a friction
  // platen, kinematics.cpp).
  for (Group& grp : groups_)
    if (grp.hinge)
      advance_hinges(grp.mode[1] == DofMode::velocity ? drive_at(grp.profile[1], clock_, t).a : 0.0, grp, within_step);
  // Platen friction (uniaxial test), from the support forces just gathered;
  // it corrects the accelerations of its particles' free x and θ dofs
  // (kinematics.hpp), which the reactions above do not read.
  for (Group& grp : groups_)
    if (grp.friction > 0.0)
      apply_platen_friction(grp, n_, x, f_int_.data(), p_.mass.data(), im,
                            grp.mode[1] == DofMode::velocity ? drive_at(grp.profile[1], clock_, t).a : 0.0,
                            f_ext_.data(), acc);
}

double Solver::kinetic_energy() const {
  double ke = 0.0;
  const double* v = d_[1].data();
  for (std::size_t k = 0; k < 3 * n_; ++k) ke += 0.5 * v[k] * v[k] / p_.inv_mass[k];
  return ke;
}

StepResult Solver::account_energy() {
  const double* x = d_[0].data();
  const double* v = d_[1].data();
  // Contact powers at the new velocities: the rate at which elastic energy is
  // stored (−f_el·v_rel) and at which damping and friction dissipate.
  // Only near pairs can touch (narrow_phase), and they are ascending: the
  // same sum as over all slots.
  double p_el = 0.0, p_diss = 0.0;
  for (const std::uint32_t c : near_pairs_) {
    if (!touching_[c]) continue;
    const std::size_t i = key_first(keys_[c]), j = key_second(keys_[c]);
    PairBodies b;
    b.ci = {x[i], x[n_ + i]};
    b.cj = {x[j], x[n_ + j]};
    b.vi = {v[i], v[n_ + i]};
    b.vj = {v[j], v[n_ + j]};
    b.wi = v[2 * n_ + i];
    b.wj = v[2 * n_ + j];
    const Vec2 vr = relative_velocity_at(b, pair_point_[c]);
    p_el -= dot(pair_elastic_[c], vr);
    p_diss -= dot(pair_force_[c] - pair_elastic_[c], vr);
  }
  // External and support powers; support force = M·a − f_int − f_ext − M·g.
  // Only the terms a scene has: external forces and prescribed dofs are
  // visited only if there are any (the sums keep the ascending dof order).
  double p_ext = 0.0, p_sup = 0.0;
  const double g[3] = {settings_.gravity.x, settings_.gravity.y, 0.0};
  if (has_external_forces_)
    for (std::size_t k = 0; k < 3 * n_; ++k) p_ext += f_ext_[k] * v[k];
  for (const std::uint32_t k : prescribed_dofs_) {
    const double m = 1.0 / p_.inv_mass[k];
    p_sup += (m * accel_[k] - f_int_[k] - f_ext_[k] - m * g[k / n_]) * v[k];
  }
  // Particle damping: its forces of this step at the new velocities.
  const double p_damp = damp_delta_.empty() ? 0.0 : damping_power(3 * n_, damp_mass_.data(), damp_delta_.data(), v);
  if (step_ > 0) { // trapezoid rule over the step just taken
    const double h = 0.5 * dt_;
    if (!damp_delta_.empty()) energy_.damping_dissipated += h * (power_damping_ + p_damp);
    energy_.contact_elastic += h * (power_elastic_ + p_el);
    energy_.contact_dissipated += h * (power_dissipated_ + p_diss);
    energy_.external_work += h * (power_external_ + p_ext);
    energy_.prescribed_work += h * (power_prescribed_ + p_sup);
  }
  power_elastic_ = p_el, power_dissipated_ = p_diss, power_external_ = p_ext, power_prescribed_ = p_sup;
  power_damping_ = p_damp;
  double wg = 0.0; // closed form; no loop when there is no gravity
  if (g[0] != 0.0 || g[1] != 0.0)
    for (std::size_t i = 0; i < n_; ++i)
      wg += p_.mass[i] * (g[0] * (x[i] - x0_[i]) + g[1] * (x[n_ + i] - x0_[n_ + i]));
  energy_.gravity_work = wg;
  energy_.kinetic = kinetic_energy();
  if (bonds_) {
    energy_.bond_elastic = bonds_->elastic_energy();
    energy_.bond_dissipated = bonds_->dissipated_energy();
  }

  // Stability: a non-finite state, or more kinetic energy than was ever put in.
  StepResult r;
  const double ratio = critical_time_step() > 0 && std::isfinite(dt_crit_) ? dt_ / critical_time_step() : 0.0;
  char buf[512];
  if (!std::isfinite(energy_.kinetic) || !std::isfinite(wg)) {
    std::size_t bad = 0;
    for (std::size_t k = 0; k < 3 * n_; ++k)
      if (!std::isfinite(x[k]) || !std::isfinite(v[k])) {
        bad = k % n_;
        break;
      }
    std::snprintf(buf, sizeof buf, "step %zu (t = %.6g s): non-finite state at particle %zu; dt/dt_crit = %.3g",
                  step_, time_, bad, ratio);
    r = {false, buf};
    return r;
  }
  const double positive_work = std::max(0.0, energy_.gravity_work + energy_.prescribed_work + energy_.external_work);
  const double supplied = energy_supplied0_ + positive_work;
  // An energy balance off by energy_factor/5 (default 2) times everything put in is also a
  // blow-up (the kinetic energy may already have left with flying particles).
  const double scale = energy_scale() + positive_work;
  const bool balance_broken = scale > 1e-30 && std::abs(energy_.balance_error()) > 0.2 * settings_.energy_factor * scale;
  if ((energy_.kinetic > settings_.energy_factor * supplied && energy_.kinetic > 1e-30) || balance_broken) {
    std::size_t fastest = 0;
    double best = -1.0;
    for (std::size_t i = 0; i < n_; ++i) {
      const double e = (v[i] * v[i] + v[n_ + i] * v[n_ + i]) * p_.mass[i] + v[2 * n_ + i] * v[2 * n_ + i] * p_.inertia[i];
      if (e > best) best = e, fastest = i;
    }
    std::snprintf(buf, sizeof buf,
                  "step %zu (t = %.6g s): energy blow-up: kinetic energy %.3g J/m, energy supplied %.3g J/m, balance "
                  "error %.3g J/m; fastest particle %zu; dt/dt_crit = %.3g",
                  step_, time_, energy_.kinetic, supplied, energy_.balance_error(), fastest, ratio);
    r = {false, buf};
  }
  return r;
}

double Solver::energy_scale() const {
  refresh_initial_energy();
  return energy_supplied0_ + std::abs(energy_.gravity_work) + std::abs(energy_.prescribed_work) +
         std::abs(energy_.external_work);
}

void Solver::estimate_critical_time_step() {
  const std::vector<double> w2 = oscillator_frequencies_squared();
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n_; ++i)
    if (w2[i] > 0.0) dt = std::min(dt, 2.0 / std::sqrt(w2[i]));
  dt_crit_ = dt;
}

std::vector<double> Solver::oscillator_frequencies_squared() const {
  std::vector<double> kt(n_, 0.0), kr(n_, 0.0), present(n_, 0.0);
  const double ep = settings_.contact.stiffness;
  const double* x = d_[0].data();
  // Present contacts: the stiffness a contact reaches face-on, E_p·min(d_i,d_j)/d_c.
  for (std::size_t c = 0; c < keys_.size(); ++c) {
    if (!touching_[c]) continue;
    const std::size_t i = key_first(keys_[c]), j = key_second(keys_[c]);
    const double di = p_.diameter[i], dj = p_.diameter[j];
    const double k = ep * std::min(di, dj) * (di + dj) / (di * dj);
    for (std::size_t q : {i, j}) {
      const Vec2 arm = pair_point_[c] - Vec2{x[q], x[n_ + q]};
      kt[q] += k;
      kr[q] += k * dot(arm, arm);
      present[q] += 1.0;
    }
  }
  // Contacts that will form: pad to the assumed count with a face-on contact
  // with an equal neighbour (k = 2·E_p, lever arm d/2).
  if (ep > 0.0 && broad_.any_active())
    for (std::size_t i = 0; i < n_; ++i) {
      const double extra = std::max(0.0, settings_.assumed_contacts - present[i]);
      kt[i] += extra * 2.0 * ep;
      kr[i] += extra * 2.0 * ep * 0.25 * p_.diameter[i] * p_.diameter[i];
    }
  if (bonds_) bonds_->add_stiffness(kt, kr);
  std::vector<double> w2(n_);
  for (std::size_t i = 0; i < n_; ++i) w2[i] = std::max(2.0 * kt[i] / p_.mass[i], 2.0 * kr[i] / p_.inertia[i]);
  return w2;
}

std::array<double, 3> Solver::mean_displacement(std::size_t g) const {
  std::array<double, 3> s{0.0, 0.0, 0.0};
  const Group& grp = groups_[g];
  for (std::uint32_t i : grp.members)
    for (std::size_t c = 0; c < 3; ++c) s[c] += d_[0][c * n_ + i] - x0_[c * n_ + i];
  for (double& v : s) v /= static_cast<double>(grp.members.size());
  return s;
}

} // namespace dem
