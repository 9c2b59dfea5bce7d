#pragma once
/// \file
/// Conditional probabilities of avalanche occurrence (Peña et al., section 5): time is cut into
/// intervals dt = Δγ/γ̇; each interval has a value x (the stiffness Δτ/Δγ over the interval, or the
/// force ratio F_s/F_n at its end) and a flag "an avalanche starts in it". The pairs
/// (x of interval k−1, flag of interval k) give P(x|A), P(A), P(x) and P(A|x), both by Bayes'
/// theorem and by direct counting.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace gouge::stats {

/// Largest number of bins conditional_probabilities() accepts (memory stays bounded).
inline constexpr std::size_t max_conditional_bins = 1'000'000;

/// Which quantity conditions the avalanche probability.
enum class ConditionVariable {
  stiffness,  ///< Δτ/Δγ over the interval (τ from the shear-stress or shear-force column)
  friction,   ///< F_s/F_n at the end of the interval
};

/// The interval series of a run.
struct IntervalSeries {
  double dt = 0.0;                  ///< interval length Δγ/γ̇ (γ̇ from the first and last samples)
  double t0 = 0.0;                  ///< start of the first interval (the first sample time)
  std::vector<double> x;            ///< conditioning value of each interval
  std::vector<std::uint8_t> starts; ///< 1 when at least one avalanche starts in the interval
};

/// Samples of a run (time series, time increasing, strain increasing) and event start times.
struct RunSeries {
  std::span<const double> time;          ///< sample times
  std::span<const double> strain;        ///< shear strain γ at each sample
  std::span<const double> shear;         ///< shear stress τ or shear force F_s at each sample
  std::span<const double> normal;        ///< normal force F_n (used for friction)
  std::span<const double> event_starts;  ///< avalanche start times (any order)
};

/// Cuts the run into whole intervals of strain width dgamma (values at the interval edges by linear
/// interpolation in time). Throws std::invalid_argument on mismatched sizes, non-increasing time,
/// non-increasing total strain, a zero normal force (friction), or fewer than 3 intervals.
[[nodiscard]] IntervalSeries interval_series(const RunSeries& run, double dgamma, ConditionVariable variable);

/// A normal fit with an Anderson-Darling test of normality (mean and variance estimated).
struct NormalFit {
  double mean = 0.0;        ///< sample mean
  double sd = 0.0;          ///< sample standard deviation (n − 1)
  double ad_statistic = 0.0;///< A²
  double p_value = 0.0;     ///< from A*² = A²(1 + 0.75/n + 2.25/n²) (D'Agostino & Stephens 1986, table 4.9)
  std::size_t n = 0;        ///< sample size
};

/// Fits a normal distribution and tests normality; needs n ≥ 8 and a positive spread
/// (throws std::invalid_argument otherwise).
[[nodiscard]] NormalFit normal_fit(std::span<const double> x);

/// Anderson-Darling p-value for normality from A² and n (the approximation of normal_fit; 0 for
/// A*² ≥ 153.467, where the fitted exponent would turn upwards).
[[nodiscard]] double anderson_darling_normal_p(double a2, std::size_t n) noexcept;

/// Binned conditional probabilities.
struct Conditional {
  std::size_t n_pairs = 0;             ///< intervals k ≥ 1 (each paired with interval k − 1) with x in range
  std::size_t n_outside = 0;           ///< pairs left out because x was outside the range
  std::size_t n_avalanche = 0;         ///< of which start an avalanche
  double p_a = 0.0;                    ///< P(A) = n_avalanche/n_pairs
  std::vector<double> edges;           ///< bin edges of x (by default equal width, min to max of x)
  std::vector<double> centres;         ///< bin centres (geometric for log bins)
  std::vector<std::size_t> count_x;    ///< pairs with x in the bin
  std::vector<std::size_t> count_xa;   ///< ... followed by an avalanche
  std::vector<double> p_x;             ///< P(x): count_x/n_pairs (probability per bin)
  std::vector<double> p_x_given_a;     ///< P(x|A): count_xa/n_avalanche
  std::vector<double> p_a_given_x_bayes;  ///< P(x|A)P(A)/P(x) (NaN for empty bins)
  std::vector<double> p_a_given_x_direct; ///< count_xa/count_x (NaN for empty bins)
  std::vector<std::ptrdiff_t> pair_bin;   ///< for k = 1..n−1 (index k − 1): the bin of x[k−1], −1 when outside the range
  double q = 0.0;                      ///< slope of the least-squares fit P(A|x) = q log10 x + r
  double r = 0.0;                      ///< its intercept
  std::size_t q_bins = 0;              ///< bins in that fit (non-empty, centre > 0)
  NormalFit x_given_a;                 ///< normal fit of the x preceding avalanches (when ≥ 8 of them)
  bool has_normal_fit = false;         ///< whether x_given_a was computed
};

/// Conditional probabilities from the pairs (x[k−1], starts[k]), k = 1..n−1, with `bins` equal bins.
/// Throws std::invalid_argument when there are fewer than 2 intervals, no avalanche, or bins = 0.
[[nodiscard]] Conditional conditional_probabilities(std::span<const double> x, std::span<const std::uint8_t> starts,
                                                    std::size_t bins = 20);

/// How the bins of x are laid out.
enum class Binning {
  linear,    ///< equal width between the range ends (the paper's, and the default)
  log,       ///< equal width in log10 x (positive x only; centres are geometric)
  quantile,  ///< edges at the quantiles of the x in range: about the same number of pairs per bin
};

/// Parses "linear", "log", "quantile"; throws std::invalid_argument otherwise.
[[nodiscard]] Binning parse_binning(std::string_view name);

/// Options of the general conditional_probabilities().
struct ConditionalOptions {
  std::size_t bins = 20;              ///< number of bins (quantile bins may merge on ties)
  Binning binning = Binning::linear;  ///< bin layout
  std::optional<double> lo, hi;       ///< range of x binned (default: the smallest and largest x in use;
                                      ///< for log bins the smallest positive x)
};

/// As above with a bin layout and range. Pairs whose x lies outside the range (or is ≤ 0 with log
/// bins) are left out of every probability and counted in `Conditional::n_outside`; P(A), P(x) and
/// P(x|A) are over the pairs kept, so Bayes and the direct count still agree exactly.
[[nodiscard]] Conditional conditional_probabilities(std::span<const double> x, std::span<const std::uint8_t> starts,
                                                    const ConditionalOptions& options);

}  // namespace gouge::stats
