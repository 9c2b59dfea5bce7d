// Likelihood-ratio tests of a power-law tail against other distributions (Vuong 1989; Clauset,
// Shalizi & Newman 2009, section 5).
#include <gouge/stats/optimize.hpp>
#include <gouge/stats/powerlaw.hpp>
#include <gouge/stats/special.hpp>

#include "powerlaw_optimize.hpp"
#include "powerlaw_detail.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <functional>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace gouge::stats {
namespace {

constexpr double log_sqrt_2pi = 0.91893853320467274178;

/// The tail the alternatives are fitted on.
struct Tail {
  std::vector<double> x;     ///< values ≥ xmin
  std::vector<double> logx;  ///< their logarithms
  double xmin = 0.0;
  bool discrete = false;
  double sum = 0.0, sum_log = 0.0;
};

/// ln Σ_{k ≥ xmin} f(k) for a positive, eventually decreasing f given as ln f: explicit sum of
/// the first terms, then the integral tail ∫_X^∞ f (supplied in logs) plus f(X)/2.
double log_discrete_normaliser(const std::function<double(double)>& log_f,
                               const std::function<double(double)>& log_integral_from, double xmin) {
  constexpr int explicit_terms = 2000;
  const double reference = log_f(xmin);
  double sum = 0.0;
  for (int k = 0; k < explicit_terms; ++k) sum += std::exp(log_f(xmin + k) - reference);
  const double top = xmin + explicit_terms;
  sum += std::exp(log_integral_from(top) - reference) + 0.5 * std::exp(log_f(top) - reference);
  return reference + std::log(sum);
}

/// Pointwise log-likelihoods of each alternative at its ML parameters, and whether the fit
/// converged inside its parameter bounds (else why not).
struct Fitted {
  std::vector<double> parameters;
  std::vector<double> logp;
  bool converged = true;
  std::vector<std::string> warnings;
  void flag(std::string why) {
    converged = false;
    warnings.push_back(std::move(why));
  }
};

/// Maximum of f(x, y) by the Nelder-Mead of optimize.hpp (minimising −f), in coordinates scaled
/// by `step` so that one initial simplex edge is `step` along each axis. NaN counts as −∞.
struct Maximum2 {
  std::array<double, 2> x{};
  double value = 0.0;
  bool converged = false;
  std::size_t evaluations = 0;
};

template <class F>
Maximum2 maximize2(F&& f, std::array<double, 2> start, std::array<double, 2> step) {
  const Objective objective = [&](const Eigen::VectorXd& y) {
    const double v = f(start[0] + step[0] * y(0), start[1] + step[1] * y(1));
    return std::isnan(v) ? HUGE_VAL : -v;
  };
  NelderMeadOptions o;
  o.initial_step = 1.0;
  o.f_tolerance = 1e-13;
  o.x_tolerance = 1e-9;
  o.max_evaluations = 6000;
  o.restarts = 2;
  const Minimum m = nelder_mead(objective, Eigen::VectorXd::Zero(2), o);
  return {{start[0] + step[0] * m.x(0), start[1] + step[1] * m.x(1)}, -m.f, m.converged, m.evaluations};
}

/// Flags a fit whose optimiser stopped on its evaluation budget.
void require_converged(Fitted& f, const Maximum2& m, const char* what) {
  if (!m.converged)
    f.flag(fmt::format("{}: the optimiser did not meet its tolerances in {} evaluations", what, m.evaluations));
}

/// True when x is within a relative 1e-3 of a bound (for a positive bound b: x ≥ b(1 − 1e-3) or
/// x ≤ b(1 + 1e-3) for an upper and a lower bound).
bool near_upper(double x, double b) { return x >= b - 1e-3 * std::abs(b); }
bool near_lower(double x, double b) { return x <= b + 1e-3 * std::abs(b); }

Fitted fit_exponential(const Tail& t) {
  const auto n = static_cast<double>(t.x.size());
  const double excess = t.sum / n - t.xmin;
  Fitted f;
  double log_c, lambda;
  if (t.discrete) {
    // Geometric: p(x) = (1 − e^−λ) e^{−λ(x − xmin)}, MLE e^−λ = m/(1 + m), m the mean excess.
    lambda = std::log1p(1.0 / excess);
    log_c = std::log(-std::expm1(-lambda));
  } else {
    lambda = 1.0 / excess;
    log_c = std::log(lambda);
  }
  f.parameters = {lambda};
  for (const double x : t.x) f.logp.push_back(log_c - lambda * (x - t.xmin));
  return f;
}

Fitted fit_stretched_exponential(const Tail& t) {
  const auto n = static_cast<double>(t.x.size());
  // ln p = ln β + ln λ + (β−1) ln x − λ(x^β − xmin^β); in the continuous case λ(β) has a closed
  // form, leaving a one-dimensional profile likelihood in ln β.
  auto lambda_of = [&](double beta) {
    const double xb = std::pow(t.xmin, beta);
    double s = 0.0;
    for (const double x : t.x) s += std::pow(x, beta) - xb;
    return n / s;
  };
  auto loglik = [&](double beta, double lambda) {
    if (!(beta > 0.0) || !(lambda > 0.0)) return -HUGE_VAL;
    const double xb = std::pow(t.xmin, beta);
    double l = 0.0;
    if (t.discrete) {
      auto log_f = [&](double x) { return (beta - 1.0) * std::log(x) - lambda * (std::pow(x, beta) - xb); };
      auto log_int = [&](double x) { return -lambda * (std::pow(x, beta) - xb) - std::log(lambda * beta); };
      const double log_z = log_discrete_normaliser(log_f, log_int, t.xmin);
      for (std::size_t i = 0; i < t.x.size(); ++i) l += (beta - 1.0) * t.logx[i] - lambda * (std::pow(t.x[i], beta) - xb);
      return l - n * log_z;
    }
    for (std::size_t i = 0; i < t.x.size(); ++i) l += (beta - 1.0) * t.logx[i] - lambda * (std::pow(t.x[i], beta) - xb);
    return l + n * (std::log(beta) + std::log(lambda));
  };
  constexpr double beta_lo = 1e-3, beta_hi = 20.0;
  const double log_beta = detail::maximize_golden([&](double lb) { return loglik(std::exp(lb), lambda_of(std::exp(lb))); },
                                                  std::log(beta_lo), std::log(beta_hi), 1e-10);
  double beta = std::exp(log_beta), lambda = lambda_of(beta);
  Fitted f;
  if (t.discrete) {
    const Maximum2 m = maximize2([&](double lb, double ll) { return loglik(std::exp(lb), std::exp(ll)); },
                                 {log_beta, std::log(lambda)}, {0.05, 0.1});
    beta = std::exp(m.x[0]);
    lambda = std::exp(m.x[1]);
    require_converged(f, m, "stretched exponential");
  }
  if (near_lower(beta, beta_lo)) f.flag(fmt::format("stretched exponential: beta = {:.6g} at (or below) its bound {}", beta, beta_lo));
  if (near_upper(beta, beta_hi)) f.flag(fmt::format("stretched exponential: beta = {:.6g} at its bound {}", beta, beta_hi));
  f.parameters = {beta, lambda};
  const double xb = std::pow(t.xmin, beta);
  double log_c = std::log(beta) + std::log(lambda);
  if (t.discrete) {
    auto log_f = [&](double x) { return (beta - 1.0) * std::log(x) - lambda * (std::pow(x, beta) - xb); };
    auto log_int = [&](double x) { return -lambda * (std::pow(x, beta) - xb) - std::log(lambda * beta); };
    log_c = -log_discrete_normaliser(log_f, log_int, t.xmin);
  }
  for (std::size_t i = 0; i < t.x.size(); ++i)
    f.logp.push_back(log_c + (beta - 1.0) * t.logx[i] - lambda * (std::pow(t.x[i], beta) - xb));
  return f;
}

Fitted fit_lognormal(const Tail& t) {
  const auto n = static_cast<double>(t.x.size());
  const double lxmin = std::log(t.xmin);
  auto log_z = [&](double mu, double sigma) {
    if (t.discrete) {
      auto log_f = [&](double x) {
        const double z = (std::log(x) - mu) / sigma;
        return -std::log(x) - 0.5 * z * z;
      };
      // ∫_X^∞ e^{−(ln x − μ)²/2σ²}/x dx = σ √(2π) (1 − Φ((ln X − μ)/σ)).
      auto log_int = [&](double x) { return std::log(sigma) + log_sqrt_2pi + log_normal_sf((std::log(x) - mu) / sigma); };
      return log_discrete_normaliser(log_f, log_int, t.xmin);
    }
    return std::log(sigma) + log_sqrt_2pi + log_normal_sf((lxmin - mu) / sigma);
  };
  constexpr double sigma_lo = 1e-6, sigma_hi = 1e6, mu_bound = 1e4;
  auto loglik = [&](double mu, double log_sigma) {
    const double sigma = std::exp(log_sigma);
    if (!(sigma > sigma_lo) || !(sigma < sigma_hi) || std::abs(mu) > mu_bound) return -HUGE_VAL;
    double l = 0.0;
    for (const double lx : t.logx) {
      const double z = (lx - mu) / sigma;
      l -= lx + 0.5 * z * z;
    }
    return l - n * log_z(mu, sigma);
  };
  const double mean = t.sum_log / n;
  double var = 0.0;
  for (const double lx : t.logx) var += (lx - mean) * (lx - mean);
  const double sd = std::sqrt(std::max(var / n, 1e-6));
  const Maximum2 m = maximize2(loglik, {mean, std::log(sd)}, {0.5 * sd + 0.1, 0.2});
  Fitted f;
  const double mu = m.x[0], sigma = std::exp(m.x[1]);
  f.parameters = {mu, sigma};
  require_converged(f, m, "log-normal");
  if (near_upper(std::abs(mu), mu_bound))
    f.flag(fmt::format("log-normal: mu = {:.6g} at its bound {}{}", mu, mu < 0 ? "-" : "", mu_bound));
  if (near_lower(sigma, sigma_lo)) f.flag(fmt::format("log-normal: sigma = {:.6g} at its bound {}", sigma, sigma_lo));
  if (near_upper(sigma, sigma_hi)) f.flag(fmt::format("log-normal: sigma = {:.6g} at its bound {}", sigma, sigma_hi));
  const double lz = log_z(mu, sigma);
  for (const double lx : t.logx) {
    const double z = (lx - mu) / sigma;
    f.logp.push_back(-lx - 0.5 * z * z - lz);
  }
  return f;
}

Fitted fit_cutoff_power_law(const Tail& t, double alpha0) {
  const auto n = static_cast<double>(t.x.size());
  // p(x) = x^−α e^−λx / Z, continuous Z = λ^{α−1} Γ(1−α, λ xmin).
  auto log_z = [&](double alpha, double lambda) {
    if (t.discrete) {
      auto log_f = [&](double x) { return -alpha * std::log(x) - lambda * x; };
      auto log_int = [&](double x) { return (alpha - 1.0) * std::log(lambda) + log_upper_incomplete_gamma(1.0 - alpha, lambda * x); };
      return log_discrete_normaliser(log_f, log_int, t.xmin);
    }
    return (alpha - 1.0) * std::log(lambda) + log_upper_incomplete_gamma(1.0 - alpha, lambda * t.xmin);
  };
  constexpr double alpha_bound = 20.0;
  auto loglik = [&](double alpha, double log_lambda) {
    const double lambda = std::exp(log_lambda);
    if (alpha > alpha_bound || alpha < -alpha_bound || !(lambda > 0.0) || !std::isfinite(lambda)) return -HUGE_VAL;
    return -alpha * t.sum_log - lambda * t.sum - n * log_z(alpha, lambda);
  };
  const double start_lambda = std::log(0.1 / (t.sum / n));
  const Maximum2 m = maximize2(loglik, {alpha0, start_lambda}, {0.1, 1.0});
  Fitted f;
  const double alpha = m.x[0], lambda = std::exp(m.x[1]);
  f.parameters = {alpha, lambda};
  require_converged(f, m, "truncated power law");
  if (near_upper(std::abs(alpha), alpha_bound))
    f.flag(fmt::format("truncated power law: alpha = {:.6g} at its bound {}{}", alpha, alpha < 0 ? "-" : "", alpha_bound));
  const double lz = log_z(alpha, lambda);
  for (std::size_t i = 0; i < t.x.size(); ++i) f.logp.push_back(-alpha * t.logx[i] - lambda * t.x[i] - lz);
  return f;
}

}  // namespace

