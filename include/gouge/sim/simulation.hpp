#pragma once
/// @file
/// `gouge::Simulation<Law, Integrator>`: a sheared packing of rigid convex polygons.
///
/// The particle store is a structure of arrays in sample order. Each step:
///   1. the integrator predicts all degrees of freedom; the wall layers are put on their lines;
///   2. the Verlet list is rebuilt if some particle moved more than skin/2 (histories carried over);
///   3. world-frame vertices and boxes are computed once per particle;
///   4. every listed pair is tested (box; for a pair apart in the last step, the separating axis
///      found then, skipped while the pair was apart along it by more than its vertices have moved
///      since; then overlap()); the law gives the force and the new history of each contact;
///      forces, torques and wall loads are accumulated;
///   5. a non-finite value, a position the neighbour grid cannot index (step 2) or a containment
///      stops the step with a SimulationError;
///   6. the integrator corrects with the accelerations; the walls are put on their lines again.
/// Nothing in the loop allocates (after the first steps) or calls a virtual function. On several
/// threads (set_threads) steps 3 and 4 run in fixed chunks, with the same results.
///
/// The default Simulation<DefaultLaw, Gear5> and Simulation<DefaultLaw, VelocityVerlet> are
/// compiled into gouge::core (lib/sim/simulation.cpp).

#include <gouge/boundary/shear_cell.hpp>
#include <gouge/contact/default_law.hpp>
#include <gouge/contact/law.hpp>
#include <gouge/contact/pair.hpp>
#include <gouge/geometry/box.hpp>
#include <gouge/geometry/overlap.hpp>
#include <gouge/geometry/polygon.hpp>
#include <gouge/integrate/gear.hpp>
#include <gouge/integrate/integrator.hpp>
#include <gouge/integrate/time_step.hpp>
#include <gouge/integrate/verlet.hpp>
#include <gouge/io/archive.hpp>
#include <gouge/neighbor/verlet_list.hpp>
#include <gouge/sample/sample.hpp>
#include <gouge/sim/error.hpp>
#include <gouge/sim/observables.hpp>
#include <gouge/sim/thread_pool.hpp>
#include <gouge/sim/parameters.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace gouge {

/// Mean mass of the bulk particles of a sample at areal density rho (all particles if no bulk).
[[nodiscard]] inline double mean_bulk_mass(const sample::Sample& s, double rho) {
  double sum = 0, all = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < s.cells.size(); ++k) {
    const double m = rho * geometry::area(s.cells[k]);
    all += m;
    if (s.kinds[k] == sample::Kind::bulk) {
      sum += m;
      ++n;
    }
  }
  if (n > 0) return sum / static_cast<double>(n);
  return s.cells.empty() ? 0.0 : all / static_cast<double>(s.cells.size());
}

/// Per-contact state kept between steps and shown to output. Trivially copyable (checkpoints).
template <class History>
struct ContactRecord {
  History history{};        ///< the law's history
  double fn = 0, ft = 0;    ///< last forces on i (normal, tangential)
  double xi = 0;            ///< ξ for output
  double delta = 0;         ///< δ
  double length = 0;        ///< |S|: also the fallback when S vanishes
  double energy = 0;        ///< stored elastic energy
  double px = 0, py = 0;    ///< application point (i's frame of images)
  double nx = 1, ny = 0;    ///< normal, i into j: also the fallback when S vanishes
  double sx = 0, sy = 0;    ///< while apart: the last separating axis found (0, 0: none yet)
  std::uint8_t active = 0;  ///< 1 when the pair overlaps
  std::uint8_t sliding = 0; ///< 1 at the Coulomb limit
};

/// A shear simulation of polygons with contact law Law and integrator Integ.
template <ContactLaw Law = DefaultLaw, Integrator Integ = VelocityVerlet>
class Simulation {
 public:
  using law_type = Law;                   ///< the contact law
  using integrator_type = Integ;          ///< the integrator
  using History = typename Law::History;  ///< per-contact history of the law
  using Record = ContactRecord<History>;  ///< per-pair record

  /// Builds the simulation from a sample (particles at rest, walls moving) with a given law.
  /// Throws std::invalid_argument naming the parameter when a parameter is out of range, when
  /// Δt is above the integrator's stability bound (the message says which Δt would do), or when
  /// the sample is inconsistent.
  Simulation(const sample::Sample& sample, const SimulationParameters& params, Law law)
      : params_(params), law_(std::move(law)), n_(sample.cells.size()), width_(sample.width),
        integ_(3 * sample.cells.size(), params.dt, params.integrator),
        list_(sample.width > 0 ? sample.width : 1.0, 1.0) {
    setup(sample);
  }

  /// Builds the simulation with the default law made from params.material, its damping set
  /// for the reference pair m_eff = m̄/2 (m̄ the mean bulk mass).
  Simulation(const sample::Sample& sample, const SimulationParameters& params)
    requires std::same_as<Law, DefaultLaw>
      : Simulation(sample, params, make_default_law(params.material, 0.5 * mean_bulk_mass(sample, params.material.density))) {}

  /// Advances one time step. Throws SimulationError (see error.hpp) when the step produces a
  /// non-finite value, a position out of the neighbour grid's range or a containment.
  void step() {
    PhaseClock clock(timing_);
    integ_.predict();
    const double t = static_cast<double>(step_ + 1) * params_.dt;
    impose_walls(t);
    clock.lap(times_.integration);
    if (list_.needs_rebuild(neighbor_input())) {
      try {
        rebuild();
      } catch (const NeighborInputError& e) {
        report_neighbor_input(e);
      }
    }
    clock.lap(times_.neighbors);
    update_world();
    clock.lap(times_.vertices);
    compute_forces();
    clock.lap(times_.contacts);
    integ_.correct(acc_);
    impose_walls(t);
    clock.lap(times_.integration);
    times_.steps += timing_ ? 1U : 0U;
    ++step_;
  }

  /// Turns the per-phase wall-clock timing of step() on or off (off by default; costs ~0.1 µs a step).
  void set_phase_timing(bool on) noexcept { timing_ = on; }
  /// Accumulated phase times (not part of the checkpointed state).
  [[nodiscard]] const PhaseTimes& phase_times() const noexcept { return times_; }
  /// Forgets the accumulated phase times.
  void reset_phase_times() noexcept { times_ = {}; }

  /// Computes the contacts, the world vertices and the forces on n threads (1 by default: the
  /// serial loop). The pairs are split into fixed chunks and each particle's force is summed from
  /// its pairs in list order, as the serial loop adds them, so that the trajectory is bit for bit
  /// the same for every n (thread_pool.hpp). Pays from about 32 × 32
  /// particles on (docs/performance.md). The law's evaluate() is then called concurrently (it
  /// is const and pure).
  /// Throws std::invalid_argument for n = 0.
  void set_threads(unsigned n) {
    if (n == 0) throw std::invalid_argument("threads must be at least 1");
    threads_ = n;
    pool_.reset();
    if (n > 1) pool_.emplace(n);
    images_.resize(n);
  }
  /// The number of threads set by set_threads().
  [[nodiscard]] unsigned threads() const noexcept { return threads_; }

  /// Runs `steps` steps and calls observer(*this) after every `every`-th step (every = 0: never).
  template <class Observer>
  void run(std::uint64_t steps, std::uint64_t every, Observer&& observer) {
    for (std::uint64_t s = 0; s < steps; ++s) {
      step();
      if (every != 0 && step_ % every == 0) observer(std::as_const(*this));
    }
  }
  /// Runs `steps` steps.
  void run(std::uint64_t steps) {
    for (std::uint64_t s = 0; s < steps; ++s) step();
  }

