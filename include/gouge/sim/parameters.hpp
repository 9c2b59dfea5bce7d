#pragma once
/// @file
/// Parameters of a shear simulation: a plain struct with the paper's defaults.

#include <gouge/boundary/shear_cell.hpp>
#include <gouge/contact/default_law.hpp>
#include <gouge/integrate/integrator.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gouge {

/// Which integrator a run uses (configuration key run.integrator); see make_and_run().
enum class IntegratorKind : std::uint8_t {
  gear5,   ///< gouge::Gear5 (default)
  verlet,  ///< gouge::VelocityVerlet
};

/// "gear5" or "verlet".
[[nodiscard]] inline std::string_view to_string(IntegratorKind k) noexcept {
  return k == IntegratorKind::gear5 ? "gear5" : "verlet";
}

/// Parses "gear5" or "verlet"; throws std::invalid_argument naming the accepted words.
[[nodiscard]] inline IntegratorKind integrator_kind_from_string(std::string_view s) {
  if (s == "gear5") return IntegratorKind::gear5;
  if (s == "verlet") return IntegratorKind::verlet;
  throw std::invalid_argument("run.integrator must be \"gear5\" or \"verlet\", got \"" + std::string(s) + "\"");
}

/// Everything a Simulation needs besides the sample (and, for a custom law, the law itself).
struct SimulationParameters {
  MaterialParameters material;  ///< k_n, k_t/k_n, μ, damping (used by the default law)
  double density = 10.0;        ///< areal density ρ (kg/m²): 1 g/cm²
  double dt = 0.005;            ///< time step Δt (s)
  double shear_rate = 1.25e-5;  ///< γ̇ (1/s)
  WallMode wall_mode = WallMode::symmetric;
  /// Integrator for with_default_simulation(); a Simulation<Law, Integ> itself uses Integ.
  IntegratorKind integrator_kind = IntegratorKind::gear5;
  IntegratorOptions integrator;  ///< Gear c0
  /// Verlet-list skin in units of the mean particle size ℓ̄ = √(mean cell area).
  double skin = 0.1;
  /// Bins of the K0 velocity profile across the gap; 0 = one per mean particle size.
  int profile_bins = 0;
  /// Refuse a Δt above the integrator's stability bound (Simulation's constructor throws).
  bool check_time_step = true;
};

}  // namespace gouge
