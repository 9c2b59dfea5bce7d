#include "gouge/stats/omori.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "gouge/stats/optimize.hpp"

namespace gouge::stats {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// (e^{qL} − 1)/q, smooth through q = 0.
double expm1_over(double q, double L) noexcept {
  const double x = q * L;
  if (std::abs(x) < 1e-4) return L * (1.0 + x / 2.0 + x * x / 6.0);
  return std::expm1(x) / q;
}

// Kolmogorov survival function Q(λ) = 2 Σ (−1)^{k−1} e^{−2k²λ²}.
double kolmogorov_q(double lambda) noexcept {
  if (lambda < 0.2) return 1.0;
  double sum = 0.0;
  for (int k = 1; k <= 100; ++k) {
    const double term = std::exp(-2.0 * k * k * lambda * lambda);
    sum += (k % 2 == 1 ? term : -term);
    if (term < 1e-16) break;
  }
  return std::clamp(2.0 * sum, 0.0, 1.0);
}

}  // namespace

double omori_integral(double c, double p, double start, double end) noexcept {
  const double q = 1.0 - p;
  const double L = std::log((end + c) / (start + c));
  return std::exp(q * std::log(start + c)) * expm1_over(q, L);
}

double omori_loglikelihood(std::span<const double> times, std::span<const Window> windows, double K, double c,
                           double p) {
  if (!(K > 0.0) || !(c > 0.0)) return -inf;
  double sum_log = 0.0, area = 0.0;
  for (double t : times) sum_log += std::log(t + c);
  for (const Window& w : windows) area += omori_integral(c, p, w.start, w.end);
  return static_cast<double>(times.size()) * std::log(K) - p * sum_log - K * area;
}

OmoriFit fit_omori(std::span<const double> times, std::span<const Window> windows) {
  const std::size_t n = times.size();
  if (n < 3) throw std::invalid_argument(fmt::format("Omori fit: needs at least 3 events, got {}", n));
  double span_lo = inf, span_hi = 0.0;
  for (const Window& w : windows) {
    if (!(w.end > w.start) || !(w.start >= 0.0))
      throw std::invalid_argument(fmt::format("Omori fit: bad window [{}, {}] (need 0 <= start < end)", w.start, w.end));
    span_lo = std::min(span_lo, w.start), span_hi = std::max(span_hi, w.end);
  }
  const auto [t_lo, t_hi] = std::ranges::minmax(times);
  if (t_lo == t_hi)
    throw std::invalid_argument(fmt::format("Omori fit: all {} event times are equal (t = {}); there is no decay to fit", n, t_lo));
  const auto N = static_cast<double>(n);
  constexpr double p_lo = -2.0, p_hi = 10.0;
  // Profile log-likelihood in θ = (ln c, p) with K = N/ΣA.
  const auto profile = [&](const Eigen::VectorXd& th) {
    const double c = std::exp(th(0)), p = th(1);
    if (!(c > 0.0) || !std::isfinite(c) || p < p_lo || p > p_hi) return inf;
    double area = 0.0;
    for (const Window& w : windows) area += omori_integral(c, p, w.start, w.end);
    if (!(area > 0.0) || !std::isfinite(area)) return inf;
    return -omori_loglikelihood(times, windows, N / area, c, p);
  };
  // Starts: c from a small fraction of the observed span up to its scale, p = 1.1.
  const double scale = std::max(span_hi - span_lo, 1e-300);
  Minimum best{Eigen::VectorXd(), inf, 0, false};
  for (const double frac : {1e-4, 1e-2, 1.0}) {
    Eigen::VectorXd x0(2);
    x0 << std::log(std::max(frac * scale, span_lo + 1e-12 * scale)), 1.1;
    const Minimum m = nelder_mead(profile, x0, {.initial_step = 0.5, .f_tolerance = 1e-7, .x_tolerance = 1e-3, .restarts = 0});
    if (m.f < best.f) best = m;
  }
  if (std::isfinite(best.f)) best = nelder_mead(profile, best.x, {.initial_step = 0.05});
  if (!std::isfinite(best.f)) throw std::invalid_argument("Omori fit: the likelihood has no finite maximum");
  OmoriFit fit;
  fit.c = std::exp(best.x(0));
  fit.p = best.x(1);
  double area = 0.0;
  for (const Window& w : windows) area += omori_integral(fit.c, fit.p, w.start, w.end);
  fit.K = N / area;
  fit.n = n;
  if (!best.converged)
    fit.warnings.push_back(fmt::format("Omori fit: the optimiser did not meet its tolerances in {} evaluations",
                                       best.evaluations));
  if (fit.p <= p_lo + 1e-3) fit.warnings.push_back(fmt::format("Omori fit: p = {:.6g} at its bound {}", fit.p, p_lo));
  if (fit.p >= p_hi - 1e-3) fit.warnings.push_back(fmt::format("Omori fit: p = {:.6g} at its bound {}", fit.p, p_hi));
  if (fit.c <= 1e-12 * scale)
    fit.warnings.push_back(fmt::format("Omori fit: c = {:.6g} ran to its bound 0 (below 1e-12 of the span {:.6g})", fit.c, scale));
  if (fit.c >= 1e6 * scale)
    fit.warnings.push_back(fmt::format("Omori fit: c = {:.6g} ran off to infinity (above 1e6 times the span {:.6g}): "
                                       "the rate is flat, c and p are not identified", fit.c, scale));
  fit.converged = best.converged && fit.warnings.empty();
  fit.loglikelihood = omori_loglikelihood(times, windows, fit.K, fit.c, fit.p);
  fit.aic = -2.0 * fit.loglikelihood + 2.0 * 3.0;
  // Observed information in φ = (ln K, ln c, p), mapped to (K, c, p) with J = diag(K, c, 1)
  // (exact at the maximum, where the gradient vanishes).
  const auto negll = [&](const Eigen::VectorXd& ph) {
    return -omori_loglikelihood(times, windows, std::exp(ph(0)), std::exp(ph(1)), ph(2));
  };
  Eigen::VectorXd phi(3);
  phi << std::log(fit.K), std::log(fit.c), fit.p;
  const Eigen::MatrixXd H = numeric_hessian(negll, phi, 1e-4);
  const Eigen::Matrix3d J = Eigen::Vector3d(fit.K, fit.c, 1.0).asDiagonal();
  Eigen::FullPivLU<Eigen::MatrixXd> lu(H);
  if (lu.isInvertible()) {
    fit.covariance = J * Eigen::Matrix3d(lu.inverse()) * J;
    fit.K_std = std::sqrt(std::max(fit.covariance(0, 0), 0.0));
    fit.c_std = std::sqrt(std::max(fit.covariance(1, 1), 0.0));
    fit.p_std = std::sqrt(std::max(fit.covariance(2, 2), 0.0));
  } else {
    fit.K_std = fit.c_std = fit.p_std = std::numeric_limits<double>::quiet_NaN();
    fit.warnings.push_back("Omori fit: the observed information is singular (a parameter is not identified by the "
                           "data); standard errors are undefined");
  }
  return fit;
}

