#pragma once
/// \file
/// Omori-Utsu aftershock decay λ(t) = K (t + c)^−p (t after the mainshock): the exact integral,
/// the maximum-likelihood fit of (K, c, p) (Ogata 1983) on one or several observation windows,
/// transformed-time residuals with a Kolmogorov-Smirnov test, and exact synthetic sequences.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "gouge/stats/random.hpp"

namespace gouge::stats {

/// An observation interval [start, end] in the time of λ (time since the mainshock).
struct Window {
  double start = 0.0;  ///< S
  double end = 0.0;    ///< T > S
};

/// A(c, p; S, T) = ∫_S^T (t + c)^−p dt = ((T+c)^{1−p} − (S+c)^{1−p})/(1−p), ln((T+c)/(S+c)) at p = 1;
/// evaluated as (S+c)^{1−p}·(e^{(1−p)L} − 1)/(1−p) with L = ln((T+c)/(S+c)) and a third-order
/// series in (1−p)L when |(1−p)L| < 1e−4, so it is smooth and accurate through p = 1.
[[nodiscard]] double omori_integral(double c, double p, double start, double end) noexcept;

/// Log-likelihood of a Poisson process with rate K (t + c)^−p: Σ ln λ(t_i) − K Σ_w A(c, p; S_w, T_w).
/// `times` are the events inside the windows (the caller selects them).
[[nodiscard]] double omori_loglikelihood(std::span<const double> times, std::span<const Window> windows, double K,
                                         double c, double p);

/// Maximum-likelihood Omori-Utsu fit.
struct OmoriFit {
  double K = 0.0, c = 0.0, p = 0.0;                ///< estimates
  double K_std = 0.0, c_std = 0.0, p_std = 0.0;    ///< standard errors (inverse observed Fisher information)
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero(); ///< covariance of (K, c, p)
  double loglikelihood = 0.0;                      ///< at the estimate
  double aic = 0.0;                                ///< −2 ln L + 2·3
  std::size_t n = 0;                               ///< events used
  /// The optimiser met its tolerances and no parameter ended at a bound of the search
  /// (−2 ≤ p ≤ 10; 10⁻¹² ≤ c/span ≤ 10⁶, span the extent of the windows); `warnings` says why not.
  bool converged = false;
  std::vector<std::string> warnings;               ///< one sentence per problem, naming the parameter
};

/// Fits (K, c, p) by maximum likelihood on events in several windows sharing the parameters
/// (one window per stacked sequence). K = N/Σ A(c, p) in closed form; (ln c, p) by Nelder-Mead from
/// several starts (coarse), then from the best (fine). Throws std::invalid_argument with fewer than 3
/// events, with all event times equal (no decay to fit), or an empty window.
[[nodiscard]] OmoriFit fit_omori(std::span<const double> times, std::span<const Window> windows);

/// As above on the events of `times` inside [start, end] (one window).
[[nodiscard]] OmoriFit fit_omori(std::span<const double> times, double start, double end);

/// Transformed times τ_i = Λ(t_i) = K A(c, p; start, t_i); a unit-rate Poisson process if the model holds.
[[nodiscard]] std::vector<double> omori_transformed_times(std::span<const double> times, double start, double K,
                                                          double c, double p);

/// A Kolmogorov-Smirnov test result.
struct KsTest {
  double statistic = 0.0;  ///< D = sup |F_n − F|
  double p_value = 0.0;    ///< asymptotic Kolmogorov p-value with Stephens' finite-n correction
};

/// KS test of values against the uniform distribution on [0, 1].
[[nodiscard]] KsTest ks_uniform(std::span<const double> u);

/// Residual test of an Omori fit on [start, end]: given n events, the τ_i/Λ(end) of a unit-rate
/// Poisson process are uniform on [0, 1]; KS test of that.
[[nodiscard]] KsTest omori_residual_test(std::span<const double> times, double start, double end, const OmoriFit& fit);

/// An Omori-Utsu sequence on [start, end] drawn exactly: unit-rate Poisson arrivals τ (exponential
/// gaps) mapped through the inverse compensator Λ^−1. Times are increasing.
[[nodiscard]] std::vector<double> sample_omori(Rng& rng, double K, double c, double p, double start, double end);

}  // namespace gouge::stats
