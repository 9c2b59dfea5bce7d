#pragma once
/// @file
/// Fifth-order Gear predictor-corrector (six scaled derivatives per degree of freedom).

#include <gouge/integrate/integrator.hpp>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace gouge {

/// Gear's predictor-corrector of order 5 for second-order equations, on scaled derivatives
/// r_k = Δt^k/k! d^k r/dt^k, k = 0..5, stored as six arrays (structure of arrays).
///
/// Predict with the Pascal triangle; with the acceleration a at the predicted state, correct
/// with Δ = (Δt²/2) a − r_2 and r_k += c_k Δ, c = (c0, 251/360, 1, 11/18, 1/6, 1/60).
/// The velocity reported is r_1/Δt: the predicted velocity between predict() and correct(), the
/// corrected one after.
class Gear5 {
 public:
  static constexpr std::string_view name = "gear5";
  /// The one-step map of the scaled derivatives (r_0..r_5) for the damped oscillator
  /// ẍ = −ω²x − γẋ at h = ωΔt, g = γΔt: what the time-step rule (time_step.hpp) takes the
  /// stability boundary from. Undamped with c0 = 3/16 it amplifies above h = 0.313 (10 steps per
  /// π/ω); the boundary shrinks with damping (h = 0.157 at ζ = 0.5), tests/integrate checks both.
  [[nodiscard]] static Eigen::MatrixXd amplification(double h, double g, const IntegratorOptions& options = {}) {
    const std::array<double, 6> c = {options.gear_c0, 251.0 / 360.0, 1.0, 11.0 / 18.0, 1.0 / 6.0, 1.0 / 60.0};
    Eigen::MatrixXd pascal = Eigen::MatrixXd::Zero(6, 6), correct = Eigen::MatrixXd::Identity(6, 6);
    for (int i = 0; i < 6; ++i)
      for (int j = i; j < 6; ++j) pascal(i, j) = binomial(j, i);
    // Δ = (Δt²/2) a − r2 with a = −ω² r0 − γ r1/Δt at the predicted state
    const std::array<double, 6> d = {-0.5 * h * h, -0.5 * g, -1.0, 0.0, 0.0, 0.0};
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) correct(i, j) += c[static_cast<std::size_t>(i)] * d[static_cast<std::size_t>(j)];
    return correct * pascal;
  }

  /// n degrees of freedom, all at rest at 0; time step dt > 0; options.gear_c0 the corrector c0.
  Gear5(std::size_t n, double dt, const IntegratorOptions& options = {})
      : dt_(dt), inv_dt_(1.0 / dt) {
    if (!(dt > 0.0)) throw std::invalid_argument("Gear5: time step must be positive");
    if (!(options.gear_c0 > 0.0 && options.gear_c0 < 1.0))
      throw std::invalid_argument("Gear5: gear_c0 must lie in (0, 1), typically 3/16 or 3/20");
    c_ = {options.gear_c0, 251.0 / 360.0, 1.0, 11.0 / 18.0, 1.0 / 6.0, 1.0 / 60.0};
    for (auto& r : r_) r.assign(n, 0.0);
  }

  /// Number of degrees of freedom.
  [[nodiscard]] std::size_t size() const noexcept { return r_[0].size(); }
  /// Time step (s).
  [[nodiscard]] double dt() const noexcept { return dt_; }
  /// The corrector coefficients c_0..c_5.
  [[nodiscard]] const std::array<double, 6>& coefficients() const noexcept { return c_; }

  /// Taylor prediction of all six derivatives to t + Δt.
  void predict() noexcept {
    predict_all(size(), r_[0].data(), r_[1].data(), r_[2].data(), r_[3].data(), r_[4].data(), r_[5].data());
  }

  /// Corrects every DOF with its acceleration at the predicted state (acc.size() == size()).
  void correct(std::span<const double> acc) noexcept {
    correct_all(size(), acc.data(), 0.5 * dt_ * dt_, c_, r_[0].data(), r_[1].data(), r_[2].data(), r_[3].data(),
                r_[4].data(), r_[5].data());
  }

  /// Imposes position x and velocity v on DOF k (higher derivatives set to zero): a driven DOF.
  void set(std::size_t k, double x, double v) noexcept {
    r_[0][k] = x;
    r_[1][k] = v * dt_;
    for (std::size_t d = 2; d < 6; ++d) r_[d][k] = 0.0;
  }

  /// Sets all six time derivatives d^k r/dt^k (unscaled) of DOF k.
  void set_derivatives(std::size_t k, const std::array<double, 6>& derivatives) noexcept {
    double scale = 1.0;
    for (std::size_t d = 0; d < 6; ++d) {
      r_[d][k] = derivatives[d] * scale;
      scale *= dt_ / static_cast<double>(d + 1);
    }
  }

  /// Position of DOF k.
  [[nodiscard]] double position(std::size_t k) const noexcept { return r_[0][k]; }
  /// Velocity of DOF k (predicted between predict() and correct()).
  [[nodiscard]] double velocity(std::size_t k) const noexcept { return r_[1][k] * inv_dt_; }
  /// All positions, DOF order.
  [[nodiscard]] std::span<const double> positions() const noexcept { return r_[0]; }

  /// Shifts the position of DOF k by dx (e.g. re-wrapping a periodic coordinate).
  void shift(std::size_t k, double dx) noexcept { r_[0][k] += dx; }

  /// Visits the whole state for checkpoints: ar(name, std::vector<double>&).
  template <class Archive>
  void serialize(Archive& ar) {
    static constexpr std::array<const char*, 6> names = {"gear.r0", "gear.r1", "gear.r2",
                                                         "gear.r3", "gear.r4", "gear.r5"};
    for (std::size_t d = 0; d < 6; ++d) ar(names[d], r_[d]);
  }

 private:
  // The six arrays never alias: restrict lets the compiler vectorise both loops.
  static void predict_all(std::size_t n, double* __restrict r0, double* __restrict r1, double* __restrict r2,
                          double* __restrict r3, double* __restrict r4, const double* __restrict r5) noexcept {
    for (std::size_t k = 0; k < n; ++k) {
      r0[k] += r1[k] + r2[k] + r3[k] + r4[k] + r5[k];
      r1[k] += 2.0 * r2[k] + 3.0 * r3[k] + 4.0 * r4[k] + 5.0 * r5[k];
      r2[k] += 3.0 * r3[k] + 6.0 * r4[k] + 10.0 * r5[k];
      r3[k] += 4.0 * r4[k] + 10.0 * r5[k];
      r4[k] += 5.0 * r5[k];
    }
  }
  static void correct_all(std::size_t n, const double* __restrict acc, double h2, const std::array<double, 6>& c,
                          double* __restrict r0, double* __restrict r1, double* __restrict r2, double* __restrict r3,
                          double* __restrict r4, double* __restrict r5) noexcept {
    const double c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3], c4 = c[4], c5 = c[5];
    for (std::size_t k = 0; k < n; ++k) {
      const double delta = h2 * acc[k] - r2[k];
      r0[k] += c0 * delta;
      r1[k] += c1 * delta;
      r2[k] += c2 * delta;
      r3[k] += c3 * delta;
      r4[k] += c4 * delta;
      r5[k] += c5 * delta;
    }
  }

  static constexpr double binomial(int n, int k) noexcept {
    double b = 1;
    for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
    return b;
  }

  double dt_;
  double inv_dt_;
  std::array<double, 6> c_{};
  std::array<std::vector<double>, 6> r_;
};

static_assert(Integrator<Gear5>);

}  // namespace gouge
