#pragma once
// Private: the sorted-distinct view of a sample shared by the power-law estimators.
#include <cstddef>
#include <span>
#include <vector>

namespace gouge::stats::detail {

/// Sorted distinct values with counts and suffix sums, so that any tail x ≥ value[i] is O(1).
struct Distinct {
  std::vector<double> value;        ///< distinct values, ascending
  std::vector<double> log_value;    ///< ln value
  std::vector<std::size_t> count;   ///< multiplicity of each value
  std::vector<std::size_t> above;   ///< number of data ≥ value[i]; above[size()] = 0
  std::vector<double> log_above;    ///< Σ ln x over the data ≥ value[i]; log_above[size()] = 0
  [[nodiscard]] std::size_t size() const noexcept { return value.size(); }
  [[nodiscard]] std::size_t n() const noexcept { return above.front(); }
  /// Index of the first distinct value ≥ x (size() if none).
  [[nodiscard]] std::size_t lower_bound(double x) const noexcept;
};

/// Builds the view; `sorted` must be ascending and positive.
void make_distinct(std::span<const double> sorted, Distinct& out);

/// Validated, sorted copy of the data (positive finite; integers ≥ 1 when discrete); throws
/// std::invalid_argument.
[[nodiscard]] std::vector<double> sorted_checked(std::span<const double> data, bool discrete);

}  // namespace gouge::stats::detail