std::string alternative_name(Alternative alternative) {
  switch (alternative) {
    case Alternative::exponential: return "exponential";
    case Alternative::stretched_exponential: return "stretched_exponential";
    case Alternative::lognormal: return "lognormal";
    case Alternative::truncated_power_law: return "truncated_power_law";
  }
  return "unknown";
}

LikelihoodRatio compare_power_law(std::span<const double> data, const PowerLawFit& fit, Alternative alternative) {
  const auto sorted = detail::sorted_checked(data, fit.discrete);
  Tail t;
  t.xmin = fit.xmin;
  t.discrete = fit.discrete;
  for (const double x : sorted)
    if (x >= fit.xmin) {
      t.x.push_back(x);
      t.logx.push_back(std::log(x));
      t.sum += x;
      t.sum_log += t.logx.back();
    }
  if (t.x.size() < 2) throw std::invalid_argument("likelihood-ratio test: fewer than two values in the tail");
  // Pointwise log-likelihood of the power law.
  std::vector<double> logp_pl;
  const double a = fit.alpha;
  const double log_c = fit.discrete ? -std::log(hurwitz_zeta(a, fit.xmin)) : std::log(a - 1.0) + (a - 1.0) * std::log(fit.xmin);
  for (const double lx : t.logx) logp_pl.push_back(log_c - a * lx);

  Fitted alt;
  switch (alternative) {
    case Alternative::exponential: alt = fit_exponential(t); break;
    case Alternative::stretched_exponential: alt = fit_stretched_exponential(t); break;
    case Alternative::lognormal: alt = fit_lognormal(t); break;
    case Alternative::truncated_power_law: alt = fit_cutoff_power_law(t, a); break;
  }
  LikelihoodRatio result;
  result.alternative = alternative;
  result.parameters = alt.parameters;
  result.converged = alt.converged;
  result.warnings = alt.warnings;
  result.nested = alternative == Alternative::truncated_power_law;
  const auto n = static_cast<double>(t.x.size());
  double sum = 0.0, sum_alt = 0.0;
  for (std::size_t i = 0; i < t.x.size(); ++i) {
    sum += logp_pl[i] - alt.logp[i];
    sum_alt += alt.logp[i];
  }
  const double mean = sum / n;
  double var = 0.0;
  for (std::size_t i = 0; i < t.x.size(); ++i) {
    const double r = logp_pl[i] - alt.logp[i] - mean;
    var += r * r;
  }
  var /= n;
  result.loglikelihood = sum_alt;
  result.ratio = sum;
  const double sd = std::sqrt(var);
  result.normalized_ratio = sd > 0.0 ? sum / (std::sqrt(n) * sd) : 0.0;
  result.p_value = result.nested ? std::erfc(std::sqrt(std::abs(sum)))
                                 : (sd > 0.0 ? std::erfc(std::abs(sum) / std::sqrt(2.0 * n * var)) : 1.0);
  return result;
}

}  // namespace gouge::stats
