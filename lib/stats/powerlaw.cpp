#include <gouge/stats/powerlaw.hpp>
#include <gouge/stats/special.hpp>

#include "powerlaw_optimize.hpp"
#include "powerlaw_detail.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

namespace gouge::stats {
namespace detail {

std::size_t Distinct::lower_bound(double x) const noexcept {
  return static_cast<std::size_t>(std::ranges::lower_bound(value, x) - value.begin());
}

void make_distinct(std::span<const double> sorted, Distinct& out) {
  out.value.clear();
  out.count.clear();
  for (const double x : sorted) {
    if (!out.value.empty() && out.value.back() == x) {
      ++out.count.back();
    } else {
      out.value.push_back(x);
      out.count.push_back(1);
    }
  }
  const std::size_t d = out.value.size();
  out.log_value.resize(d);
  out.above.assign(d + 1, 0);
  out.log_above.assign(d + 1, 0.0);
  for (std::size_t i = d; i-- > 0;) {
    out.log_value[i] = std::log(out.value[i]);
    out.above[i] = out.above[i + 1] + out.count[i];
    out.log_above[i] = out.log_above[i + 1] + static_cast<double>(out.count[i]) * out.log_value[i];
  }
}

std::vector<double> sorted_checked(std::span<const double> data, bool discrete) {
  std::vector<double> sorted(data.begin(), data.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const double x = sorted[i];
    if (!std::isfinite(x) || !(x > 0.0))
      throw std::invalid_argument(fmt::format("power-law data: value {} (index {}) is not positive and finite", x, i));
    if (discrete && (x != std::floor(x) || x < 1.0))
      throw std::invalid_argument(fmt::format("discrete power-law data: value {} (index {}) is not an integer >= 1", x, i));
  }
  std::ranges::sort(sorted);
  return sorted;
}

}  // namespace detail

namespace {

using detail::Distinct;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// Exponent, log-likelihood and standard error of a tail starting at distinct index i.
struct TailFit {
  double alpha = nan, loglikelihood = nan, sigma = nan, zeta = nan;
};

TailFit fit_continuous_tail(const Distinct& d, std::size_t i) {
  const auto m = static_cast<double>(d.above[i]);
  const double lx = d.log_value[i];
  const double s = d.log_above[i] - m * lx;  // Σ ln(x/xmin)
  TailFit f;
  if (!(s > 0.0)) return f;
  f.alpha = 1.0 + m / s;
  f.loglikelihood = m * std::log(f.alpha - 1.0) - m * lx - f.alpha * s;
  f.sigma = (f.alpha - 1.0) / std::sqrt(m);
  return f;
}

TailFit fit_discrete_tail(const Distinct& d, std::size_t i) {
  const auto m = static_cast<double>(d.above[i]);
  const double q = d.value[i];
  const double mean_log = d.log_above[i] / m;
  TailFit f;
  if (!(mean_log > d.log_value[i])) return f;
  // Score: E_α[ln X] − mean ln x, with E_α[ln X] = −ζ'(α, q)/ζ(α, q) decreasing in α.
  auto score = [&](double a) {
    const auto z = hurwitz_zeta_derivatives(a, q);
    return -z.d1 / z.value - mean_log;
  };
  double lo = 1.0 + 1e-9, hi = 2.0;
  double flo = score(lo), fhi = score(hi);
  while (fhi > 0.0 && hi < 60.0) {
    lo = hi;
    flo = fhi;
    hi *= 1.6;
    fhi = score(hi);
  }
  if (!(flo > 0.0) || !(fhi <= 0.0)) return f;
  f.alpha = detail::find_root(score, lo, hi, flo, fhi, 1e-13);
  const auto z = hurwitz_zeta_derivatives(f.alpha, q);
  f.zeta = z.value;
  f.loglikelihood = -m * std::log(z.value) - f.alpha * d.log_above[i];
  const double r = z.d1 / z.value;
  const double variance = z.d2 / z.value - r * r;
  f.sigma = variance > 0.0 ? 1.0 / std::sqrt(m * variance) : nan;
  return f;
}

/// Clauset's continuous KS distance of the tail at i; stops early (returning a value > bound)
/// as soon as the running maximum exceeds bound.
double ks_continuous(const Distinct& d, std::size_t i, double alpha, double bound) {
  const auto m = static_cast<double>(d.above[i]);
  const double lx = d.log_value[i];
  const double e = alpha - 1.0;
  double worst = 0.0;
  for (std::size_t k = i; k < d.size(); ++k) {
    const double fit = -std::expm1(e * (lx - d.log_value[k]));
    const auto first = static_cast<double>(d.above[i] - d.above[k]);
    const double last = first + static_cast<double>(std::max<std::size_t>(d.count[k], 1) - 1);
    worst = std::max({worst, std::abs(fit - first / m), std::abs(fit - last / m)});
    if (worst > bound) return worst;
  }
  return worst;
}

/// Discrete KS distance (inclusive CDFs at every integer ≥ xmin), early exit as above.
double ks_discrete(const Distinct& d, std::size_t i, double alpha, double zeta0, double bound) {
  const auto m = static_cast<double>(d.above[i]);
  double cumulative = std::pow(d.value[i], -alpha);  // Σ_{x = xmin}^{v_k} x^-α
  double worst = 0.0;
  for (std::size_t k = i;; ++k) {
    const double empirical = static_cast<double>(d.above[i] - d.above[k + 1]) / m;
    worst = std::max(worst, std::abs(cumulative / zeta0 - empirical));
    if (worst > bound || k + 1 == d.size()) return worst;
    const double next = d.value[k + 1];
    const double gap = next - d.value[k];
    double before_next = cumulative;  // Σ up to next − 1
    if (gap <= 16.0) {
      for (double x = d.value[k] + 1.0; x < next; x += 1.0) before_next += std::pow(x, -alpha);
    } else {
      before_next = zeta0 - hurwitz_zeta(alpha, next);
    }
    if (gap > 1.0) worst = std::max(worst, std::abs(before_next / zeta0 - empirical));
    cumulative = before_next + std::pow(next, -alpha);
  }
}

PowerLawFit make_fit(const Distinct& d, std::size_t i, bool discrete, const TailFit& t, double ks) {
  PowerLawFit fit;
  fit.discrete = discrete;
  fit.alpha = t.alpha;
  fit.xmin = d.value[i];
  fit.n = d.n();
  fit.n_tail = d.above[i];
  fit.ks_distance = ks;
  fit.loglikelihood = t.loglikelihood;
  fit.sigma = t.sigma;
  return fit;
}

TailFit fit_tail(const Distinct& d, std::size_t i, bool discrete) {
  return discrete ? fit_discrete_tail(d, i) : fit_continuous_tail(d, i);
}

double ks_tail(const Distinct& d, std::size_t i, bool discrete, const TailFit& t, double bound) {
  return discrete ? ks_discrete(d, i, t.alpha, t.zeta, bound) : ks_continuous(d, i, t.alpha, bound);
}

/// Fit on prepared data: the workhorse of fit_power_law() and of each bootstrap set.
PowerLawFit fit_distinct(const Distinct& d, const PowerLawOptions& options) {
  const bool discrete = options.discrete;
  if (options.xmin) {
    // The tail x ≥ xmin with xmin itself as the first (possibly empty) level.
    const double xmin = *options.xmin;
    const std::size_t i = d.lower_bound(xmin);
    if (!(xmin > 0.0) || i + 1 >= d.size())
      throw std::invalid_argument(fmt::format("xmin = {} leaves fewer than two distinct values in the tail", xmin));
    if (discrete && xmin != std::floor(xmin)) throw std::invalid_argument(fmt::format("discrete fit: xmin = {} is not an integer", xmin));
    Distinct tail;
    const std::size_t dn = d.size() - i + (d.value[i] != xmin ? 1U : 0U);
    tail.value.reserve(dn);
    tail.count.reserve(dn);
    if (d.value[i] != xmin) {
      tail.value.push_back(xmin);
      tail.count.push_back(0);
    }
    for (std::size_t k = i; k < d.size(); ++k) {
      tail.value.push_back(d.value[k]);
      tail.count.push_back(d.count[k]);
    }
    tail.log_value.assign(dn, 0.0);
    tail.above.assign(dn + 1, 0);
    tail.log_above.assign(dn + 1, 0.0);
    for (std::size_t k = dn; k-- > 0;) {
      tail.log_value[k] = std::log(tail.value[k]);
      tail.above[k] = tail.above[k + 1] + tail.count[k];
      tail.log_above[k] = tail.log_above[k + 1] + static_cast<double>(tail.count[k]) * tail.log_value[k];
    }
    const TailFit t = fit_tail(tail, 0, discrete);
    if (std::isnan(t.alpha)) throw std::invalid_argument(fmt::format("no power-law fit above xmin = {}", xmin));
    PowerLawFit fit = make_fit(tail, 0, discrete, t, ks_tail(tail, 0, discrete, t, HUGE_VAL));
    fit.n = d.n();
    return fit;
  }
  const std::size_t min_tail = std::max<std::size_t>(options.min_tail, 2);
  // Candidates are the distinct indices 0 .. n_candidates − 1 (tails shrink as i grows).
  std::size_t n_candidates = 0;
  while (n_candidates + 1 < d.size() && d.above[n_candidates] >= min_tail) ++n_candidates;
  double best = HUGE_VAL;
  std::size_t best_i = d.size(), evaluated = 0;
  TailFit best_t;
  const auto evaluate = [&](std::size_t i) {
    ++evaluated;
    const TailFit t = fit_tail(d, i, discrete);
    if (std::isnan(t.alpha) || std::isnan(t.loglikelihood)) return;
    const double ks = ks_tail(d, i, discrete, t, best);
    if (ks < best || (ks == best && i < best_i)) {
      best = ks;
      best_i = i;
      best_t = t;
    }
  };
  const bool exact = options.exact || n_candidates <= options.exact_limit;
  if (exact) {
    for (std::size_t i = 0; i < n_candidates; ++i) evaluate(i);
  } else {
    // Nested grids over the bracket [lo, hi] of candidate indices.
    const std::size_t points = std::max<std::size_t>(options.grid_points, 8), half = points / 2;
    std::size_t lo = 0, hi = n_candidates - 1;
    std::vector<std::size_t> grid;
    for (;;) {
      if (hi - lo + 1 <= points) {
        for (std::size_t i = lo; i <= hi; ++i)
          if (i != best_i) evaluate(i);
        break;
      }
      grid.clear();
      const double a = d.log_value[lo], b = d.log_value[hi];
      for (std::size_t g = 0; g <= half; ++g) {
        grid.push_back(lo + (hi - lo) * g / half);  // evenly spaced in rank
        const double v = a + (b - a) * static_cast<double>(g) / static_cast<double>(half);  // in log value
        const auto it = std::lower_bound(d.log_value.begin() + static_cast<std::ptrdiff_t>(lo),
                                         d.log_value.begin() + static_cast<std::ptrdiff_t>(hi) + 1, v);
        grid.push_back(std::min(static_cast<std::size_t>(it - d.log_value.begin()), hi));
      }
      const bool have_best = best_i >= lo && best_i <= hi;
      if (have_best) grid.push_back(best_i);
      std::ranges::sort(grid);
      grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
      for (const std::size_t i : grid)
        if (!(have_best && i == best_i)) evaluate(i);
      if (best_i < lo || best_i > hi) {  // no usable candidate on this grid: scan the bracket
        for (std::size_t i = lo; i <= hi; ++i) evaluate(i);
        break;
      }
      const auto p = static_cast<std::size_t>(std::ranges::lower_bound(grid, best_i) - grid.begin());
      const std::size_t new_lo = grid[p > 0 ? p - 1 : 0], new_hi = grid[std::min(p + 1, grid.size() - 1)];
      if (new_hi - new_lo >= hi - lo) {  // no progress (cannot happen with rank spacing): scan exactly
        for (std::size_t i = lo; i <= hi; ++i) evaluate(i);
        break;
      }
      lo = new_lo;
      hi = new_hi;
    }
  }
  if (best_i == d.size())
    throw std::invalid_argument(fmt::format("no power-law fit: need at least {} values in a tail with two distinct values", min_tail));
  PowerLawFit fit = make_fit(d, best_i, discrete, best_t, best);
  fit.exact_search = exact;
  fit.candidates = evaluated;
  return fit;
}

}  // namespace

DiscretePowerLawSampler::DiscretePowerLawSampler(double xmin, double alpha)
    : xmin_(xmin), alpha_(alpha), zeta0_(hurwitz_zeta(alpha, xmin)) {
  if (!(xmin >= 1.0) || xmin != std::floor(xmin) || !(alpha > 1.0))
    throw std::invalid_argument(fmt::format("discrete power law: need integer xmin >= 1 and alpha > 1, got {}, {}", xmin, alpha));
  // ccdf_[k] = P(X >= xmin + k), down to 1e-7 or 2^20 entries.
  double tail = zeta0_;
  ccdf_.push_back(1.0);
  for (std::size_t k = 0; k < (1U << 20U) && ccdf_.back() > 1e-7; ++k) {
    tail -= std::pow(xmin + static_cast<double>(k), -alpha);
    ccdf_.push_back(tail / zeta0_);
  }
}

double DiscretePowerLawSampler::operator()(Rng& rng) const {
  const double u = uniform_pos(rng);  // X = max{x : P(X >= x) >= u}
  if (u > ccdf_.back()) {
    // First k with ccdf_[k] < u (ccdf_ decreases); then X = xmin + k - 1.
    const auto it = std::upper_bound(ccdf_.begin(), ccdf_.end(), u, std::greater<>());
    return xmin_ + static_cast<double>(it - ccdf_.begin() - 1);
  }
  double lo = xmin_ + static_cast<double>(ccdf_.size() - 1);  // P(X >= lo) >= u
  double hi = lo * 2.0;
  while (hurwitz_zeta(alpha_, hi) / zeta0_ >= u) hi *= 2.0;
  while (hi - lo > 1.0) {
    const double mid = std::floor(0.5 * (lo + hi));
    (hurwitz_zeta(alpha_, mid) / zeta0_ >= u ? lo : hi) = mid;
  }
  return lo;
}

PowerLawFit fit_power_law(std::span<const double> data, const PowerLawOptions& options) {
  const auto sorted = detail::sorted_checked(data, options.discrete);
  Distinct d;
  detail::make_distinct(sorted, d);
  if (d.size() < 2) throw std::invalid_argument("power-law fit: need at least two distinct values");
  return fit_distinct(d, options);
}

std::vector<XminScanPoint> scan_xmin(std::span<const double> data, bool discrete, std::size_t min_tail) {
  const auto sorted = detail::sorted_checked(data, discrete);
  Distinct d;
  detail::make_distinct(sorted, d);
  std::vector<XminScanPoint> curve;
  for (std::size_t i = 0; i + 1 < d.size() && d.above[i] >= std::max<std::size_t>(min_tail, 2); ++i) {
    const TailFit t = fit_tail(d, i, discrete);
    if (std::isnan(t.alpha)) continue;
    curve.push_back({d.value[i], t.alpha, t.sigma, ks_tail(d, i, discrete, t, HUGE_VAL), d.above[i]});
  }
  return curve;
}

namespace {

/// Runs body(state, b) for every set b < sets on `threads` workers (0: all cores), each with its own
/// state from make_state(); sets are handed out through an atomic counter and each result is
/// stored by its index, so that nothing depends on the number of threads.
template <class MakeState, class Body>
void for_each_set(std::size_t sets, unsigned threads, MakeState make_state, Body body) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    auto state = make_state();
    for (std::size_t b = next++; b < sets; b = next++) body(state, b);
  };
  if (threads == 0) threads = std::max(1U, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(sets, 1)));
  std::vector<std::jthread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
}

