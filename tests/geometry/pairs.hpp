#pragma once
/// @file
/// Random convex polygons and contact configurations shared by the geometry tests, the benchmark
/// and the fuzzer. Seeded std::mt19937_64 with our own uniform mapping (portable, reproducible).

#include <gouge/geometry/polygon.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace gouge::testing {

using geometry::Polygon;

/// Uniform double in [lo, hi) from the top 53 bits of one draw.
inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Uniform integer in [lo, hi] (the modulo bias is negligible for small ranges).
inline int uniform_int(std::mt19937_64& rng, int lo, int hi) {
  return lo + static_cast<int>(rng() % static_cast<std::uint64_t>(hi - lo + 1));
}

/// A random convex polygon with n vertices on an ellipse of semi-axes (1, ratio), turned by a
/// random angle and centred at the origin; angular gaps are at least a fifth of the mean gap so
/// that no edge is degenerate.
inline Polygon random_convex(std::mt19937_64& rng, int n, double ratio = 1.0) {
  const double mean_gap = 2 * std::numbers::pi / n;
  std::array<double, 16> gap{};
  double total = 0;
  for (int k = 0; k < n; ++k) total += gap[static_cast<std::size_t>(k)] = uniform(rng, 0.2, 1.8) * mean_gap;
  const double phase = uniform(rng, 0, 2 * std::numbers::pi), turn = uniform(rng, 0, std::numbers::pi);
  const Eigen::Rotation2Dd rot(turn);
  Polygon p;
  double t = phase;
  for (int k = 0; k < n; ++k) {
    p.push_back(rot * Vec2(std::cos(t), ratio * std::sin(t)));
    t += gap[static_cast<std::size_t>(k)] / total * 2 * std::numbers::pi;
  }
  const Vec2 c = geometry::centroid(p);
  for (Vec2& v : p) v -= c;
  return p;
}

/// p turned by angle about the origin and moved by shift.
inline Polygon moved(const Polygon& p, double angle, const Vec2& shift) {
  const Eigen::Rotation2Dd rot(angle);
  Polygon q;
  for (const Vec2& v : p) q.push_back(rot * v + shift);
  return q;
}

/// Places b face to face against edge ia of a: b's edge ib antiparallel to it, pushed in by depth
/// along the edge normal, slid along the edge by `slide` (a fraction of the shorter edge).
inline Polygon face_contact(const Polygon& a, int ia, const Polygon& b, int ib, double depth, double slide) {
  const auto at = [](const Polygon& p, int i) { return p[(i % p.size() + p.size()) % p.size()]; };
  const Vec2 ea = at(a, ia + 1) - at(a, ia), eb = at(b, ib + 1) - at(b, ib);
  const double angle = std::atan2(-ea.y(), -ea.x()) - std::atan2(eb.y(), eb.x());
  Polygon q = moved(b, angle, Vec2::Zero());
  // Midpoint of b's edge onto the midpoint of a's edge, then slide and push.
  const Vec2 ma = 0.5 * (at(a, ia) + at(a, ia + 1)), mb = 0.5 * (at(q, ib) + at(q, ib + 1));
  const Vec2 t = ea.normalized(), out(t.y(), -t.x());
  const double len = std::min(ea.norm(), eb.norm());
  return moved(q, 0, ma - mb + slide * len * t + (-depth) * out);
}

/// Places b so that its vertex ib points into edge ia of a (along the edge's inward normal, the
/// vertex's bisector turned by tilt), to depth below the edge, at fraction `where` along it.
inline Polygon vertex_contact(const Polygon& a, int ia, const Polygon& b, int ib, double depth, double where,
                              double tilt = 0) {
  const auto at = [](const Polygon& p, int i) { return p[(i % p.size() + p.size()) % p.size()]; };
  const Vec2 ea = at(a, ia + 1) - at(a, ia), t = ea.normalized(), out(t.y(), -t.x());
  const Vec2 v = at(b, ib), bis = (v - at(b, ib - 1)).normalized() - (at(b, ib + 1) - v).normalized();
  // Turn b so that its vertex bisector points along −out (into a), then tilt.
  const double angle = std::atan2(-out.y(), -out.x()) - std::atan2(bis.y(), bis.x()) + tilt;
  Polygon q = moved(b, angle, Vec2::Zero());
  const Vec2 target = at(a, ia) + where * ea - depth * out;
  return moved(q, 0, target - at(q, ib));
}

}  // namespace gouge::testing
