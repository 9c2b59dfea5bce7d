#pragma once
/// @file
/// Broad phase: a cell grid that builds a Verlet list of candidate pairs with a skin, periodic in
/// x (minimum image), and the rule that says when to rebuild it.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace gouge {

namespace detail {
/// True for an archive that restores (overwrites the values it visits): one with a `reading`
/// tag set (io::BinaryReader), or one without the tag that does not accept const values.
template <class Archive>
inline constexpr bool restoring_archive = [] {
  if constexpr (requires { Archive::reading; })
    return static_cast<bool>(Archive::reading);
  else
    return !requires(Archive& ar, const std::vector<double>& v) { ar("x", v); };
}();
}  // namespace detail

/// Thrown by VerletList::build() when the configuration cannot be put on its cell grid: a
/// position is not finite, an x lies more than 10^9 periods from 0, or the particles spread over
/// 2^24 interaction ranges or more in y. A simulation turns it into a SimulationError of its step.
class NeighborInputError : public std::runtime_error {
 public:
  NeighborInputError(bool non_finite, std::vector<std::uint32_t> particles, const std::string& what)
      : std::runtime_error(what), non_finite_(non_finite), particles_(std::move(particles)) {}
  /// True when a position is NaN or infinite (otherwise it is finite but out of range).
  [[nodiscard]] bool non_finite() const noexcept { return non_finite_; }
  /// The particles concerned: every one out of range, or the lowest and the highest in y.
  [[nodiscard]] const std::vector<std::uint32_t>& particles() const noexcept { return particles_; }

 private:
  bool non_finite_;
  std::vector<std::uint32_t> particles_;
};

/// A candidate pair of particles, i < j.
struct NeighborPair {
  std::uint32_t i;  ///< first particle (smaller index)
  std::uint32_t j;  ///< second particle
  /// Same pair.
  friend bool operator==(const NeighborPair&, const NeighborPair&) = default;
  /// Lexicographic (i, j) order: the order of every list this module makes.
  friend bool operator<(const NeighborPair& a, const NeighborPair& b) noexcept {
    return a.i != b.i ? a.i < b.i : a.j < b.j;
  }
};

/// Positions, orientations and bounding radii of the particles, structure of arrays.
struct NeighborInput {
  std::span<const double> x;       ///< centre x (m), unwrapped (any real value)
  std::span<const double> y;       ///< centre y (m)
  std::span<const double> theta;   ///< orientation (rad)
  std::span<const double> radius;  ///< bounding radius about the centre (m)
  /// Exclusion groups: particles of the same non-zero group are never paired (a wall layer).
  std::span<const std::uint8_t> group;
};

/// Verlet list over a cell grid, periodic in x with period `width`.
///
/// Pairs whose bounding circles come closer than the skin are listed. The list stays complete
/// while every particle's vertices moved less than skin/2 since the build (vertex displacement
/// bound |Δx| + r|Δθ|); needs_rebuild() checks that. Building costs O(N) plus a sort of each
/// particle's few neighbours; buffers are kept, so a steady state allocates nothing.
class VerletList {
 public:
  /// Period in x (m) and skin (m). Throws std::invalid_argument if either is not positive.
  VerletList(double width, double skin);

  /// Rebuilds the list from the current configuration and remembers it as the reference.
  /// Throws std::invalid_argument if the period is shorter than twice the largest interaction
  /// range (2 r_max + skin), where minimum image would miss pairs, and NeighborInputError if a
  /// position is not finite or x is more than 10^9 periods from 0, or the particles spread over
  /// 2^24 ranges or more in y (the grid could not be indexed). The list is unchanged then.
  void build(const NeighborInput& in);

  /// True when some particle's vertices may have moved more than skin/2 since the last build
  /// (or when nothing was built yet or the particle count changed).
  [[nodiscard]] bool needs_rebuild(const NeighborInput& in) const noexcept;

  /// The candidate pairs, sorted by (i, j).
  [[nodiscard]] std::span<const NeighborPair> pairs() const noexcept { return pairs_; }
  /// Number of builds so far.
  [[nodiscard]] std::uint64_t builds() const noexcept { return builds_; }
  /// Skin (m).
  [[nodiscard]] double skin() const noexcept { return skin_; }
  /// Period in x (m).
  [[nodiscard]] double width() const noexcept { return width_; }

  /// Visits the state (reference configuration, pair list, build count) for checkpoints. When
  /// restoring, the state read is checked as validate() does (with the particle count read) and
  /// std::runtime_error names what is wrong; the list is then left empty (rebuilt at the next step).
  template <class Archive>
  void serialize(Archive& ar) {
    ar("neighbor.x_ref", x_ref_);
    ar("neighbor.y_ref", y_ref_);
    ar("neighbor.theta_ref", theta_ref_);
    ar("neighbor.pairs", pairs_);
    ar("neighbor.builds", builds_);
    if constexpr (detail::restoring_archive<Archive>) {
      try {
        validate(x_ref_.size());
      } catch (...) {
        forget();
        throw;
      }
    }
  }

  /// Checks a restored state for n particles: the reference arrays have n finite values each (none
  /// before the first build), and every pair has i < j < n, pairs in strictly increasing (i, j)
  /// order. Throws std::runtime_error naming the entry and what is wrong.
  void validate(std::size_t n) const;

  /// validate(in.x.size()), and the pairs are exactly those that build() makes from the reference
  /// configuration (in's radii and groups; in's positions are not used), so that a restored list
  /// is the one the run had. The reference x must lie within 10^9 periods of 0 and the reference y
  /// span less than 10^6 interaction ranges (a rebuild's grid stays small).
  void validate(const NeighborInput& in) const;

 private:
  double width_;
  double skin_;
  std::uint64_t builds_ = 0;
  std::vector<double> x_ref_, y_ref_, theta_ref_;
  std::vector<NeighborPair> pairs_;
  // grid buffers, reused
  std::vector<std::uint32_t> cell_of_, cell_start_, cell_items_;

  /// Drops the reference and the pairs (needs_rebuild() is then true): after a refused restore.
  void forget() noexcept {
    builds_ = 0;
    x_ref_.clear();
    y_ref_.clear();
    theta_ref_.clear();
    pairs_.clear();
  }
};

/// Carries per-pair data across a rebuild: for every pair of `now` that was also in `before`,
/// copies its datum; other pairs get `fresh`. Both lists sorted by (i, j); linear time.
template <class T>
void carry_over(std::span<const NeighborPair> before, std::span<const T> data_before,
                std::span<const NeighborPair> now, std::vector<T>& data_now, const T& fresh) {
  data_now.resize(now.size());
  std::size_t a = 0;
  for (std::size_t b = 0; b < now.size(); ++b) {
    while (a < before.size() && before[a] < now[b]) ++a;
    data_now[b] = (a < before.size() && before[a] == now[b]) ? data_before[a] : fresh;
  }
}

}  // namespace gouge
