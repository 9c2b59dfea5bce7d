#pragma once
/// \file
/// Temporal ETAS (Ogata 1988): λ(t) = μ + Σ_{t_j < t} K e^{α(M_j − Mz)} (t − t_j + c)^−p,
/// maximum-likelihood fit on a target window [S, T] with earlier events entering only the history.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace gouge::stats {

/// ETAS parameters (α per natural-log unit of magnitude, as in SAPP's etasap).
struct EtasParams {
  double mu = 0.0;     ///< background rate
  double K = 0.0;      ///< productivity at M = Mz
  double c = 0.0;      ///< Omori c
  double alpha = 0.0;  ///< magnitude sensitivity of productivity
  double p = 0.0;      ///< Omori p
};

/// A catalogue and the target window of an ETAS fit.
struct EtasData {
  std::span<const double> times;       ///< event times, non-decreasing
  std::span<const double> magnitudes;  ///< one magnitude per event
  double start = 0.0;                  ///< S: events before S are history only
  double end = 0.0;                    ///< T: events after T are ignored
  double mz = 0.0;                     ///< reference magnitude Mz
};

/// Log-likelihood Σ_{S≤t_i≤T} ln λ(t_i) − μ(T − S) − Σ_{t_j≤T} K e^{α(M_j−Mz)} A(c, p; max(S, t_j) − t_j, T − t_j).
/// O(n²) in the number of events; returns −inf outside the domain (K, c > 0, μ ≥ 0).
/// Throws std::invalid_argument on inconsistent data (sizes, unsorted times, empty window).
[[nodiscard]] double etas_loglikelihood(const EtasData& data, const EtasParams& params);

/// Options of fit_etas.
struct EtasOptions {
  bool fit_mu = true;  ///< false: μ fixed at 0 (pure aftershock sequence)
};

/// An ETAS fit.
struct EtasFit {
  EtasParams params;             ///< estimates
  EtasParams std;                ///< standard errors (inverse observed Fisher information; NaN if singular, 0 if fixed)
  double loglikelihood = 0.0;    ///< at the estimate
  double aic = 0.0;              ///< −2 ln L + 2k (k = 5, or 4 with μ fixed)
  std::size_t n_target = 0;      ///< events in [S, T]
  std::size_t n_history = 0;     ///< events before S
  std::size_t evaluations = 0;   ///< kernel evaluations (each O(n²))
  /// The optimiser met its tolerances and no parameter ended at a bound of the search
  /// (|α| ≤ 20, −2 ≤ p ≤ 10, 10⁻¹² ≤ c/(T − S) ≤ 10⁶); `warnings` says why not. μ = 0 with a
  /// fitted background is a boundary of the model, not of the search: it gets a warning but does not
  /// make the fit unconverged.
  bool converged = false;
  std::vector<std::string> warnings;  ///< one sentence per problem, naming the parameter
};

/// Maximum-likelihood ETAS fit. (μ, K) are profiled out exactly for given (c, α, p) (the
/// likelihood is concave in them: K = (N − μ(T−S))/G and a safeguarded 1-D Newton in μ), and
/// (ln c, α, p) are found by a coarse Nelder-Mead search from each of a fixed set of starts and a
/// fine one from the best; deterministic.
/// Throws std::invalid_argument with fewer than 5 target events or inconsistent data.
[[nodiscard]] EtasFit fit_etas(const EtasData& data, const EtasOptions& options = {});

}  // namespace gouge::stats
