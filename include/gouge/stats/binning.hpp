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

/// A least-squares line on a log-log histogram, with the standard error of its slope.
struct LogLogLine {
  double slope = 0.0;      ///< slope of log10 y against log10 (bin centre)
  double std_error = 0.0;  ///< its ordinary least-squares standard error √(s²/Sxx), s² = SSR/(m − 2); NaN for m = 2
  double intercept = 0.0;  ///< intercept (log10 units)
  double r_squared = 0.0;  ///< coefficient of determination
};

/// Least-squares slopes of a log-binned histogram in the two conventions found in papers
/// (docs/statistics.md §4). For a density p(x) ∝ x^−α:
///  - per bin: log10 of the raw count of each logarithmic bin; a bin [x, x·r) holds ∝ x^{1−α}
///    values, so the slope estimates 1 − α;
///  - per unit x: log10 of the density count/(N·width); the slope estimates −α.
/// On the same bins the two slopes differ by exactly 1 (width ∝ centre) and have the same error.
/// Least-squares errors on log bins are not trustworthy (Goldstein et al. 2004): report these
/// beside the MLE, never instead of it.
struct LogBinnedSlopes {
  double bins_per_decade = 0.0;     ///< B
  double x0 = 0.0;                  ///< lowest edge; bins [x0·10^{k/B}, x0·10^{(k+1)/B})
  std::size_t n = 0;                ///< values ≥ x0 that were binned
  std::vector<LogBin> bins;         ///< the non-empty bins used (empty bins are dropped: log 0)
  LogLogLine per_bin;               ///< log10 count against log10 centre
  LogLogLine per_unit_x;            ///< log10 density against log10 centre
};

/// Bins the values ≥ x0 (default: the smallest value) with `bins_per_decade` bins a decade and
/// fits both lines; needs at least two non-empty bins (throws std::invalid_argument).
[[nodiscard]] LogBinnedSlopes log_binned_slopes(std::span<const double> values, double bins_per_decade = 5.0,
                                                std::optional<double> x0 = {});

}  // namespace gouge::stats
