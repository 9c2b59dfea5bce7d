#pragma once
/// @file
/// The `gouge::Integrator` concept: how the step loop advances degrees of freedom in time.
///
/// An integrator owns the time-integration state of n scalar degrees of freedom (the simulation
/// lays them out component by component: x of every particle, then y, then θ). Each step the loop
///   1. calls predict() to move every DOF to its predicted state at t + Δt,
///   2. reads position(k) and velocity(k) to evaluate the forces there,
///   3. calls correct() with the accelerations (F/m, τ/I) at the predicted state.
/// Driven DOFs (wall particles) are imposed with set() after predict() and after correct().
/// Integrators have no virtual functions; the step loop is a template over the integrator type.

#include <Eigen/Core>

#include <concepts>
#include <cstddef>
#include <span>
#include <string_view>

namespace gouge {

/// Options common to the integrators (each one reads what it needs).
struct IntegratorOptions {
  /// Gear corrector coefficient c0: 3/16 (default; Gear's value for position-only forces) or
  /// 3/20 (Gear's recommendation for velocity-dependent forces).
  double gear_c0 = 3.0 / 16.0;
};

/// What the step loop needs from an integrator.
template <class I>
concept Integrator =
    std::constructible_from<I, std::size_t, double, const IntegratorOptions&> &&
    requires(I integ, const I cinteg, std::size_t k, double value, std::span<const double> acc) {
      /// Short name used in messages and configuration ("gear5", "verlet").
      { I::name } -> std::convertible_to<std::string_view>;
      /// The one-step map of the scheme's state for ẍ = −ω²x − γẋ at ωΔt = h, γΔt = g: the
      /// time-step rule (time_step.hpp) finds the stability boundary from its spectral radius.
      { I::amplification(value, value, IntegratorOptions{}) } -> std::convertible_to<Eigen::MatrixXd>;
      { cinteg.size() } -> std::same_as<std::size_t>;
      { cinteg.dt() } -> std::same_as<double>;
      integ.predict();
      integ.correct(acc);
      integ.set(k, value, value);
      { cinteg.position(k) } -> std::same_as<double>;
      { cinteg.velocity(k) } -> std::same_as<double>;
      /// Positions of all DOFs (contiguous, same layout as the DOFs).
      { cinteg.positions() } -> std::same_as<std::span<const double>>;
    };

}  // namespace gouge
