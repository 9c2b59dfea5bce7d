#include "gouge/stats/conditional.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace gouge::stats {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Linear interpolation of y(t) at increasing query times, walking the samples once.
struct Interpolator {
  std::span<const double> t, y;
  std::size_t i = 0;
  double operator()(double at) {
    while (i + 2 < t.size() && t[i + 1] < at) ++i;
    const double w = (at - t[i]) / (t[i + 1] - t[i]);
    return y[i] + std::clamp(w, 0.0, 1.0) * (y[i + 1] - y[i]);
  }
};

// ln Φ(z) and ln(1 − Φ(z)) without cancellation in the tails.
double log_phi(double z) { return std::log(0.5 * std::erfc(-z / std::numbers::sqrt2)); }
double log_phi_c(double z) { return std::log(0.5 * std::erfc(z / std::numbers::sqrt2)); }

}  // namespace

IntervalSeries interval_series(const RunSeries& run, double dgamma, ConditionVariable variable) {
  const std::size_t n = run.time.size();
  if (run.strain.size() != n || run.shear.size() != n || run.normal.size() != n)
    throw std::invalid_argument("conditional: the time series columns differ in length");
  if (n < 2) throw std::invalid_argument("conditional: the time series needs at least 2 samples");
  for (std::size_t i = 1; i < n; ++i)
    if (!(run.time[i] > run.time[i - 1]))
      throw std::invalid_argument(fmt::format("conditional: time is not increasing at sample {}", i + 1));
  if (!(dgamma > 0.0)) throw std::invalid_argument("conditional: dgamma must be > 0");
  const double rate = (run.strain[n - 1] - run.strain[0]) / (run.time[n - 1] - run.time[0]);
  if (!(rate > 0.0)) throw std::invalid_argument("conditional: the strain does not increase over the run");
  IntervalSeries s;
  s.dt = dgamma / rate;
  s.t0 = run.time[0];
  const auto count = static_cast<std::size_t>(std::floor((run.time[n - 1] - s.t0) / s.dt * (1.0 + 1e-12)));
  if (count < 3) throw std::invalid_argument(fmt::format("conditional: only {} intervals of dgamma = {}", count, dgamma));
  Interpolator tau{run.time, run.shear}, gamma{run.time, run.strain}, fs{run.time, run.shear}, fn{run.time, run.normal};
  s.x.resize(count);
  s.starts.assign(count, 0);
  double tau0 = tau(s.t0), gamma0 = gamma(s.t0);
  for (std::size_t k = 0; k < count; ++k) {
    const double te = s.t0 + static_cast<double>(k + 1) * s.dt;
    if (variable == ConditionVariable::stiffness) {
      const double tau1 = tau(te), gamma1 = gamma(te);
      if (!(gamma1 > gamma0))
        throw std::invalid_argument(fmt::format("conditional: no strain increment in interval {}", k + 1));
      s.x[k] = (tau1 - tau0) / (gamma1 - gamma0);
      tau0 = tau1, gamma0 = gamma1;
    } else {
      const double f_n = fn(te);
      if (f_n == 0.0) throw std::invalid_argument(fmt::format("conditional: zero normal force at t = {}", te));
      s.x[k] = fs(te) / f_n;
    }
  }
  for (double t : run.event_starts) {
    const double k = std::floor((t - s.t0) / s.dt);
    if (k >= 0.0 && k < static_cast<double>(count)) s.starts[static_cast<std::size_t>(k)] = 1;
  }
  return s;
}

double anderson_darling_normal_p(double a2, std::size_t n) noexcept {
  const auto m = static_cast<double>(n);
  const double a = a2 * (1.0 + 0.75 / m + 2.25 / (m * m));
  double p = 0.0;
  // The fitted exponent turns upwards past its minimum at A* = 5.709/0.0372 ≈ 153.5: p is 0 there.
  if (a >= 153.467) p = 0.0;
  else if (a >= 0.6) p = std::exp(1.2937 - 5.709 * a + 0.0186 * a * a);
  else if (a >= 0.34) p = std::exp(0.9177 - 4.279 * a - 1.38 * a * a);
  else if (a >= 0.2) p = 1.0 - std::exp(-8.318 + 42.796 * a - 59.938 * a * a);
  else p = 1.0 - std::exp(-13.436 + 101.14 * a - 223.73 * a * a);
  return std::clamp(p, 0.0, 1.0);
}