  // ---- global quantities ------------------------------------------------------------------

  /// Steps done since the start.
  [[nodiscard]] std::uint64_t steps() const noexcept { return step_; }
  /// Simulated time t = steps × Δt (s).
  [[nodiscard]] double time() const noexcept { return static_cast<double>(step_) * params_.dt; }
  /// γ = (v_top − v_bottom) t / h.
  [[nodiscard]] double strain() const noexcept {
    return gap_ > 0 ? (walls_.top - walls_.bottom) * time() / gap_ : 0.0;
  }
  /// Gap h between the centre lines (mean centroid height) of the two wall layers (m).
  [[nodiscard]] double gap() const noexcept { return gap_; }
  /// Centre line (mean centroid height) of the bottom wall layer (m); top_line() − bottom_line() = gap().
  [[nodiscard]] double bottom_line() const noexcept { return y_bottom_; }
  /// Centre line of the top wall layer (m).
  [[nodiscard]] double top_line() const noexcept { return y_bottom_ + gap_; }
  /// Period L_x (m).
  [[nodiscard]] double width() const noexcept { return width_; }
  /// The parameters the simulation was built with.
  [[nodiscard]] const SimulationParameters& parameters() const noexcept { return params_; }
  /// The contact law in use (for the default law: its resolved k_n, ν_n, k_t, ν_t, μ).
  [[nodiscard]] const Law& law() const noexcept { return law_; }
  /// Horizontal velocities of the two wall layers (m/s).
  [[nodiscard]] const WallVelocities& wall_velocities() const noexcept { return walls_; }
  /// Mean particle size ℓ̄ = √(mean cell area) (m).
  [[nodiscard]] double mean_size() const noexcept { return mean_size_; }
  /// The time-step rule's figures for this law and sample (integrate/time_step.hpp): the
  /// contact time t* of the lightest contact, rotation and dashpot included, and the largest Δt.
  [[nodiscard]] const TimeStepLimit& time_step_limit() const noexcept { return limit_; }

  /// The global observables now (O(particles + pairs)).
  [[nodiscard]] Observables observe() const {
    Observables o = observe_scalars();
    const double area = width_ * (gap_ > 0 ? gap_ : 1.0);
    for_each_contact([&](const ContactView& c) {
      const Vec2 f_on_j = -(c.fn * c.normal + c.ft * perp(c.normal));
      o.contact_stress += f_on_j * c.branch.transpose();
    });
    o.contact_stress /= area;
    return o;
  }

  /// The observables of one pass over the particles (O(particles)), for sampling every step:
  /// all of observe() but the contact stress, which stays zero.
  [[nodiscard]] Observables observe_scalars() const {
    Observables o;
    o.step = step_;
    o.time = time();
    o.strain = strain();
    for (std::size_t k = 0; k < n_; ++k) {
      if (kind_[k] != sample::Kind::bulk) continue;
      const double vx = integ_.velocity(k), vy = integ_.velocity(n_ + k), w = integ_.velocity(2 * n_ + k);
      o.kinetic_translational += 0.5 * mass_[k] * (vx * vx + vy * vy);
      o.kinetic_rotational += 0.5 * inertia_[k] * w * w;
      const double va = affine_velocity(integ_.position(n_ + k));
      o.k0_affine += 0.5 * mass_[k] * va * va;
      if (profile_samples_ > 0) {
        const double vp = profile_mean(integ_.position(n_ + k));
        o.k0_profile += 0.5 * mass_[k] * vp * vp;
      }
    }
    o.kinetic = o.kinetic_translational + o.kinetic_rotational;
    o.profile_samples = profile_samples_;
    o.shear_force_top = -wall_force_[2];
    o.shear_force_bottom = wall_force_[0];
    o.normal_force_top = wall_force_[3];
    o.normal_force_bottom = -wall_force_[1];
    o.shear_force = 0.5 * (o.shear_force_top + o.shear_force_bottom);
    o.normal_force = 0.5 * (o.normal_force_top + o.normal_force_bottom);
    o.friction_ratio = o.normal_force != 0.0 ? o.shear_force / o.normal_force : 0.0;
    o.shear_stress = o.shear_force / width_;
    o.normal_stress = o.normal_force / width_;
    o.stored_energy = stored_energy_;
    o.contacts = n_contacts_;
    o.sliding_fraction = n_contacts_ > 0 ? static_cast<double>(n_sliding_) / n_contacts_ : 0.0;
    o.coordination = n_bulk_ > 0 ? static_cast<double>(2 * n_bulk_bulk_ + (n_contacts_ - n_bulk_bulk_)) /
                                       static_cast<double>(n_bulk_)
                                 : 0.0;
    o.multiple_crossings = multiple_crossings_;
    o.vanishing_lines = vanishing_lines_;
    o.neighbor_builds = list_.builds();
    return o;
  }

  // ---- K0 profile ---------------------------------------------------------------------------

  /// Adds the current bulk velocities to the binned profile ⟨v_x⟩(y) behind Observables::k0_profile.
  void accumulate_profile() {
    for (std::size_t k = 0; k < n_; ++k) {
      if (kind_[k] != sample::Kind::bulk) continue;
      const std::size_t b = bin_of(integ_.position(n_ + k));
      profile_sum_[b] += integ_.velocity(k);
      profile_count_[b] += 1.0;
    }
    ++profile_samples_;
  }
  /// Forgets the accumulated profile (e.g. at the end of the transient).
  void reset_profile() {
    std::fill(profile_sum_.begin(), profile_sum_.end(), 0.0);
    std::fill(profile_count_.begin(), profile_count_.end(), 0.0);
    profile_samples_ = 0;
  }
  /// Bin centres (m) and mean ⟨v_x⟩ (m/s) of the accumulated profile (0 in empty bins).
  [[nodiscard]] std::vector<std::pair<double, double>> profile() const {
    std::vector<std::pair<double, double>> out;
    const double dy = gap_ / static_cast<double>(profile_sum_.size());
    for (std::size_t b = 0; b < profile_sum_.size(); ++b)
      out.emplace_back(y_bottom_ + (static_cast<double>(b) + 0.5) * dy,
                       profile_count_[b] > 0 ? profile_sum_[b] / profile_count_[b] : 0.0);
    return out;
  }

  // ---- particles ----------------------------------------------------------------------------

