#pragma once
/// @file
/// Fixed-capacity convex polygon and its mass properties.
///
/// Vertices are stored counter-clockwise in a std::array, so a polygon never allocates and can
/// live in the particle store and the contact loop. The free functions take spans, so they work for
/// any capacity and for plain vertex arrays.

#include <gouge/geometry/vec.hpp>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>

namespace gouge::geometry {

/// Default vertex capacity. It holds every cell the sample generator can make (see
/// docs/geometry.md for the worst case and the test that checks it).
inline constexpr int default_capacity = 16;

/// A convex polygon with at most Capacity vertices, counter-clockwise.
template <int Capacity = default_capacity>
class ConvexPolygon {
  static_assert(Capacity >= 3, "a polygon needs room for at least three vertices");

 public:
  static constexpr int capacity = Capacity;
  using value_type = Vec2;             ///< element type (for generic range code, e.g. Boost.Range)
  using iterator = Vec2*;              ///< mutable vertex iterator
  using const_iterator = const Vec2*;  ///< vertex iterator

  ConvexPolygon() = default;

  /// Copies the vertices; throws std::length_error if there are more than Capacity.
  explicit ConvexPolygon(std::span<const Vec2> vertices) {
    if (vertices.size() > static_cast<std::size_t>(Capacity)) {
      throw std::length_error("polygon with " + std::to_string(vertices.size()) +
                              " vertices exceeds the capacity of " + std::to_string(Capacity));
    }
    for (const Vec2& v : vertices) v_[static_cast<std::size_t>(n_++)] = v;
  }

  /// Appends a vertex; throws std::length_error when full.
  void push_back(const Vec2& v) {
    if (n_ == Capacity) throw std::length_error("polygon capacity exceeded");
    v_[static_cast<std::size_t>(n_++)] = v;
  }

  [[nodiscard]] int size() const noexcept { return n_; }
  [[nodiscard]] bool empty() const noexcept { return n_ == 0; }
  void clear() noexcept { n_ = 0; }

  [[nodiscard]] const Vec2& operator[](int i) const noexcept { return v_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] Vec2& operator[](int i) noexcept { return v_[static_cast<std::size_t>(i)]; }

  [[nodiscard]] const Vec2* begin() const noexcept { return v_.data(); }
  [[nodiscard]] const Vec2* end() const noexcept { return v_.data() + n_; }
  [[nodiscard]] Vec2* begin() noexcept { return v_.data(); }
  [[nodiscard]] Vec2* end() noexcept { return v_.data() + n_; }

  /// The vertices as a span (what the free functions and overlap() take).
  [[nodiscard]] std::span<const Vec2> vertices() const noexcept {
    return {v_.data(), static_cast<std::size_t>(n_)};
  }
  // No conversion operator: a ConvexPolygon is a contiguous sized range, so std::span<const Vec2>
  // converts from it implicitly (a conversion operator as well makes g++ warn under -Wconversion).

 private:
  std::array<Vec2, static_cast<std::size_t>(Capacity)> v_{};
  int n_ = 0;
};

/// The polygon type used throughout the library.
using Polygon = ConvexPolygon<>;

/// Signed area (positive for counter-clockwise vertices).
[[nodiscard]] double signed_area(std::span<const Vec2> p) noexcept;

/// Area of a counter-clockwise polygon.
[[nodiscard]] inline double area(std::span<const Vec2> p) noexcept { return signed_area(p); }

/// Centroid (centre of area). Returns the vertex mean for a polygon of zero area.
[[nodiscard]] Vec2 centroid(std::span<const Vec2> p) noexcept;

/// Second-moment tensor about the centroid, ∫ (r − c)(r − c)ᵀ dA (units m⁴).
[[nodiscard]] Eigen::Matrix2d second_moment(std::span<const Vec2> p) noexcept;

/// Polar moment of area about the centroid, ∫ |r − c|² dA = trace of second_moment (m⁴).
/// Multiply by the areal density to get the moment of inertia.
[[nodiscard]] double polar_moment(std::span<const Vec2> p) noexcept;

/// Aspect ratio λ = √(J1/J2) of the inertia ellipse (J1 ≥ J2 the eigenvalues of second_moment):
/// a/b for an a × b rectangle, 1 for a regular polygon.
[[nodiscard]] double aspect_ratio(std::span<const Vec2> p) noexcept;

/// Angle in (−π/2, π/2] of the long axis of the inertia ellipse, from the x axis.
[[nodiscard]] double orientation(std::span<const Vec2> p) noexcept;

/// Why a vertex list is not an acceptable convex polygon, or empty when it is.
/// Checks: at least 3 vertices, finite coordinates, counter-clockwise, strictly convex up to a
/// relative tolerance (collinear vertices within tol × size are accepted), no repeated vertex.
[[nodiscard]] std::string convexity_problem(std::span<const Vec2> p, double rel_tol = 1e-12);

}  // namespace gouge::geometry
