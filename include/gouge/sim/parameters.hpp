#pragma once
/// @file
/// Parameters of a shear simulation: a plain struct with the paper's defaults.

#include <gouge/boundary/shear_cell.hpp>
#include <gouge/contact/default_law.hpp>
#include <gouge/integrate/integrator.hpp>

#include <cstdint>

namespace gouge {

/// Everything a Simulation needs besides the sample (and, for a custom law, the law itself).
struct SimulationParameters {
  MaterialParameters material;  ///< k_n, k_t/k_n, μ, damping (used by the default law)
  double density = 10.0;        ///< areal density ρ (kg/m²): 1 g/cm²
  double dt = 0.005;            ///< time step Δt (s)
  double shear_rate = 1.25e-5;  ///< γ̇ (1/s)
  WallMode wall_mode = WallMode::symmetric;
  IntegratorOptions integrator;  ///< Gear c0 (the integrator type is the Simulation's template argument)
  /// Verlet-list skin in units of the mean particle size ℓ̄ = √(mean cell area).
  double skin = 0.1;
  /// Bins of the K0 velocity profile across the gap; 0 = one per mean particle size.
  int profile_bins = 0;
  /// Refuse a Δt above the integrator's stability bound (Simulation's constructor throws).
  bool check_time_step = true;
};

}  // namespace gouge