  /// Number of particles (bulk and wall), in sample order.
  [[nodiscard]] std::size_t size() const noexcept { return n_; }
  /// Number of bulk (free) particles.
  [[nodiscard]] std::size_t bulk_count() const noexcept { return n_bulk_; }
  /// Bulk or which wall layer particle k belongs to.
  [[nodiscard]] sample::Kind kind(std::size_t k) const noexcept { return kind_[k]; }
  /// Mass ρA of particle k (kg per unit thickness).
  [[nodiscard]] double mass(std::size_t k) const noexcept { return mass_[k]; }
  /// Moment of inertia about the centroid ρ∫r² dA (kg m²).
  [[nodiscard]] double inertia(std::size_t k) const noexcept { return inertia_[k]; }
  /// Centre of mass (x unwrapped: add any multiple of the width).
  [[nodiscard]] Vec2 position(std::size_t k) const noexcept { return {integ_.position(k), integ_.position(n_ + k)}; }
  /// Orientation θ, which is also the accumulated rotation since the start (rad, not wrapped).
  [[nodiscard]] double rotation(std::size_t k) const noexcept { return integ_.position(2 * n_ + k); }
  /// Velocity of particle k (m/s).
  [[nodiscard]] Vec2 velocity(std::size_t k) const noexcept { return {integ_.velocity(k), integ_.velocity(n_ + k)}; }
  /// Angular velocity ω of particle k (rad/s).
  [[nodiscard]] double angular_velocity(std::size_t k) const noexcept { return integ_.velocity(2 * n_ + k); }
  /// Net contact force on particle k in the last step (N/m).
  [[nodiscard]] Vec2 force(std::size_t k) const noexcept { return {force_[k], force_[n_ + k]}; }
  /// Net torque on particle k in the last step (N).
  [[nodiscard]] double torque(std::size_t k) const noexcept { return force_[2 * n_ + k]; }
  /// World-frame vertices (counter-clockwise) of particle k at the last force evaluation.
  [[nodiscard]] std::span<const Vec2> vertices(std::size_t k) const noexcept { return world_[k].vertices(); }
  /// Body-frame vertices of particle k (about its centroid, at θ = 0).
  [[nodiscard]] std::span<const Vec2> body_vertices(std::size_t k) const noexcept { return body_[k].vertices(); }

  /// Sets the velocity and spin of a bulk particle (initial conditions, tests).
  void set_velocity(std::size_t k, const Vec2& v, double omega) {
    if (kind_[k] != sample::Kind::bulk) throw std::invalid_argument("set_velocity: particle " + std::to_string(k) + " is a wall particle");
    integ_.set(k, integ_.position(k), v.x());
    integ_.set(n_ + k, integ_.position(n_ + k), v.y());
    integ_.set(2 * n_ + k, integ_.position(2 * n_ + k), omega);
  }

  // ---- contacts -----------------------------------------------------------------------------

