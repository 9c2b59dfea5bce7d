#pragma once
/// \file
/// Special functions needed by the power-law estimators, written for double precision without
/// Boost: the Hurwitz zeta function with its derivatives in s, and the upper incomplete gamma
/// function for any real s (negative included). All are pure functions (thread-safe).

namespace gouge::stats {

/// Hurwitz zeta ζ(s, q) = Σ_{k≥0} (k + q)^-s and its first two derivatives with respect to s.
struct ZetaDerivatives {
  double value = 0.0;  ///< ζ(s, q)
  double d1 = 0.0;     ///< ∂ζ/∂s = −Σ ln(k + q) (k + q)^-s
  double d2 = 0.0;     ///< ∂²ζ/∂s² = Σ ln²(k + q) (k + q)^-s
};

/// ζ(s, q) for s > 1, q > 0 by Euler-Maclaurin summation (direct terms until k + q ≥ 12 + s,
/// then the tail integral, the half term and 12 Bernoulli corrections); relative error ~1e-15.
/// Returns NaN outside the domain.
[[nodiscard]] double hurwitz_zeta(double s, double q) noexcept;

/// ζ(s, q) and its derivatives in s, same method and domain as hurwitz_zeta().
[[nodiscard]] ZetaDerivatives hurwitz_zeta_derivatives(double s, double q) noexcept;

/// Upper incomplete gamma function Γ(s, x) = ∫_x^∞ t^{s−1} e^{−t} dt for x > 0 and any real s
/// (s ≤ 0 included, where it is finite for x > 0): Legendre's continued fraction for x ≥ 1.5,
/// otherwise Γ(s) − γ(s, x) by series for s > 0, E1 by series at s = 0, and the downward
/// recurrence Γ(s, x) = (Γ(s+1, x) − x^s e^{−x}) / s for s < 0. NaN for x ≤ 0.
[[nodiscard]] double upper_incomplete_gamma(double s, double x) noexcept;

/// ln Γ(s, x), accurate where Γ(s, x) itself underflows (large x, continued fraction in logs).
[[nodiscard]] double log_upper_incomplete_gamma(double s, double x) noexcept;

/// Standard normal cumulative distribution function Φ(z).
[[nodiscard]] double normal_cdf(double z) noexcept;

/// ln(1 − Φ(z)), accurate for large z (uses the complementary error function scaled asymptotics).
[[nodiscard]] double log_normal_sf(double z) noexcept;

}  // namespace gouge::stats
