#pragma once
/// @file
/// Polygon samples: x-periodic Voronoi tilings of a square lattice with one random seed per cell,
/// optionally stretched by an area-preserving affine map (anisotropic samples), with wall layers.
///
/// Coordinate convention. The box is periodic in x with period `width` (Lx) and runs from y = 0 to
/// y = `height` (H). Every cell is stored in world coordinates, counter-clockwise, with its vertices
/// contiguous: a cell that crosses x = Lx (or x = 0) is NOT cut; some of its vertices lie outside
/// [0, Lx). Its seed, and hence (almost always) its centroid, lies in [0, Lx). Users of a sample
/// (the dynamics) take distances with the minimum image in x. In an unshrunk sample neighbouring
/// cells share their edges exactly: a shared vertex has bitwise the same coordinates in both cells,
/// and across the periodic boundary the image vertex is exactly the original ± Lx (all coordinates
/// and Lx lie on a common dyadic grid, so the addition is exact).
///
/// The file format and the algorithm are described in docs/samples.md.

#include <gouge/geometry/polygon.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace gouge::sample {

/// What a particle is: free (bulk) or part of a driven wall layer.
enum class Kind : std::uint8_t {
  bulk,         ///< moves freely
  bottom_wall,  ///< bottom row of the lattice: driven at the bottom velocity
  top_wall,     ///< top row of the lattice: driven at the top velocity
};

/// The word used for a kind in sample files and output ("bulk", "bottom_wall", "top_wall").
[[nodiscard]] const char* to_string(Kind kind) noexcept;

/// Parses an orientation as the programs and configuration files take it: "H" (0°, long axes along
/// the shear), "V" (90°) or a finite number of degrees ("30", "-12.5"). Throws std::invalid_argument
/// naming the text otherwise.
[[nodiscard]] double parse_orientation(std::string_view text);

/// A packing of convex polygons in a box periodic in x.
struct Sample {
  double width = 0;                      ///< period Lx in x (m)
  double height = 0;                     ///< y runs from 0 to height (m)
  std::vector<geometry::Polygon> cells;  ///< world coordinates, counter-clockwise (see file comment)
  std::vector<Kind> kinds;               ///< one per cell
};

/// The largest ⟨λ⟩ accepted (sample.lambda, gouge-sample --lambda): a cell of aspect ratio 100
/// already spans 10 lattice spacings; the stretch saturates at ⟨λ⟩ ≈ 5.1×10^7 for λ ≥ 10^8.
inline constexpr double max_lambda = 100.0;

/// Parameters of generate(). Defaults: the paper's 16 × 16 isotropic sample with ℓ = 1 m.
struct SampleOptions {
  int nx = 16;                   ///< lattice columns, ≥ 3 (the period is Lx = nx ℓ before stretching)
  int ny = 16;                   ///< lattice rows, ≥ 3 (bottom and top rows are the walls)
  double spacing = 1.0;          ///< lattice spacing ℓ (m), in [1e-9, 1e9]
  double lambda = 1.0;           ///< requested mean aspect ratio ⟨λ⟩ in [1, max_lambda]; exactly 1 means no stretch
  double orientation_deg = 0;    ///< direction θ0 of the long axes from x: H = 0, V = 90 (degrees)
  std::uint64_t seed = 1;        ///< seed of the std::mt19937_64 that places the lattice seeds
  double shrink = 1.0;           ///< scale each cell by this factor about its centroid, (0, 1]; 1 = off

  /// Field-wise equality.
  friend bool operator==(const SampleOptions&, const SampleOptions&) = default;
};

/// What generate() measured on the sample it made.
struct SampleReport {
  double mean_lambda = 0;     ///< ⟨λ⟩ over all cells, λ = √(J1/J2) of the second-moment tensor
  double sd_lambda = 0;       ///< standard deviation of λ over the cells (divisor n − 1)
  double nematic_order = 0;   ///< S = |⟨exp(2iθ)⟩|, θ the long-axis angle of each cell (0 isotropic, 1 aligned)
  double stretch = 1;         ///< s: the map's axis ratio (U Uᵀ has eigenvalues s and 1/s); 1 = no stretch
  double map_a = 1;           ///< U = [[a, b], [0, d]]: x' = a x + b y (before snapping to the grid)
  double map_b = 0;           ///< see map_a
  double map_d = 1;           ///< y' = d y
  double total_area = 0;      ///< Σ cell areas (m²); equals width × height when unshrunk
  int max_vertices = 0;       ///< largest vertex count of a cell
  int n_wall = 0;             ///< number of wall cells (both layers)
  /// generate() only: the Voronoi seed of each cell, mapped by U (not snapped to the grid), so
  /// that cell k is the set of points of the box nearest to seeds[k] in the metric of U⁻ᵀU⁻¹.
  std::vector<Vec2> seeds;
};

/// Builds a sample. Throws std::invalid_argument with a message naming the option when an option
/// is out of range (nx or ny < 3, ℓ ≤ 0 or not finite, λ < 1 or not reachable, shrink not in (0, 1]),
/// and std::length_error if a cell needs more than geometry::default_capacity vertices.
/// The same options give a bit-identical sample on every platform.
[[nodiscard]] Sample generate(const SampleOptions& options, SampleReport* report = nullptr);

/// Measures ⟨λ⟩, its spread, S, the total area, the largest vertex count and the wall count of a sample
/// (stretch, map and seeds stay at their defaults).
[[nodiscard]] SampleReport measure(const Sample& sample);

/// Writes a sample in the text format of docs/samples.md, 17 significant digits (exact round trip).
/// Atomic: writes a temporary file next to `path` and renames it. Throws std::runtime_error naming the
/// file on failure (and leaves no file behind).
void write_sample(const Sample& sample, const std::filesystem::path& path);

/// Reads and validates a sample file. Throws std::runtime_error with "file:line: what was expected"
/// on malformed text, wrong counts, a polygon that is not convex, clockwise, over capacity, outside
/// 0 ≤ y ≤ height or not narrower than the period, or that overlaps another one (area above 10⁻¹² of the smaller).
[[nodiscard]] Sample read_sample(const std::filesystem::path& path);

/// read_sample() on a text already in memory; `name` stands for the file in messages
/// ("name:line: what was expected").
[[nodiscard]] Sample parse_sample(std::string_view text, std::string_view name);

/// Why a sample is not valid (same checks as read_sample after parsing), or empty when it is.
/// The message names the offending particle by its index.
[[nodiscard]] std::string validation_problem(const Sample& sample);

}  // namespace gouge::sample
