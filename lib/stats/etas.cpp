#include "gouge/stats/etas.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "gouge/stats/omori.hpp"
#include "gouge/stats/optimize.hpp"

namespace gouge::stats {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The catalogue rearranged for repeated kernel evaluation: for every target event the time
// lags to all strictly earlier events, flattened; for every event up to T its integration range.
struct Prepared {
  std::vector<double> lag;          // t_i − t_j for each target i and each j with t_j < t_i
  std::vector<std::size_t> offset;  // target i owns lag[offset[i] .. offset[i+1])
  std::vector<double> dm;           // M_j − Mz of the events up to T
  std::vector<double> from, to;     // A(c, p; from_j, to_j) is event j's share of the integral
  double duration = 0.0;            // T − S
  std::size_t n_history = 0;
};

Prepared prepare(const EtasData& d) {
  if (d.times.size() != d.magnitudes.size())
    throw std::invalid_argument(fmt::format("ETAS: {} times but {} magnitudes", d.times.size(), d.magnitudes.size()));
  if (!(d.end > d.start)) throw std::invalid_argument(fmt::format("ETAS: empty window [{}, {}]", d.start, d.end));
  if (!std::ranges::is_sorted(d.times)) throw std::invalid_argument("ETAS: event times must be non-decreasing");
  Prepared p;
  p.duration = d.end - d.start;
  p.offset.push_back(0);
  for (std::size_t i = 0; i < d.times.size() && d.times[i] <= d.end; ++i) {
    const double t = d.times[i];
    p.dm.push_back(d.magnitudes[i] - d.mz);
    p.from.push_back(std::max(d.start, t) - t);
    p.to.push_back(d.end - t);
    if (t < d.start) {
      ++p.n_history;
      continue;
    }
    for (std::size_t j = 0; j < i && d.times[j] < t; ++j) p.lag.push_back(t - d.times[j]);
    p.offset.push_back(p.lag.size());
  }
  return p;
}

// Triggering sums g_i = Σ_j e^{α ΔM_j}(lag + c)^−p and the integral G for given (c, α, p).
struct Kernel {
  std::vector<double> g;
  double G = 0.0;
};

void evaluate(const Prepared& pr, double c, double alpha, double p, Kernel& k, std::vector<double>& w) {
  const std::size_t n_events = pr.dm.size();
  w.resize(n_events);
  k.G = 0.0;
  for (std::size_t j = 0; j < n_events; ++j) {
    w[j] = std::exp(alpha * pr.dm[j]);
    k.G += w[j] * omori_integral(c, p, pr.from[j], pr.to[j]);
  }
  const std::size_t n_target = pr.offset.size() - 1;
  k.g.resize(n_target);
  for (std::size_t i = 0; i < n_target; ++i) {
    double s = 0.0;
    const std::size_t b = pr.offset[i], e = pr.offset[i + 1];
    for (std::size_t q = b; q < e; ++q) s += w[q - b] * std::exp(-p * std::log(pr.lag[q] + c));
    k.g[i] = s;
  }
}

double full_ll(const Kernel& k, double duration, double mu, double K) {
  double s = 0.0;
  for (double g : k.g) s += std::log(mu + K * g);
  return s - mu * duration - K * k.G;
}

// Maximises over (μ, K) for a fixed kernel; returns the profile log-likelihood.
double profile(const Kernel& k, double duration, bool fit_mu, double& mu, double& K) {
  const auto N = static_cast<double>(k.g.size());
  if (!(k.G > 0.0) || !std::isfinite(k.G)) return -inf;
  if (!fit_mu) {
    mu = 0.0, K = N / k.G;
    return full_ll(k, duration, mu, K);
  }
  // At the maximum N = μ(T−S) + K G, leaving a concave 1-D problem in μ ∈ [0, N/(T−S)].
  const double hi_mu = N / duration;
  const auto K_of = [&](double m) { return std::max((N - m * duration) / k.G, 0.0); };
  const auto slope = [&](double m, double* curv) {
    double d1 = 0.0, d2 = 0.0;
    const double Km = K_of(m);
    for (double g : k.g) {
      const double a = 1.0 - duration * g / k.G, den = m + Km * g;
      d1 += a / den, d2 -= a * a / (den * den);
    }
    if (curv != nullptr) *curv = d2;
    return d1;
  };
  double lo = 0.0, hi = hi_mu;
  const bool zero_ok = std::ranges::all_of(k.g, [](double g) { return g > 0.0; });
  if (zero_ok && slope(0.0, nullptr) <= 0.0) {
    mu = 0.0;
  } else if (slope(hi_mu, nullptr) >= 0.0) {
    mu = hi_mu;
  } else {
    double m = zero_ok ? 0.0 : 0.5 * hi_mu;
    for (int it = 0; it < 200; ++it) {
      double curv = 0.0;
      const double s = slope(m, &curv);
      if (s > 0.0) lo = m;
      else hi = m;
      double next = m - s / curv;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::abs(next - m) <= 1e-14 * hi_mu) { m = next; break; }
      m = next;
    }
    mu = m;
  }
  K = K_of(mu);
  return full_ll(k, duration, mu, K);
}

}  // namespace

