#pragma once
/// \file
/// Gutenberg-Richter b-values: log10 N(≥M) = a − b M.
///
/// Estimators follow SeismoStats' conventions (see docs/statistics-seismic.md): magnitudes are
/// binned to multiples of dm by floor(M/dm + 0.5 + 1e−12)·dm and only binned M ≥ Mc − dm/2 are
/// kept. With dm = 0 the magnitudes are taken as continuous and every estimator reduces to Aki's.

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace gouge::stats {

/// Largest number of magnitude bins (Gutenberg-Richter table, Mc candidates of b-stability) that
/// the functions below build; a dm that would need more is refused (std::invalid_argument).
inline constexpr std::size_t max_magnitude_bins = 1'000'000;

/// The estimator of a b-value.
enum class BMethod {
  classic,        ///< exact MLE for binned magnitudes (Tinti & Mulargia 1987); Aki's when dm = 0
  utsu,           ///< Utsu's approximation β = 1/(mean − Mc + dm/2)
  positive,       ///< b-positive (van der Elst 2021): successive differences ≥ dmc
  more_positive,  ///< b-more-positive (Lippiello & Petrillo 2024): next later event larger by ≥ dmc
};

/// Parses "classic", "utsu", "positive", "more-positive"; throws std::invalid_argument otherwise.
[[nodiscard]] BMethod parse_bmethod(std::string_view name);
/// The name parse_bmethod accepts.
[[nodiscard]] std::string_view to_string(BMethod method) noexcept;

/// Magnitude rounded to the bin grid: floor(m/dm + 0.5 + 1e−12)·dm (m itself when dm = 0).
[[nodiscard]] double bin_magnitude(double m, double dm) noexcept;

/// bin_magnitude of every value.
[[nodiscard]] std::vector<double> bin_magnitudes(std::span<const double> m, double dm);

/// The binned magnitudes with M ≥ mc − dm/2 (dm = 0: M ≥ mc), in the original (time) order.
[[nodiscard]] std::vector<double> magnitudes_above(std::span<const double> m, double mc, double dm);

/// Exact binned MLE of β = b ln 10: (1/dm) ln(1 + dm/(mean − mc)); Aki's 1/(mean − mc) when dm = 0.
/// `m` are magnitudes already binned and ≥ mc − dm/2. Throws std::invalid_argument when the
/// sample is empty or its mean is not above mc (no spread to estimate from).
[[nodiscard]] double beta_classic(std::span<const double> m, double mc, double dm);

/// Utsu's β = 1/(mean − mc + dm/2) on binned magnitudes ≥ mc − dm/2.
[[nodiscard]] double beta_utsu(std::span<const double> m, double mc, double dm);

/// Positive successive differences of a time-ordered catalogue: M_i − M_{i−1} where it is
/// ≥ dmc − dm/2 (the tolerance absorbs rounding of binned values).
[[nodiscard]] std::vector<double> positive_differences(std::span<const double> m, double dmc, double dm);

/// "More positive" differences: for each event, M_j − M_i for the first later event j with
/// M_j − M_i ≥ dmc − dm/2; events without such a successor contribute nothing.
[[nodiscard]] std::vector<double> more_positive_differences(std::span<const double> m, double dmc, double dm);

/// Aki's standard error b/√n.
[[nodiscard]] double aki_std(double b, std::size_t n) noexcept;

/// Shi & Bolt (1982) standard error ln(10) b² √(Σ(M_i − M̄)²/(n(n − 1))); needs n ≥ 2.
[[nodiscard]] double shi_bolt_std(std::span<const double> m, double b);

/// Options of b_value.
struct BValueOptions {
  double mc = 0.0;                      ///< completeness magnitude
  double dm = 0.0;                      ///< bin width (0: continuous magnitudes)
  double dmc = 0.0;                     ///< minimum difference for b-positive methods (0: use dm)
  BMethod method = BMethod::classic;    ///< estimator
};

/// A b-value estimate.
struct BValue {
  double b = 0.0;        ///< b-value (log10 units)
  double beta = 0.0;     ///< b ln 10
  double std = 0.0;      ///< Shi-Bolt standard error on the values the estimate used
  double aki_std = 0.0;  ///< Aki's b/√n
  double a = 0.0;        ///< a-value: log10 N(≥ mc) + b mc, counting the events ≥ mc − dm/2
  double mc = 0.0;       ///< completeness magnitude used
  std::size_t n = 0;     ///< events ≥ mc − dm/2
  std::size_t n_used = 0;///< values entering the estimator (differences for the positive methods)
};

/// b-value of a time-ordered catalogue: bins, cuts at Mc, applies the chosen estimator.
/// Throws std::invalid_argument when fewer than two values remain or they have no spread.
[[nodiscard]] BValue b_value(std::span<const double> magnitudes, const BValueOptions& options);

/// Mc by maximum curvature (Wiemer & Wyss 2000): the most populated magnitude bin, plus
/// `correction` (0.2 is the usual choice). dm must be > 0.
[[nodiscard]] double mc_max_curvature(std::span<const double> magnitudes, double dm, double correction = 0.0);

/// Mc by b-value stability (Cao & Gao 2002; Woessner & Wiemer 2005): the smallest candidate Mc
/// (binned magnitudes from the smallest up) where |b̄ − b(Mc)| ≤ σ_Shi-Bolt(Mc), b̄ being the mean
/// of b(Mc + k dm) over the span [Mc, Mc + width) (width 0.5 by default), classic estimator.
/// Candidates need ≥ `min_events` events. Throws std::invalid_argument when no candidate is stable.
[[nodiscard]] double mc_b_stability(std::span<const double> magnitudes, double dm, double width = 0.5,
                                    std::size_t min_events = 50);

/// Gutenberg-Richter table: counts per magnitude bin and the cumulative counts N(≥M).
struct GutenbergRichter {
  std::vector<double> magnitudes;        ///< bin centres from mc up, step dm
  std::vector<std::size_t> counts;       ///< events in each bin
  std::vector<std::size_t> cumulative;   ///< events at or above each bin
  double a = 0.0;                        ///< MLE a-value (classic b)
  double b = 0.0;                        ///< MLE b-value (classic)
  double b_std = 0.0;                    ///< Shi-Bolt error of b
  double a_lsq = 0.0;                    ///< least-squares intercept of log10 N(≥M) on M
  double b_lsq = 0.0;                    ///< least-squares slope (sign flipped) of log10 N(≥M)
};

/// Bins (dm > 0), keeps M ≥ mc − dm/2 and tabulates; throws std::invalid_argument on too few events
/// or when the range of magnitudes needs more than max_magnitude_bins bins of width dm.
[[nodiscard]] GutenbergRichter gutenberg_richter(std::span<const double> magnitudes, double mc, double dm);

/// Magnitude of an energy with E ∝ 10^{1.5 M}: M = (2/3) log10(E) (the additive constant does not
/// change a b-value). E must be > 0.
[[nodiscard]] double magnitude_from_energy(double energy) noexcept;

/// M = (2/3) log10(E) + constant: the Gutenberg-Richter energy relation log10 E = 1.5 M + k read
/// backwards, constant = −2k/3 (k = 4.8 for E in joules and earthquakes: constant = −3.2). The
/// constant shifts every magnitude (and Mc) alike and does not change b. E must be > 0.
[[nodiscard]] double magnitude_from_energy(double energy, double constant) noexcept;

/// magnitude_from_energy of every value; throws std::invalid_argument naming the (1-based) index
/// of the first energy that is not positive and finite.
[[nodiscard]] std::vector<double> magnitudes_from_energies(std::span<const double> energies, double constant = 0.0);

/// Exponent c of the energy pdf P(E) ∝ E^−c implied by a b-value: c = 1 + 2b/3
/// (the cumulative distribution N(≥E) ∝ E^{−2b/3}).
[[nodiscard]] double energy_pdf_exponent(double b) noexcept;

/// Inverse of energy_pdf_exponent: b = 3(c − 1)/2.
[[nodiscard]] double b_from_energy_pdf_exponent(double c) noexcept;

}  // namespace gouge::stats