OmoriFit fit_omori(std::span<const double> times, double start, double end) {
  std::vector<double> inside;
  for (double t : times)
    if (t >= start && t <= end) inside.push_back(t);
  const Window w{start, end};
  return fit_omori(inside, std::span(&w, 1));
}

std::vector<double> omori_transformed_times(std::span<const double> times, double start, double K, double c,
                                            double p) {
  std::vector<double> tau(times.size());
  std::ranges::transform(times, tau.begin(), [&](double t) { return K * omori_integral(c, p, start, t); });
  return tau;
}

KsTest ks_uniform(std::span<const double> u) {
  if (u.empty()) throw std::invalid_argument("KS test: no values");
  std::vector<double> s(u.begin(), u.end());
  std::ranges::sort(s);
  const auto n = static_cast<double>(s.size());
  double d = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double f = std::clamp(s[i], 0.0, 1.0);
    d = std::max({d, static_cast<double>(i + 1) / n - f, f - static_cast<double>(i) / n});
  }
  const double rn = std::sqrt(n);
  return {d, kolmogorov_q((rn + 0.12 + 0.11 / rn) * d)};
}

KsTest omori_residual_test(std::span<const double> times, double start, double end, const OmoriFit& fit) {
  std::vector<double> inside;
  for (double t : times)
    if (t >= start && t <= end) inside.push_back(t);
  std::vector<double> tau = omori_transformed_times(inside, start, fit.K, fit.c, fit.p);
  const double total = fit.K * omori_integral(fit.c, fit.p, start, end);
  for (double& x : tau) x /= total;
  return ks_uniform(tau);
}

std::vector<double> sample_omori(Rng& rng, double K, double c, double p, double start, double end) {
  const double total = K * omori_integral(c, p, start, end);
  const double q = 1.0 - p;
  const double ls = std::log(start + c);
  const double base = std::exp(q * ls);  // (S + c)^q
  std::vector<double> t;
  for (double tau = exponential(rng, 1.0); tau < total; tau += exponential(rng, 1.0)) {
    // Solve K·A(c, p; S, t) = τ: (t+c)^q = (S+c)^q + qτ/K, written to stay exact as q → 0.
    const double y = q * tau / (K * base);
    const double log_tc = ls + (std::abs(y) < 1e-12 ? tau / (K * base) : std::log1p(y) / q);
    t.push_back(std::min(std::exp(log_tc) - c, end));
  }
  return t;
}

}  // namespace gouge::stats
