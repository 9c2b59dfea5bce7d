#pragma once
/// \file
/// Power-law fits after Clauset, Shalizi & Newman (2009, SIAM Review 51:661): maximum-likelihood
/// exponents (continuous and discrete), xmin by Kolmogorov-Smirnov minimisation, the
/// semi-parametric bootstrap goodness-of-fit test, Vuong likelihood-ratio tests against other
/// heavy-tailed distributions and the doubly truncated power law.
///
/// Conventions (see docs/statistics.md): the KS distance of a continuous fit is Clauset's,
/// max_j |P(z_j) − j/m| over the sorted tail z_0 ≤ … ≤ z_{m−1} (so each of several tied values
/// takes its own empirical level); for a discrete fit it is max_k |S(k) − P(k)| over the integers
/// k ≥ xmin with both CDFs inclusive, P(X ≤ k).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <gouge/stats/random.hpp>

namespace gouge::stats {

/// A power-law tail p(x) ∝ x^−α for x ≥ xmin.
struct PowerLawFit {
  bool discrete = false;      ///< integer data, p(x) = x^−α / ζ(α, xmin)
  double alpha = 0.0;         ///< maximum-likelihood exponent α
  double xmin = 0.0;          ///< lower bound of the power-law tail
  std::size_t n = 0;          ///< number of values in the data
  std::size_t n_tail = 0;     ///< number of values ≥ xmin
  double ks_distance = 0.0;   ///< Kolmogorov-Smirnov distance between tail and fit
  double loglikelihood = 0.0; ///< ln L of the tail at α
  double sigma = 0.0;         ///< standard error of α: (α−1)/√n_tail, discrete: from the Fisher information
  bool exact_search = true;   ///< xmin from every candidate (false: the nested grid of PowerLawOptions)
  std::size_t candidates = 0; ///< candidates xmin whose fit was evaluated (0 with a fixed xmin)
};

/// Options of fit_power_law().
struct PowerLawOptions {
  bool discrete = false;        ///< fit the discrete power law (values must be integers ≥ 1)
  std::optional<double> xmin;   ///< fixed xmin; when empty, xmin minimises the KS distance
  std::size_t min_tail = 2;     ///< candidates xmin keep at least this many values in the tail
  /// Always scan every candidate xmin (the exact Clauset search). Otherwise the scan is exact only
  /// when there are at most `exact_limit` candidates, and beyond that it searches nested grids:
  /// `grid_points` candidates (half evenly spaced in rank, half log-spaced in value) over the
  /// current bracket, then again inside the two grid intervals around the best one, until the
  /// bracket holds at most grid_points candidates, which are all evaluated. About
  /// 3·grid_points fits for 10⁶ distinct values instead of 10⁶ (docs/statistics.md §5).
  bool exact = false;
  std::size_t exact_limit = 10'000;  ///< largest number of candidates scanned exactly by default
  std::size_t grid_points = 200;     ///< candidates per grid level (at least 8)
};

/// Fits a power law to the data (positive, finite; integers ≥ 1 when discrete). Without a fixed
/// xmin every distinct value but the largest is a candidate and the smallest KS distance wins
/// (ties: the smallest xmin); with more than options.exact_limit candidates (and not
/// options.exact) the candidates are searched on nested grids. Each KS distance stops as soon as
/// its running maximum exceeds the best one. Throws std::invalid_argument on unusable data.
[[nodiscard]] PowerLawFit fit_power_law(std::span<const double> data, const PowerLawOptions& options = {});

/// One point of the exponent-against-xmin curve.
struct XminScanPoint {
  double xmin = 0.0;          ///< candidate xmin
  double alpha = 0.0;         ///< MLE exponent of the tail above it
  double sigma = 0.0;         ///< its standard error
  double ks_distance = 0.0;   ///< KS distance of that fit
  std::size_t n_tail = 0;     ///< tail size
};

/// The fit for every candidate xmin (each distinct value but the largest, tail ≥ min_tail).
[[nodiscard]] std::vector<XminScanPoint> scan_xmin(std::span<const double> data, bool discrete,
                                                   std::size_t min_tail = 2);

/// Exact sampler of the discrete power law p(x) = x^−α / ζ(α, xmin) on the integers x ≥ xmin:
/// inversion of the CCDF, tabulated down to 1e−7 (binary search), beyond by bisection on ζ.
class DiscretePowerLawSampler {
 public:
  /// Throws std::invalid_argument unless xmin is an integer ≥ 1 and α > 1.
  DiscretePowerLawSampler(double xmin, double alpha);
  /// One variate (an integer value as a double).
  double operator()(Rng& rng) const;

