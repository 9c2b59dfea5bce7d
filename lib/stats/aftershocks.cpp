#include "gouge/stats/aftershocks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "gouge/stats/bvalue.hpp"

namespace gouge::stats {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Ordinary least squares y = a + b x; returns {a, b, standard error of b}.
std::array<double, 3> line_fit(std::span<const double> x, std::span<const double> y) {
  const auto n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= n, my /= n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sxx += (x[i] - mx) * (x[i] - mx), sxy += (x[i] - mx) * (y[i] - my);
  const double b = sxy / sxx, a = my - b * mx;
  double rss = 0;
  for (std::size_t i = 0; i < x.size(); ++i) rss += (y[i] - a - b * x[i]) * (y[i] - a - b * x[i]);
  const double se = x.size() > 2 ? std::sqrt(rss / (n - 2.0) / sxx) : nan;
  return {a, b, se};
}

}  // namespace

std::vector<Sequence> mainshock_sequences(std::span<const double> times, std::span<const double> energies,
                                          double ratio, double end) {
  if (times.size() != energies.size())
    throw std::invalid_argument(fmt::format("sequences: {} times but {} energies", times.size(), energies.size()));
  std::vector<Sequence> out;
  double e_main = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!(energies[i] > 0.0) || !std::isfinite(energies[i]))
      throw std::invalid_argument(fmt::format("sequences: event {} has energy {} (expected > 0)", i + 1, energies[i]));
    if (i > 0 && times[i] < times[i - 1])
      throw std::invalid_argument(fmt::format("sequences: event {} is earlier than event {}", i + 1, i));
    if (out.empty() || energies[i] > ratio * e_main) {
      if (!out.empty()) out.back().duration = times[i] - times[out.back().mainshock];
      out.push_back({i, {}, 0.0});
      e_main = energies[i];
    } else {
      out.back().aftershocks.push_back(i);
    }
  }
  if (!out.empty()) {
    const double last = std::isnan(end) ? times.back() : std::max(end, times.back());
    out.back().duration = last - times[out.back().mainshock];
  }
  return out;
}

StackedSequences stack_sequences(std::span<const double> times, std::span<const Sequence> sequences, double start) {
  StackedSequences s;
  for (const Sequence& q : sequences) {
    if (!(q.duration > start)) continue;
    s.windows.push_back({start, q.duration});
    for (std::size_t i : q.aftershocks)
      if (const double dt = times[i] - times[q.mainshock]; dt >= start) s.elapsed.push_back(dt);
  }
  std::ranges::sort(s.elapsed);
  return s;
}

WaitingTimeFit fit_waiting_times(std::span<const double> elapsed, std::size_t n_sequences, double bins_per_decade) {
  std::vector<double> t;
  for (double x : elapsed)
    if (x > 0.0) t.push_back(x);
  if (t.size() < 2 || n_sequences == 0 || !(bins_per_decade > 0.0))
    throw std::invalid_argument("waiting times: needs at least 2 positive elapsed times and one sequence");
  std::ranges::sort(t);
  const double lo = std::log10(t.front()), width = 1.0 / bins_per_decade;
  const double bins = std::floor((std::log10(t.back()) - lo) / width) + 1.0;
  if (!(bins <= 1e6))
    throw std::invalid_argument(fmt::format("waiting times: {:.3g} bins of 1/{} decade is more than the limit of 10^6",
                                            bins, bins_per_decade));
  const auto nb = static_cast<std::size_t>(bins);
  std::vector<std::size_t> counts(nb, 0);
  for (double x : t) ++counts[std::min(static_cast<std::size_t>(std::floor((std::log10(x) - lo) / width)), nb - 1)];
  WaitingTimeFit f;
  std::vector<double> lx, ly;
  for (std::size_t k = 0; k < nb; ++k) {
    if (counts[k] == 0) continue;
    const double a = std::pow(10.0, lo + static_cast<double>(k) * width), b = a * std::pow(10.0, width);
    const double rate = static_cast<double>(counts[k]) / ((b - a) * static_cast<double>(n_sequences));
    f.t.push_back(std::sqrt(a * b));
    f.n.push_back(rate);
    f.counts.push_back(counts[k]);
    lx.push_back(std::log1p(f.t.back()));
    ly.push_back(std::log(rate));
  }
  if (f.t.size() < 2) throw std::invalid_argument("waiting times: fewer than 2 non-empty bins");
  const auto [a, b, se] = line_fit(lx, ly);
  f.d = std::exp(a);
  f.p = -b;
  f.p_std = se;
  return f;
}

SequenceLaws sequence_laws(std::span<const double> energies, std::span<const Sequence> sequences) {
  SequenceLaws laws{nan, nan, 0, nan, nan};
  std::vector<double> bath, mm, ln;
  for (const Sequence& q : sequences) {
    if (q.aftershocks.empty()) continue;
    double largest = 0.0;
    for (std::size_t i : q.aftershocks) largest = std::max(largest, energies[i]);
    const double m_main = magnitude_from_energy(energies[q.mainshock]);
    bath.push_back(m_main - magnitude_from_energy(largest));
    mm.push_back(m_main);
    ln.push_back(std::log10(static_cast<double>(q.aftershocks.size())));
  }
  laws.bath_n = bath.size();
  if (!bath.empty()) {
    double m = 0;
    for (double x : bath) m += x;
    m /= static_cast<double>(bath.size());
    double ss = 0;
    for (double x : bath) ss += (x - m) * (x - m);
    laws.bath_mean = m;
    laws.bath_std = bath.size() > 1 ? std::sqrt(ss / static_cast<double>(bath.size() - 1)) : nan;
  }
  if (mm.size() >= 2 && std::ranges::minmax(mm).min < std::ranges::minmax(mm).max) {
    const auto [a, b, se] = line_fit(mm, ln);
    laws.productivity = b;
    laws.productivity_intercept = a;
  }
  return laws;
}

}  // namespace gouge::stats
