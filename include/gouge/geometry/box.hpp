#pragma once
/// @file
/// Axis-aligned bounding boxes and the separating-axis test: cheap early-outs before overlap().

#include <gouge/geometry/vec.hpp>

#include <span>

namespace gouge::geometry {

/// An axis-aligned box [lo, hi]; empty when lo > hi in some coordinate.
struct Box {
  Vec2 lo = Vec2::Constant(1.0);   ///< lower-left corner
  Vec2 hi = Vec2::Constant(-1.0);  ///< upper-right corner (the default box is empty)

  /// True when the box holds no point.
  [[nodiscard]] bool empty() const noexcept { return lo.x() > hi.x() || lo.y() > hi.y(); }
  /// The larger side (0 for a point, negative for an empty box).
  [[nodiscard]] double extent() const noexcept { return (hi - lo).maxCoeff(); }
};

/// Bounding box of a vertex list (an empty box for an empty list).
[[nodiscard]] inline Box bounding_box(std::span<const Vec2> p) noexcept {
  Box box;
  if (p.empty()) return box;
  box.lo = box.hi = p[0];
  for (const Vec2& v : p.subspan(1)) {
    box.lo = box.lo.cwiseMin(v);
    box.hi = box.hi.cwiseMax(v);
  }
  return box;
}

/// True when the two boxes, each grown by margin on every side, share a point.
[[nodiscard]] inline bool boxes_overlap(const Box& a, const Box& b, double margin = 0.0) noexcept {
  return a.lo.x() <= b.hi.x() + 2 * margin && b.lo.x() <= a.hi.x() + 2 * margin &&
         a.lo.y() <= b.hi.y() + 2 * margin && b.lo.y() <= a.hi.y() + 2 * margin;
}

/// Separating-axis test for two convex counter-clockwise polygons: true when an edge line of a or
/// of b has the other polygon strictly on its outer side. Touching polygons are not separated.
/// Costs about 2·n·m multiplications; overlap() does the same test on b's edges internally.
[[nodiscard]] inline bool separated(std::span<const Vec2> a, std::span<const Vec2> b) noexcept {
  const auto one_way = [](std::span<const Vec2> p, std::span<const Vec2> q) {
    for (std::size_t j = 0; j < p.size(); ++j) {
      const Vec2& s = p[j];
      const Vec2 e = p[j + 1 == p.size() ? 0 : j + 1] - s;
      bool all_out = true;
      for (const Vec2& v : q) all_out = all_out && cross(e, v - s) < 0;
      if (all_out) return true;
    }
    return false;
  };
  return one_way(a, b) || one_way(b, a);
}

}  // namespace gouge::geometry
