#pragma once
/// @file
/// The one time-step rule of gouge: the largest stable Δt for a law's stiffness bound, the
/// lightest contact a sample can make (rotation included) and an integrator.
///
/// The fastest mode. A contact point of particles i and j moves, under a force along any
/// direction, as a point of effective mass m* with 1/m* = Σ_{k=i,j} (1/m_k + r_k²/I_k) (r_k the
/// largest distance of a vertex from k's centroid: the longest lever arm; a wall particle
/// contributes 0). With the stiffest spring k and the dashpot −m_eff ν v of the law's
/// StiffnessBound, that point obeys m* ẍ + m_eff ν ẋ + k x = 0: frequency ω0 = √(k/m*), damping
/// rate γ = ν m_eff/m*, damping ratio ζ = γ/(2ω0). Rotation makes the mode both faster and more
/// damped than the translation of a pair.
///
/// The integrator's boundary. Each integrator states its one-step map for ẍ = −ω²x − γẋ
/// (`I::amplification(ωΔt, γΔt, options)`); h_max(ζ) is the largest ωΔt at which its spectral
/// radius stays ≤ 1. Damping shrinks it for Gear (0.313 undamped, 0.157 at ζ = 0.5, 0.081 at
/// ζ = 1) much more than for Verlet (2.0, 0.83, 0.47).
///
/// The rule: Δt ≤ time_step_safety · h_max(ζ) / ω0. Simulation's constructor applies it and
/// refuses a larger Δt, naming the Δt that would do; the experiment layer validates a
/// configuration by building the simulation, so there is no second rule.

#include <gouge/contact/law.hpp>
#include <gouge/integrate/integrator.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <span>

namespace gouge {

/// Fraction of the stability boundary a run may use: at the boundary an oscillation neither grows
/// nor decays, and Gear's 5th-order scheme spins particles up within strain 0.1 when the fastest
/// mode sits at 0.82–0.98 of it (docs/model.md, "Time step"); at 0.5 and below the results no longer change
/// when Δt is halved.
inline constexpr double time_step_safety = 0.5;

/// Mass properties of the lightest contact that the bulk particles of a sample can make.
struct ContactMasses {
  double m_eff = 0;         ///< m_i m_j/(m_i + m_j) of the two lightest bulk particles (kg)
  double m_point = 0;       ///< m* of the two bulk particles with the lightest contact points (kg)
  double damping_gain = 1;  ///< largest m_eff/m* of any pair (≥ 1): how much faster a dashpot acts at the point
};

/// The lightest contact among particles with masses m, moments of inertia I (kg m²) and lever
/// arms r (m); only entries with bulk[k] ≠ 0 count. m_point = 0 when there is no bulk particle.
[[nodiscard]] inline ContactMasses lightest_contact(std::span<const double> m, std::span<const double> inertia,
                                                    std::span<const double> r,
                                                    std::span<const unsigned char> bulk) noexcept {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double m1 = inf, m2 = inf, p1 = inf, p2 = inf, gain = 1;
  std::size_t n = 0;
  for (std::size_t k = 0; k < m.size(); ++k) {
    if (bulk[k] == 0) continue;
    ++n;
    const double point = 1.0 / (1.0 / m[k] + r[k] * r[k] / inertia[k]);
    if (m[k] < m1) {
      m2 = m1;
      m1 = m[k];
    } else if (m[k] < m2) {
      m2 = m[k];
    }
    if (point < p1) {
      p2 = p1;
      p1 = point;
    } else if (point < p2) {
      p2 = point;
    }
    gain = std::max(gain, m[k] / point);  // m_eff/m* of a pair ≤ the larger m_k/m*_k of the two
  }
  if (n == 0) return {0, 0, 1};
  if (n == 1) return {m1, p1, gain};  // its only partners are walls
  return {m1 * m2 / (m1 + m2), p1 * p2 / (p1 + p2), gain};
}

/// The largest ωΔt at which the one-step map of Integ for a damped oscillator of damping ratio
/// zeta has spectral radius ≤ 1 (a scan in 2 % steps from ωΔt = 0.001, then bisection).
template <Integrator Integ>
[[nodiscard]] double stability_boundary(double zeta, const IntegratorOptions& options = {}) {
  const auto stable = [&](double h) {
    const Eigen::MatrixXd m = Integ::amplification(h, 2.0 * zeta * h, options);
    return m.eigenvalues().cwiseAbs().maxCoeff() <= 1.0 + 1e-12;
  };
  double lo = 1e-3, hi = lo;
  while (hi < 10.0 && stable(hi)) {
    lo = hi;
    hi *= 1.02;
  }
  if (hi >= 10.0) return lo;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

/// What the rule gives for one law, sample and integrator.
struct TimeStepLimit {
  bool checked = false;     ///< false when the law states no bound (StiffnessBound::unstated)
  double omega = 0;         ///< ω0 of the fastest mode (rad/s)
  double damping_ratio = 0; ///< its ζ
  double boundary = 0;      ///< h_max(ζ): the integrator's stable ωΔt
  double contact_time = std::numeric_limits<double>::infinity();  ///< π/ω0 (s)
  double max_dt = std::numeric_limits<double>::infinity();        ///< safety · h_max/ω0 (s)

  /// Steps per contact time π/ω0 at time step dt.
  [[nodiscard]] double steps_per_contact(double dt) const noexcept { return contact_time / dt; }
};

/// The rule of the file comment for a bound, the lightest contact and the integrator.
template <Integrator Integ>
[[nodiscard]] TimeStepLimit time_step_limit(const StiffnessBound& bound, const ContactMasses& masses,
                                            const IntegratorOptions& options = {}) {
  TimeStepLimit t;
  if (!bound.stated || !(masses.m_point > 0)) return t;
  t.checked = true;
  t.omega = std::sqrt(bound.stiffness / masses.m_point);
  if (!(t.omega > 0)) return t;
  t.damping_ratio = 0.5 * bound.damping_rate * masses.damping_gain / t.omega;
  t.boundary = stability_boundary<Integ>(t.damping_ratio, options);
  t.contact_time = std::numbers::pi / t.omega;
  t.max_dt = time_step_safety * t.boundary / t.omega;
  return t;
}

}  // namespace gouge
