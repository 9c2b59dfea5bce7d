#include <gouge/stats/binning.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace gouge::stats {

std::vector<LogBin> log_binned_pdf(std::span<const double> values, double bins_per_decade, std::optional<double> x0) {
  if (values.empty()) throw std::invalid_argument("log_binned_pdf: no values");
  if (!(bins_per_decade > 0.0) || !std::isfinite(bins_per_decade))
    throw std::invalid_argument(fmt::format("log_binned_pdf: bins per decade must be positive, got {}", bins_per_decade));
  std::vector<double> sorted(values.begin(), values.end());
  std::ranges::sort(sorted);
  const double origin = x0.value_or(sorted.front());
  if (!(origin > 0.0) || !(sorted.front() >= origin) || !std::isfinite(sorted.back()))
    throw std::invalid_argument(fmt::format("log_binned_pdf: values must be finite and >= x0 = {} > 0", origin));
  auto edge = [&](double k) { return origin * std::pow(10.0, k / bins_per_decade); };
  std::vector<LogBin> bins;
  const auto n = static_cast<double>(sorted.size());
  std::size_t i = 0;
  while (i < sorted.size()) {
    // Bin of sorted[i], corrected for rounding at the edges.
    double k = std::floor(bins_per_decade * std::log10(sorted[i] / origin));
    while (edge(k) > sorted[i]) k -= 1.0;
    while (edge(k + 1.0) <= sorted[i]) k += 1.0;
    LogBin bin;
    bin.lower = edge(k);
    bin.upper = edge(k + 1.0);
    bin.centre = std::sqrt(bin.lower * bin.upper);
    while (i < sorted.size() && sorted[i] < bin.upper) {
      ++bin.count;
      ++i;
    }
    bin.density = static_cast<double>(bin.count) / (n * (bin.upper - bin.lower));
    bins.push_back(bin);
  }
  return bins;
}

std::vector<CcdfPoint> ccdf(std::span<const double> values) {
  std::vector<double> sorted(values.begin(), values.end());
  std::ranges::sort(sorted);
  std::vector<CcdfPoint> points;
  const auto n = static_cast<double>(sorted.size());
  for (std::size_t i = 0; i < sorted.size(); ++i)
    if (i == 0 || sorted[i] != sorted[i - 1]) points.push_back({sorted[i], static_cast<double>(sorted.size() - i) / n});
  return points;
}

LineFit least_squares(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size() || x.size() < 2) throw std::invalid_argument("least_squares: need two or more (x, y) pairs");
  const auto n = static_cast<double>(x.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (!(sxx > 0.0)) throw std::invalid_argument("least_squares: all x are equal");
  LineFit fit;
  fit.slope = sxy / sxx;
  fit.intercept = my - fit.slope * mx;
  fit.r_squared = syy > 0.0 ? sxy * sxy / (sxx * syy) : 1.0;
  fit.points = x.size();
  return fit;
}

LineFit least_squares_loglog(std::span<const LogBin> bins) {
  std::vector<double> x, y;
  for (const auto& b : bins) {
    x.push_back(std::log10(b.centre));
    y.push_back(std::log10(b.density));
  }
  return least_squares(x, y);
}

namespace {
LogLogLine loglog_line(std::span<const double> x, std::span<const double> y) {
  const LineFit f = least_squares(x, y);
  LogLogLine line{f.slope, std::numeric_limits<double>::quiet_NaN(), f.intercept, f.r_squared};
  if (x.size() > 2) {
    double mx = 0.0;
    for (const double v : x) mx += v;
    mx /= static_cast<double>(x.size());
    double sxx = 0.0, ssr = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      sxx += (x[i] - mx) * (x[i] - mx);
      const double r = y[i] - (f.intercept + f.slope * x[i]);
      ssr += r * r;
    }
    line.std_error = std::sqrt(ssr / static_cast<double>(x.size() - 2) / sxx);
  }
  return line;
}
}  // namespace

LogBinnedSlopes log_binned_slopes(std::span<const double> values, double bins_per_decade, std::optional<double> x0) {
  if (values.empty()) throw std::invalid_argument("log-binned slopes: no values");
  const double origin = x0.value_or(*std::ranges::min_element(values));
  std::vector<double> kept;
  for (const double v : values)
    if (v >= origin) kept.push_back(v);
  if (kept.empty()) throw std::invalid_argument(fmt::format("log-binned slopes: no values >= x0 = {}", origin));
  LogBinnedSlopes s;
  s.bins_per_decade = bins_per_decade;
  s.x0 = origin;
  s.n = kept.size();
  s.bins = log_binned_pdf(kept, bins_per_decade, origin);
  if (s.bins.size() < 2)
    throw std::invalid_argument(fmt::format("log-binned slopes: {} non-empty bin(s); need at least 2", s.bins.size()));
  std::vector<double> lx, lc, ld;
  for (const auto& b : s.bins) {
    lx.push_back(std::log10(b.centre));
    lc.push_back(std::log10(static_cast<double>(b.count)));
    ld.push_back(std::log10(b.density));
  }
  s.per_bin = loglog_line(lx, lc);
  s.per_unit_x = loglog_line(lx, ld);
  return s;
}

}  // namespace gouge::stats
