#pragma once
/// @file
/// The contact law of the paper, composed at compile time from a normal and a tangential part,
/// and the damping relations that set its viscous coefficients.
///
/// f_n = min(0, −k_n δ − m_eff ν_n v_n)                 (never attractive)
/// ξ′ = ξ + v_t Δt,  f_t* = −k_t ξ′ − m_eff ν_t v_t
/// |f_t*| ≤ μ|f_n|:  stick, ξ ← ξ′, f_t = f_t*
/// otherwise:        slide, f_t = μ|f_n| sign(f_t*), ξ held (it may only shrink)
/// See docs/model.md for the choices.

#include <gouge/contact/composed_law.hpp>
#include <gouge/contact/law.hpp>

#include <cstdint>

#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

namespace gouge {

/// Viscous rate ν (1/s) of m ẍ + m ν ẋ + k x = 0 whose half-period collision has restitution ε:
/// ν = 2ω0(−ln ε)/√(π² + ln²ε), ω0 = √(k/m). Requires 0 < ε ≤ 1, k > 0, m > 0.
[[nodiscard]] inline double damping_rate_from_restitution(double eps, double k, double m_eff) {
  if (!(eps > 0.0 && eps <= 1.0)) throw std::invalid_argument("restitution must lie in (0, 1]");
  if (!(k > 0.0 && m_eff > 0.0)) throw std::invalid_argument("stiffness and mass must be positive");
  const double omega0 = std::sqrt(k / m_eff);
  const double l = std::log(eps);
  return 2.0 * omega0 * (-l) / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

/// Inverse of damping_rate_from_restitution: ε = exp(−πν/√(4ω0² − ν²)); 0 when overdamped.
[[nodiscard]] inline double restitution_from_damping_rate(double nu, double k, double m_eff) {
  if (!(nu >= 0.0)) throw std::invalid_argument("damping rate must be non-negative");
  if (!(k > 0.0 && m_eff > 0.0)) throw std::invalid_argument("stiffness and mass must be positive");
  const double disc = 4.0 * k / m_eff - nu * nu;
  if (disc <= 0.0) return 0.0;
  return std::exp(-std::numbers::pi * nu / std::sqrt(disc));
}

/// Normal part: linear spring on δ plus linear dashpot, total clipped at zero.
struct LinearSpringDashpotNormal {
  double kn = 400.0;  ///< normal stiffness k_n (N/m per m of δ, per unit thickness)
  double nu_n = 0.0;  ///< normal viscous rate ν_n (1/s); the dashpot force is −m_eff ν_n v_n

  /// Normal force on i along n (≤ 0).
  [[nodiscard]] double force(const ContactInput& in) const noexcept {
    const double f = -kn * in.delta - in.m_eff * nu_n * in.vn;
    return f < 0.0 ? f : 0.0;
  }
  /// Elastic energy ½ k_n δ².
  [[nodiscard]] double energy(const ContactInput& in) const noexcept {
    return 0.5 * kn * in.delta * in.delta;
  }
  /// k_n and ν_n.
  [[nodiscard]] StiffnessBound stiffness_bound() const noexcept { return {kn, nu_n, true}; }
};

/// Tangential part: spring ξ with a dashpot and the Coulomb limit μ|f_n|; ξ held while sliding.
/// Contacts with a wall particle use mu_wall when it is set (≥ 0), else mu.
struct CoulombSpringDashpotTangential {
  double kt = 400.0 / 3.0;  ///< tangential stiffness k_t (N/m per m)
  double nu_t = 0.0;        ///< tangential viscous rate ν_t (1/s)
  double mu = 0.5;          ///< friction coefficient μ
  double mu_wall = -1.0;    ///< μ of contacts with a wall particle; < 0: the same as mu

  /// Per-contact state: the spring elongation along t.
  struct History {
    double xi = 0.0;  ///< ξ (m)
  };
  /// Tangential force on i, the new history and whether the contact slides.
  struct Result {
    double ft;        ///< tangential force on i along t
    History history;  ///< new history
    bool sliding;     ///< at the Coulomb limit
  };

  /// Tangential force for the contact `in` with total normal force fn and old history h.
  [[nodiscard]] Result force(const ContactInput& in, double fn, const History& h) const noexcept {
    const double xi_trial = h.xi + in.vt * in.dt;
    const double ft_trial = -kt * xi_trial - in.m_eff * nu_t * in.vt;
    const double limit = (mu_wall >= 0.0 && in.touches_wall() ? mu_wall : mu) * std::abs(fn);
    if (std::abs(ft_trial) <= limit) return {ft_trial, {xi_trial}, false};
    const double xi = std::abs(xi_trial) < std::abs(h.xi) ? xi_trial : h.xi;
    return {std::copysign(limit, ft_trial), {xi}, true};
  }
  /// Elastic energy ½ k_t ξ².
  [[nodiscard]] double energy(const History& h) const noexcept { return 0.5 * kt * h.xi * h.xi; }
  /// ξ.
  [[nodiscard]] double elongation(const History& h) const noexcept { return h.xi; }
  /// k_t and ν_t.
  [[nodiscard]] StiffnessBound stiffness_bound() const noexcept { return {kt, nu_t, true}; }
};

/// The paper's law.
using DefaultLaw = ComposedLaw<LinearSpringDashpotNormal, CoulombSpringDashpotTangential>;
static_assert(ContactLaw<DefaultLaw>);

/// Restitution coefficient ε_n of the paper read literally (its section 2).
inline constexpr double paper_restitution_n = 0.9875;
/// ε_t/ε_n of the paper read literally.
inline constexpr double paper_restitution_t_over_n = 1.0053;
/// The calibrated default ε_n: the paper's Fig. 4 (a quiet baseline, bursts above K0) appears
/// with it; docs/calibration.md gives the evidence.
inline constexpr double calibrated_restitution_n = 0.5;

/// Where the normal damping of the default law comes from.
enum class Damping : std::uint8_t {
  calibrated,      ///< ε_n = calibrated_restitution_n
  paper_literal,   ///< ε_n = paper_restitution_n
  explicit_value,  ///< ε_n = MaterialParameters::restitution_n as given
  rate,            ///< ν_n = MaterialParameters::damping_n given directly (1/s)
};

/// The material of the particles and of the default law: the one parameter model of the
/// [material] table of an experiment (experiment/config.hpp), with the paper's values.
struct MaterialParameters {
  double density = 10.0;          ///< areal density ρ (kg/m²): 1 g/cm²
  double kn = 400.0;              ///< k_n (N/m)
  double kt_over_kn = 1.0 / 3.0;  ///< k_t/k_n
  double friction = 0.5;          ///< μ
  /// μ of contacts with a wall particle; empty: the same as friction.
  std::optional<double> wall_friction;
  Damping damping = Damping::calibrated;  ///< where ν_n comes from
  /// ε_n of the reference pair: the preset's value for calibrated / paper_literal; unused for rate.
  double restitution_n = calibrated_restitution_n;
  double damping_n = 0.0;  ///< ν_n (1/s) when damping is rate, else 0
  /// ε_t/ε_n; empty ("derived"): ν_t = ν_n k_t/k_n, the paper's rule (≈ 1.0053 at ε_n = 0.9875).
  std::optional<double> restitution_t_over_n;

  /// The paper's literal numbers: k_n = 400 N/m, k_t/k_n = 1/3, μ = 0.5, ε_n = 0.9875,
  /// ε_t/ε_n = 1.0053.
  [[nodiscard]] static MaterialParameters paper_literal() {
    MaterialParameters p;
    p.damping = Damping::paper_literal;
    p.restitution_n = paper_restitution_n;
    p.restitution_t_over_n = paper_restitution_t_over_n;
    return p;
  }
  /// Field-wise equality.
  friend bool operator==(const MaterialParameters&, const MaterialParameters&) = default;
};

/// ν_n and ν_t resolved for a reference pair of effective mass m_eff_ref (kg).
struct DampingRates {
  double nu_n;  ///< 1/s
  double nu_t;  ///< 1/s
};

/// Resolves the damping rates of `p` for the reference pair; throws std::invalid_argument with
/// the offending key on bad values.
[[nodiscard]] inline DampingRates resolve_damping(const MaterialParameters& p, double m_eff_ref) {
  if (!(p.kn > 0.0)) throw std::invalid_argument("material.kn must be positive, got " + std::to_string(p.kn));
  if (!(p.kt_over_kn >= 0.0))
    throw std::invalid_argument("material.kt_over_kn must be non-negative, got " + std::to_string(p.kt_over_kn));
  if (!(p.friction >= 0.0))
    throw std::invalid_argument("material.friction must be non-negative, got " + std::to_string(p.friction));
  const double kt = p.kt_over_kn * p.kn;
  double nu_n = 0.0;
  if (p.damping == Damping::rate) {
    if (!(p.damping_n >= 0.0)) throw std::invalid_argument("material.damping_n must be non-negative");
    nu_n = p.damping_n;
  } else {
    if (!(p.restitution_n > 0.0 && p.restitution_n <= 1.0))
      throw std::invalid_argument("material.restitution_n must lie in (0, 1], got " +
                                  std::to_string(p.restitution_n));
    nu_n = damping_rate_from_restitution(p.restitution_n, p.kn, m_eff_ref);
  }
  double nu_t = nu_n * p.kt_over_kn;
  if (p.restitution_t_over_n && kt > 0.0) {
    const double eps_n = restitution_from_damping_rate(nu_n, p.kn, m_eff_ref);
    const double eps_t = *p.restitution_t_over_n * eps_n;
    if (!(eps_t > 0.0 && eps_t <= 1.0))
      throw std::invalid_argument("material.restitution_t_over_n gives ε_t = " + std::to_string(eps_t) +
                                  ", outside (0, 1]");
    nu_t = damping_rate_from_restitution(eps_t, kt, m_eff_ref);
  }
  return {nu_n, nu_t};
}

/// The default law for material `p`, damping set for a reference pair of effective mass m_eff_ref.
[[nodiscard]] inline DefaultLaw make_default_law(const MaterialParameters& p, double m_eff_ref) {
  const DampingRates r = resolve_damping(p, m_eff_ref);
  DefaultLaw law;
  law.normal = {p.kn, r.nu_n};
  law.tangential = {p.kt_over_kn * p.kn, r.nu_t, p.friction, p.wall_friction.value_or(-1.0)};
  return law;
}

}  // namespace gouge