  /// Calls f(const ContactView&) for every contact of the last step, in (i, j) order.
  template <class F>
  void for_each_contact(F&& f) const {
    const auto pairs = list_.pairs();
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const Record& r = records_[p];
      if (r.active == 0) continue;
      ContactView c;
      c.i = pairs[p].i;
      c.j = pairs[p].j;
      c.point = {r.px, r.py};
      c.normal = {r.nx, r.ny};
      c.branch = {minimum_image(integ_.position(c.j) - integ_.position(c.i), width_),
                  integ_.position(n_ + c.j) - integ_.position(n_ + c.i)};
      c.delta = r.delta;
      c.length = r.length;
      c.xi = r.xi;
      c.fn = r.fn;
      c.ft = r.ft;
      c.energy = r.energy;
      c.sliding = r.sliding != 0;
      f(std::as_const(c));
    }
  }
  /// The candidate pairs and their records (same order; records with active = 0 are not contacts).
  [[nodiscard]] std::span<const NeighborPair> pairs() const noexcept { return list_.pairs(); }
  /// Records parallel to pairs().
  [[nodiscard]] std::span<const Record> records() const noexcept { return records_; }

  // ---- checkpoints --------------------------------------------------------------------------

  /// Visits every piece of state as named entries, `ar("sim.step", step)` (io/archive.hpp:
  /// io::BinaryWriter writes, io::BinaryReader restores, from a file or from bytes in memory).
  /// Restoring into a Simulation built from the same sample and parameters makes the continued
  /// run bit-identical to the uninterrupted one.
  /// A restored state is checked before use (sizes, indices, pair list, finite values, step count
  /// against the wall positions), so that no input, however crafted, reads out of bounds: on any
  /// problem it throws std::runtime_error naming the entry ("does not fit" for another sample)
  /// and the simulation keeps the state it had before the call.
  template <class Archive>
  void serialize(Archive& ar) {
    if constexpr (detail::restoring_archive<Archive>) {
      io::BinaryWriter backup(backup_kind, 1);
      visit_state(backup);
      try {
        visit_state(ar);
        validate_restored();
      } catch (...) {
        io::BinaryReader previous(backup.bytes(), "the state before the restore", backup_kind, 1);
        visit_state(previous);
        reset_pair_cache();
        update_world();
        throw;
      }
    } else {
      visit_state(ar);
    }
    reset_pair_cache();
    update_world();
  }

 private:
  /// Chunks of the work shared by the threads (ThreadPool::run_chunks): pairs and particles.
  static constexpr std::size_t pair_chunk = 128, particle_chunk = 64;
  /// The largest step count a checkpoint may hold: 2^53, where step × Δt stops being exact.
  static constexpr std::uint64_t max_checkpoint_steps = std::uint64_t{1} << 53;
  /// Kind of the in-memory archive that keeps the state while a restore is tried.
  static constexpr const char* backup_kind = "gouge::Simulation state";

  /// Forwards the integrator's entries and checks, when restoring, that each is an array of
  /// 3 n finite values (the integrators check nothing themselves).
  template <class Archive>
  struct IntegratorEntries {
    Archive& ar;
    std::size_t dofs;
    template <class T>
    void operator()(std::string_view name, T& value) {
      ar(name, value);
      if constexpr (detail::restoring_archive<Archive> && std::is_same_v<T, std::vector<double>>)
        check_finite_array(name, value, dofs);
    }
  };

  static void check_finite_array(std::string_view name, const std::vector<double>& v, std::size_t size) {
    if (v.size() != size)
      throw std::runtime_error(fmt::format("checkpoint: {} has {} values, expected {}", name, v.size(), size));
    for (std::size_t k = 0; k < v.size(); ++k)
      if (!std::isfinite(v[k])) throw std::runtime_error(fmt::format("checkpoint: {}[{}] is not finite", name, k));
  }

  template <class Archive>
  void visit_state(Archive& ar) {
    ar("sim.particles", n_checked_);
    if constexpr (detail::restoring_archive<Archive>) {
      if (n_checked_ != n_)
        throw std::runtime_error("checkpoint does not fit this simulation (" + std::to_string(n_checked_) +
                                 " particles stored, " + std::to_string(n_) + " here)");
    }
    ar("sim.step", step_);
    IntegratorEntries<Archive> integ_entries{ar, 3 * n_};
    integ_.serialize(integ_entries);
    list_.serialize(ar);
    ar("sim.records", records_);
    ar("sim.force", force_);
    ar("sim.acc", acc_);
    ar("sim.wall_force", wall_force_);
    ar("sim.stored_energy", stored_energy_);
    ar("sim.contacts", n_contacts_);
    ar("sim.sliding", n_sliding_);
    ar("sim.bulk_bulk", n_bulk_bulk_);
    ar("sim.multiple_crossings", multiple_crossings_);
    ar("sim.vanishing_lines", vanishing_lines_);
    ar("sim.profile_sum", profile_sum_);
    ar("sim.profile_count", profile_count_);
    ar("sim.profile_samples", profile_samples_);
  }

  /// The structural checks of a restored state (see serialize()).
  void validate_restored() const {
    const auto fail = [](const std::string& what) { throw std::runtime_error("checkpoint: " + what); };
    if (n_checked_ != n_ || integ_.size() != 3 * n_)
      throw std::runtime_error("checkpoint does not fit this simulation (" + std::to_string(n_checked_) +
                               " particles stored, " + std::to_string(n_) + " here)");
    if (step_ > max_checkpoint_steps)
      fail(fmt::format("sim.step = {} is above 2^53 = {} (step x dt would not be exact)", step_, max_checkpoint_steps));
    const double t = time();
    // positions: near the sample (x within 10^9 periods, y within a gap of the wall lines), so
    // that the next rebuild's grid stays small; walls exactly where the step count puts them
    const double margin = gap_ + 10.0 * mean_size_;
    for (std::size_t k = 0; k < n_; ++k) {
      const double x = integ_.position(k), y = integ_.position(n_ + k);
      if (!(std::abs(x) <= 1e9 * width_))
        fail(fmt::format("particle {} is at x = {:g} m, more than 10^9 periods from the origin", k, x));
      if (!(y >= y_bottom_ - margin && y <= y_bottom_ + gap_ + margin))
        fail(fmt::format("particle {} is at y = {:g} m, more than the gap {:g} m outside the walls at {:g} and {:g} m",
                         k, y, gap_, y_bottom_, y_bottom_ + gap_));
      if (kind_[k] != sample::Kind::bulk) {
        const double v = kind_[k] == sample::Kind::top_wall ? walls_.top : walls_.bottom;
        const double expected = wall_x0_[k] + v * t;
        if (!(std::abs(x - expected) <= 1e-12 * (std::abs(expected) + width_)))  // the same sum when valid
          fail(fmt::format("wall particle {} is at x = {:.17g} m but sim.step = {} puts it at {:.17g} m", k, x, step_,
                           expected));
      }
    }
    list_.validate(neighbor_input());
    const auto pairs = list_.pairs();
    for (std::size_t p = 0; p < pairs.size(); ++p)
      if (group_[pairs[p].i] != 0 && group_[pairs[p].i] == group_[pairs[p].j])
        fail(fmt::format("neighbor.pairs[{}] = ({}, {}) joins two particles of one wall layer", p, pairs[p].i,
                         pairs[p].j));
    if (records_.size() != pairs.size())
      fail(fmt::format("sim.records has {} records for {} neighbor pairs", records_.size(), pairs.size()));
    std::size_t active = 0;
    for (std::size_t p = 0; p < records_.size(); ++p) {
      const Record& r = records_[p];
      const double values[] = {r.fn, r.ft, r.xi, r.delta, r.length, r.energy, r.px, r.py, r.nx, r.ny, r.sx, r.sy};
      for (const double v : values)
        if (!std::isfinite(v)) fail(fmt::format("sim.records[{}] holds a non-finite value", p));
      if (r.active > 1 || r.sliding > 1) fail(fmt::format("sim.records[{}] has a flag other than 0 or 1", p));
      active += r.active;
    }
    check_finite_array("sim.force", force_, 3 * n_);
    check_finite_array("sim.acc", acc_, 3 * n_);
    check_finite_array("sim.wall_force", wall_force_, 4);
    if (!std::isfinite(stored_energy_)) fail("sim.stored_energy is not finite");
    if (n_contacts_ != active)
      fail(fmt::format("sim.contacts = {} but {} records are active", n_contacts_, active));
    if (n_sliding_ > n_contacts_ || n_bulk_bulk_ > n_contacts_)
      fail(fmt::format("sim.sliding = {} or sim.bulk_bulk = {} exceeds sim.contacts = {}", n_sliding_, n_bulk_bulk_,
                       n_contacts_));
    check_finite_array("sim.profile_sum", profile_sum_, bins_);
    check_finite_array("sim.profile_count", profile_count_, bins_);
    for (std::size_t b = 0; b < bins_; ++b)
      if (profile_count_[b] < 0) fail(fmt::format("sim.profile_count[{}] is negative", b));
  }

  /// Adds the time since the last lap to a phase total when timing is on.
  struct PhaseClock {
    using clock = std::chrono::steady_clock;
    explicit PhaseClock(bool enabled) noexcept : on(enabled), last(enabled ? clock::now() : clock::time_point{}) {}
    bool on;
    clock::time_point last;
    void lap(double& total) noexcept {
      if (!on) return;
      const auto now = clock::now();
      total += std::chrono::duration<double>(now - last).count();
      last = now;
    }
  };

  // ---- set-up -------------------------------------------------------------------------------
  void setup(const sample::Sample& s) {
    const auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
    if (s.kinds.size() != n_) fail("sample: " + std::to_string(n_) + " cells but " + std::to_string(s.kinds.size()) + " kinds");
    if (n_ == 0) fail("sample: no particles");
    if (!(s.width > 0.0 && std::isfinite(s.width))) fail("sample: width must be positive");
    if (!(params_.material.density > 0.0)) fail("material.density must be positive");
    if (!(params_.dt > 0.0 && std::isfinite(params_.dt))) fail("run.dt must be positive");
    if (!std::isfinite(params_.shear_rate)) fail("run.shear_rate must be finite");
    if (!(params_.skin > 0.0)) fail("neighbor skin must be positive");
    n_checked_ = n_;
    mass_.resize(n_);
    inertia_.resize(n_);
    inv_mass_.resize(n_);
    inv_inertia_.resize(n_);
    radius_.resize(n_);
    kind_ = s.kinds;
    group_.resize(n_);
    body_.resize(n_);
    world_.resize(n_);
    box_.resize(n_);
    wall_x0_.assign(n_, 0.0);
    force_.assign(3 * n_, 0.0);
    acc_.assign(3 * n_, 0.0);
    wall_force_.assign(4, 0.0);
    double area_sum = 0, y_b = 0, y_t = 0;
    std::size_t n_b = 0, n_t = 0;
    for (std::size_t k = 0; k < n_; ++k) {
      const auto& cell = s.cells[k];
      const double a = geometry::area(cell);
      if (!(a > 0.0)) fail("sample: cell " + std::to_string(k) + " has no positive area");
      const Vec2 c = geometry::centroid(cell);
      area_sum += a;
      mass_[k] = params_.material.density * a;
      inertia_[k] = params_.material.density * geometry::polar_moment(cell);
      const bool bulk = kind_[k] == sample::Kind::bulk;
      inv_mass_[k] = bulk ? 1.0 / mass_[k] : 0.0;
      inv_inertia_[k] = bulk ? 1.0 / inertia_[k] : 0.0;
      group_[k] = static_cast<std::uint8_t>(kind_[k]);
      geometry::Polygon b;
      double r = 0;
      for (const Vec2& v : cell) {
        b.push_back(v - c);
        r = std::max(r, (v - c).norm());
      }
      body_[k] = b;
      world_[k] = b;
      radius_[k] = r;
      integ_.set(k, c.x(), 0.0);
      integ_.set(n_ + k, c.y(), 0.0);
      integ_.set(2 * n_ + k, 0.0, 0.0);
      wall_x0_[k] = c.x();
      if (bulk) {
        ++n_bulk_;
      } else if (kind_[k] == sample::Kind::bottom_wall) {
        y_b += c.y();
        ++n_b;
      } else {
        y_t += c.y();
        ++n_t;
      }
      if (!bulk) walls_idx_.push_back(static_cast<std::uint32_t>(k));
    }
    mean_size_ = std::sqrt(area_sum / static_cast<double>(n_));
    y_bottom_ = n_b > 0 ? y_b / static_cast<double>(n_b) : 0.0;
    y_top_ = n_t > 0 ? y_t / static_cast<double>(n_t) : s.height;
    gap_ = y_top_ - y_bottom_;
    if (!(gap_ > 0.0)) gap_ = s.height > 0 ? s.height : mean_size_;
    walls_ = gouge::wall_velocities(params_.wall_mode, params_.shear_rate, gap_);
    bins_ = params_.profile_bins > 0 ? static_cast<std::size_t>(params_.profile_bins)
                                     : static_cast<std::size_t>(std::max(1.0, std::round(gap_ / mean_size_)));
    profile_sum_.assign(bins_, 0.0);
    profile_count_.assign(bins_, 0.0);
    list_ = VerletList(width_, params_.skin * mean_size_);
    check_time_step();
    impose_walls(0.0);
    rebuild();
    update_world();
  }

  // The one time-step rule (integrate/time_step.hpp) for this law and sample.
  void check_time_step() {
    std::vector<unsigned char> bulk(n_);
    for (std::size_t k = 0; k < n_; ++k) bulk[k] = kind_[k] == sample::Kind::bulk ? 1 : 0;
    const ContactMasses masses = lightest_contact(mass_, inertia_, radius_, bulk);
    limit_ = gouge::time_step_limit<Integ>(law_.stiffness_bound(), masses, params_.integrator);
    if (!params_.check_time_step || !limit_.checked || params_.dt <= limit_.max_dt) return;
    throw std::invalid_argument(fmt::format(
        "run.dt = {:.6g} s is too large for the fastest contact mode (rotation and dashpot included: omega0 = "
        "{:.4g} rad/s, damping ratio {:.3g}, omega0 dt = {:.3g}); {} is stable up to omega0 dt = {:.3g} there and "
        "a run may use {:g} of it: use run.dt <= {:.4g} s",
        params_.dt, limit_.omega, limit_.damping_ratio, limit_.omega * params_.dt, Integ::name, limit_.boundary,
        time_step_safety, limit_.max_dt));
  }

  // ---- step parts ---------------------------------------------------------------------------
  [[nodiscard]] NeighborInput neighbor_input() const noexcept {
    const auto p = integ_.positions();
    return {p.subspan(0, n_), p.subspan(n_, n_), p.subspan(2 * n_, n_), radius_, group_};
  }

  void impose_walls(double t) noexcept {
    for (const std::uint32_t k : walls_idx_) {
      const double v = kind_[k] == sample::Kind::top_wall ? walls_.top : walls_.bottom;
      integ_.set(k, wall_x0_[k] + v * t, v);
      integ_.set(n_ + k, integ_.position(n_ + k), 0.0);
      integ_.set(2 * n_ + k, 0.0, 0.0);
    }
  }

  void rebuild() {
    pairs_before_.assign(list_.pairs().begin(), list_.pairs().end());
    list_.build(neighbor_input());
    carry_over<Record>(pairs_before_, records_, list_.pairs(), records_next_, Record{});
    std::swap(records_, records_next_);
    reset_pair_cache();
  }

  /// Sets up the per-pair cache for the current pair list (effective masses; separations unknown)
  /// and forgets the vertex motion: after a rebuild and after a restore.
  void reset_pair_cache() {
    const auto pairs = list_.pairs();
    pair_cache_.resize(pairs.size());
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const std::uint32_t i = pairs[p].i, j = pairs[p].j;
      const double inv_sum = inv_mass_[i] + inv_mass_[j];
      pair_cache_[p] = {0.0, 0.0, inv_sum > 0 ? 1.0 / inv_sum : mass_[i] * mass_[j] / (mass_[i] + mass_[j])};
    }
    last_q_.clear();
    pairs_of_.first.clear();  // index_pairs() again before the next threaded step
  }

  // world_[k] has body_[k]'s vertex count (set-up copies body_), so only the vertices are written.
  void update_world() noexcept {
    // how far any vertex of each particle can have moved since the last call: unknown (infinite)
    // on the first call and after a restore
    const bool known = last_q_.size() == 3 * n_;
    if (!known) motion_.assign(n_, std::numeric_limits<double>::infinity());
    if (threads_ <= 1) {
      place(0, n_, known);
    } else {
      pool_->run_chunks(n_, particle_chunk, [&](unsigned, std::size_t first, std::size_t last) { place(first, last, known); });
    }
    const double* q = integ_.positions().data();
    last_q_.assign(q, q + 3 * n_);
  }

  /// The world vertices and boxes of particles first … last − 1, and (when last_q_ is known)
  /// their vertex motion since the last call.
  void place(std::size_t first, std::size_t last, bool known) noexcept {
    const double* q = integ_.positions().data();
    for (std::size_t k = first; k < last; ++k) {
      const double th = q[2 * n_ + k];
      const double c = std::cos(th), s = std::sin(th);
      const Vec2 centre(q[k], q[n_ + k]), cs(c, s), sc(s, -c);
      const geometry::Polygon& b = body_[k];
      geometry::Polygon& w = world_[k];
      // (x + c bx − s by, y + s bx + c by) on both rows at once, rounded as written: the y row's
      // (y + s bx) − (−c) by equals (y + s bx) + c by exactly
      const auto world = [&](int v) { return Vec2((centre + cs * b[v].x()) - sc * b[v].y()); };
      // the box as geometry::bounding_box() makes it (overlap() is given it)
      Vec2 lo = world(0), hi = lo;
      w[0] = lo;
      for (int v = 1; v < b.size(); ++v) {
        const Vec2 p = world(v);
        w[v] = p;
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      box_[k] = {lo, hi};
    }
    if (!known) return;
    // |Δx| + |Δy| + r|Δθ| (a chord is shorter than its arc)
    for (std::size_t k = first; k < last; ++k)
      motion_[k] = std::abs(q[k] - last_q_[k]) + std::abs(q[n_ + k] - last_q_[n_ + k]) +
                   radius_[k] * std::abs(q[2 * n_ + k] - last_q_[2 * n_ + k]);
  }

  /// What evaluate_pair() found for one listed pair: the loads to add (when in contact) and the
  /// pair's share of the step's counters.
  struct PairOutcome {
    enum class Kind : std::uint8_t { apart, contact, i_in_j, j_in_i };
    PairLoads loads;
    double energy = 0;
    std::uint32_t i = 0, j = 0;
    Kind kind = Kind::apart;
    bool wall_i = false, wall_j = false, sliding = false, multiple = false, vanishing = false;
  };

  /// The arrays of the contact loop, read once a step (the loop's byte-sized stores could alias
  /// the vectors' own pointers, which the compiler would then reload at every pair).
  struct PairCache;
  struct StepArrays {
    const NeighborPair* pairs;
    Record* records;
    PairCache* cache;
    const double* positions;
    const geometry::Box* box;
    const double* motion;
    const double* radius;
    double width, dt;
  };
  [[nodiscard]] StepArrays step_arrays() noexcept {
    return {list_.pairs().data(), records_.data(), pair_cache_.data(), integ_.positions().data(),
            box_.data(), motion_.data(), radius_.data(), width_, params_.dt};
  }

  /// Tests listed pair p and, when the two overlap, evaluates the law and calls
  /// found(const PairOutcome&) (with a contact or a containment; nothing for a pair apart).
  /// Updates the pair's own record and cache and nothing shared (image is the caller's scratch
  /// polygon), so that pairs can be evaluated concurrently.
  template <class Found>
  [[gnu::always_inline]] void evaluate_pair(const StepArrays& a, std::size_t p, geometry::Polygon& image,
                                            Found&& found) {
    const std::uint32_t i = a.pairs[p].i, j = a.pairs[p].j;
    const double* const xs = a.positions;
    const double* const ys = xs + n_;
    Record& rec = a.records[p];
    PairCache& cache = a.cache[p];
    const geometry::Box& bi = a.box[i];
    const geometry::Box& bj = a.box[j];
    // boxes apart in y (no image needed), then in x with j's image next to i
    if (bj.lo.y() > bi.hi.y() || bi.lo.y() > bj.hi.y()) {
      if (rec.active != 0) rec = Record{};
      cache.distance = 0;
      return;
    }
    const double shift = image_shift(xs[j] - xs[i], a.width);  // j's image next to i is at x_j − shift
    if (bj.lo.x() - shift > bi.hi.x() || bi.lo.x() > bj.hi.x() - shift) {
      if (rec.active != 0) rec = Record{};
      cache.distance = 0;
      return;
    }
    const Vec2 pos_i(xs[i], ys[i]), pos_j(xs[j] - shift, ys[j]);
    // a pair that was apart last step is usually still separated along a cheap axis
    if (rec.active == 0) {
      // Still separated along rec's axis if it was by more than both particles' vertices have
      // moved since; the margins (relative to the coordinates' size) exceed the round-off of
      // the projections by a factor of 1000, so that apart() would return true unchanged.
      const double scale = std::abs(pos_i.x()) + std::abs(pos_i.y()) + std::abs(pos_j.x()) +
                           std::abs(pos_j.y()) + std::abs(shift) + a.radius[i] + a.radius[j];
      const double left = cache.distance - (a.motion[i] + a.motion[j]) - 1e-14 * scale;
      if (cache.shift == shift && left > 1e-12 * scale) {
        cache.distance = left;
        return;
      }
      double gap = 0;
      if (apart(rec, pos_j - pos_i, world_[i].vertices(), world_[j].vertices(), shift, gap)) {
        cache.distance = gap / std::sqrt(rec.sx * rec.sx + rec.sy * rec.sy);
        cache.shift = shift;
        return;
      }
      cache.distance = 0;
    }
    std::span<const Vec2> wj = world_[j].vertices();
    geometry::Box box_j = bj;
    if (shift != 0.0) {
      image.clear();
      for (const Vec2& v : wj) image.push_back({v.x() - shift, v.y()});
      wj = image.vertices();
      box_j.lo.x() -= shift;  // the image's box: subtraction is monotonic
      box_j.hi.x() -= shift;
    }
    const geometry::Overlap o = geometry::overlap(world_[i].vertices(), bi, wj, box_j);
    if (o.empty()) {
      if (rec.active != 0) rec = Record{};
      return;
    }
    PairOutcome out;
    out.i = i;
    out.j = j;
    if (o.has(geometry::OverlapFlag::a_in_b) || o.has(geometry::OverlapFlag::b_in_a)) {
      out.kind = o.has(geometry::OverlapFlag::a_in_b) ? PairOutcome::Kind::i_in_j : PairOutcome::Kind::j_in_i;
      found(std::as_const(out));
      return;
    }
    out.multiple = o.has(geometry::OverlapFlag::multiple_crossings);
    Vec2 fallback_normal(rec.nx, rec.ny);
    double fallback_length = rec.length;
    if (rec.active == 0) {
      const Vec2 d = pos_j - pos_i;
      fallback_normal = d.norm() > 0 ? Vec2(d / d.norm()) : Vec2(1.0, 0.0);
      fallback_length = 0.0;
    }
    const ContactGeometry g = contact_geometry(o, fallback_normal, fallback_length);
    out.vanishing = g.fallback;
    const BodyMotion mi{pos_i, {integ_.velocity(i), integ_.velocity(n_ + i)}, integ_.velocity(2 * n_ + i)};
    const BodyMotion mj{pos_j, {integ_.velocity(j), integ_.velocity(n_ + j)}, integ_.velocity(2 * n_ + j)};
    out.wall_i = kind_[i] != sample::Kind::bulk;
    out.wall_j = kind_[j] != sample::Kind::bulk;
    ContactInput in = contact_input(g, mi, mj, cache.m_eff, a.dt);
    in.kind_i = out.wall_i ? BodyKind::wall : BodyKind::bulk;
    in.kind_j = out.wall_j ? BodyKind::wall : BodyKind::bulk;
    const ContactResult<History> r = law_.evaluate(in, rec.history);
    out.loads = pair_loads(r, g, pos_i, pos_j);
    out.energy = r.energy;
    out.sliding = r.sliding;
    out.kind = PairOutcome::Kind::contact;
    rec.history = r.history;
    rec.fn = r.fn;
    rec.ft = r.ft;
    rec.xi = r.xi;
    rec.delta = in.delta;
    rec.length = g.length;
    rec.energy = r.energy;
    rec.px = g.point.x();
    rec.py = g.point.y();
    rec.nx = g.normal.x();
    rec.ny = g.normal.y();
    rec.active = 1;
    rec.sliding = r.sliding ? 1 : 0;
    found(std::as_const(out));
  }

  /// evaluate_pair() for the listed pairs first … last − 1, in order; found(p, outcome).
  template <class Found>
  void evaluate_pairs(std::size_t first, std::size_t last, geometry::Polygon& image, Found&& found) {
    const StepArrays arrays = step_arrays();
    for (std::size_t p = first; p < last; ++p)
      evaluate_pair(arrays, p, image, [&](const PairOutcome& o) __attribute__((always_inline)) { found(p, o); });
  }

  /// Adds a pair's outcome to the step's sums. The pairs are added in list order whatever the
  /// number of threads, so that every sum is rounded the same way.
  [[gnu::always_inline]] void accumulate(const PairOutcome& out) {
    if (out.kind == PairOutcome::Kind::apart) return;  // (only from the threads' table)
    const std::uint32_t i = out.i, j = out.j;
    if (out.kind != PairOutcome::Kind::contact) {
      const bool i_inside = out.kind == PairOutcome::Kind::i_in_j;
      throw SimulationError(SimulationError::Kind::containment, step_ + 1, {i, j},
                            "step " + std::to_string(step_ + 1) + ": particle " + std::to_string(i_inside ? i : j) +
                                " lies inside particle " + std::to_string(i_inside ? j : i) +
                                " (time step too large or stiffness too low)");
    }
    const PairLoads& l = out.loads;
    force_[i] += l.force_i.x();
    force_[n_ + i] += l.force_i.y();
    force_[2 * n_ + i] += l.torque_i;
    force_[j] -= l.force_i.x();
    force_[n_ + j] -= l.force_i.y();
    force_[2 * n_ + j] += l.torque_j;
    // loads on the wall layers (forces of the other particles on each wall particle)
    if (out.wall_i) add_wall_load(i, l.force_i);
    if (out.wall_j) add_wall_load(j, -l.force_i);
    if (!out.wall_i && !out.wall_j) ++n_bulk_bulk_;
    multiple_crossings_ += out.multiple ? 1U : 0U;
    vanishing_lines_ += out.vanishing ? 1U : 0U;
    stored_energy_ += out.energy;
    ++n_contacts_;
    n_sliding_ += out.sliding ? 1U : 0U;
  }

  void compute_forces() {
    stored_energy_ = 0;
    n_contacts_ = n_sliding_ = n_bulk_bulk_ = 0;
    if (threads_ > 1) {
      compute_forces_threaded();
      return;
    }
    std::fill(force_.begin(), force_.end(), 0.0);
    std::fill(wall_force_.begin(), wall_force_.end(), 0.0);
    evaluate_pairs(0, list_.pairs().size(), images_[0].value,
                   [this](std::size_t, const PairOutcome& o) __attribute__((always_inline)) { accumulate(o); });
    double check = 0;
    for (std::size_t k = 0; k < n_; ++k) check += accelerate(k);
    if (!std::isfinite(check)) report_non_finite();
  }

  /// Accelerations of particle k from its force (walls: inverse mass 0), and its share of the
  /// finiteness check of the whole step: any non-finite value makes the sum non-finite. The
  /// particle's nine values are summed apart first, so that only one addition a particle waits
  /// for the previous one.
  [[gnu::always_inline]] double accelerate(std::size_t k) noexcept {
    acc_[k] = force_[k] * inv_mass_[k];
    acc_[n_ + k] = force_[n_ + k] * inv_mass_[k];
    acc_[2 * n_ + k] = force_[2 * n_ + k] * inv_inertia_[k];
    const double a = acc_[k] + acc_[n_ + k] + acc_[2 * n_ + k];
    const double x = integ_.position(k) + integ_.position(n_ + k) + integ_.position(2 * n_ + k);
    const double v = integ_.velocity(k) + integ_.velocity(n_ + k) + integ_.velocity(2 * n_ + k);
    return (a + x) + v;
  }

  /// The counters of a chunk of pairs (integers: their sum is exact in any order).
  struct Tally {
    std::uint32_t contacts = 0, sliding = 0, bulk_bulk = 0;
    std::uint64_t multiple = 0, vanishing = 0;
    bool contained = false;
  };

  /// The threads' results for pair_chunk consecutive pairs, on cache lines of their own (two
  /// threads write neighbouring chunks): loads and energy (0 when apart), what was found.
  struct alignas(64) PairChunk {
    std::array<PairLoads, pair_chunk> loads;
    std::array<double, pair_chunk> energy;
    std::array<typename PairOutcome::Kind, pair_chunk> kind;
  };

  /// compute_forces() on the threads. Each particle's force is the sum of its pairs' loads in
  /// list order, as the serial loop adds them, and the stored energy and the wall loads are
  /// summed in list order on this thread, so that every bit is the serial loop's.
  void compute_forces_threaded() {
    const std::size_t n_pairs = list_.pairs().size();
    if (pairs_of_.first.size() != n_ + 1) index_pairs();
    chunks_.resize((n_pairs + pair_chunk - 1) / pair_chunk);
    tallies_.assign(pool_->size(), {});
    pool_->run_chunks(n_pairs, pair_chunk, [&](unsigned b, std::size_t first, std::size_t last) {
      Tally& t = tallies_[b].value;
      PairChunk& chunk = chunks_[first / pair_chunk];
      chunk.kind.fill(PairOutcome::Kind::apart);
      chunk.energy.fill(0.0);
      chunk.loads.fill(PairLoads{});
      evaluate_pairs(first, last, images_[b].value, [&](std::size_t p, const PairOutcome& o) {
        const std::size_t q = p - first;
        chunk.kind[q] = o.kind;
        if (o.kind != PairOutcome::Kind::contact) {
          t.contained = true;
          return;
        }
        chunk.energy[q] = o.energy;
        chunk.loads[q] = o.loads;
        ++t.contacts;
        t.sliding += o.sliding ? 1U : 0U;
        t.bulk_bulk += !o.wall_i && !o.wall_j ? 1U : 0U;
        t.multiple += o.multiple ? 1U : 0U;
        t.vanishing += o.vanishing ? 1U : 0U;
      });
    });
    for (const auto& [t] : tallies_) {
      if (t.contained) {  // the first containment in list order, as the serial loop stops at it
        for (std::size_t p = 0; p < n_pairs; ++p) {
          const auto kind = chunks_[p / pair_chunk].kind[p % pair_chunk];
          if (kind == PairOutcome::Kind::apart || kind == PairOutcome::Kind::contact) continue;
          PairOutcome o;
          o.i = list_.pairs()[p].i;
          o.j = list_.pairs()[p].j;
          o.kind = kind;
          accumulate(o);  // throws
        }
      }
      n_contacts_ += t.contacts;
      n_sliding_ += t.sliding;
      n_bulk_bulk_ += t.bulk_bulk;
      multiple_crossings_ += t.multiple;
      vanishing_lines_ += t.vanishing;
    }
    for (std::size_t p = 0; p < n_pairs; ++p)  // (+0 for the pairs apart: exact)
      stored_energy_ += chunks_[p / pair_chunk].energy[p % pair_chunk];
    std::fill(wall_force_.begin(), wall_force_.end(), 0.0);
    for (const std::uint32_t p : wall_pairs_) {
      const PairChunk& chunk = chunks_[p / pair_chunk];
      if (chunk.kind[p % pair_chunk] != PairOutcome::Kind::contact) continue;
      const std::uint32_t i = list_.pairs()[p].i, j = list_.pairs()[p].j;
      const Vec2& f = chunk.loads[p % pair_chunk].force_i;
      if (kind_[i] != sample::Kind::bulk) add_wall_load(i, f);
      if (kind_[j] != sample::Kind::bulk) add_wall_load(j, -f);
    }
    // each particle's force from its pairs (0 + the loads in list order), then its accelerations
    checks_.assign(pool_->size(), {});
    pool_->run_chunks(n_, particle_chunk, [&](unsigned b, std::size_t first, std::size_t last) {
      double sum = 0;
      for (std::size_t k = first; k < last; ++k) {
        double fx = 0, fy = 0, torque = 0;
        for (std::uint32_t e = pairs_of_.first[k]; e < pairs_of_.first[k + 1]; ++e) {
          // (the pairs apart add +0, which leaves sums that start at +0 as they are)
          const std::uint32_t entry = pairs_of_.entries[e];
          const std::uint32_t p = entry >> 1;
          const PairLoads& l = chunks_[p / pair_chunk].loads[p % pair_chunk];
          if ((entry & 1U) == 0) {  // k is the pair's i
            fx += l.force_i.x();
            fy += l.force_i.y();
            torque += l.torque_i;
          } else {
            fx -= l.force_i.x();
            fy -= l.force_i.y();
            torque += l.torque_j;
          }
        }
        force_[k] = fx;
        force_[n_ + k] = fy;
        force_[2 * n_ + k] = torque;
        sum += accelerate(k);
      }
      checks_[b].value = sum;
    });
    double check = 0;  // (the chunks' partial sums: only whether the total is finite is used)
    for (const auto& [c] : checks_) check += c;
    if (!std::isfinite(check)) report_non_finite();
  }

  /// For the threads: each particle's pairs in list order (entry 2p for the pair's i, 2p + 1 for
  /// its j) and the pairs with a wall particle; after each list build.
  void index_pairs() {
    const auto pairs = list_.pairs();
    pairs_of_.first.assign(n_ + 1, 0);
    for (const NeighborPair& q : pairs) {
      ++pairs_of_.first[q.i + 1];
      ++pairs_of_.first[q.j + 1];
    }
    for (std::size_t k = 0; k < n_; ++k) pairs_of_.first[k + 1] += pairs_of_.first[k];
    pairs_of_.entries.resize(2 * pairs.size());
    std::vector<std::uint32_t>& next = pairs_of_.next;
    next.assign(pairs_of_.first.begin(), pairs_of_.first.end() - 1);
    wall_pairs_.clear();
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const std::uint32_t i = pairs[p].i, j = pairs[p].j, code = static_cast<std::uint32_t>(2 * p);
      pairs_of_.entries[next[i]++] = code;
      pairs_of_.entries[next[j]++] = code + 1;
      if (kind_[i] != sample::Kind::bulk || kind_[j] != sample::Kind::bulk) wall_pairs_.push_back(static_cast<std::uint32_t>(p));
    }
  }

  /// True when the projections of a and of b (shifted by −shift in x) on u do not overlap;
  /// gap is then the distance between them in units of |u|.
  [[nodiscard]] static bool separated_along(const Vec2& u, std::span<const Vec2> a, std::span<const Vec2> b,
                                            double shift, double& gap) noexcept {
    double a_max = -std::numeric_limits<double>::infinity(), b_min = std::numeric_limits<double>::infinity();
    for (const Vec2& v : a) a_max = std::max(a_max, u.dot(v));
    for (const Vec2& v : b) b_min = std::min(b_min, u.dot(v));
    const double b_low = b_min - u.x() * shift;
    gap = b_low - a_max;
    return a_max < b_low;
  }

  /// For a pair not in contact in the last step: true when an axis separates a from b's image
  /// (b shifted by −shift in x): the axis that worked last time, the centre line, or an edge
  /// normal of either polygon. The axis found is kept in rec for the next step, and gap is the
  /// separation along it in units of its length.
  [[nodiscard]] static bool apart(Record& rec, const Vec2& centre_line, std::span<const Vec2> a,
                                  std::span<const Vec2> b, double shift, double& gap) noexcept {
    if ((rec.sx != 0.0 || rec.sy != 0.0) && separated_along({rec.sx, rec.sy}, a, b, shift, gap)) return true;
    const auto found = [&](const Vec2& u) {
      rec.sx = u.x();
      rec.sy = u.y();
      return true;
    };
    if (separated_along(centre_line, a, b, shift, gap)) return found(centre_line);
    for (std::size_t k = 0; k < a.size(); ++k) {  // outward normals of a's edges
      const Vec2 e = a[k + 1 == a.size() ? 0 : k + 1] - a[k];
      const Vec2 u(e.y(), -e.x());
      if (separated_along(u, a, b, shift, gap)) return found(u);
    }
    for (std::size_t k = 0; k < b.size(); ++k) {  // inward normals of b's edges
      const Vec2 e = b[k + 1 == b.size() ? 0 : k + 1] - b[k];
      const Vec2 u(-e.y(), e.x());
      if (separated_along(u, a, b, shift, gap)) return found(u);
    }
    return false;
  }

  void add_wall_load(std::uint32_t w, const Vec2& f) noexcept {
    const std::size_t slot = kind_[w] == sample::Kind::top_wall ? 2 : 0;
    wall_force_[slot] += f.x();
    wall_force_[slot + 1] += f.y();
  }

  [[noreturn]] void report_non_finite() const {
    std::vector<std::uint32_t> bad;
    for (std::size_t k = 0; k < n_; ++k) {
      bool ok = true;
      for (std::size_t d = 0; d < 3; ++d) {
        const std::size_t q = d * n_ + k;
        ok = ok && std::isfinite(force_[q]) && std::isfinite(integ_.position(q)) && std::isfinite(integ_.velocity(q));
      }
      if (!ok) bad.push_back(static_cast<std::uint32_t>(k));
    }
    std::string list;
    for (std::size_t q = 0; q < bad.size() && q < 10; ++q) list += (q ? ", " : "") + std::to_string(bad[q]);
    if (bad.size() > 10) list += ", ...";
    throw SimulationError(SimulationError::Kind::non_finite, step_ + 1, bad,
                          "step " + std::to_string(step_ + 1) + ": non-finite position, velocity or force of particle(s) " +
                              list);
  }

  /// A predicted configuration that the neighbour list cannot take (huge or infinite velocities):
  /// the SimulationError of this step.
  [[noreturn]] void report_neighbor_input(const NeighborInputError& e) const {
    throw SimulationError(e.non_finite() ? SimulationError::Kind::non_finite : SimulationError::Kind::out_of_range,
                          step_ + 1, e.particles(),
                          "step " + std::to_string(step_ + 1) + ": the predicted positions cannot be put on the " +
                              "neighbour grid: " + e.what());
  }

  [[nodiscard]] double affine_velocity(double y) const noexcept {
    return walls_.bottom + (walls_.top - walls_.bottom) * (y - y_bottom_) / gap_;
  }
  [[nodiscard]] std::size_t bin_of(double y) const noexcept {
    const double u = (y - y_bottom_) / gap_ * static_cast<double>(bins_);
    if (!(u > 0)) return 0;
    return std::min(static_cast<std::size_t>(u), bins_ - 1);
  }
  [[nodiscard]] double profile_mean(double y) const noexcept {
    const std::size_t b = bin_of(y);
    return profile_count_[b] > 0 ? profile_sum_[b] / profile_count_[b] : 0.0;
  }

  SimulationParameters params_;
  Law law_;
  std::size_t n_;
  std::size_t n_checked_ = 0;
  double width_;
  Integ integ_;
  VerletList list_;
  std::vector<double> mass_, inertia_, inv_mass_, inv_inertia_, radius_;
  std::vector<sample::Kind> kind_;
  std::vector<std::uint8_t> group_;
  std::vector<geometry::Polygon> body_, world_;
  std::vector<geometry::Box> box_;
  unsigned threads_ = 1;
  std::optional<ThreadPool> pool_;         // threads_ > 1
  std::vector<Padded<geometry::Polygon>> images_ = std::vector<Padded<geometry::Polygon>>(1);  // j's periodic image, per thread
  std::vector<Padded<double>> checks_;             // per thread: the finiteness check's partial sums
  std::vector<PairChunk> chunks_;          // the pairs' results, when they run on several threads
  std::vector<Padded<Tally>> tallies_;             // per thread
  struct PairIndex {
    std::vector<std::uint32_t> first, entries, next;  // CSR: particle k's entries [first[k], first[k + 1])
  } pairs_of_;
  std::vector<std::uint32_t> wall_pairs_;  // the pairs with a wall particle, in list order
  std::vector<std::uint32_t> walls_idx_;
  std::vector<double> wall_x0_;
  std::size_t n_bulk_ = 0;
  double mean_size_ = 0, y_bottom_ = 0, y_top_ = 0, gap_ = 0;
  TimeStepLimit limit_;
  WallVelocities walls_;
  std::vector<double> force_, acc_;
  std::vector<Record> records_, records_next_;
  /// Per pair, derived from the state and not checkpointed (a restore rebuilds it).
  struct PairCache {
    /// How far apart the pair was along rec's separating axis (m), less the vertex motion
    /// since (a lower bound); 0: unknown.
    double distance = 0;
    double shift = 0;  ///< the image shift the distance was measured with
    double m_eff = 0;  ///< effective mass m_i m_j/(m_i + m_j) (kg; a wall counts as infinitely heavy)
  };
  std::vector<PairCache> pair_cache_;
  std::vector<double> motion_, last_q_;  // per particle vertex motion bound; positions at the last update_world
  std::vector<NeighborPair> pairs_before_;
  std::uint64_t step_ = 0;
  std::vector<double> wall_force_;  // bottom fx, fy, top fx, fy: forces of the bulk on the walls
  double stored_energy_ = 0;
  std::uint32_t n_contacts_ = 0, n_sliding_ = 0, n_bulk_bulk_ = 0;
  std::uint64_t multiple_crossings_ = 0, vanishing_lines_ = 0;
  std::size_t bins_ = 1;
  std::vector<double> profile_sum_, profile_count_;
  std::uint64_t profile_samples_ = 0;
  bool timing_ = false;
  PhaseTimes times_;
};

extern template class Simulation<DefaultLaw, Gear5>;
extern template class Simulation<DefaultLaw, VelocityVerlet>;

}  // namespace gouge
