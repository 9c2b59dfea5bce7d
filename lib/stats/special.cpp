#include <gouge/stats/special.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace gouge::stats {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// B_{2j} / (2j)! for j = 1..12.
constexpr std::array<double, 12> bernoulli_over_factorial = {
    1.0 / 12.0,
    -1.0 / 720.0,
    1.0 / 30240.0,
    -1.0 / 1209600.0,
    1.0 / 47900160.0,
    -691.0 / 1307674368000.0,
    1.0 / 74724249600.0,
    -3617.0 / 10670622842880000.0,
    43867.0 / 5109094217170944000.0,
    -174611.0 / 802857662698291200000.0,
    77683.0 / 14101100039391805440000.0,
    -236364091.0 / 1693824136731743669452800000.0,
};

/// Σ over k of (q + k)^-s with derivatives, for the direct part of the Euler-Maclaurin sum.
void add_power(ZetaDerivatives& z, double a, double s) noexcept {
  const double l = std::log(a);
  const double t = std::exp(-s * l);
  z.value += t;
  z.d1 -= l * t;
  z.d2 += l * l * t;
}

}  // namespace

ZetaDerivatives hurwitz_zeta_derivatives(double s, double q) noexcept {
  if (!(s > 1.0) || !(q > 0.0) || !std::isfinite(s) || !std::isfinite(q)) return {nan, nan, nan};
  ZetaDerivatives z;
  const double cut = 12.0 + s;
  double a = q;
  while (a < cut) {
    add_power(z, a, s);
    a += 1.0;
  }
  // Tail from a: ∫_a^∞ x^-s dx + a^-s/2 + Σ_j B_2j/(2j)! s(s+1)..(s+2j-2) a^{-s-2j+1}.
  const double l = std::log(a);
  const double u = s - 1.0;
  const double au = std::exp(-u * l);  // a^{1-s}
  z.value += au / u;
  z.d1 += au * (-l / u - 1.0 / (u * u));
  z.d2 += au * (l * l / u + 2.0 * l / (u * u) + 2.0 / (u * u * u));
  const double as = au / a;  // a^-s
  z.value += 0.5 * as;
  z.d1 -= 0.5 * l * as;
  z.d2 += 0.5 * l * l * as;
  // Pochhammer product P(s) = s(s+1)...(s+2j-2) with derivatives, times a^{-s-2j+1}.
  double p = s;
  double dp = 1.0;
  double d2p = 0.0;
  double power = as / a;  // a^{-s-1}
  const double inv_a2 = 1.0 / (a * a);
  for (std::size_t j = 0; j < bernoulli_over_factorial.size(); ++j) {
    const double c = bernoulli_over_factorial[j] * power;
    z.value += c * p;
    z.d1 += c * (dp - l * p);
    z.d2 += c * (d2p - 2.0 * l * dp + l * l * p);
    // Advance P by the factors (s + 2j + 1)(s + 2j + 2).
    for (int f = 1; f <= 2; ++f) {
      const double factor = s + 2.0 * static_cast<double>(j) + static_cast<double>(f);
      d2p = d2p * factor + 2.0 * dp;
      dp = dp * factor + p;
      p *= factor;
    }
    power *= inv_a2;
  }
  return z;
}

double hurwitz_zeta(double s, double q) noexcept { return hurwitz_zeta_derivatives(s, q).value; }

namespace {

/// Γ(s) − γ(s, x) for s > 0, x < 1.5 by the series of γ.
double upper_gamma_series(double s, double x) noexcept {
  double term = 1.0 / s;
  double sum = term;
  for (int n = 1; n < 500; ++n) {
    term *= x / (s + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * 1e-17) break;
  }
  const double lower = sum * std::exp(s * std::log(x) - x);
  return std::tgamma(s) - lower;
}

/// ln of Legendre's continued fraction e^{-x} x^s / (x + 1 − s − 1(1−s)/(x + 3 − s − ...)),
/// evaluated with the modified Lentz method; valid for any s when x is not small.
double log_upper_gamma_fraction(double s, double x) noexcept {
  constexpr double tiny = 1e-300;
  double b = x + 1.0 - s;
  double c = 1.0 / tiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < 2000; ++i) {
    const double an = -i * (i - s);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-16) break;
  }
  return s * std::log(x) - x + std::log(h);
}

/// E1(x) = Γ(0, x) for 0 < x < 1.5 by its series.
double exponential_integral_series(double x) noexcept {
  double sum = 0.0;
  double term = 1.0;
  for (int k = 1; k < 200; ++k) {
    term *= -x / k;
    sum += term / k;
    if (std::abs(term) < 1e-18) break;
  }
  return -std::numbers::egamma - std::log(x) - sum;
}

}  // namespace

double upper_incomplete_gamma(double s, double x) noexcept {
  if (!(x > 0.0) || !std::isfinite(s)) return nan;
  if (x >= 1.5) return std::exp(log_upper_gamma_fraction(s, x));
  if (s > 0.0) return upper_gamma_series(s, x);
  // s <= 0: recur upward from s + m in (0, 1] (or 0), then back down.
  const double m = std::ceil(-s);
  const double top = s + m;
  double g = top > 0.0 ? upper_gamma_series(top, x) : exponential_integral_series(x);
  const double ex = std::exp(-x);
  for (double t = top - 1.0; t >= s - 0.5; t -= 1.0) g = (g - std::pow(x, t) * ex) / t;
  return g;
}

double log_upper_incomplete_gamma(double s, double x) noexcept {
  if (!(x > 0.0) || !std::isfinite(s)) return nan;
  if (x >= 1.5) return log_upper_gamma_fraction(s, x);
  return std::log(upper_incomplete_gamma(s, x));
}

double normal_cdf(double z) noexcept { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

double log_normal_sf(double z) noexcept {
  if (z < 5.0) return std::log(0.5 * std::erfc(z / std::numbers::sqrt2));
  // Mills ratio continued fraction: 1 − Φ(z) = φ(z) / (z + 1/(z + 2/(z + 3/(z + ...)))).
  double f = z;
  for (int k = 60; k >= 1; --k) f = z + k / f;
  return -0.5 * z * z - 0.5 * std::log(2.0 * std::numbers::pi) - std::log(f);
}

}  // namespace gouge::stats
