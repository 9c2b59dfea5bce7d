#include <gouge/geometry/polygon.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace gouge::geometry {
namespace {

// Moments are accumulated about the first vertex to keep round-off relative to the polygon's size.
struct Moments {
  double a = 0;          // signed area
  Vec2 s = Vec2::Zero(); // first moment about origin o
  double sxx = 0, syy = 0, sxy = 0;  // second moments about o
  Vec2 o = Vec2::Zero();
};

Moments moments(std::span<const Vec2> p) noexcept {
  Moments m;
  if (p.size() < 3) return m;
  m.o = p[0];
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Vec2 u = p[i] - m.o, v = p[i + 1] - m.o;
    const double c = cross(u, v);
    m.a += 0.5 * c;
    m.s += c / 6.0 * (u + v);
    m.sxx += c / 12.0 * (u.x() * u.x() + u.x() * v.x() + v.x() * v.x());
    m.syy += c / 12.0 * (u.y() * u.y() + u.y() * v.y() + v.y() * v.y());
    m.sxy += c / 24.0 * (2 * u.x() * u.y() + u.x() * v.y() + v.x() * u.y() + 2 * v.x() * v.y());
  }
  return m;
}

}  // namespace

double signed_area(std::span<const Vec2> p) noexcept { return moments(p).a; }

Vec2 centroid(std::span<const Vec2> p) noexcept {
  const Moments m = moments(p);
  if (m.a == 0.0) {
    Vec2 mean = Vec2::Zero();
    for (const Vec2& v : p) mean += v;
    return p.empty() ? mean : Vec2(mean / static_cast<double>(p.size()));
  }
  return m.o + m.s / m.a;
}

Eigen::Matrix2d second_moment(std::span<const Vec2> p) noexcept {
  const Moments m = moments(p);
  Eigen::Matrix2d j = Eigen::Matrix2d::Zero();
  if (m.a == 0.0) return j;
  const Vec2 c = m.s / m.a;  // centroid relative to o (parallel-axis shift)
  j(0, 0) = m.sxx - m.a * c.x() * c.x();
  j(1, 1) = m.syy - m.a * c.y() * c.y();
  j(0, 1) = j(1, 0) = m.sxy - m.a * c.x() * c.y();
  return j;
}

double polar_moment(std::span<const Vec2> p) noexcept { return second_moment(p).trace(); }

double aspect_ratio(std::span<const Vec2> p) noexcept {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(second_moment(p), Eigen::EigenvaluesOnly);
  const double j2 = es.eigenvalues()(0), j1 = es.eigenvalues()(1);
  return j2 > 0 ? std::sqrt(j1 / j2) : 0.0;
}

double orientation(std::span<const Vec2> p) noexcept {
  const Eigen::Matrix2d j = second_moment(p);
  double theta = 0.5 * std::atan2(2 * j(0, 1), j(0, 0) - j(1, 1));
  if (theta <= -M_PI / 2) theta += M_PI;
  return theta;
}

std::string convexity_problem(std::span<const Vec2> p, double rel_tol) {
  if (p.size() < 3) return fmt::format("has {} vertices, at least 3 expected", p.size());
  double size = 0;
  for (const Vec2& v : p) {
    if (!std::isfinite(v.x()) || !std::isfinite(v.y())) return "has a non-finite coordinate";
    size = std::max(size, (v - p[0]).norm());
  }
  if (size == 0) return "has all its vertices at one point";
  const double tol = rel_tol * size * size;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % n];
    const Vec2& c = p[(i + 2) % n];
    if ((b - a).norm() <= rel_tol * size) return fmt::format("repeats vertex {}", (i + 1) % n);
    if (cross(b - a, c - b) < -tol) {
      return signed_area(p) < 0 ? "is clockwise, counter-clockwise expected"
                                : fmt::format("is not convex at vertex {}", (i + 1) % n);
    }
  }
  // Convex at every vertex but winding more than once (a star) is caught by the turning total.
  double turning = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e0 = p[(i + 1) % n] - p[i], e1 = p[(i + 2) % n] - p[(i + 1) % n];
    turning += std::atan2(cross(e0, e1), e0.dot(e1));
  }
  if (std::abs(turning - 2 * M_PI) > 1e-6) return "winds around more than once";
  return {};
}

}  // namespace gouge::geometry
