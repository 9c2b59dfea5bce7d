// polygon.hpp and box.hpp: mass properties against closed formulas, validation messages.
#include <gouge/geometry/box.hpp>
#include <gouge/geometry/polygon.hpp>

#include "pairs.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

using gouge::Vec2;
using gouge::geometry::Polygon;
namespace geo = gouge::geometry;

namespace {

Polygon rectangle(double w, double h, const Vec2& c = Vec2::Zero(), double angle = 0) {
  const std::array<Vec2, 4> v{{{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}}};
  return gouge::testing::moved(Polygon(v), angle, c);
}

Polygon regular(int n, double radius, const Vec2& c = Vec2::Zero()) {
  Polygon p;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * std::numbers::pi * k / n;
    p.push_back(c + radius * Vec2(std::cos(t), std::sin(t)));
  }
  return p;
}

}  // namespace

TEST_CASE("rectangle: area, centroid, second moment, aspect ratio, orientation", "[geometry][polygon]") {
  const double w = 3.0, h = 1.25;
  const Vec2 c(10.5, -7.25);
  const Polygon p = rectangle(w, h, c);
  CHECK(geo::area(p) == Approx(w * h).epsilon(1e-14));
  CHECK((geo::centroid(p) - c).norm() < 1e-13);
  const Eigen::Matrix2d j = geo::second_moment(p);
  CHECK(j(0, 0) == Approx(w * w * w * h / 12).epsilon(1e-12));
  CHECK(j(1, 1) == Approx(w * h * h * h / 12).epsilon(1e-12));
  CHECK(std::abs(j(0, 1)) < 1e-12);
  CHECK(geo::polar_moment(p) == Approx(w * h * (w * w + h * h) / 12).epsilon(1e-12));
  CHECK(geo::aspect_ratio(p) == Approx(w / h).epsilon(1e-12));
  CHECK(std::abs(geo::orientation(p)) < 1e-12);

  // Turned by 60°: same invariants, the long axis turns with it.
  const Polygon q = rectangle(w, h, c, std::numbers::pi / 3);
  CHECK(geo::area(q) == Approx(w * h).epsilon(1e-13));
  CHECK(geo::aspect_ratio(q) == Approx(w / h).epsilon(1e-11));
  CHECK(geo::orientation(q) == Approx(std::numbers::pi / 3).epsilon(1e-11));
  CHECK(geo::polar_moment(q) == Approx(w * h * (w * w + h * h) / 12).epsilon(1e-11));
  // A tall rectangle points along y: orientation π/2 (the interval is (−π/2, π/2]).
  CHECK(geo::orientation(rectangle(1, 4)) == Approx(std::numbers::pi / 2).epsilon(1e-12));
}

TEST_CASE("triangle: area, centroid and second moment from the vertex formulas", "[geometry][polygon]") {
  const std::array<Vec2, 3> v{{{0.3, -1.0}, {2.5, 0.25}, {-0.75, 1.5}}};
  const double a = 0.5 * gouge::cross(v[1] - v[0], v[2] - v[0]);
  const Vec2 c = (v[0] + v[1] + v[2]) / 3;
  Eigen::Matrix2d j = Eigen::Matrix2d::Zero();  // ∫(r−c)(r−c)ᵀ dA = (A/12) Σ (v−c)(v−c)ᵀ
  for (const Vec2& x : v) j += (x - c) * (x - c).transpose();
  j *= a / 12;
  CHECK(geo::area(v) == Approx(a).epsilon(1e-14));
  CHECK((geo::centroid(v) - c).norm() < 1e-14);
  CHECK((geo::second_moment(v) - j).norm() < 1e-13 * j.norm());
  // Clockwise order gives the negative signed area.
  const std::array<Vec2, 3> cw{{v[0], v[2], v[1]}};
  CHECK(geo::signed_area(cw) == Approx(-a).epsilon(1e-14));
}

TEST_CASE("regular polygons: area, polar moment, aspect ratio 1", "[geometry][polygon]") {
  for (int n : {3, 4, 5, 6, 7, 8, 12, 16}) {
    const double r = 0.7, t = 2 * std::numbers::pi / n;
    const Polygon p = regular(n, r, Vec2(-3, 2));
    CAPTURE(n);
    CHECK(geo::area(p) == Approx(n * r * r * std::sin(t) / 2).epsilon(1e-13));
    CHECK((geo::centroid(p) - Vec2(-3, 2)).norm() < 1e-13);
    CHECK(geo::polar_moment(p) == Approx(n * std::pow(r, 4) * std::sin(t) * (2 + std::cos(t)) / 12).epsilon(1e-12));
    CHECK(geo::aspect_ratio(p) == Approx(1.0).epsilon(1e-9));
  }
}

