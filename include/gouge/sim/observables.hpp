#pragma once
/// @file
/// What a simulation reports: the global observables of one instant and the view of one contact.

#include <gouge/geometry/vec.hpp>

#include <Eigen/Core>

#include <cstdint>

namespace gouge {

/// Global observables at the current step (Simulation::observe()). Forces are per unit thickness.
///
/// Wall forces are the forces the bulk exerts on each wall layer. Signs: F_s > 0 when the bulk
/// resists the shear (top wall pulled back along −x, bottom wall pulled along +x), F_n > 0 when the
/// bulk pushes the walls apart. The unlabelled values are the means of top and bottom.
struct Observables {
  std::uint64_t step = 0;           ///< steps done
  double time = 0;                  ///< t = step Δt (s)
  double strain = 0;                ///< γ = D_x/h, D_x the relative wall displacement
  double kinetic_translational = 0; ///< Σ_bulk ½ m v² (J/m)
  double kinetic_rotational = 0;    ///< Σ_bulk ½ I ω² (J/m)
  double kinetic = 0;               ///< K: the sum of both parts
  double k0_profile = 0;            ///< K0 from the accumulated mean profile ⟨v_x⟩(y); 0 before any sample
  double k0_affine = 0;             ///< K0 of the affine profile between the walls
  std::uint64_t profile_samples = 0;///< number of accumulate_profile() calls behind k0_profile
  double shear_force = 0;           ///< F_s (N/m), mean of top and bottom
  double normal_force = 0;          ///< F_n (N/m), mean of top and bottom
  double shear_force_top = 0, shear_force_bottom = 0;    ///< F_s of each wall
  double normal_force_top = 0, normal_force_bottom = 0;  ///< F_n of each wall
  double friction_ratio = 0;        ///< F_s/F_n (0 when F_n = 0)
  double shear_stress = 0;          ///< τ = F_s/L_x (Pa·m)
  double normal_stress = 0;         ///< σ = F_n/L_x
  double stored_energy = 0;         ///< E_s = Σ ½(k_n δ² + k_t ξ²) over the contacts (J/m)
  double sliding_fraction = 0;      ///< n_s: sliding contacts / contacts
  std::uint32_t contacts = 0;       ///< contacts with positive overlap (bulk–bulk and bulk–wall)
  double coordination = 0;          ///< mean contacts per bulk particle: (2 N_bb + N_bw)/N_bulk
  /// Contact stress σ = (1/A) Σ f ⊗ l over contacts (f the force on j, l the branch vector
  /// from i to j), A = L_x h; compression positive.
  Eigen::Matrix2d contact_stress = Eigen::Matrix2d::Zero();
  /// Counters since the start: contact evaluations with more than two crossings, and with a
  /// vanishing contact line (fallback normal used).
  std::uint64_t multiple_crossings = 0, vanishing_lines = 0;
  std::uint64_t neighbor_builds = 0;  ///< Verlet-list builds since the start
};

/// Wall-clock time spent in each phase of step() while phase timing is on (s).
struct PhaseTimes {
  double integration = 0;  ///< predict, correct and the wall constraints
  double neighbors = 0;    ///< rebuild test and Verlet-list rebuilds
  double vertices = 0;     ///< world-frame vertices and boxes
  double contacts = 0;     ///< overlaps, contact law, force accumulation and the finiteness check
  std::uint64_t steps = 0; ///< steps timed
};

/// One contact, for output (Simulation::for_each_contact).
struct ContactView {
  std::uint32_t i = 0, j = 0;     ///< particle indices (sample order), i < j
  Vec2 point = Vec2::Zero();      ///< application point (centroid of the overlap), near i's image
  Vec2 normal{1, 0};              ///< unit normal from i into j
  Vec2 branch = Vec2::Zero();     ///< x_j − x_i, minimum image (m)
  double delta = 0;               ///< δ = a/|S| (m)
  double length = 0;              ///< |S| (m)
  double xi = 0;                  ///< tangential spring elongation ξ (m)
  double fn = 0;                  ///< normal force on i along n (≤ 0)
  double ft = 0;                  ///< tangential force on i along t = ẑ × n
  double energy = 0;              ///< stored elastic energy (J/m)
  bool sliding = false;           ///< at the Coulomb limit
  /// Elastic strains of the contact: δ/|l| (normal) and ξ/|l| (tangential).
  [[nodiscard]] double normal_strain() const noexcept { return delta / branch.norm(); }
  [[nodiscard]] double tangential_strain() const noexcept { return xi / branch.norm(); }
};

}  // namespace gouge