NormalFit normal_fit(std::span<const double> x) {
  const std::size_t n = x.size();
  if (n < 8) throw std::invalid_argument(fmt::format("normal fit: needs at least 8 values, got {}", n));
  std::vector<double> s(x.begin(), x.end());
  std::ranges::sort(s);
  const auto m = static_cast<double>(n);
  double mean = 0;
  for (double v : s) mean += v;
  mean /= m;
  double ss = 0;
  for (double v : s) ss += (v - mean) * (v - mean);
  const double sd = std::sqrt(ss / (m - 1.0));
  if (!(sd > 0.0)) throw std::invalid_argument("normal fit: the values have no spread");
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i)
    sum += static_cast<double>(2 * i + 1) * (log_phi((s[i] - mean) / sd) + log_phi_c((s[n - 1 - i] - mean) / sd));
  const double a2 = -m - sum / m;
  return {mean, sd, a2, anderson_darling_normal_p(a2, n), n};
}

Binning parse_binning(std::string_view name) {
  if (name == "linear") return Binning::linear;
  if (name == "log") return Binning::log;
  if (name == "quantile") return Binning::quantile;
  throw std::invalid_argument(fmt::format("unknown binning '{}' (expected linear, log or quantile)", name));
}

Conditional conditional_probabilities(std::span<const double> x, std::span<const std::uint8_t> starts, std::size_t bins) {
  ConditionalOptions options;
  options.bins = bins;
  return conditional_probabilities(x, starts, options);
}