 private:
  double xmin_, alpha_, zeta0_;
  std::vector<double> ccdf_;
};

/// Options of bootstrap_power_law().
struct BootstrapOptions {
  std::size_t sets = 1000;     ///< number of synthetic data sets
  std::uint64_t seed = 1;      ///< seed: set b uses stream_rng(seed, b)
  unsigned threads = 1;        ///< worker threads (0: hardware concurrency); the result does not depend on it
};

/// Result of the semi-parametric bootstrap.
struct BootstrapResult {
  double p_value = 0.0;               ///< fraction of synthetic sets with KS distance ≥ the observed one
  std::size_t sets = 0;               ///< number of synthetic sets
  std::vector<double> ks_distances;   ///< KS distance of each synthetic set (index = set)
};

/// Clauset's goodness-of-fit test: each synthetic value comes from the fitted tail with probability
/// n_tail/n, else uniformly from the observed values below xmin; each synthetic set is refitted
/// with the same options (xmin scan included unless xmin was fixed).
[[nodiscard]] BootstrapResult bootstrap_power_law(std::span<const double> data, const PowerLawFit& fit,
                                                  const PowerLawOptions& options, const BootstrapOptions& bootstrap);

/// A bootstrap confidence interval of the exponent.
struct AlphaInterval {
  double level = 0.95;          ///< coverage asked for
  double lower = 0.0;           ///< the (1 − level)/2 quantile of the refitted α (type 7)
  double upper = 0.0;           ///< the (1 + level)/2 quantile
  double median = 0.0;          ///< the median of the refitted α
  double std = 0.0;             ///< their standard deviation (n − 1)
  std::size_t sets = 0;         ///< resamples drawn
  std::size_t failed = 0;       ///< resamples without a fit (left out of the quantiles)
  std::vector<double> alphas;   ///< α of each resample (NaN when it had no fit), index = set
  std::vector<double> xmins;    ///< xmin of each resample (NaN likewise)
};

/// Nonparametric bootstrap of the exponent (Clauset et al. 2009, §3.4 for xmin): each set draws n
/// values with replacement from the data and is refitted with `options`, the xmin search included
/// unless xmin is fixed, so that the interval carries the uncertainty of xmin too; the interval is
/// the percentile interval of the refitted α. Set b uses stream_rng(seed, b): the result does not
/// depend on the number of threads. Throws std::invalid_argument on unusable data or a level
/// outside (0, 1); all-NaN quantiles when no resample could be fitted.
[[nodiscard]] AlphaInterval bootstrap_alpha_interval(std::span<const double> data, const PowerLawOptions& options,
                                                     const BootstrapOptions& bootstrap, double level = 0.95);

/// Alternative distributions for likelihood-ratio tests, all on the tail x ≥ xmin.
enum class Alternative {
  exponential,             ///< p ∝ e^−λx
  stretched_exponential,   ///< p ∝ x^{β−1} e^{−λx^β}
  lognormal,               ///< p ∝ x^−1 exp(−(ln x − μ)²/2σ²)
  truncated_power_law,     ///< power law with exponential cutoff, p ∝ x^−α e^−λx (nests the power law)
};

/// Name of an alternative as used in JSON ("exponential", "stretched_exponential", "lognormal",
/// "truncated_power_law").
[[nodiscard]] std::string alternative_name(Alternative alternative);

/// Vuong's likelihood-ratio test of the power law against an alternative.
struct LikelihoodRatio {
  Alternative alternative{};       ///< the alternative distribution
  std::vector<double> parameters;  ///< its ML parameters (λ; β, λ; μ, σ; α, λ)
  double loglikelihood = 0.0;      ///< its log-likelihood on the tail
  double ratio = 0.0;              ///< R = ln L_powerlaw − ln L_alternative (> 0 favours the power law)
  double normalized_ratio = 0.0;   ///< R / (√n σ), σ² the variance of the pointwise log ratios
  double p_value = 1.0;            ///< erfc(|R|/√(2nσ²)); nested case: 1 − χ²₁(2|R|) = erfc(√|R|)
  bool nested = false;             ///< true for the truncated power law
  /// The alternative's fit converged inside its parameter bounds. When false the ratio compares
  /// the power law with a degenerate or unfinished fit and is not meaningful; `warnings` says why
  /// (a parameter at its bound: log-normal |μ| ≤ 10⁴, 10⁻⁶ < σ < 10⁶; stretched exponential
  /// 10⁻³ ≤ β ≤ 20; truncated power law |α| ≤ 20; or the optimiser out of evaluations).
  bool converged = true;
  std::vector<std::string> warnings;  ///< one sentence per problem, naming the parameter
};

/// Fits the alternative by maximum likelihood on the tail of `fit` and compares. Continuous fits
/// use the continuous densities; discrete fits use the discrete exponential (geometric) and
/// the other densities evaluated at the integers and normalised over x ≥ xmin.
[[nodiscard]] LikelihoodRatio compare_power_law(std::span<const double> data, const PowerLawFit& fit,
                                                Alternative alternative);

/// A doubly truncated (continuous) power law p(x) = (α−1) x^−α / (xmin^{1−α} − xmax^{1−α}).
struct TruncatedPowerLawFit {
  double alpha = 0.0;          ///< MLE exponent (any real value; α = 1 is the log-uniform law)
  double xmin = 0.0;           ///< lower bound
  double xmax = 0.0;           ///< upper bound
  std::size_t n_tail = 0;      ///< values in [xmin, xmax]
  double loglikelihood = 0.0;  ///< ln L at α
  double sigma = 0.0;          ///< standard error from the observed Fisher information
  double ks_distance = 0.0;    ///< KS distance (same convention as the continuous fit)
};

/// Fits α on the values in [xmin, xmax] (xmin < xmax, at least two values). Throws
/// std::invalid_argument otherwise.
[[nodiscard]] TruncatedPowerLawFit fit_doubly_truncated_power_law(std::span<const double> data, double xmin,
                                                                  double xmax);

}  // namespace gouge::stats
