#pragma once
/// \file
/// Logarithmic histograms and complementary CDFs for display, and the paper's least-squares
/// line on log-binned data. The least-squares slope is biased and its error bar is not
/// meaningful (Goldstein, Morris & Yen 2004); it is kept only to compare with the paper. Use
/// fit_power_law() for exponents.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace gouge::stats {

/// One bin [lower, upper) of a logarithmic histogram.
struct LogBin {
  double lower = 0.0;    ///< x0 · 10^{k/B}
  double upper = 0.0;    ///< x0 · 10^{(k+1)/B}
  double centre = 0.0;   ///< geometric centre √(lower · upper)
  std::size_t count = 0; ///< values in the bin
  double density = 0.0;  ///< count / (N · (upper − lower)), N all values
};

/// Logarithmic pdf estimate with `bins_per_decade` bins a decade from x0 (default: the smallest
/// value); empty bins are dropped. Values must be positive and ≥ x0; throws std::invalid_argument.
[[nodiscard]] std::vector<LogBin> log_binned_pdf(std::span<const double> values, double bins_per_decade = 5.0,
                                                 std::optional<double> x0 = {});

/// One point of the empirical complementary CDF.
struct CcdfPoint {
  double x = 0.0;            ///< a distinct value
  double probability = 0.0;  ///< fraction of values ≥ x
};

/// Empirical CCDF P(X ≥ x) at each distinct value, ascending.
[[nodiscard]] std::vector<CcdfPoint> ccdf(std::span<const double> values);

/// An ordinary least-squares line y = slope · x + intercept.
struct LineFit {
  double slope = 0.0;      ///< slope
  double intercept = 0.0;  ///< intercept
  double r_squared = 0.0;  ///< coefficient of determination
  std::size_t points = 0;  ///< number of points
};

/// Least-squares line through (x, y); needs two distinct x. Throws std::invalid_argument.
[[nodiscard]] LineFit least_squares(std::span<const double> x, std::span<const double> y);

/// The paper's exponent estimate: least squares of log10 density against log10 centre; the pdf
/// exponent is −slope.
[[nodiscard]] LineFit least_squares_loglog(std::span<const LogBin> bins);

}  // namespace gouge::stats