Conditional conditional_probabilities(std::span<const double> x, std::span<const std::uint8_t> starts,
                                      const ConditionalOptions& o) {
  const std::size_t bins = o.bins;
  if (x.size() != starts.size()) throw std::invalid_argument("conditional: x and avalanche flags differ in length");
  if (x.size() < 2 || bins == 0) throw std::invalid_argument("conditional: needs at least 2 intervals and 1 bin");
  if (bins > max_conditional_bins)
    throw std::invalid_argument(fmt::format("conditional: {} bins is more than the limit of {}", bins, max_conditional_bins));
  if (o.lo && o.hi && !(*o.lo < *o.hi))
    throw std::invalid_argument(fmt::format("conditional: the range [{}, {}] is empty (need lo < hi)", *o.lo, *o.hi));
  const bool log_bins = o.binning == Binning::log;
  if (log_bins && o.lo && !(*o.lo > 0.0))
    throw std::invalid_argument(fmt::format("conditional: log bins need a positive lower end, got {}", *o.lo));
  // The pairs in use: x[k−1] inside the range (and > 0 for log bins).
  const auto usable = [&](double v) {
    return (!log_bins || v > 0.0) && (!o.lo || v >= *o.lo) && (!o.hi || v <= *o.hi);
  };
  std::vector<double> in_range;
  for (std::size_t k = 1; k < x.size(); ++k)
    if (usable(x[k - 1])) in_range.push_back(x[k - 1]);
  Conditional c;
  c.n_pairs = in_range.size();
  c.n_outside = x.size() - 1 - in_range.size();
  if (c.n_pairs == 0) throw std::invalid_argument("conditional: no interval has its x in the range");
  std::vector<double> before;  // x preceding each avalanche start
  for (std::size_t k = 1; k < x.size(); ++k)
    if (starts[k] != 0 && usable(x[k - 1])) before.push_back(x[k - 1]);
  c.n_avalanche = before.size();
  if (c.n_avalanche == 0) throw std::invalid_argument("conditional: no interval (with x in range) starts an avalanche");
  const auto [lo_it, hi_it] = std::ranges::minmax_element(in_range);
  const double lo = o.lo.value_or(*lo_it);
  double hi = o.hi.value_or(*hi_it);
  if (!(hi > lo)) hi = log_bins ? lo * 10.0 : lo + 1.0;  // a single value: one decade or one unit
  c.edges.resize(bins + 1);
  switch (o.binning) {
    case Binning::linear:
      for (std::size_t b = 0; b <= bins; ++b) c.edges[b] = lo + static_cast<double>(b) * ((hi - lo) / static_cast<double>(bins));
      break;
    case Binning::log: {
      const double a = std::log10(lo), w = (std::log10(hi) - a) / static_cast<double>(bins);
      for (std::size_t b = 0; b <= bins; ++b) c.edges[b] = std::pow(10.0, a + static_cast<double>(b) * w);
      c.edges[0] = lo;
      break;
    }
    case Binning::quantile: {
      std::vector<double> sorted = in_range;
      std::ranges::sort(sorted);
      const auto m = static_cast<double>(sorted.size() - 1);
      for (std::size_t b = 0; b <= bins; ++b) {
        // Linear interpolation between order statistics (type 7 quantiles).
        const double h = m * static_cast<double>(b) / static_cast<double>(bins);
        const auto j = static_cast<std::size_t>(std::floor(h));
        const double frac = h - static_cast<double>(j);
        c.edges[b] = j + 1 < sorted.size() ? sorted[j] + frac * (sorted[j + 1] - sorted[j]) : sorted.back();
      }
      c.edges.front() = lo;
      c.edges.erase(std::unique(c.edges.begin(), c.edges.end()), c.edges.end());  // ties merge bins
      if (c.edges.size() < 2) c.edges = {lo, hi};
      break;
    }
  }
  c.edges.back() = hi;
  const std::size_t nb = c.edges.size() - 1;
  const double width = (hi - lo) / static_cast<double>(nb);
  const auto bin_of = [&](double v) {
    if (o.binning == Binning::linear) return std::min(static_cast<std::size_t>((v - lo) / width), nb - 1);
    const auto it = std::ranges::upper_bound(c.edges, v);
    const auto b = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - c.edges.begin() - 1, 0));
    return std::min(b, nb - 1);
  };
  c.count_x.assign(nb, 0);
  c.count_xa.assign(nb, 0);
  c.pair_bin.assign(x.size() - 1, -1);
  for (std::size_t k = 1; k < x.size(); ++k) {
    if (!usable(x[k - 1])) continue;
    const std::size_t b = bin_of(x[k - 1]);
    c.pair_bin[k - 1] = static_cast<std::ptrdiff_t>(b);
    ++c.count_x[b];
    if (starts[k] != 0) ++c.count_xa[b];
  }
  const auto np = static_cast<double>(c.n_pairs), na = static_cast<double>(c.n_avalanche);
  c.p_a = na / np;
  std::vector<double> lx, ly;
  for (std::size_t b = 0; b < nb; ++b) {
    c.centres.push_back(log_bins ? std::sqrt(c.edges[b] * c.edges[b + 1]) : 0.5 * (c.edges[b] + c.edges[b + 1]));
    c.p_x.push_back(static_cast<double>(c.count_x[b]) / np);
    c.p_x_given_a.push_back(static_cast<double>(c.count_xa[b]) / na);
    const bool empty = c.count_x[b] == 0;
    c.p_a_given_x_bayes.push_back(empty ? nan : c.p_x_given_a[b] * c.p_a / c.p_x[b]);
    c.p_a_given_x_direct.push_back(empty ? nan : static_cast<double>(c.count_xa[b]) / static_cast<double>(c.count_x[b]));
    if (!empty && c.centres[b] > 0.0) lx.push_back(std::log10(c.centres[b])), ly.push_back(c.p_a_given_x_direct[b]);
  }
  c.q_bins = lx.size();
  c.q = c.r = nan;
  if (lx.size() >= 2) {
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < lx.size(); ++i) mx += lx[i], my += ly[i];
    mx /= static_cast<double>(lx.size()), my /= static_cast<double>(lx.size());
    double sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < lx.size(); ++i) sxx += (lx[i] - mx) * (lx[i] - mx), sxy += (lx[i] - mx) * (ly[i] - my);
    if (sxx > 0.0) c.q = sxy / sxx, c.r = my - c.q * mx;
  }
  if (before.size() >= 8) {
    const auto [bmin, bmax] = std::ranges::minmax(before);
    if (bmax > bmin) c.x_given_a = normal_fit(before), c.has_normal_fit = true;
  }
  return c;
}

}  // namespace gouge::stats
