#pragma once
/// @file
/// Registers gouge::Vec2 as a Boost.Geometry point and ConvexPolygon<N> as an open,
/// counter-clockwise Boost.Geometry ring, so that every Boost.Geometry algorithm (area,
/// intersection, within, ...) takes them directly:
///
///     #define BOOST_GEOMETRY_NO_ROBUSTNESS   // exact doubles, no integer-grid snapping
///     #include <gouge/geometry/boost_registration.hpp>
///     double a = boost::geometry::area(polygon);
///
/// Boost.Geometry is the test oracle of the kernel, never its inner loop. Define
/// BOOST_GEOMETRY_NO_ROBUSTNESS before including this header (in every translation unit) when
/// comparing with overlap(): Boost's default rescaling makes intersection areas wrong by up to 4e-4.

#include <gouge/geometry/polygon.hpp>
#include <gouge/geometry/vec.hpp>

#include <boost/geometry/core/access.hpp>
#include <boost/geometry/core/closure.hpp>
#include <boost/geometry/core/coordinate_dimension.hpp>
#include <boost/geometry/core/coordinate_system.hpp>
#include <boost/geometry/core/coordinate_type.hpp>
#include <boost/geometry/core/cs.hpp>
#include <boost/geometry/core/point_order.hpp>
#include <boost/geometry/core/tags.hpp>

#include <boost/mpl/int.hpp>

#include <cstddef>

namespace boost::geometry::traits {

/// gouge::Vec2 is a point ...
template <>
struct tag<gouge::Vec2> {
  using type = point_tag;
};
/// ... with double coordinates ...
template <>
struct coordinate_type<gouge::Vec2> {
  using type = double;
};
/// ... in the Cartesian plane ...
template <>
struct coordinate_system<gouge::Vec2> {
  using type = cs::cartesian;
};
/// ... of dimension 2 ...
template <>
struct dimension<gouge::Vec2> : boost::mpl::int_<2> {};
/// ... whose coordinates are x() = [0] and y() = [1].
template <std::size_t D>
struct access<gouge::Vec2, D> {
  static_assert(D < 2, "gouge::Vec2 has two coordinates");
  /// Coordinate D of p.
  static double get(const gouge::Vec2& p) noexcept { return p[static_cast<Eigen::Index>(D)]; }
  /// Sets coordinate D of p.
  static void set(gouge::Vec2& p, double value) noexcept { p[static_cast<Eigen::Index>(D)] = value; }
};

/// A ConvexPolygon is a ring ...
template <int N>
struct tag<gouge::geometry::ConvexPolygon<N>> {
  using type = ring_tag;
};
/// ... counter-clockwise ...
template <int N>
struct point_order<gouge::geometry::ConvexPolygon<N>> {
  static constexpr order_selector value = counterclockwise;
};
/// ... and open (the last vertex is not a copy of the first).
template <int N>
struct closure<gouge::geometry::ConvexPolygon<N>> {
  static constexpr closure_selector value = open;
};

}  // namespace boost::geometry::traits