double etas_loglikelihood(const EtasData& data, const EtasParams& q) {
  const Prepared pr = prepare(data);
  if (!(q.K > 0.0) || !(q.c > 0.0) || !(q.mu >= 0.0)) return -inf;
  Kernel k;
  std::vector<double> w;
  evaluate(pr, q.c, q.alpha, q.p, k, w);
  return full_ll(k, pr.duration, q.mu, q.K);
}

EtasFit fit_etas(const EtasData& data, const EtasOptions& options) {
  const Prepared pr = prepare(data);
  const std::size_t n = pr.offset.size() - 1;
  if (n < 5) throw std::invalid_argument(fmt::format("ETAS fit: needs at least 5 events in the window, got {}", n));
  // With μ = 0 a target event without an earlier event has λ = 0: the likelihood is −∞ everywhere,
  // so say so at once instead of letting every optimiser start fail.
  if (!options.fit_mu)
    for (std::size_t i = 0; i < n; ++i)
      if (pr.offset[i + 1] == pr.offset[i])
        throw std::invalid_argument(fmt::format(
            "ETAS fit: the likelihood has no finite maximum (with mu fixed at 0 every event in the window needs an "
            "earlier event, and target event {} has none: start the window after the first event)", i + 1));
  Kernel k;
  std::vector<double> w;
  std::size_t evaluations = 0;
  constexpr double alpha_bound = 20.0, p_lo = -2.0, p_hi = 10.0;
  const auto negprofile = [&](const Eigen::VectorXd& x) {
    const double c = std::exp(x(0));
    if (!(c > 0.0) || !std::isfinite(c) || std::abs(x(1)) > alpha_bound || x(2) < p_lo || x(2) > p_hi) return inf;
    ++evaluations;
    evaluate(pr, c, x(1), x(2), k, w);
    double mu = 0.0, K = 0.0;
    return -profile(k, pr.duration, options.fit_mu, mu, K);
  };
  Minimum best{Eigen::VectorXd(), inf, 0, false};
  const double scale = pr.duration;
  for (const auto& [cf, alpha, p] : {std::tuple{1e-3, 1.0, 1.1}, std::tuple{1e-2, 2.0, 1.2}, std::tuple{1e-4, 2.5, 1.0}}) {
    Eigen::VectorXd x0(3);
    x0 << std::log(cf * scale), alpha, p;
    // Coarse search from every start, then one fine search from the best.
    const Minimum m = nelder_mead(negprofile, x0, {.initial_step = 0.3, .f_tolerance = 1e-7, .x_tolerance = 1e-3, .restarts = 0});
    if (m.f < best.f) best = m;
  }
  if (std::isfinite(best.f))
    best = nelder_mead(negprofile, best.x, {.initial_step = 0.05, .f_tolerance = 1e-12, .x_tolerance = 1e-7});
  if (!std::isfinite(best.f))
    throw std::invalid_argument(options.fit_mu ? "ETAS fit: the likelihood has no finite maximum"
                                               : "ETAS fit: the likelihood has no finite maximum (with mu fixed at 0 "
                                                 "every event in the window needs an earlier event: start the window "
                                                 "after the first event)");

  EtasFit fit;
  fit.params.c = std::exp(best.x(0));
  fit.params.alpha = best.x(1);
  fit.params.p = best.x(2);
  evaluate(pr, fit.params.c, fit.params.alpha, fit.params.p, k, w);
  fit.loglikelihood = profile(k, pr.duration, options.fit_mu, fit.params.mu, fit.params.K);
  if (!best.converged)
    fit.warnings.push_back(fmt::format("ETAS fit: the optimiser did not meet its tolerances in {} evaluations",
                                       best.evaluations));
  if (std::abs(fit.params.alpha) >= alpha_bound - 1e-3)
    fit.warnings.push_back(fmt::format("ETAS fit: alpha = {:.6g} at its bound {}{}", fit.params.alpha,
                                       fit.params.alpha < 0 ? "-" : "", alpha_bound));
  if (fit.params.p <= p_lo + 1e-3) fit.warnings.push_back(fmt::format("ETAS fit: p = {:.6g} at its bound {}", fit.params.p, p_lo));
  if (fit.params.p >= p_hi - 1e-3) fit.warnings.push_back(fmt::format("ETAS fit: p = {:.6g} at its bound {}", fit.params.p, p_hi));
  if (fit.params.c <= 1e-12 * scale)
    fit.warnings.push_back(fmt::format("ETAS fit: c = {:.6g} ran to its bound 0 (below 1e-12 of T - S)", fit.params.c));
  if (fit.params.c >= 1e6 * scale)
    fit.warnings.push_back(fmt::format("ETAS fit: c = {:.6g} ran off to infinity (above 1e6 (T - S))", fit.params.c));
  fit.converged = best.converged && fit.warnings.empty();
  if (options.fit_mu && !(fit.params.mu > 0.0))
    fit.warnings.push_back("ETAS fit: mu = 0 at its lower bound (no background rate is needed; its error is undefined)");
  fit.n_target = n;
  fit.n_history = pr.n_history;
  const bool mu_free = options.fit_mu && fit.params.mu > 0.0;
  fit.aic = -2.0 * fit.loglikelihood + 2.0 * (options.fit_mu ? 5.0 : 4.0);

  // Observed information in φ = ([ln μ], ln K, ln c, α, p), mapped back with J = diag(μ, K, c, 1, 1).
  const Eigen::Index off = mu_free ? 1 : 0;
  const auto negll = [&](const Eigen::VectorXd& ph) {
    ++evaluations;
    Kernel kk;
    std::vector<double> ww;
    evaluate(pr, std::exp(ph(off + 1)), ph(off + 2), ph(off + 3), kk, ww);
    return -full_ll(kk, pr.duration, mu_free ? std::exp(ph(0)) : 0.0, std::exp(ph(off)));
  };
  Eigen::VectorXd phi(off + 4);
  if (mu_free) phi(0) = std::log(fit.params.mu);
  phi.tail(4) << std::log(fit.params.K), std::log(fit.params.c), fit.params.alpha, fit.params.p;
  const Eigen::MatrixXd H = numeric_hessian(negll, phi, 1e-4);
  Eigen::VectorXd jac(off + 4);
  if (mu_free) jac(0) = fit.params.mu;
  jac.tail(4) << fit.params.K, fit.params.c, 1.0, 1.0;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(H);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  fit.std = {nan, nan, nan, nan, nan};
  if (lu.isInvertible()) {
    const Eigen::MatrixXd cov = jac.asDiagonal() * lu.inverse() * jac.asDiagonal();
    const auto sd = [&](Eigen::Index i) { return cov(i, i) >= 0.0 ? std::sqrt(cov(i, i)) : nan; };
    fit.std = {mu_free ? sd(0) : 0.0, sd(off), sd(off + 1), sd(off + 2), sd(off + 3)};
  }
  if (options.fit_mu && !mu_free) fit.std.mu = nan;  // μ on its boundary: no Gaussian error
  if (!lu.isInvertible())
    fit.warnings.push_back("ETAS fit: the observed information is singular (a parameter is not identified by the "
                           "data); standard errors are undefined");
  fit.evaluations = evaluations;
  return fit;
}

}  // namespace gouge::stats