/// Scratch buffers of one bootstrap worker.
struct BootstrapScratch {
  std::vector<double> synthetic;
  Distinct distinct;
};

/// The type-7 quantile of sorted values (linear interpolation between order statistics).
double quantile_sorted(const std::vector<double>& v, double q) {
  const double h = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

BootstrapResult bootstrap_power_law(std::span<const double> data, const PowerLawFit& fit,
                                    const PowerLawOptions& options, const BootstrapOptions& bootstrap) {
  const auto sorted = detail::sorted_checked(data, options.discrete);
  const std::size_t n = sorted.size();
  const auto below = static_cast<std::size_t>(std::ranges::lower_bound(sorted, fit.xmin) - sorted.begin());
  const double p_tail = static_cast<double>(n - below) / static_cast<double>(n);
  std::optional<DiscretePowerLawSampler> discrete_sampler;
  if (options.discrete) discrete_sampler.emplace(fit.xmin, fit.alpha);

  BootstrapResult result;
  result.sets = bootstrap.sets;
  result.ks_distances.assign(bootstrap.sets, nan);
  for_each_set(
      bootstrap.sets, bootstrap.threads, [n] { return BootstrapScratch{std::vector<double>(n), {}}; },
      [&](BootstrapScratch& s, std::size_t b) {
        Rng rng = stream_rng(bootstrap.seed, b);
        for (double& x : s.synthetic) {
          if (below == 0 || uniform01(rng) < p_tail) {
            x = discrete_sampler ? (*discrete_sampler)(rng) : pareto(rng, fit.xmin, fit.alpha);
          } else {
            x = sorted[uniform_index(rng, below)];
          }
        }
        std::ranges::sort(s.synthetic);
        detail::make_distinct(s.synthetic, s.distinct);
        try {
          result.ks_distances[b] = s.distinct.size() < 2 ? HUGE_VAL : fit_distinct(s.distinct, options).ks_distance;
        } catch (const std::invalid_argument&) {
          result.ks_distances[b] = HUGE_VAL;  // no fit possible: as bad as it gets
        }
      });
  std::size_t exceed = 0;
  for (const double ks : result.ks_distances) exceed += ks >= fit.ks_distance ? 1U : 0U;
  result.p_value = bootstrap.sets ? static_cast<double>(exceed) / static_cast<double>(bootstrap.sets) : nan;
  return result;
}

AlphaInterval bootstrap_alpha_interval(std::span<const double> data, const PowerLawOptions& options,
                                       const BootstrapOptions& bootstrap, double level) {
  if (!(level > 0.0 && level < 1.0))
    throw std::invalid_argument(fmt::format("bootstrap interval: the level must be in (0, 1), got {}", level));
  const auto sorted = detail::sorted_checked(data, options.discrete);
  const std::size_t n = sorted.size();
  if (n < 2) throw std::invalid_argument("bootstrap interval: need at least two values");
  AlphaInterval result;
  result.level = level;
  result.sets = bootstrap.sets;
  result.alphas.assign(bootstrap.sets, nan);
  result.xmins.assign(bootstrap.sets, nan);
  for_each_set(
      bootstrap.sets, bootstrap.threads, [n] { return BootstrapScratch{std::vector<double>(n), {}}; },
      [&](BootstrapScratch& s, std::size_t b) {
        Rng rng = stream_rng(bootstrap.seed, b);
        for (double& x : s.synthetic) x = sorted[uniform_index(rng, n)];
        std::ranges::sort(s.synthetic);
        detail::make_distinct(s.synthetic, s.distinct);
        if (s.distinct.size() < 2) return;  // a resample of one repeated value: no fit
        try {
          const PowerLawFit f = fit_distinct(s.distinct, options);
          result.alphas[b] = f.alpha;
          result.xmins[b] = f.xmin;
        } catch (const std::invalid_argument&) {
          // no fit on this resample (e.g. a fixed xmin above all of it): left out
        }
      });
  std::vector<double> ok;
  for (const double a : result.alphas)
    if (std::isfinite(a)) ok.push_back(a);
  result.failed = bootstrap.sets - ok.size();
  if (ok.empty()) {
    result.lower = result.upper = result.median = result.std = nan;
    return result;
  }
  std::ranges::sort(ok);
  result.lower = quantile_sorted(ok, 0.5 * (1.0 - level));
  result.upper = quantile_sorted(ok, 0.5 * (1.0 + level));
  result.median = quantile_sorted(ok, 0.5);
  double mean = 0.0, ss = 0.0;
  for (const double a : ok) mean += a;
  mean /= static_cast<double>(ok.size());
  for (const double a : ok) ss += (a - mean) * (a - mean);
  result.std = ok.size() > 1 ? std::sqrt(ss / static_cast<double>(ok.size() - 1)) : nan;
  return result;
}

TruncatedPowerLawFit fit_doubly_truncated_power_law(std::span<const double> data, double xmin, double xmax) {
  if (!(xmin > 0.0) || !(xmax > xmin) || !std::isfinite(xmax))
    throw std::invalid_argument(fmt::format("doubly truncated power law: need 0 < xmin < xmax, got [{}, {}]", xmin, xmax));
  std::vector<double> logs;
  for (const double x : data)
    if (x >= xmin && x <= xmax) logs.push_back(std::log(x / xmin));
  if (logs.size() < 2) throw std::invalid_argument("doubly truncated power law: fewer than two values in [xmin, xmax]");
  std::ranges::sort(logs);
  const auto m = static_cast<double>(logs.size());
  double s = 0.0;
  for (const double l : logs) s += l;
  const double lr = std::log(xmax / xmin);
  // ln L(α) = m ln C − α Σ ln x with C = u / (xmin^u (e^{u lr} − 1)), u = 1 − α, lr = ln(xmax/xmin):
  // = m ln(u / expm1(u lr)) − m ln xmin − α s, s = Σ ln(x/xmin); ln(u/expm1(u lr)) → −ln lr − u lr/2.
  auto loglik = [&](double alpha) {
    const double u = 1.0 - alpha;
    const double log_norm = std::abs(u * lr) < 1e-10 ? -std::log(lr) - 0.5 * u * lr
                                                     : std::log(u / std::expm1(u * lr));
    return m * (log_norm - std::log(xmin)) - alpha * s;
  };
  TruncatedPowerLawFit fit;
  fit.xmin = xmin;
  fit.xmax = xmax;
  fit.n_tail = logs.size();
  fit.alpha = detail::maximize_golden(loglik, -20.0, 20.0, 1e-13);
  fit.loglikelihood = loglik(fit.alpha);
  const double h = 1e-4 * (1.0 + std::abs(fit.alpha));
  const double curvature = (loglik(fit.alpha + h) - 2.0 * fit.loglikelihood + loglik(fit.alpha - h)) / (h * h);
  fit.sigma = curvature < 0.0 ? 1.0 / std::sqrt(-curvature) : nan;
  // KS, continuous convention; CDF = ((x/xmin)^u − 1) / (r^u − 1).
  const double u = 1.0 - fit.alpha;
  double worst = 0.0;
  for (std::size_t j = 0; j < logs.size(); ++j) {
    const double cdf = std::abs(u) < 1e-12 ? logs[j] / lr : std::expm1(u * logs[j]) / std::expm1(u * lr);
    worst = std::max(worst, std::abs(cdf - static_cast<double>(j) / m));
  }
  fit.ks_distance = worst;
  return fit;
}

}  // namespace gouge::stats
