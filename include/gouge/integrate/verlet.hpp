#pragma once
/// @file
/// Velocity Verlet with a first-order velocity predictor for velocity-dependent forces.

#include <gouge/integrate/integrator.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace gouge {

/// Velocity Verlet (kick-drift-kick), symplectic and time-reversible for position-dependent
/// forces: neutral (no numerical damping or growth) for an oscillator up to ωΔt = 2.
///
/// predict(): x ← x + vΔt + ½aΔt², v½ = v + ½aΔt; forces are evaluated with the velocity
/// estimate v* = v + aΔt (error O(Δt²) for the damping force).
/// correct(a′): v ← v½ + ½a′Δt, a ← a′.
class VelocityVerlet {
 public:
  static constexpr std::string_view name = "verlet";
  /// The one-step map of (x, vΔt, aΔt²) for the damped oscillator ẍ = −ω²x − γẋ at h = ωΔt,
  /// g = γΔt, forces evaluated with v* = v + aΔt as predict() does: what the time-step rule
  /// (time_step.hpp) takes the stability boundary from (h = 2 undamped, 0.83 at ζ = 0.5).
  [[nodiscard]] static Eigen::MatrixXd amplification(double h, double g, const IntegratorOptions& /*options*/ = {}) {
    Eigen::MatrixXd m(3, 3);
    for (int k = 0; k < 3; ++k) {
      const double x = k == 0 ? 1.0 : 0.0, v = k == 1 ? 1.0 : 0.0, a = k == 2 ? 1.0 : 0.0;
      const double x1 = x + v + 0.5 * a, v_half = v + 0.5 * a, v_star = v + a;
      const double a1 = -h * h * x1 - g * v_star;
      m(0, k) = x1;
      m(1, k) = v_half + 0.5 * a1;
      m(2, k) = a1;
    }
    return m;
  }

  /// n degrees of freedom at rest at 0, time step dt > 0 (options unused).
  VelocityVerlet(std::size_t n, double dt, const IntegratorOptions& /*options*/ = {}) : dt_(dt) {
    if (!(dt > 0.0)) throw std::invalid_argument("VelocityVerlet: time step must be positive");
    x_.assign(n, 0.0);
    v_.assign(n, 0.0);
    a_.assign(n, 0.0);
    vp_.assign(n, 0.0);
  }

  /// Number of degrees of freedom.
  [[nodiscard]] std::size_t size() const noexcept { return x_.size(); }
  /// Time step (s).
  [[nodiscard]] double dt() const noexcept { return dt_; }

  /// Drift to t + Δt and half kick; velocity() then reports the predictor v + aΔt.
  void predict() noexcept {
    const std::size_t n = size();
    const double h = dt_;
    for (std::size_t k = 0; k < n; ++k) {
      x_[k] += h * (v_[k] + 0.5 * h * a_[k]);
      v_[k] += 0.5 * h * a_[k];
      vp_[k] = v_[k] + 0.5 * h * a_[k];
    }
  }

  /// Second half kick with the new accelerations.
  void correct(std::span<const double> acc) noexcept {
    const std::size_t n = size();
    const double hh = 0.5 * dt_;
    for (std::size_t k = 0; k < n; ++k) {
      v_[k] += hh * acc[k];
      a_[k] = acc[k];
      vp_[k] = v_[k];
    }
  }

  /// Imposes position x and velocity v (zero acceleration) on DOF k.
  void set(std::size_t k, double x, double v) noexcept {
    x_[k] = x;
    v_[k] = v;
    vp_[k] = v;
    a_[k] = 0.0;
  }

  /// Sets the acceleration remembered from the last step (initial forces).
  void set_acceleration(std::size_t k, double a) noexcept { a_[k] = a; }

  /// Position of DOF k.
  [[nodiscard]] double position(std::size_t k) const noexcept { return x_[k]; }
  /// Velocity of DOF k (predicted between predict() and correct()).
  [[nodiscard]] double velocity(std::size_t k) const noexcept { return vp_[k]; }
  /// All positions, DOF order.
  [[nodiscard]] std::span<const double> positions() const noexcept { return x_; }

  /// Shifts the position of DOF k by dx.
  void shift(std::size_t k, double dx) noexcept { x_[k] += dx; }

  /// Visits the whole state for checkpoints.
  template <class Archive>
  void serialize(Archive& ar) {
    ar("verlet.x", x_);
    ar("verlet.v", v_);
    ar("verlet.a", a_);
    ar("verlet.vp", vp_);
  }

 private:
  double dt_;
  std::vector<double> x_, v_, a_, vp_;
};

static_assert(Integrator<VelocityVerlet>);

}  // namespace gouge