TEST_CASE("capacity: push_back and construction refuse more than Capacity vertices", "[geometry][polygon]") {
  geo::ConvexPolygon<3> p;
  for (int k = 0; k < 3; ++k) p.push_back(Vec2(k, k * k));
  CHECK(p.size() == 3);
  CHECK_THROWS_AS(p.push_back(Vec2(0, 1)), std::length_error);
  const std::vector<Vec2> four(4, Vec2::Zero());
  CHECK_THROWS_AS(geo::ConvexPolygon<3>(four), std::length_error);
  // A ConvexPolygon converts to std::span implicitly (it is a contiguous range).
  const std::span<const Vec2> s = regular(5, 1.0);
  CHECK(s.size() == 5);
}

TEST_CASE("convexity_problem: accepts good polygons, names what is wrong", "[geometry][polygon]") {
  CHECK(geo::convexity_problem(regular(6, 1.0)).empty());
  CHECK(geo::convexity_problem(rectangle(1e-6, 3e-6)).empty());  // tolerance is relative
  // A collinear vertex is accepted (tiling cells can have them).
  const std::array<Vec2, 4> collinear{{{0, 0}, {1, 0}, {2, 0}, {1, 1}}};
  CHECK(geo::convexity_problem(collinear).empty());

  const std::array<Vec2, 2> two{{{0, 0}, {1, 0}}};
  CHECK(geo::convexity_problem(two) == "has 2 vertices, at least 3 expected");
  const std::array<Vec2, 3> cw{{{0, 0}, {0, 1}, {1, 0}}};
  CHECK(geo::convexity_problem(cw) == "is clockwise, counter-clockwise expected");
  const std::array<Vec2, 5> dent{{{0, 0}, {2, 0}, {2, 2}, {1, 0.5}, {0, 2}}};
  CHECK(geo::convexity_problem(dent) == "is not convex at vertex 3");
  const std::array<Vec2, 4> repeat{{{0, 0}, {1, 0}, {1, 0}, {0, 1}}};
  CHECK(geo::convexity_problem(repeat) == "repeats vertex 2");
  const std::array<Vec2, 3> nan{{{0, 0}, {1, std::nan("")}, {0, 1}}};
  CHECK(geo::convexity_problem(nan) == "has a non-finite coordinate");
  Polygon star;  // a pentagram: every turn is left, but it winds twice
  for (int k = 0; k < 5; ++k) {
    const double t = 4 * std::numbers::pi * k / 5;
    star.push_back(Vec2(std::cos(t), std::sin(t)));
  }
  CHECK(geo::convexity_problem(star) == "winds around more than once");
}

TEST_CASE("bounding boxes and the separating-axis test", "[geometry][box]") {
  const Polygon a = rectangle(2, 1), b = rectangle(2, 1, Vec2(2.5, 0)), c = rectangle(2, 1, Vec2(2, 0));
  const geo::Box ba = geo::bounding_box(a);
  CHECK(ba.lo == Vec2(-1, -0.5));
  CHECK(ba.hi == Vec2(1, 0.5));
  CHECK(ba.extent() == 2.0);
  CHECK(geo::Box{}.empty());
  CHECK(geo::bounding_box(std::span<const Vec2>{}).empty());
  CHECK_FALSE(geo::boxes_overlap(ba, geo::bounding_box(b)));
  CHECK(geo::boxes_overlap(ba, geo::bounding_box(b), 0.25));  // a gap of 0.5 closes at margin 0.25
  CHECK(geo::boxes_overlap(ba, geo::bounding_box(c)));      // touching boxes overlap
  CHECK(geo::separated(a, b));
  CHECK_FALSE(geo::separated(a, c));  // touching is not separated
  // Boxes overlap but a diagonal edge separates: the SAT sees it.
  const std::array<Vec2, 3> t1{{{0, 0}, {1, 0}, {0, 1}}}, t2{{{0.9, 0.9}, {1.5, 0.6}, {1.2, 1.5}}};
  CHECK(geo::boxes_overlap(geo::bounding_box(t1), geo::bounding_box(t2)));
  CHECK(geo::separated(t1, t2));
  CHECK(geo::separated(t2, t1));
}
