#pragma once
/// @file
/// Parameters of a shear simulation: a plain struct with the paper's defaults.

#include <gouge/boundary/shear_cell.hpp>
#include <gouge/contact/default_law.hpp>
#include <gouge/integrate/gear.hpp>
#include <gouge/integrate/integrator.hpp>
#include <gouge/integrate/verlet.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace gouge {

/// Which integrator a run uses (configuration key run.integrator); see with_integrator().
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

/// Calls f(std::type_identity<Integ>{}) with the integrator type that `kind` names and returns
/// what f returns (every branch must return the same type): the one place where the
/// run.integrator key becomes a template argument.
template <class F>
decltype(auto) with_integrator(IntegratorKind kind, F&& f) {
  if (kind == IntegratorKind::verlet) return f(std::type_identity<VelocityVerlet>{});
  return f(std::type_identity<Gear5>{});
}

/// Default time step Δt (s): the paper's.
inline constexpr double default_time_step = 0.005;
/// Default shear rate γ̇ (1/s): 10× the paper's 1.25e-5, still quasi-static (docs/calibration.md).
inline constexpr double default_shear_rate = 1.25e-4;

/// Everything a Simulation needs besides the sample and the law. experiment::simulation_parameters()
/// makes it from an experiment's configuration; the defaults are the same.
struct SimulationParameters {
  MaterialParameters material;  ///< ρ (and, for the default law, k_n, k_t/k_n, μ, damping)
  double dt = default_time_step;           ///< time step Δt (s)
  double shear_rate = default_shear_rate;  ///< γ̇ (1/s)
  WallMode wall_mode = WallMode::symmetric;  ///< wall motion
  IntegratorOptions integrator;  ///< Gear c0
  /// Verlet-list skin in units of the mean particle size ℓ̄ = √(mean cell area).
  double skin = 0.1;
  /// Bins of the K0 velocity profile across the gap; 0 = one per mean particle size.
  int profile_bins = 0;
  /// Refuse a Δt above the stability bound of integrate/time_step.hpp (Simulation's constructor throws).
  bool check_time_step = true;
};

}  // namespace gouge
