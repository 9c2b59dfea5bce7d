#pragma once
/// @file
/// Overlap of two convex polygons: area, centroid, contact line, normal and crossing points.
///
/// Conventions (docs/geometry.md has the figures):
/// - Both polygons are convex and counter-clockwise; any vertex count from 3 to default_capacity.
/// - Walking a's boundary counter-clockwise, each chain of a inside b starts at a crossing P_in and
///   ends at a crossing P_out. The contact line is S = Σ (P_out − P_in) over the chains; for the
///   usual two crossings S = P_out − P_in.
/// - Argument order: a pair is always clipped in one canonical order (the lexicographic order of
///   the vertex coordinates), so overlap(b, a) is overlap(a, b) seen from b bit for bit: the same
///   area, centroid and crossing points, S and the normal negated, entries and exits swapped,
///   a_in_b and b_in_a swapped. S(a, b) = −S(b, a) holds exactly, also in degenerate cases.
///   An edge on both boundaries (a's edge on b's edge line, same side) counts half for each.
/// - The normal n = (S_y, −S_x)/|S| points from a into b; length = |S|; the deformation length of
///   the contact model is δ = area/length (depth d for flat contacts, d/2 for a vertex in an edge).
/// - Tolerances are relative to the size L of the pair (the larger side of the two bounding
///   boxes): a point within overlap_tolerance·L of an edge line is on that line.
///
/// The kernel allocates nothing, calls nothing virtual and never returns NaN for finite input.

#include <gouge/geometry/box.hpp>
#include <gouge/geometry/polygon.hpp>
#include <gouge/geometry/vec.hpp>

#include <array>
#include <cstdint>
#include <span>

namespace gouge::geometry {

/// Relative tolerance of the on-the-line test, in units of the pair's size L.
inline constexpr double overlap_tolerance = 1e-13;

/// Overlaps with area ≤ sliver_area·L² (but above the touching limit overlap_tolerance·L²) are
/// flagged as slivers: their area has a relative round-off error above about 1e-6.
inline constexpr double sliver_area = 1e-10;

/// A contact line shorter than vanishing_line_length·L is flagged as vanishing (see OverlapFlag).
inline constexpr double vanishing_line_length = 1e-10;

/// Most crossing points two default-capacity convex polygons can have (an edge of a convex
/// polygon crosses another convex boundary at most twice).
inline constexpr int max_crossings = 2 * default_capacity;

/// Most vertices an overlap polygon of two default-capacity polygons can have.
inline constexpr int max_overlap_vertices = 2 * default_capacity;

/// The overlap polygon, when the caller asks for it (for drawings and checks).
using OverlapRegion = ConvexPolygon<max_overlap_vertices>;

/// Bit flags of Overlap::flags. Several can be set at once.
enum class OverlapFlag : std::uint32_t {
  none = 0,
  /// The polygons touch (a point or a segment in common) but their overlap area is at most
  /// overlap_tolerance·L²: area is 0, empty() is true, centroid is a common point (or the mean
  /// of the common vertices), normal is zero.
  touching = 1U << 0,
  /// An edge of a lies on the line of an edge of b (within the tolerance), as in the packed
  /// tiling where neighbours share edges.
  collinear = 1U << 1,
  /// More than two crossing points: S is the sum over all chains.
  multiple_crossings = 1U << 2,
  /// area > 0 but |S| ≤ vanishing_line_length·L (e.g. symmetric deep overlaps, or containment): normal is
  /// left zero and the caller must use its fallback (previous normal, or the centre line).
  vanishing_line = 1U << 3,
  /// a lies inside b (no crossing; a's boundary is the overlap's boundary).
  a_in_b = 1U << 4,
  /// b lies inside a.
  b_in_a = 1U << 5,
  /// 0 < area ≤ sliver_area·L²: a thin overlap, correct but with reduced relative accuracy.
  sliver = 1U << 6,
  /// The input was not usable: fewer than 3 or more than default_capacity vertices, a non-finite
  /// coordinate, or a size outside [1e-150, 1e150]. The result is empty.
  bad_input = 1U << 7,
};

/// Combines flags.
[[nodiscard]] constexpr OverlapFlag operator|(OverlapFlag x, OverlapFlag y) noexcept {
  return static_cast<OverlapFlag>(static_cast<std::uint32_t>(x) | static_cast<std::uint32_t>(y));
}

/// A crossing point of the two boundaries.
struct Crossing {
  Vec2 point;  ///< where the boundaries cross (world frame)
  bool exit;   ///< true for P_out (a's boundary leaves b here), false for P_in (enters b)
};

/// The result of overlap(a, b).
struct Overlap {
  double area = 0;                    ///< overlap area (0 when empty or touching)
  Vec2 centroid = Vec2::Zero();       ///< centroid of the overlap (point of the force)
  Vec2 line = Vec2::Zero();           ///< contact line S = Σ (P_out − P_in)
  Vec2 normal = Vec2::Zero();         ///< unit normal from a into b; zero if vanishing_line
  double length = 0;                  ///< |S|
  int n_crossings = 0;                ///< number of valid entries in crossings
  std::uint32_t flags = 0;            ///< OR of OverlapFlag values
  /// Crossing points in counter-clockwise order along the overlap boundary (only the first
  /// n_crossings entries are set).
  std::array<Crossing, max_crossings> crossings;

  /// True when there is no overlap of positive area.
  [[nodiscard]] bool empty() const noexcept { return !(area > 0); }
  /// True when flag f is set.
  [[nodiscard]] bool has(OverlapFlag f) const noexcept {
    return (flags & static_cast<std::uint32_t>(f)) != 0;
  }
  /// δ = area/|S|, the deformation length of the contact model (0 when empty or |S| = 0).
  [[nodiscard]] double depth() const noexcept { return length > 0 ? area / length : 0.0; }
};

/// Overlap of two convex counter-clockwise polygons a and b (DESIGN.md §2).
///
/// Clips one polygon of the pair (in the canonical order) against the edges of the other that cut
/// it (Sutherland-Hodgman on stack buffers, each vertex tagged with the boundary its outgoing edge
/// lies on), starting with the edge that faces it, then takes area, centroid and crossing points
/// from the clipped ring in one pass. Edges that leave the ring (or its bounding box) inside are
/// skipped; an edge with the ring strictly outside ends the call at once (separating axis), one
/// with the ring outside or on it returns a touching result.
[[nodiscard]] Overlap overlap(std::span<const Vec2> a, std::span<const Vec2> b) noexcept;

/// The same, and also stores the overlap polygon in region (empty when there is none; for a
/// touching pair, the degenerate polygon of the common points).
[[nodiscard]] Overlap overlap(std::span<const Vec2> a, std::span<const Vec2> b,
                              OverlapRegion& region) noexcept;

/// The same for a caller that has the two bounding boxes already (the contact loop of a
/// simulation keeps one per particle): box_a and box_b must be the bounding boxes of a and b as
/// bounding_box() gives them (a box shifted with its polygon is one too), and the coordinates must
/// be finite, which this overload does not check vertex by vertex (a non-finite box still gives
/// bad_input). The result is then bit for bit that of overlap(a, b), without the two passes that
/// find the boxes.
[[nodiscard]] Overlap overlap(std::span<const Vec2> a, const Box& box_a, std::span<const Vec2> b,
                              const Box& box_b) noexcept;

}  // namespace gouge::geometry
