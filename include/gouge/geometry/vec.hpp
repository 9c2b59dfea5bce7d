#pragma once
/// @file
/// The 2D vector type of gouge and the few operations on it that Eigen does not name.

#include <Eigen/Core>

namespace gouge {

/// A point or vector in the plane (SI units: metres, or whatever the quantity is).
using Vec2 = Eigen::Vector2d;

/// z-component of the 3D cross product (a, 0) × (b, 0).
[[nodiscard]] inline double cross(const Vec2& a, const Vec2& b) noexcept {
  return a.x() * b.y() - a.y() * b.x();
}

/// ẑ × v: v turned by +90°.
[[nodiscard]] inline Vec2 perp(const Vec2& v) noexcept { return {-v.y(), v.x()}; }

/// ω ẑ × r: the velocity of a point at r from the centre of a body spinning at ω.
[[nodiscard]] inline Vec2 spin_velocity(double omega, const Vec2& r) noexcept {
  return {-omega * r.y(), omega * r.x()};
}

}  // namespace gouge
